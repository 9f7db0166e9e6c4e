#!/usr/bin/env python3
"""Lap-by-lap metrics from iterations.csv of one or more runs, one panel per column, one line per
run (runs that differ only in replicate: their mean with a 95 % confidence band): RMS angle and angular velocity errors (--quantity errors: thesis Figs 5.2, 5.5, 5.7, 6.1),
RMS torque (--quantity torque: Fig 6.3), or any columns (--columns). A sweep directory stands
for all its runs.

  scripts/python scripts/plot/per_iteration.py RUN_DIR --out rms.png
  scripts/python scripts/plot/per_iteration.py out/ch6_compare --quantity torque --out tau.png
"""

import os

import fdplot

QUANTITIES = {
    "errors": ["rms_q_err_1_rad", "rms_q_err_2_rad", "rms_dq_err_1_rad_s", "rms_dq_err_2_rad_s"],
    "torque": ["rms_tau_1_Nm", "rms_tau_2_Nm"],
    "position": ["rms_pos_err_m", "max_pos_err_m"],
}


def plot(runs, columns, title=None, yscale="auto"):
    ncols = 1 if len(columns) == 1 else 2
    nrows = (len(columns) + ncols - 1) // ncols
    title = title or "Per-iteration metrics" + (f": {runs[0].label()}" if len(runs) == 1 else "")
    fig, axes = fdplot.figure(nrows, ncols, title, (4.6, 2.8))
    for i, column in enumerate(columns):
        ax = axes[i // ncols][i % ncols]
        values = [run.iterations[column] for run in runs]
        replicated = any(k in run.swept for run in runs for k in fdplot.SEED_KEYS)
        for k, (label, group) in enumerate(fdplot.replicate_sets(runs) if replicated else []):
            laps = min(len(r.iterations) for r in group)  # a diverged replicate ends early
            fdplot.band(ax, group[0].iterations["iteration"][:laps], [r.iterations[column][:laps] for r in group],
                        fdplot.color(k), label, linestyle=fdplot.LINE_STYLES[k % len(fdplot.LINE_STYLES)])
        for k, (run, v) in enumerate([] if replicated else zip(runs, values)):
            ax.plot(run.iterations["iteration"], v, color=fdplot.color(k),
                    linestyle=fdplot.LINE_STYLES[k % len(fdplot.LINE_STYLES)],
                    marker=fdplot.MARKERS[k % len(fdplot.MARKERS)], markersize=3, label=run.label())
        fdplot.set_scale(ax, values, yscale)
        ax.set_ylabel(fdplot.column_label(column))
        ax.set_xlabel("iteration")
    for j in range(len(columns), nrows * ncols):
        axes[j // ncols][j % ncols].set_visible(False)
    axes[0][0].legend()
    return fig


def main(argv=None):
    p = fdplot.parser(__doc__, "run directories or sweep directories", "FIRST_DIR/<quantity>.png",
                      many=True)
    p.add_argument("--quantity", choices=sorted(QUANTITIES), default="errors",
                   help="which columns: " + "; ".join(f"{k}: {' '.join(v)}"
                                                     for k, v in QUANTITIES.items()))
    p.add_argument("--columns", nargs="+", metavar="COL", help="iterations.csv columns instead")
    a = p.parse_args(argv)
    columns = a.columns or QUANTITIES[a.quantity]
    fig = plot(fdplot.load_runs(a.inputs), columns, a.title, a.yscale)
    default = os.path.join(a.inputs[0], ("metrics" if a.columns else a.quantity) + ".png")
    fdplot.save(fig, a.out or default)


if __name__ == "__main__":
    fdplot.run_main(main)
