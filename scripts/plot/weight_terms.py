#!/usr/bin/env python3
"""The two terms of the CMAC weight update, lap by lap (thesis Fig 5.3): the state-error term
||eta|| = ||phi||·||eps|| against the learning term ||gamma·phi·(g - phi^T w)||, for C_M and for
C_F (before beta), from trace.csv of a forward_cmac run; one column per lap (default: first, last).

  scripts/python scripts/plot/weight_terms.py RUN_DIR --out terms.png
"""

import os

import fdcmac
from fdcmac import labels, style

# (trace group, network, the terms' unit: ŵ̇/β, the network output's unit per second)
GROUPS = [("cm", r"$C_M$", r"1/(kg·m$^2$·s)"), ("cf", r"$C_F$", r"rad/s$^3$")]


def plot(run, laps=(1, -1), title=None, yscale="auto"):
    run.require_cmac("the weight-update terms")
    laps = run.laps(laps)
    title = title or f"{labels.run_label(run)}: state-error term and learning term of the weight update"
    fig, axes = style.lap_figure(len(GROUPS), [lap for lap, _ in laps], title, (4.6, 2.6))
    panels = []
    for row, (group, name, unit) in enumerate(GROUPS):
        for col, (lap, rows) in enumerate(laps):
            ax, t = axes[row][col], rows["lap_time_s"]
            eta, learning = rows["eta_norm_" + group], rows["learning_norm_" + group]
            ax.plot(t, learning, style.MEASURED, color="#d62728",
                    label=r"learning term $\|\gamma\phi(g-\phi^T\hat w)\|$")
            ax.plot(t, eta, style.MEASURED, color="#1f77b4", alpha=0.85, label=r"state-error term $\|\eta\|$")
            panels.append((ax, [eta, learning]))
        axes[row][0].set_ylabel(f"{name} update terms, " + r"$\dot{\hat w}/\beta$" + f"\n({unit})")
    style.set_scales(panels, yscale)
    return style.finish(fig)


def main(argv=None):
    p = fdcmac.plotcli.parser(__doc__, "a forward_cmac run directory", "DIR/weight_terms.png")
    fdcmac.plotcli.add_laps_arg(p, [1, -1])
    a = p.parse_args(argv)
    fig = plot(fdcmac.Run(a.input), a.laps, a.title, a.yscale)
    style.save(fig, a.out or os.path.join(a.input, "weight_terms.png"))


if __name__ == "__main__":
    fdcmac.plotcli.run_main(main)
