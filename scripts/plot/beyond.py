#!/usr/bin/env python3
"""The figures of docs/BEYOND.md from a results tree of configs/beyond/ sweeps, as
`fdcmac run configs/beyond/*.yaml --out RESULTS_DIR` leaves it: per study, the last lap's
position error and torque against the swept parameter (one line per controller), and the
lap-by-lap position error at the study's hardest setting. Prints each path written.

  scripts/python scripts/plot/beyond.py RESULTS_DIR [--out FIG_DIR] [-j JOBS]   (default RESULTS_DIR/figures)
"""

import argparse
import concurrent.futures
import os
import sys

import fdcmac
from fdcmac import labels, style
from fdcmac.results import cell_text
import path
import per_iteration
import sweep_metric

# study -> (swept key, metric columns, caption)
STUDIES = {
    "a1_friction": ("plant.friction.coulomb", ["max_pos_err_m", "rms_tau_1_Nm", "rms_tau_2_Nm"],
                    "(a1) joint friction the models do not have (viscous 0.05 N·m·s/rad, small random torque)"),
    "a2_disturbance": ("plant.disturbance.std", ["max_pos_err_m", "rms_tau_1_Nm", "rms_tau_2_Nm"],
                       "(a2) band-limited random torque on top of friction"),
    "b_torque_limit": ("plant.torque_limit", ["max_pos_err_m", "rms_tau_1_Nm", "rms_tau_applied_1_Nm",
                                               "saturated_time_1_s"],
                       "(b) actuator torque limit on both joints"),
    "c_pick_place": ("plant.payload_schedule.mass", ["max_pos_err_m", "rms_tau_1_Nm", "rms_tau_2_Nm"],
                     "(c) payload picked up at lap fraction 0.25, dropped at 0.75, every lap"),
    "d_gravity": ("plant.gravity", ["max_pos_err_m", "rms_tau_1_Nm", "rms_tau_2_Nm"],
                  "(d) vertical arm with a 0.5 kg payload the models do not know"),
    "d3_gravity_model_prior": ("plant.gravity", ["max_pos_err_m", "rms_tau_1_Nm", "rms_tau_2_Nm"],
                               "(d3) vertical arm, method 3 with C_F starting from the model"),
    "e_sensor_noise": ("plant.sensor_noise.dq_std", ["max_pos_err_m", "rms_tau_1_Nm", "rms_tau_2_Nm"],
                       "(e) sensor noise (q: 1e-4 rad), 1 kg payload the models do not know"),
    "d2_gravity_exact_model": ("plant.gravity", ["max_pos_err_m", "rms_tau_1_Nm", "rms_tau_2_Nm"],
                               "(d2) vertical arm, exact model: methods 2 and 3 learning gravity"),
    "h_ilc": ("plant.payload_schedule.mass", ["max_pos_err_m", "rms_tau_1_Nm", "rms_tau_2_Nm"],
              "(h) ILC against method 3, a payload the models do not know from lap 26, sensor noise"),
    "k_model_perturbation": ("perturbation.fraction", ["max_pos_err_m", "rms_tau_1_Nm", "rms_tau_2_Nm"],
                             "(k) a nominal model with masses and lengths off by up to ±10 % or ±20 %"),
    "g_three_link": ("arm.payload", ["max_pos_err_m", "rms_tau_*_Nm", "max_tau_*_Nm"],
                     "(g) three-link planar arm, a payload the nominal model does not know"),
    "g_ur5": ("arm.payload", ["max_pos_err_m", "rms_tau_*_Nm", "max_tau_*_Nm"],
              "(g) UR5 with gravity, a payload the nominal model does not know"),
    "i_ur5_descriptions": ("arm.payload", ["max_pos_err_m", "rms_tau_*_Nm"],
                           "(i) UR5 of ROS-Industrial modelled by UR's DH table, friction, sensor noise"),
    "j_panda_cartesian": ("arm.payload", ["max_pos_err_m", "rms_tau_*_Nm"],
                          "(j) Panda, a square in a vertical plane, a payload the model does not know"),
}


# Studies whose swept key means something else than its usual label says: the x axis's label.
X_LABELS = {"h_ilc": "payload from lap 26, unknown to the models (kg)"}

# (g): the zipped controller keys that name a variant (the rest follow cmac_m_prior)
OTHER_ARMS = ("g_three_link", "g_ur5")
OTHER_ARMS_KEYS = ("arm.payload", "controller.type", "controller.gain", "controller.cmac_m_prior")


def hardest(sweep, key):
    """The runs at the last value of the swept key (the hardest setting of each study)."""
    column = sweep.table[key]
    last = cell_text(column.iloc[len(sweep.table) - 1])
    return last, [sweep.run(i) for i in range(len(sweep.table)) if cell_text(column.iloc[i]) == last]


GENERALIZATION = ("f_generalization", "f_generalization_payload")


def generalization_figures(results, out):
    """(f): the end-effector path on the new paths with learning on (the first and last traced
    laps: 51 and 60), and the per-lap error, Ĉ_M error and trained fraction of every transfer run."""
    runs = fdcmac.Sweep(os.path.join(results, GENERALIZATION[0])).runs()
    payload = fdcmac.Sweep(os.path.join(results, GENERALIZATION[1])).runs()
    for r in runs + payload:  # short labels: the new path's kind (or the payload) and learning on/frozen
        schedule = r.swept.get("task.path_schedule", "")
        kind = next((k for k in ("circle", "figure_eight", "random") if f"path: {k}" in schedule), "square + 1 kg")
        frozen = r.swept.get("controller.learning_until", "0") not in ("", "0")
        r.swept = {"new": kind, "learning": "frozen" if frozen else "on"}
    learning = [r for r in runs if r.swept["learning"] == "on"]
    written = []
    traced = {int(k) for k in learning[0].trace["iteration"]}  # 1, 51, 60; 1 alone in a one-lap test run
    fig = path.plot(learning, laps=(-2, -1) if len(traced) > 2 else (-1,),
                    title="Beyond the thesis (f): method 3 after 50 laps of the square, on a new path with learning on")
    written.extend(style.save(fig, os.path.join(out, "f_generalization.png"), quiet=True))
    fig = per_iteration.plot(runs + payload, ["rms_pos_err_m", "rms_cmac_m_err", "cmac_m_trained_fraction"],
                             title="Beyond the thesis (f): 50 laps of the square, then a new path (or a 1 kg payload), "
                                   "learning on or frozen (learning_until=50)")
    written.extend(style.save(fig, os.path.join(out, "f_generalization_laps.png"), quiet=True))
    return written


def sheet():
    """stem -> (the configs that made its inputs, one line on what it shows): docs/figures.md"""
    lines = {"f_generalization": ("f_generalization", "(f) Method 3 after 50 laps of the square: the end-effector path on "
                                                     "new paths with learning on, first and last traced lap"),
             "f_generalization_laps": ("f_generalization f_generalization_payload",
                                       "(f) Position error, Ĉ_M error and trained fraction lap by lap, learning on or frozen after lap 50")}
    for name, (key, _, caption) in STUDIES.items():
        what = labels.column_label(key, urdf=name in OTHER_ARMS).rsplit(" (", 1)[0]  # (g): URDF arms
        lines[name] = (name, f"{caption}: last-lap position error and torque against the {what}, one line per controller")
        lines[f"{name}_laps"] = (name, f"{caption}: lap by lap at the hardest setting")
    return lines


def study_figures(results, out, name):
    """The two figures of one study (or of (f), name None): (paths written, errors)."""
    if name is None:
        try:
            return generalization_figures(results, out), []
        except fdcmac.DataError as e:
            return [], [f"{GENERALIZATION[0]}: {e}"]
    key, ys, caption = STUDIES[name]
    written = []
    try:
        sweep = fdcmac.Sweep(os.path.join(results, name))
        if name in OTHER_ARMS:  # the zipped β, ν and C_F inputs go with cmac_m_prior: not in the labels
            sweep.keys = [k for k in sweep.keys if k in OTHER_ARMS_KEYS]
        what = labels.column_label(key, urdf=sweep.run(0).urdf).rsplit(" (", 1)[0]
        what = X_LABELS.get(name, what).rsplit(" (", 1)[0]
        fig = sweep_metric.plot(sweep, key, ys, title=f"Beyond the thesis {caption}:\n"
                                                    f"last-lap metrics against the {what}", xlabel=X_LABELS.get(name))
        written.extend(style.save(fig, os.path.join(out, f"{name}.png"), quiet=True))
        value, runs = hardest(sweep, key)
        at = labels.key_words(key, value) if key != "arm.payload" else f"a payload of {value} kg"
        at = f"a payload of {value} kg from lap 26" if name == "h_ilc" else at
        fig = per_iteration.plot(runs, ["max_pos_err_m", "rms_tau_1_Nm"], worst=name in OTHER_ARMS,
                                 title=f"Beyond the thesis {caption}:\nlap by lap at {at}")
        written.extend(style.save(fig, os.path.join(out, f"{name}_laps.png"), quiet=True))
        return written, []
    except fdcmac.DataError as e:
        return written, [f"{name}: {e}"]


def figures(results, out, jobs=1):
    """Every study's figures, jobs at a time (worker processes forked after the imports, so
    each figure costs what it costs drawn alone; the files do not depend on jobs)."""
    names = [None] + list(STUDIES)
    with concurrent.futures.ProcessPoolExecutor(max(1, jobs)) as pool:
        done = list((pool.map if jobs > 1 else map)(study_figures, [results] * len(names),
                                                     [out] * len(names), names))
    return [p for w, _ in done for p in w], [f for _, fs in done for f in fs]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("results", help="the directory holding the configs/beyond sweeps")
    p.add_argument("--out", help="figure directory (default RESULTS_DIR/figures)")
    p.add_argument("-j", "--jobs", type=int, default=os.cpu_count() or 1,
                   help="studies drawn in parallel (default: the number of cores)")
    a = p.parse_args(argv)
    written, failed = figures(a.results, a.out or os.path.join(a.results, "figures"), a.jobs)
    for w in written:
        print(w)
    for f in failed:
        print(f"beyond.py: {f}", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
