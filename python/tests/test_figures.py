"""The figure check (fdcmac.figcheck) finds what a reader would: each kind of fault is drawn and
must be reported; a well-made figure passes. And the visual language is the same everywhere."""
import os

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")
from fdcmac import figcheck, labels, style  # noqa: E402


def good_figure(title="A title in words"):
    fig, axes = style.figure(1, 2, title, (3.5, 2.5))
    for ax in axes[0]:
        ax.plot([1, 2, 3], [1, 4, 9], label="a run")
        ax.set_ylabel("position error (m)")
        style.lap_axis(ax)
    return style.finish(fig)


def test_a_good_figure_passes():
    assert figcheck.problems(good_figure()) == []


def test_a_clipped_label_is_found():
    fig = good_figure()
    fig.axes[0].set_ylabel("a very long label " * 8 + "(m)")
    fig.set_layout_engine("none")
    found = figcheck.problems(fig)
    assert any("y label" in p and "leaves the figure" in p for p in found), found


def test_a_label_running_into_the_next_panel_is_found():
    fig = good_figure()
    fig.set_layout_engine("none")
    fig.axes[0].set_position([0.10, 0.25, 0.38, 0.6])
    fig.axes[1].set_position([0.50, 0.25, 0.38, 0.6])  # its y label and ticks now sit on panel 1
    found = figcheck.problems(fig)
    assert any("overlaps" in p for p in found), found


def test_an_empty_panel_is_found():
    fig, axes = style.figure(1, 2, "Two panels", (3.5, 2.5))
    axes[0][0].plot([1, 2], [1, 2])
    for ax in axes[0]:
        ax.set_xlabel("time (s)")
        ax.set_ylabel("torque (N·m)")
    found = figcheck.problems(fig)
    assert any("panel 2" in p and "no data" in p for p in found), found


def test_an_axis_without_a_unit_is_found():
    fig = good_figure()
    fig.axes[1].set_ylabel("position error")
    found = figcheck.problems(fig)
    assert any("no unit in its label 'position error'" in p for p in found), found
    fig.axes[0].set_xlabel("")
    assert any("x axis has no label" in p for p in figcheck.problems(fig))


def test_save_refuses_a_bad_figure_when_checking(tmp_path, monkeypatch):
    monkeypatch.setattr(style, "CHECK", True)
    fig = good_figure()
    fig.axes[1].set_ylabel("no unit")
    with pytest.raises(Exception, match="figure check"):
        style.save(fig, str(tmp_path / "bad.png"), quiet=True)
    assert not os.listdir(tmp_path)  # nothing written
    style.save(good_figure(), str(tmp_path / "good"), quiet=True)
    assert sorted(os.listdir(tmp_path)) == ["good.pdf", "good.png"]


def test_one_colour_and_marker_per_variant_in_every_figure():
    m3 = {"controller.type": "forward_cmac", "controller.method": "3"}
    ct = {"controller.type": "computed_torque", "controller.model": "nominal"}
    a = style.Styles([m3, ct], ["a", "b"])
    b = style.Styles([ct, {"controller.type": "pd", "controller.model": "real"}, m3], ["x", "y", "z"])
    assert a[0]["color"] == b[2]["color"] == style.VARIANTS["FD-CMAC method 3"][0]
    assert a[1]["color"] == b[0]["color"] and a[1]["marker"] == b[0]["marker"] == "s"
    # two settings of one variant: two shades of its colour, the second with hollow markers
    c = style.Styles([ct, dict(ct, **{"controller.gain": "5"})], ["g0.5", "g5"])
    assert c[0]["color"] != c[1]["color"] and c[1]["markerfacecolor"] == "none"
    # one variant alone on three paths: three colours, the first the variant's own (a shade
    # would hide a difference that has no order); with a second variant drawn, shades again
    paths = [dict(m3, **{"task.path": p}) for p in ("circle", "figure_eight", "random")]
    d = style.Styles(paths, ["c", "f", "r"])
    assert d[0]["color"] == style.VARIANTS["FD-CMAC method 3"][0]
    assert len({d[i]["color"] for i in range(3)}) == 3
    assert not any(d[i]["color"] in [v[0] for v in style.VARIANTS.values()] for i in (1, 2))
    assert all(style._distance(d[i]["color"], d[0]["color"]) > 0.25 for i in (1, 2))
    e = style.Styles(paths + [ct], ["c", "f", "r", "ct"])
    assert [e[i]["color"] for i in range(3)] == [style.shade(d[0]["color"], k, 3) for k in range(3)]
    colours = [v[0] for k, v in style.VARIANTS.items() if not k.startswith("PD")]
    assert len(set(colours)) == len(colours)


def test_labels_for_any_joint_count_and_where_the_payload_sits():
    assert labels.column_label("rms_tau_6_Nm") == "RMS torque, joint 6 (N·m)"
    assert labels.column_label("rms_q_err_12_rad", "last lap") == "RMS angle error, joint 12, last lap (rad)"
    assert labels.column_label("rms_tau_*_Nm", joints=6) == "RMS torque, worst joint of 1–6 (N·m)"
    assert labels.per_joint("max_tau_1_Nm", 3) == ["max_tau_1_Nm", "max_tau_2_Nm", "max_tau_3_Nm"]
    assert "tool" in labels.column_label("arm.payload", urdf=True)
    assert "m$_2$" in labels.column_label("arm.payload", urdf=False)
    for name in ("rms_pos_err_m", "p1_hat_kg_m2", "cmac_m_trained_fraction", "controller.gain"):
        assert figcheck.UNIT.search(labels.column_label(name)), name


def test_shades_stay_colours():
    for k in range(4):
        assert matplotlib.colors.is_color_like(style.shade("#1f77b4", k, 4))
    assert style.shade("#1f77b4", 0, 4) == "#1f77b4"


def test_one_scale_type_across_panels():
    fig, axes = style.figure(1, 2, "scales", (3, 2), legend=False)
    wide, narrow = np.logspace(-6, 0, 50), np.linspace(1, 2, 50)
    style.set_scales([(axes[0][0], [wide]), (axes[0][1], [narrow])])
    assert axes[0][0].get_yscale() == axes[0][1].get_yscale() == "log"
    # negative values cannot be drawn on a log axis: each panel its own scale, and the title says so
    fig, axes = style.figure(1, 2, "scales", (3, 2), legend=False)
    style.set_scales([(axes[0][0], [wide]), (axes[0][1], [narrow - 1.5])])
    assert (axes[0][0].get_yscale(), axes[0][1].get_yscale()) == ("log", "linear")
    assert "log where the values span more than a factor 30" in fig._suptitle.get_text()
    fig, axes = style.figure(1, 2, "scales", (3, 2), legend=False)
    style.set_scales([(axes[0][0], [narrow]), (axes[0][1], [narrow - 1.5])])  # no wide span: linear
    assert axes[0][0].get_yscale() == axes[0][1].get_yscale() == "linear"


def test_tick_labels_running_into_each_other_are_found():
    fig = good_figure()
    ax = fig.axes[0]
    ax.set_xticks(np.linspace(1, 3, 40))
    assert any("tick labels" in p and "overlap" in p for p in figcheck.problems(fig))


def test_a_path_is_drawn_in_its_own_plane():
    """A square in the vertical x–z plane is drawn in x–z (in x–y it would be a line), a square in
    a tilted plane in 3-D, a planar arm's path in x–y."""
    import importlib.util
    import pandas as pd
    from conftest import ROOT
    spec = importlib.util.spec_from_file_location("path", os.path.join(ROOT, "scripts", "plot", "path.py"))
    path = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(path)
    t = np.linspace(0, 1, 50)
    square = {"x_des_m": np.cos(6 * t), "y_des_m": np.full(50, 0.3), "z_des_m": np.sin(6 * t)}
    assert path.plane([[(1, pd.DataFrame(square))]]) == ["x", "z"]
    tilted = dict(square, y_des_m=0.5 * np.sin(6 * t))
    assert path.plane([[(1, pd.DataFrame(tilted))]]) == ["x", "y", "z"]
    planar = {k: v for k, v in square.items() if k != "z_des_m"}
    assert path.plane([[(1, pd.DataFrame(planar))]]) == ["x", "y"]
