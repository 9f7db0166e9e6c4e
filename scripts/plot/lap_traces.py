#!/usr/bin/env python3
"""One trace.csv column against time within the lap, one line per run, one panel column per lap:
the end-effector position error after convergence (--column pos_err_m --laps -1: thesis Figs 5.8,
6.2) or the torque of a joint in the first and last lap (--column tau_1_Nm --stack: Figs 5.9,
5.10). A sweep directory stands for all its runs.

  scripts/python scripts/plot/lap_traces.py RUN_DIR... --column pos_err_m --laps -1 --out pos.png
"""

import os

import fdcmac
from fdcmac import labels, style


def plot(runs, column, laps=(1, -1), title=None, yscale="auto", stack=False):
    """stack: one row of panels per run (rows share their y range), for runs whose values differ
    too much to read on one axis, each row titled with its run; otherwise all runs in one row."""
    per_run = [run.laps(laps) for run in runs]
    lap_numbers = [lap for lap, _ in per_run[0]]
    title = title or labels.column_label(column).rsplit(" (", 1)[0].capitalize() + " within the lap" + (
        f": {labels.run_label(runs[0])}" if len(runs) == 1 else "")
    panel = (4.6 if len(lap_numbers) > 1 else 7, 2.3 if stack else 3.4)
    fig, axes = style.lap_figure(len(runs) if stack else 1, lap_numbers, title, panel,
                                 sharey="row" if stack else False)
    styles = style.Styles.of_runs(runs)
    values = {}  # panel -> the values drawn in it
    for k, (run, run_laps) in enumerate(zip(runs, per_run)):
        row = k if stack else 0
        line = styles[k]
        line.pop("marker"), line.pop("markerfacecolor")
        for col, (lap, rows) in enumerate(run_laps[: len(lap_numbers)]):
            ax = axes[row][col]
            values.setdefault(ax, []).append(rows[column])
            label = line["label"] + ("" if lap == lap_numbers[col] else f" (lap {lap})")
            ax.plot(rows["lap_time_s"], rows[column], linestyle=style.MEASURED,
                    **dict(line, label=label))
            if stack and len(runs) > 1:
                ax.set_title(f"lap (iteration) {lap_numbers[col]}: {styles[k]['label']}", fontsize=8)
        axes[row][0].set_ylabel(labels.column_label(column))
    style.set_scales(list(values.items()), yscale)
    return style.finish(fig)


def main(argv=None):
    p = fdcmac.plotcli.parser(__doc__, "run directories or sweep directories", "FIRST_DIR/trace_COLUMN.png",
                              many=True)
    p.add_argument("--column", default="pos_err_m", help="trace.csv column (default: pos_err_m)")
    fdcmac.plotcli.add_laps_arg(p, [1, -1])
    p.add_argument("--stack", action="store_true", help="one row of panels per run")
    a = p.parse_args(argv)
    fig = plot(fdcmac.load_runs(a.inputs), a.column, a.laps, a.title, a.yscale, a.stack)
    style.save(fig, a.out or os.path.join(a.inputs[0], f"trace_{a.column}.png"))


if __name__ == "__main__":
    fdcmac.plotcli.run_main(main)
