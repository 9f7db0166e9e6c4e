#!/usr/bin/env python3
"""CMAC estimates against their actual values, lap by lap (thesis Figs 5.1, 5.4, 5.6): the three
entries of C_M beside the true M^-1 and the two of C_F beside the true -M^-1 V, from trace.csv of
a forward_cmac run, with time within the lap on x and one column per lap (default: first, last).
The estimate is solid in the run's colour, the actual value dashed, the model estimate dotted.

  scripts/python scripts/plot/estimates.py RUN_DIR --out estimates.png
"""

import os

import fdcmac
from fdcmac import labels, style

# (column suffix, quantity label with unit)
ENTRIES = [
    ("minv_11_per_kg_m2", r"$\hat C_{M,11}$, $M^{-1}_{11}$ (1/(kg·m$^2$))"),
    ("minv_12_per_kg_m2", r"$\hat C_{M,12}$, $M^{-1}_{12}$ (1/(kg·m$^2$))"),
    ("minv_22_per_kg_m2", r"$\hat C_{M,22}$, $M^{-1}_{22}$ (1/(kg·m$^2$))"),
    ("f_1_rad_s2", r"$\hat C_{F,1}$, $(-M^{-1}V)_1$ (rad/s$^2$)"),
    ("f_2_rad_s2", r"$\hat C_{F,2}$, $(-M^{-1}V)_2$ (rad/s$^2$)"),
]


def plot(run, laps=(1, -1), title=None, yscale="linear", with_model=False):
    run.require_cmac("CMAC estimates")
    laps = run.laps(laps)
    title = title or f"{labels.run_label(run)}: CMAC estimates and their actual values"
    fig, axes = style.lap_figure(len(ENTRIES), [lap for lap, _ in laps], title, (4.6, 1.8))
    colour = style.Styles.of_runs([run])[0]["color"]
    panels = []
    for row, (suffix, ylabel) in enumerate(ENTRIES):
        for col, (lap, rows) in enumerate(laps):
            ax, t = axes[row][col], rows["lap_time_s"]
            lines = [rows["cmac_" + suffix], rows["true_" + suffix]]
            ax.plot(t, lines[0], style.MEASURED, color=colour, label="CMAC estimate")
            ax.plot(t, lines[1], style.REFERENCE, color="black", linewidth=1.0,
                    label="actual value (true plant)")
            if with_model:
                lines.append(rows["model_" + suffix])
                ax.plot(t, lines[2], style.MODEL, color="0.45", label="model estimate g")
            panels.append((ax, lines))
        axes[row][0].set_ylabel(ylabel)
    style.set_scales(panels, yscale)
    return style.finish(fig)


def main(argv=None):
    p = fdcmac.plotcli.parser(__doc__, "a forward_cmac run directory", "DIR/estimates.png", yscale="linear")
    fdcmac.plotcli.add_laps_arg(p, [1, -1])
    p.add_argument("--with-model", action="store_true",
                   help="also draw the model estimate g that supervises the learning "
                        "(methods 2, 3)")
    a = p.parse_args(argv)
    fig = plot(fdcmac.Run(a.input), a.laps, a.title, a.yscale, a.with_model)
    style.save(fig, a.out or os.path.join(a.input, "estimates.png"))


if __name__ == "__main__":
    fdcmac.plotcli.run_main(main)
