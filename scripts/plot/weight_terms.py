#!/usr/bin/env python3
"""The two terms of the CMAC weight update, lap by lap (thesis Fig 5.3): the state-error term
||eta|| = ||phi||·||eps|| against the learning term ||gamma·phi·(g - phi^T w)||, for C_M and for
C_F (before beta), from trace.csv of a forward_cmac run; one column per lap (default: first, last).

  scripts/python scripts/plot/weight_terms.py RUN_DIR --out terms.png
"""

import os

import fdplot

GROUPS = [("cm", r"$C_M$ update terms"), ("cf", r"$C_F$ update terms")]


def plot(run, laps=(1, -1), title=None, yscale="auto"):
    run.require_cmac("the weight-update terms")
    laps = run.laps(laps)
    title = title or f"{run.label()}: state-error term and learning term of the weight update"
    fig, axes = fdplot.lap_figure(len(GROUPS), [lap for lap, _ in laps], title, (4.6, 2.8))
    for row, (group, name) in enumerate(GROUPS):
        for col, (lap, rows) in enumerate(laps):
            ax, t = axes[row][col], rows["lap_time_s"]
            eta, learning = rows["eta_norm_" + group], rows["learning_norm_" + group]
            ax.plot(t, learning, color="C1",
                    label=r"learning term $\|\gamma\phi(g-\phi^T\hat w)\|$")
            ax.plot(t, eta, color="C0", alpha=0.85, label=r"state-error term $\|\eta\|$")
            fdplot.set_scale(ax, [eta, learning], yscale)
        axes[row][0].set_ylabel(f"{name}\n(weight-rate units, before β)")
    axes[0][0].legend()
    return fig


def main(argv=None):
    p = fdplot.parser(__doc__, "a forward_cmac run directory", "DIR/weight_terms.png")
    fdplot.add_laps_arg(p, [1, -1])
    a = p.parse_args(argv)
    fig = plot(fdplot.Run(a.input), a.laps, a.title, a.yscale)
    fdplot.save(fig, a.out or os.path.join(a.input, "weight_terms.png"))


if __name__ == "__main__":
    fdplot.run_main(main)
