#!/usr/bin/env python3
"""Final-iteration metrics of a sweep against one swept key, one line per combination of the other
swept keys, one panel per metric, from the sweep's sweep.csv: the model-estimate error against
the payload (--y rms_model_est_err --where controller.type=forward_cmac: thesis Fig 6.4) or the
end-effector position error against the payload (--y max_pos_err_m rms_pos_err_m: Fig 6.5).
Runs that did not finish ok are left out (the figure says how many). A sweep with replicates
(`seed: {count: N}`) draws each line as the mean over the replicates with its 95 % confidence
interval (Student t) as error bars.

  scripts/python scripts/plot/sweep_metric.py out/ch6_payload --x arm.payload --y max_pos_err_m
"""

import os

import fdplot
from fdplot import np

def parse_where(items):
    where = {}
    for item in items or []:
        key, sep, value = item.partition("=")
        if not sep:
            raise fdplot.DataError(f"--where {item}: expected KEY=VALUE")
        where[key] = value
    return where


def _group_label(sweep, row, skip):
    """The run's label without the keys in skip; from the swept values alone when the sweep
    directory holds only sweep.csv."""
    try:
        return sweep.run(row).label(skip)
    except fdplot.DataError:
        return ", ".join(f"{k.split('.')[-1]}={fdplot.cell_text(sweep.table[k][row])}"
                         for k in sweep.keys if k not in skip)


def plot(sweep, x, ys, where=None, title=None, yscale="auto"):
    table = sweep.table
    if x not in sweep.keys:
        raise fdplot.DataError(f"{table.path}: '{x}' is not a swept key "
                               f"(swept: {', '.join(sweep.keys)})")
    keep = np.ones(len(table), dtype=bool)
    for key, value in (where or {}).items():
        keep &= np.array([fdplot.cell_matches(v, value) for v in table[key]])
    failed = keep & (table["status"] != "ok")
    keep &= ~failed
    replicated = any(k in fdplot.SEED_KEYS for k in sweep.keys)
    others = [k for k in sweep.keys if k != x and k not in (where or {}) and k not in fdplot.SEED_KEYS]
    groups = {}  # the other keys' values -> rows, in sweep order
    for row in np.flatnonzero(keep):
        groups.setdefault(tuple(fdplot.cell_text(table[k][row]) for k in others), []).append(row)
    # colour (and marker) by the values other than controller.type, line style by controller.type
    def colour_key(g):
        return tuple(v for k, v in zip(others, g) if k != "controller.type")
    def style_key(g):
        return dict(zip(others, g)).get("controller.type")
    colours = list(dict.fromkeys(colour_key(g) for g in groups))
    styles = list(dict.fromkeys(style_key(g) for g in groups))

    ncols = min(len(ys), 2)
    nrows = (len(ys) + ncols - 1) // ncols
    name = os.path.basename(os.path.abspath(sweep.path))
    title = title or f"{name}: final-iteration metrics against {x}"
    fig, axes = fdplot.figure(nrows, ncols, title, (5.2 if len(ys) > 1 else 6.4, 3.6))
    for i, y in enumerate(ys):
        ax, drawn = axes[i // ncols][i % ncols], []
        for g, rows in groups.items():
            rows = sorted(rows, key=lambda r: table[x][r])
            c, s = colours.index(colour_key(g)), styles.index(style_key(g))
            style = dict(color=fdplot.color(c), linestyle=fdplot.LINE_STYLES[s % len(fdplot.LINE_STYLES)],
                         marker=fdplot.MARKERS[c % len(fdplot.MARKERS)], markersize=7 - 1.5 * (c % 3),
                         markerfacecolor="none",
                         label=_group_label(sweep, rows[0], {x, *(where or {}), *fdplot.SEED_KEYS}))
            if replicated:  # mean ± 95 % CI over the replicates at each x
                xs = sorted(set(table[x][rows]))
                stats = [fdplot.mean_ci([table[y][r] for r in rows if table[x][r] == v]) for v in xs]
                drawn.append([m for m, _ in stats])
                ax.errorbar(xs, drawn[-1], yerr=[0 if h != h else h for _, h in stats], capsize=3, **style)
                continue
            drawn.append(table[y][rows])
            ax.plot(table[x][rows], drawn[-1], **style)
        fdplot.set_scale(ax, drawn, yscale)
        ax.set_xlabel(fdplot.column_label(x))
        ax.set_ylabel(fdplot.column_label(y, "final iteration" + (", mean ± 95 % CI" if replicated else "")))
        if failed.any():
            ax.text(0.01, 0.99, f"{failed.sum()} runs not ok, not shown", transform=ax.transAxes,
                    va="top", fontsize=8, color="C3")
    for j in range(len(ys), nrows * ncols):
        axes[j // ncols][j % ncols].set_visible(False)
    axes[0][0].legend()
    return fig


def main(argv=None):
    p = fdplot.parser(__doc__, "a sweep directory (holding sweep.csv) or its sweep.csv",
                      "DIR/sweep_Y.png")
    p.add_argument("--x", default="arm.payload", help="the swept key on x (default: arm.payload)")
    p.add_argument("--y", nargs="+", default=["max_pos_err_m"], metavar="COL",
                   help="sweep.csv metric columns, one panel each (default: max_pos_err_m)")
    p.add_argument("--where", nargs="+", metavar="KEY=VALUE",
                   help="keep only the rows with these swept values, "
                        "e.g. controller.type=forward_cmac")
    a = p.parse_args(argv)
    sweep = fdplot.Sweep(a.input)
    fig = plot(sweep, a.x, a.y, parse_where(a.where), a.title, a.yscale)
    fdplot.save(fig, a.out or os.path.join(sweep.path, f"sweep_{a.y[0]}.png"))


if __name__ == "__main__":
    fdplot.run_main(main)
