#!/usr/bin/env python3
"""Last-lap metrics of a sweep against one swept key, one line per combination of the other
swept keys, one panel per metric, from the sweep's sweep.csv: the model-estimate error against
the payload (--y rms_model_est_err --where controller.type=forward_cmac: thesis Fig 6.4) or the
end-effector position error against the payload (--y max_pos_err_m rms_pos_err_m: Fig 6.5).
A per-joint metric with '*' for the joint (rms_tau_*_Nm) is the worst joint. Runs that did not
finish ok are left out (the title says how many). A sweep with replicates (`seed: {count: N}`)
draws each line as the mean over the replicates with its 95 % confidence interval (Student t)
as error bars.

  scripts/python scripts/plot/sweep_metric.py out/ch6_payload --x arm.payload --y max_pos_err_m
"""

import os

import numpy as np

import fdcmac
from fdcmac import labels, stats, style
from fdcmac.results import cell_matches, cell_text, column_values


def parse_where(items):
    where = {}
    for item in items or []:
        key, sep, value = item.partition("=")
        if not sep:
            raise fdcmac.DataError(f"--where {item}: expected KEY=VALUE")
        where[key] = value
    return where


def _representative(sweep, row):
    """The run of a row (its config names the variant), or a stand-in holding the swept values
    when the sweep directory holds only sweep.csv."""
    try:
        return sweep.run(row)
    except fdcmac.DataError:
        class Values:
            config = {}
            summary = {}
            urdf = False
            name = sweep.name
        v = Values()
        v.swept = {k: cell_text(sweep.table[k].iloc[row]) for k in sweep.keys}
        return v


def plot(sweep, x, ys, where=None, title=None, yscale="auto", xlabel=None):
    """xlabel: the x axis's label, when the swept key's usual one does not fit the study."""
    table = sweep.table
    if x not in sweep.keys:
        raise fdcmac.DataError(f"{table.path}: '{x}' is not a swept key "
                               f"(swept: {', '.join(sweep.keys)})")
    keep = np.ones(len(table), dtype=bool)
    for key, value in (where or {}).items():
        keep &= np.array([cell_matches(v, value) for v in table[key]])
    failed = keep & (table["status"] != "ok").to_numpy()
    keep &= ~failed
    replicated = any(k in stats.SEED_KEYS for k in sweep.keys)
    others = [k for k in sweep.keys if k != x and k not in (where or {}) and k not in stats.SEED_KEYS]
    groups = {}  # the other keys' values -> rows, in sweep order
    for row in np.flatnonzero(keep):
        groups.setdefault(tuple(cell_text(table[k].iloc[row]) for k in others), []).append(row)
    if not groups:
        raise fdcmac.DataError(f"{table.path}: no finished run matches {where or 'the sweep'}")
    reps = [_representative(sweep, rows[0]) for rows in groups.values()]
    skip = {x, *(where or {}), *stats.SEED_KEYS}
    styles = style.Styles([r.config or r.swept for r in reps],
                          [labels.run_label(r, skip=skip, others=reps) for r in reps])
    joints = fdcmac.results.joint_count(table.columns)
    urdf = any(getattr(r, "urdf", False) for r in reps)

    ncols = len(ys) if len(ys) <= 3 else 2
    nrows = (len(ys) + ncols - 1) // ncols
    notes = []
    if replicated:
        notes.append("mean ± 95 % CI over the replicates")
    if failed.any():
        notes.append(f"{failed.sum()} runs not ok, not shown")
    title = title or (f"{sweep.name}: last-lap metrics against "
                      f"{labels.column_label(x, urdf=urdf).rsplit(' (', 1)[0]}")
    if notes:
        title += "\n(" + "; ".join(notes) + ")"
    fig, axes = style.figure(nrows, ncols, title, (4.4 if len(ys) > 1 else 6.4, 3.2))
    panels = []
    xs_all = np.asarray(table[x], dtype=float) if table[x].dtype != object else None
    if xs_all is None:
        raise fdcmac.DataError(f"{table.path}: the swept key '{x}' is not numeric")
    for i, y in enumerate(ys):
        ax, drawn = axes[i // ncols][i % ncols], []
        yv = np.asarray(column_values(table, y, joints), dtype=float)
        for k, rows in enumerate(groups.values()):
            rows = sorted(rows, key=lambda r: xs_all[r])
            line = dict(styles[k], linestyle=style.MEASURED, markersize=5)
            if replicated:  # mean ± 95 % CI over the replicates at each x
                xs = sorted(set(xs_all[rows]))
                ci = [stats.mean_ci([yv[r] for r in rows if xs_all[r] == v]) for v in xs]
                drawn.append([m for m, _ in ci])
                ax.errorbar(xs, drawn[-1], yerr=[0 if h != h else h for _, h in ci], capsize=3, **line)
                continue
            drawn.append(yv[rows])
            ax.plot(xs_all[rows], drawn[-1], **line)
        panels.append((ax, drawn))
        ax.set_xlabel(xlabel or labels.column_label(x, urdf=urdf))
        ax.set_ylabel(labels.column_label(y, "last lap", joints=joints))
    style.set_scales(panels, yscale)
    style.hide_unused(axes, len(ys))
    return style.finish(fig)


def main(argv=None):
    p = fdcmac.plotcli.parser(__doc__, "a sweep directory (holding sweep.csv) or its sweep.csv",
                              "DIR/sweep_Y.png")
    p.add_argument("--x", default="arm.payload", help="the swept key on x (default: arm.payload)")
    p.add_argument("--y", nargs="+", default=["max_pos_err_m"], metavar="COL",
                   help="sweep.csv metric columns, one panel each (default: max_pos_err_m)")
    p.add_argument("--where", nargs="+", metavar="KEY=VALUE",
                   help="keep only the rows with these swept values, "
                        "e.g. controller.type=forward_cmac")
    a = p.parse_args(argv)
    sweep = fdcmac.Sweep(a.input)
    fig = plot(sweep, a.x, a.y, parse_where(a.where), a.title, a.yscale)
    style.save(fig, a.out or os.path.join(sweep.path, f"sweep_{a.y[0].replace('*', 'worst')}.png"))


if __name__ == "__main__":
    fdcmac.plotcli.run_main(main)
