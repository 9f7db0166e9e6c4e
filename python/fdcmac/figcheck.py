"""What a reader trusts at a glance, checked on a drawn figure: every text inside the figure and
clear of the other panels, every panel with data, every axis that shows numbers labelled with its
unit. problems(fig) lists what is wrong, in words; style.save() refuses such a figure when
FDCMAC_FIGURE_CHECK is set (the plot tests set it)."""

import re

import numpy as np
from matplotlib.collections import Collection
from matplotlib.lines import Line2D
from matplotlib.patches import Rectangle

UNIT = re.compile(r"\([^()]*(\([^()]*\)[^()]*)*\)\s*$")  # '... (N·m)', '... (1/(kg·m$^2$))'
SLACK = 1.0  # pixels


def _visible_texts(ax, renderer):
    """(what, text, bbox) of the axes' texts: title, labels, tick labels, legend, annotations."""
    out = []
    if not ax.axison:  # a panel without axes (the legend row): its legend and texts only
        legend = ax.get_legend()
        if legend is not None and legend.get_visible():
            out.append(("legend", legend, legend.get_window_extent(renderer)))
        return out + [("text", t, t.get_window_extent(renderer)) for t in ax.texts if t.get_visible() and t.get_text()]
    for what, t in [("title", ax.title), ("title", ax._left_title), ("title", ax._right_title),
                    ("x label", ax.xaxis.label), ("y label", ax.yaxis.label)]:
        if t.get_visible() and t.get_text():
            out.append((what, t, t.get_window_extent(renderer)))
    if hasattr(ax, "zaxis") and ax.zaxis.label.get_text():
        out.append(("z label", ax.zaxis.label, ax.zaxis.label.get_window_extent(renderer)))
    for axis in _axes_of(ax):
        for tick in _drawn_ticks(axis):
            for label in (tick.label1, tick.label2):
                if label.get_visible() and label.get_text():
                    out.append(("tick label", label, label.get_window_extent(renderer)))
    legend = ax.get_legend()
    if legend is not None and legend.get_visible():
        out.append(("legend", legend, legend.get_window_extent(renderer)))
    for t in ax.texts:
        if t.get_visible() and t.get_text():
            out.append(("text", t, t.get_window_extent(renderer)))
    return out


def _axes_of(ax):
    return [ax.xaxis, ax.yaxis] + ([ax.zaxis] if hasattr(ax, "zaxis") else [])


def _drawn_ticks(axis):
    """The ticks the last draw drew (those inside the view)."""
    return axis._update_ticks()


def _shows_numbers(axis):
    return any(t.label1.get_visible() and t.label1.get_text() for t in _drawn_ticks(axis))


def _has_data(ax):
    for line in ax.get_lines():
        y = np.asarray(line.get_ydata(), dtype=float)
        if line.get_visible() and np.isfinite(y).any():
            return True
    for c in ax.collections:
        if isinstance(c, Collection) and c.get_visible() and len(c.get_paths()):
            return True
    return any(isinstance(p, Rectangle) and p.get_visible() and p.get_height() != 0 for p in ax.patches) \
        or bool(ax.images)


def _name(ax, index):
    title = ax.get_title() or ax.get_ylabel().split("\n")[-1]
    return f"panel {index + 1}" + (f" ('{title[:40]}')" if title else "")


def _overlap(a, b):
    return (min(a.x1, b.x1) - max(a.x0, b.x0) > SLACK) and (min(a.y1, b.y1) - max(a.y0, b.y0) > SLACK)


def problems(fig):
    """The figure's problems, each a sentence; [] for a good figure."""
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    box = fig.bbox
    found = []
    legend_axes = getattr(fig, "legend_axes", None)
    panels = [ax for ax in fig.axes if ax.get_visible() and ax is not legend_axes]
    texts = {ax: _visible_texts(ax, renderer) for ax in fig.axes if ax.get_visible()}
    figure_texts = [("figure title", t, t.get_window_extent(renderer)) for t in fig.texts
                    if t.get_visible() and t.get_text()]
    if fig._suptitle is not None and fig._suptitle.get_text():
        figure_texts.append(("figure title", fig._suptitle, fig._suptitle.get_window_extent(renderer)))
    for ax, items in list(texts.items()) + [(None, figure_texts)]:
        for what, t, bb in items:
            if bb.x0 < box.x0 - SLACK or bb.y0 < box.y0 - SLACK or bb.x1 > box.x1 + SLACK or bb.y1 > box.y1 + SLACK:
                where = "the figure" if ax is None else _name(ax, fig.axes.index(ax))
                found.append(f"{what} of {where} leaves the figure: '{_text(t)[:60]}'")
    for i, a in enumerate(fig.axes):
        if a not in texts:
            continue
        for b in fig.axes:
            if b is a or b not in texts:
                continue
            obstacles = [("panel", b.patch.get_window_extent(renderer))] if b is not legend_axes else []
            obstacles += [(what, bb) for what, _, bb in texts[b]]
            for what, t, bb in texts[a]:
                for other, obb in obstacles:
                    if _overlap(bb, obb):
                        found.append(f"{what} '{_text(t)[:50]}' of {_name(a, i)} overlaps the {other} "
                                     f"of {_name(b, fig.axes.index(b))}")
                        break
        for what, t, bb in figure_texts:
            if a is not legend_axes and _overlap(bb, a.patch.get_window_extent(renderer)):
                found.append(f"{what} overlaps {_name(a, i)}")
    for i, ax in enumerate(fig.axes):
        if ax not in panels:
            continue
        for axis in _axes_of(ax):  # tick labels of one axis running into each other
            boxes = [(t.label1.get_text(), t.label1.get_window_extent(renderer)) for t in _drawn_ticks(axis)
                     if t.label1.get_visible() and t.label1.get_text()]
            for (ta, a), (tb, b) in zip(boxes, boxes[1:]):
                if _overlap(a, b):
                    found.append(f"{_name(ax, i)}: the {axis.axis_name} tick labels '{ta}' and '{tb}' overlap")
                    break
        if not _has_data(ax):
            found.append(f"{_name(ax, i)} has no data")
        for axis in _axes_of(ax):
            label = axis.label.get_text() or _neighbour_label(ax, axis.axis_name, panels)
            if _shows_numbers(axis) and not UNIT.search(label.strip()):
                found.append(f"{_name(ax, i)}: the {axis.axis_name} axis has "
                             + (f"no unit in its label '{label}'" if label else "no label"))
    return list(dict.fromkeys(found))


def _neighbour_label(ax, name, panels):
    """The label of the same axis of a panel in the same grid row (y) or column (x): panels that
    show one quantity side by side carry its label once."""
    spec = ax.get_subplotspec()
    if spec is None or name not in ("x", "y"):
        return ""
    for other in panels:
        o = other.get_subplotspec()
        if other is ax or o is None:
            continue
        same = o.rowspan == spec.rowspan if name == "y" else o.colspan == spec.colspan
        label = (other.get_ylabel() if name == "y" else other.get_xlabel())
        if same and label:
            return label
    return ""


def _text(t):
    return t.get_text() if hasattr(t, "get_text") else "legend"
