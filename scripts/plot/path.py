#!/usr/bin/env python3
"""The end-effector path in the plane: desired (x_des, y_des) against actual (x, y) from
trace.csv, one panel per traced lap (default the first and last), one line pair per run. A sweep
directory stands for all its runs. Any run with a trace: the square of the thesis or a path of
task.path (docs/config.md).

  scripts/python scripts/plot/path.py RUN_DIR... [--laps 1 -1] --out path.png
"""

import os

import fdplot


def plot(runs, laps=(1, -1), title=None):
    per_run = [run.laps(laps) for run in runs]
    lap_numbers = [lap for lap, _ in per_run[0]]
    title = title or "End-effector path, desired (dashed) and actual (solid)" + (
        f": {runs[0].label()}" if len(runs) == 1 else "")
    fig, axes = fdplot.figure(1, len(lap_numbers), title, (4.2, 4.2))
    for col, lap in enumerate(lap_numbers):
        ax = axes[0][col]
        ax.set_title(f"iteration {lap}")
        for k, (run, run_laps) in enumerate(zip(runs, per_run)):
            if col >= len(run_laps):
                continue
            _, rows = run_laps[col]
            # each run's own reference (runs of a sweep may track different paths)
            ax.plot(rows["x_des_m"], rows["y_des_m"], color=fdplot.color(k), linestyle="--", linewidth=0.8,
                    alpha=0.7)
            ax.plot(rows["x_m"], rows["y_m"], color=fdplot.color(k), linewidth=1.2, label=run.label())
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
    axes[0][0].legend(fontsize=7)
    return fig


def main(argv=None):
    p = fdplot.parser(__doc__, "run directories or sweep directories", "FIRST_DIR/path.png", many=True)
    fdplot.add_laps_arg(p, [1, -1])
    a = p.parse_args(argv)
    fig = plot(fdplot.load_runs(a.inputs), a.laps, a.title)
    fdplot.save(fig, a.out or os.path.join(a.inputs[0], "path.png"))


if __name__ == "__main__":
    fdplot.run_main(main)
