#!/usr/bin/env python3
"""Lap-by-lap metrics from iterations.csv of one or more runs, one panel per column, one line per
run (runs that differ only in replicate: their mean with a 95 % confidence band): RMS angle and
angular velocity errors of every joint (--quantity errors: thesis Figs 5.2, 5.5, 5.7, 6.1), RMS
torque (--quantity torque: Fig 6.3), or any columns (--columns; a per-joint column stands for every
joint of the arm). --worst-joint draws one panel per quantity: the largest value over the joints.
A sweep directory stands for all its runs.

  scripts/python scripts/plot/per_iteration.py RUN_DIR --out rms.png
  scripts/python scripts/plot/per_iteration.py out/ch6_compare --quantity torque --out tau.png
"""

import os

import fdcmac
from fdcmac import labels, stats, style
from fdcmac.results import column_values

QUANTITIES = {
    "errors": ["rms_q_err_1_rad", "rms_dq_err_1_rad_s"],
    "torque": ["rms_tau_1_Nm"],
    "position": ["rms_pos_err_m", "max_pos_err_m"],
}
WORDS = {"errors": "RMS angle and angular velocity errors", "torque": "RMS torque",
         "position": "end-effector position error"}


def expand(columns, joints, worst=False):
    """The columns to draw: a per-joint column as every joint's (or, worst, as the worst joint)."""
    out = []
    for c in columns:
        if labels.joint_of(c) is None or "*" in c:
            out.append(c)
        elif worst and joints > 1:
            out.append(labels.per_joint(c, 1)[0].replace(f"_{labels.joint_of(c)}_", "_*_", 1))
        else:
            out.extend(labels.per_joint(c, joints))
    return out


def plot(runs, columns, title=None, yscale="auto", worst=False, what=None):
    joints = max(r.joints for r in runs)
    columns = expand(columns, joints, worst)
    ncols = 1 if len(columns) == 1 else (2 if joints <= 2 or len(columns) % 3 else 3)
    nrows = (len(columns) + ncols - 1) // ncols
    what = what or "; ".join(labels.column_label(c).rsplit(" (", 1)[0] for c in columns[:3]) + \
        ("; …" if len(columns) > 3 else "")
    title = title or f"{what[0].upper()}{what[1:]}, lap by lap" + (
        f": {labels.run_label(runs[0])}" if len(runs) == 1 else "")
    fig, axes = style.figure(nrows, ncols, title, (4.6, 2.6))
    replicated = any(k in run.swept for run in runs for k in stats.SEED_KEYS)
    groups = replicate_sets(runs) if replicated else [(None, [r]) for r in runs]
    styles = style.Styles([g[0].config or g[0].swept for _, g in groups],
                          [label or labels.run_label(g[0], others=runs) for label, g in groups])
    panels = []
    for i, column in enumerate(columns):
        ax = axes[i // ncols][i % ncols]
        drawn = []
        for k, (label, group) in enumerate(groups):
            laps = min(len(r.iterations) for r in group)  # a diverged replicate ends early
            x = group[0].iterations["iteration"][:laps]
            values = [column_values(r.iterations, column, joints)[:laps] for r in group]
            if replicated:
                drawn.append(style.band(ax, x, values, styles[k], styles[k]["label"]))
            else:
                ax.plot(x, values[0], linestyle=style.MEASURED, markersize=3, **styles[k])
                drawn.append(values[0])
        panels.append((ax, drawn))
        ax.set_ylabel(labels.column_label(column, joints=joints))
        style.lap_axis(ax)
    style.set_scales(panels, yscale)
    style.hide_unused(axes, len(columns))
    return style.finish(fig)


def replicate_sets(runs):
    """Runs of a sweep grouped by their label without the replicate keys, in order of first
    appearance: [(label, [runs])]."""
    groups = {}
    for run in runs:
        groups.setdefault(labels.run_label(run, skip=stats.SEED_KEYS, others=runs), []).append(run)
    return list(groups.items())


def main(argv=None):
    p = fdcmac.plotcli.parser(__doc__, "run directories or sweep directories", "FIRST_DIR/<quantity>.png",
                              many=True)
    p.add_argument("--quantity", choices=sorted(QUANTITIES), default="errors",
                   help="which columns: " + "; ".join(f"{k}: {' '.join(v)}"
                                                     for k, v in QUANTITIES.items()))
    p.add_argument("--columns", nargs="+", metavar="COL", help="iterations.csv columns instead")
    p.add_argument("--worst-joint", action="store_true",
                   help="one panel per per-joint quantity: its largest value over the joints")
    a = p.parse_args(argv)
    columns = a.columns or QUANTITIES[a.quantity]
    fig = plot(fdcmac.load_runs(a.inputs), columns, a.title, a.yscale, a.worst_joint,
               None if a.columns else WORDS[a.quantity])
    default = os.path.join(a.inputs[0], ("metrics" if a.columns else a.quantity) + ".png")
    style.save(fig, a.out or default)


if __name__ == "__main__":
    fdcmac.plotcli.run_main(main)
