"""The visual language of every fdcmac figure, declared once:

- colour and marker: the controller variant (VARIANTS): FD-CMAC method 3 is the same blue circle
  in every figure; variants of one controller not in the table share its family and take a
  colour of their own from EXTRA_COLOURS (the same one in every figure);
- shade: the setting within one variant (the feedback gain, a payload): dark to light in the
  order of the setting, hollow markers after the first; a variant drawn alone whose runs differ
  by a word (a path, a robot) gives each run a colour of its own instead, as shades of one
  colour hide an unordered difference;
- line style: what a line is, and nothing else: solid what the arm did or the controller learned,
  dashed the desired or true value it is compared with, dotted the model estimate g;
- layout: constrained layout, the legend in its own row below the panels (never over data),
  titles in words, units on every axis, whole-number lap ticks, one y scale type per figure.

Figures are made with figure()/lap_figure(), finished with finish() and written with save();
FDCMAC_FIGURE_CHECK=1 makes save() refuse a figure that figcheck.problems() finds fault with.
"""

import colorsys
import os
import re
import textwrap
import warnings
import zlib

import matplotlib

matplotlib.use("Agg")  # headless: files only, no display needed
import matplotlib.colors as mcolors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

from . import labels  # noqa: E402

DPI = 110
CHECK = os.environ.get("FDCMAC_FIGURE_CHECK", "") not in ("", "0")
if CHECK:  # matplotlib's warnings (a label that does not fit, a log axis of no positive value) fail
    warnings.filterwarnings("error", category=UserWarning)
    warnings.filterwarnings("error", category=RuntimeWarning)
    warnings.filterwarnings("error", category=matplotlib.MatplotlibDeprecationWarning)

plt.rcParams.update({
    "font.size": 9,
    "axes.titlesize": 9,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "legend.fontsize": 8,
    "lines.linewidth": 1.2,
    "figure.dpi": DPI,
})

# variant (labels.variant) -> (colour, marker)
VARIANTS = {
    "FD-CMAC method 1": ("#17becf", "v"),
    "FD-CMAC method 2": ("#9467bd", "^"),
    "FD-CMAC method 3": ("#1f77b4", "o"),
    "FD-CMAC method 3 with C_F on the model": ("#2ca02c", "P"),
    "computed torque (real model)": ("#8c564b", "D"),
    "computed torque (nominal model)": ("#ff7f0e", "s"),
    "adaptive CT (real model)": ("#e377c2", "X"),
    "adaptive CT (nominal model)": ("#d62728", "X"),
    "Slotine–Li (real model)": ("#7f7f7f", "*"),
    "Slotine–Li (nominal model)": ("#bcbd22", "*"),
    "PD (real model)": ("#000000", "d"),
    "PD (nominal model)": ("#000000", "d"),
}
EXTRA_COLOURS = ["#393b79", "#637939", "#8c6d31", "#843c39", "#7b4173", "#3182bd", "#e6550d",
                 "#31a354", "#756bb1", "#636363"]
EXTRA_MARKERS = ["h", "p", "<", ">", "8", "H"]
# line style: what the line is
MEASURED, REFERENCE, MODEL = "-", "--", ":"


def variant_style(name):
    """(colour, marker) of a variant: from VARIANTS, else one of the extras chosen by the name
    (the same in every figure)."""
    if name in VARIANTS:
        return VARIANTS[name]
    h = zlib.crc32((name or "").encode())
    return EXTRA_COLOURS[h % len(EXTRA_COLOURS)], EXTRA_MARKERS[h % len(EXTRA_MARKERS)]


def shade(colour, k, n):
    """The k-th of n shades of colour, k = 0 the colour itself, later ones lighter."""
    if n <= 1 or k == 0:
        return colour
    r, g, b = mcolors.to_rgb(colour)
    h, l, s = colorsys.rgb_to_hls(r, g, b)
    l = l + (0.85 - l) * 0.75 * k / (n - 1) if l < 0.85 else l * (1 - 0.5 * k / (n - 1))
    return mcolors.to_hex(colorsys.hls_to_rgb(h, l, s))


def _ordered_difference(configs):
    """True when the configs differ only in numbers (a gain, a payload, a seed: an order a
    shade can show) or not at all; False when some key differs by a word (a path, a robot)."""
    keys = set().union(*(c.keys() for c in configs)) - {"name"} if configs else set()
    for key in keys:
        values = {str(c.get(key)) for c in configs}
        if len(values) > 1 and not all(_NUMBERS.match(v) for v in values):
            return False
    return True


def _distance(a, b):
    """Euclidean distance of two colours in RGB (0 to √3)."""
    return float(np.linalg.norm(np.subtract(mcolors.to_rgb(a), mcolors.to_rgb(b))))


_NUMBERS = re.compile(r"^(None|null|[-+0-9.eE,\[\]\s]*)$")  # a number, a list of numbers, or unset


class Styles:
    """The style of each run (or group of runs) drawn in one figure: colour and marker by variant,
    shade by the setting within the variant, labels that tell the runs apart."""

    def __init__(self, configs, label_texts):
        """configs: one flattened config (or swept values) per line drawn; label_texts: their
        legend labels."""
        self.variants = [labels.variant(c) for c in configs]
        self.labels = list(label_texts)
        used = {}
        self.styles = []
        extra = 0
        for v in dict.fromkeys(self.variants):
            colour, marker = variant_style(v)
            if colour in used.values() and v not in VARIANTS:  # two extras drawn together: the next free
                free = [c for c in EXTRA_COLOURS if c not in used.values()
                and all(_distance(c, u) > 0.25 for u in used.values())]  # none near the variant's own
                colour = free[extra % len(free)] if free else colour
                extra += 1
            used[v] = colour
        self._base = {v: (used[v], variant_style(v)[1]) for v in used}
        counts = {v: self.variants.count(v) for v in used}
        # one variant alone whose runs differ by an unordered setting (path, robot): shades of
        # one colour would hide the difference, so each run takes a colour of its own
        own = len(used) == 1 and not _ordered_difference(configs)
        free = [c for c in EXTRA_COLOURS if c not in used.values()
                and all(_distance(c, u) > 0.25 for u in used.values())]  # none near the variant's own
        seen = {}
        for v in self.variants:
            k = seen.get(v, 0)
            seen[v] = k + 1
            colour, marker = self._base[v]
            if own:
                colour = colour if k == 0 else free[(k - 1) % len(free)]
            else:
                colour = shade(colour, k, counts[v])
            self.styles.append(dict(color=colour, marker=marker,
                                    markerfacecolor=None if k == 0 else "none"))

    def __getitem__(self, i):
        return dict(self.styles[i], label=self.labels[i])

    @classmethod
    def of_runs(cls, runs, skip=()):
        return cls([r.config or r.swept for r in runs],
                   [labels.run_label(r, skip=skip, others=runs) for r in runs])


def figure(nrows, ncols, title, panel_size=(4.6, 2.5), legend=True, projection=None, **subplots):
    """A figure of nrows x ncols panels (axes always a 2-D array), the title wrapped on top and,
    with legend, a row below the panels for finish() to put the legend in; subplots: more
    plt.subplots arguments (sharey=...)."""
    size = (panel_size[0] * ncols, panel_size[1] * nrows + 0.7 + (0.5 if legend else 0))
    fig = plt.figure(figsize=size, layout="constrained", dpi=DPI)
    heights = [panel_size[1]] * nrows + ([0.01] if legend else [])
    gs = fig.add_gridspec(nrows + (1 if legend else 0), ncols, height_ratios=heights)
    axes = np.empty((nrows, ncols), dtype=object)
    sharex, sharey = subplots.pop("sharex", False), subplots.pop("sharey", False)
    for r in range(nrows):
        for c in range(ncols):
            share = {}
            if sharex == "col" and r > 0:
                share["sharex"] = axes[0][c]
            if sharey == "row" and c > 0:
                share["sharey"] = axes[r][0]
            axes[r][c] = fig.add_subplot(gs[r, c], projection=projection, **share)
            if sharex == "col" and r < nrows - 1:
                axes[r][c].tick_params(labelbottom=False)
            if sharey == "row" and c > 0:
                axes[r][c].tick_params(labelleft=False)
    if legend:
        fig.legend_axes = fig.add_subplot(gs[nrows, :])
        fig.legend_axes.set_axis_off()
    width = max(40, int(size[0] * 12.5))
    fig.suptitle("\n".join(textwrap.fill(line, width) for line in title.split("\n")), fontsize=10)
    return fig, axes


def lap_figure(nrows, laps, title, panel_size=(4.6, 2.5), **subplots):
    """One column per lap, titled with the lap number, x = time within the lap (shared down a
    column)."""
    fig, axes = figure(nrows, len(laps), title, panel_size, sharex="col", **subplots)
    for col, lap in enumerate(laps):
        axes[0][col].set_title(f"lap (iteration) {lap}")
        axes[-1][col].set_xlabel("time within the lap (s)")
    return fig, axes


def lap_axis(ax):
    """x = lap number: whole-number ticks and the label."""
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_xlabel(labels.column_label("iteration"))


def hide_unused(axes, used):
    """Removes the panels after the first used ones (no empty panels)."""
    flat = list(np.ravel(axes))
    for ax in flat[used:]:
        ax.remove()


def choose_scale(arrays, yscale="auto"):
    """'log' or 'linear' for values: auto = log when they are all >= 0 and their positive part
    spans more than a factor 30 (1st to 99th percentile)."""
    if yscale != "auto":
        return yscale
    v = np.concatenate([np.ravel(np.asarray(a, dtype=float)) for a in arrays] or [np.zeros(0)])
    v = v[np.isfinite(v)]
    pos = v[v > 0]
    spread = len(pos) and (v >= 0).all() and np.percentile(pos, 99) > 30 * np.percentile(pos, 1)
    return "log" if spread else "linear"


def set_scales(panels, yscale="auto"):
    """One y scale type for all the panels of a figure: panels = [(ax, [arrays drawn])]; auto is
    log when every panel's values are >= 0 with a positive part and some panel's span more than
    a factor 30. On a log axis of a time trace (>= 200 values) the bottom leaves out the tail of
    near-zero samples (e.g. the zero error at t = 0). Returns the scale."""
    scales = [yscale] * len(panels)
    if yscale == "auto":
        choices = [choose_scale(arrays) for _, arrays in panels]
        values = [np.concatenate([np.ravel(np.asarray(a, dtype=float)) for a in arrays] or [np.zeros(0)])
                  for _, arrays in panels]
        positive = all(len(v[np.isfinite(v)]) and (v[np.isfinite(v)] > 0).all() for v in values)
        if "log" not in choices:
            scales = ["linear"] * len(panels)
        elif positive:  # every value can be drawn on a log axis: all panels log
            scales = ["log"] * len(panels)
        else:  # zeros or negative values in some panel: each panel its own, and the figure says so
            scales = choices
            if len(set(choices)) > 1 and panels:
                fig = panels[0][0].figure
                if fig._suptitle is not None:
                    fig._suptitle.set_text(fig._suptitle.get_text() +
                                           "\n(y axes: log where the values span more than a factor 30, "
                                           "linear where they hold zeros or less)")
        yscale = "log" if "log" in scales else "linear"
    for (ax, arrays), scale in zip(panels, scales):
        if scale == "log":
            v = np.concatenate([np.ravel(np.asarray(a, dtype=float)) for a in arrays] or [np.zeros(0)])
            pos = v[np.isfinite(v) & (v > 0)]
            if not len(pos):
                continue
            ax.set_yscale("log")
            bottom = np.percentile(pos, 0.5) if len(pos) >= 200 else pos.min()
            ax.set_ylim(bottom=bottom / 2, top=pos.max() * 2)
    return yscale


def finish(fig, extra=()):
    """Puts one legend of every labelled line of the figure (each label once) in the row below
    the panels; extra: more (handle, label) pairs."""
    handles = {}
    for ax in fig.axes:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(lab, h)
    for h, lab in extra:
        handles.setdefault(lab, h)
    lax = getattr(fig, "legend_axes", None)
    if lax is None:
        return fig
    if not handles:
        lax.remove()
        return fig
    width = fig.get_figwidth()
    longest = max(len(lab) for lab in handles)
    ncol = max(1, min(len(handles), int(width * 72 / (longest * 5.2 + 40))))
    lax.legend(list(handles.values()), list(handles), loc="center", ncol=ncol, frameon=False,
               borderaxespad=0)
    rows = -(-len(handles) // ncol)
    fig.set_figheight(fig.get_figheight() + 0.17 * max(0, rows - 1))
    return fig


def save(fig, out, quiet=False):
    """Writes out as PNG and PDF (out with either extension, or none), prints both paths unless
    quiet; returns them. With FDCMAC_FIGURE_CHECK set, a figure with a problem (figcheck) is
    removed again: raises DataError naming the problems."""
    from . import figcheck
    from .results import DataError
    base, ext = os.path.splitext(out)
    if ext.lower() not in (".png", ".pdf"):
        base = out
    os.makedirs(os.path.dirname(base) or ".", exist_ok=True)
    paths = [base + ".png", base + ".pdf"]
    engine = fig.get_layout_engine()
    if engine is not None:  # lay out once, then keep it: savefig would draw once more to lay out
        engine.execute(fig)  # before it draws, and again for the PDF
        fig.set_layout_engine("none")
    fig.savefig(paths[0], dpi=DPI)
    fig.savefig(paths[1], metadata={"CreationDate": None})  # no date: the same figure, the same bytes
    # checked as written (the check draws again, so it comes last: the files do not depend on it)
    found = figcheck.problems(fig) if CHECK else []
    plt.close(fig)
    if found:
        for p in paths:
            os.remove(p)
        raise DataError(f"{base}: figure check: " + "; ".join(found))
    if not quiet:
        print("\n".join(paths))
    return paths


def band(ax, x, arrays, style, label):
    """The mean of arrays (one per replicate, equal length) against x with its pointwise 95 %
    confidence band (Student t) shaded; style: Styles entry."""
    from . import stats
    mean, half = stats.pointwise_ci(arrays)
    colour = style["color"]
    if half is not None:
        ax.fill_between(x, mean - half, mean + half, color=colour, alpha=0.2, linewidth=0)
    ax.plot(x, mean, linestyle=MEASURED, markersize=3, label=f"{label} (mean of {len(arrays)}, 95 % CI)",
            **{k: v for k, v in style.items() if k != "label"})
    return mean
