#!/usr/bin/env python3
"""The end-effector path: desired (dashed) against actual (solid) from trace.csv, one panel per
traced lap (default the first and last), one line pair per run, drawn in the path's own plane:
x–y for a planar arm, the plane the path lies in (x–z for a vertical square) for an arm in
space, or in 3-D when the path leaves every axis plane. A sweep directory stands for all its
runs. Any run with a trace: the square of the thesis or a path of task.path (docs/config.md).

  scripts/python scripts/plot/path.py RUN_DIR... [--laps 1 -1] --out path.png
"""

import os

import numpy as np
from matplotlib.ticker import MaxNLocator

import fdcmac
from fdcmac import labels, style

AXES = ("x", "y", "z")


def plane(per_run):
    """The axes to draw: the two the desired paths span, or all three."""
    present = [a for a in AXES if all(f"{a}_des_m" in rows.columns for laps in per_run for _, rows in laps)]
    if len(present) <= 2:
        return present
    spans = {a: max(float(np.ptp(rows[f"{a}_des_m"])) for laps in per_run for _, rows in laps)
             for a in present}
    largest = max(spans.values()) or 1.0
    flat = [a for a in present if spans[a] < 1e-6 * largest]
    return [a for a in present if a not in flat] if flat else present


def plot(runs, laps=(1, -1), title=None):
    per_run = [run.laps(laps) for run in runs]
    lap_numbers = [lap for lap, _ in per_run[0]]
    axes_drawn = plane(per_run)
    where = "in space" if len(axes_drawn) == 3 else f"in the {'–'.join(axes_drawn)} plane"
    title = title or f"End-effector path {where}, desired (dashed) and actual (solid)" + (
        f": {labels.run_label(runs[0])}" if len(runs) == 1 else "")
    three_d = len(axes_drawn) == 3
    fig, axes = style.figure(1, len(lap_numbers), title, (4.2, 4.2),
                             projection="3d" if three_d else None)
    styles = style.Styles.of_runs(runs)
    for col, lap in enumerate(lap_numbers):
        ax = axes[0][col]
        ax.set_title(f"lap (iteration) {lap}")
        for k, (run, run_laps) in enumerate(zip(runs, per_run)):
            if col >= len(run_laps):
                continue
            _, rows = run_laps[col]
            line = styles[k]
            line.pop("marker"), line.pop("markerfacecolor")
            desired = [rows[f"{a}_des_m"] for a in axes_drawn]
            actual = [rows[f"{a}_m"] for a in axes_drawn]
            # each run's own reference (runs of a sweep may track different paths)
            ax.plot(*desired, color=line["color"], linestyle=style.REFERENCE, linewidth=0.8, alpha=0.7)
            ax.plot(*actual, linestyle=style.MEASURED, linewidth=1.2, **line)
        if not three_d:
            ax.set_aspect("equal", adjustable="datalim")
        for axis in (ax.xaxis, ax.yaxis):
            axis.set_major_locator(MaxNLocator(5))
        ax.set_xlabel(f"{axes_drawn[0]} (m)")
        ax.set_ylabel(f"{axes_drawn[1]} (m)")
        if three_d:
            ax.set_zlabel(f"{axes_drawn[2]} (m)")
    return style.finish(fig)


def main(argv=None):
    p = fdcmac.plotcli.parser(__doc__, "run directories or sweep directories", "FIRST_DIR/path.png", many=True)
    fdcmac.plotcli.add_laps_arg(p, [1, -1])
    a = p.parse_args(argv)
    fig = plot(fdcmac.load_runs(a.inputs), a.laps, a.title)
    style.save(fig, a.out or os.path.join(a.inputs[0], "path.png"))


if __name__ == "__main__":
    fdcmac.plotcli.run_main(main)
