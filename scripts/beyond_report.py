#!/usr/bin/env python3
"""The results part of docs/BEYOND.md, computed from a results tree of configs/beyond/ sweeps.

    scripts/python scripts/beyond_report.py RESULTS_DIR --write docs/BEYOND.md
    scripts/python scripts/beyond_report.py RESULTS_DIR --check docs/BEYOND.md   # exit 1 if stale

RESULTS_DIR is what `fdcmac run configs/beyond/*.yaml --out RESULTS_DIR` leaves (scripts/beyond
does it). Every number is read from the sweeps' sweep.csv (the last lap of every run); every
comparison comes from the rule printed beside it. The hand-written discussion,
docs/beyond-discussion.md, is appended unchanged.
"""
import math
import os
import sys

import generated_report

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "plot"))
import fdplot  # noqa: E402  (its CSV and run-config readers and labels; scripts/python provides matplotlib)

# (directory, section title, what the swept parameter is, its unit)
STUDIES = [
    ("a1_friction", "(a1) Joint friction the models do not have", "Coulomb friction F_c", "N·m"),
    ("a2_disturbance", "(a2) A random external torque", "disturbance standard deviation σ", "N·m"),
    ("b_torque_limit", "(b) Actuator torque limits", "torque limit on both joints", "N·m"),
    ("c_pick_place", "(c) Pick and place: a payload carried for half of every lap", "payload mass", "kg"),
    ("d_gravity", "(d) A vertical arm: gravity with a 0.5 kg payload the models do not know", "gravity g", "m/s²"),
    ("d2_gravity_exact_model", "(d2) A vertical arm with an exact model: can C_F learn gravity?", "gravity g", "m/s²"),
    ("d3_gravity_model_prior", "(d3) A vertical arm with C_F starting from the model (beyond the thesis's design)", "gravity g", "m/s²"),
    ("e_sensor_noise", "(e) Sensor noise, with a 1 kg payload the models do not know", "q̇ noise standard deviation", "rad/s"),
]
BETTER = 0.9  # "lower" means below 0.9× the other's value; within ±10 % counts as "similar"


CONTROLLER_KEYS = ("controller.type", "controller.gain", "controller.method", "controller.cmac_f_prior")


def read_sweep(results, name):
    path = os.path.join(results, name, "sweep.csv")
    rows = fdplot.read_dicts(path)
    if not rows:
        raise SystemExit(f"beyond_report: {path} has no runs")
    keys = list(rows[0].keys())
    keys = keys[: keys.index("status")]
    for r in rows:
        # a run of a sweep that does not sweep the controller keys still has them in its config
        config = fdplot.read_config(os.path.join(results, name, r["run_dir"], "config.yaml"))
        for k in CONTROLLER_KEYS:
            if k in config:
                r.setdefault(k, config[k])
    return path, keys, rows


def num(text):
    return float(text) if text not in ("", None) else math.nan


def variant_name(row):
    kind = row.get("controller.type", "")
    gain = row.get("controller.gain", "")
    emod = num(row.get("controller.cmac_f.e_modification", "0") or "0")
    deadzone = num(row.get("controller.cmac_f.deadzone", "0") or "0")
    if kind == "forward_cmac":
        name = f"method {row.get('controller.method', '3')}" + (f" + e-mod (ν_e = {emod:g})" if emod > 0 else "")
        name += f" + deadzone ({deadzone:g})" if deadzone > 0 else ""
        name += " with C_F on the model" if row.get("controller.cmac_f_prior", "none") == "model" else ""
        if "arm.payload" in row:
            name += f", payload {row['arm.payload']} kg"
        return f"{name}, gain {gain}"
    if kind in fdplot.CONTROLLER_NAMES:
        label = fdplot.CONTROLLER_NAMES[kind]
        return f"{label.report}, gain {gain}" if label.uses_gain else label.report
    return kind


def fmt(v, scale=1.0, digits=3):
    if math.isnan(v):
        return "—"
    return f"{v * scale:.{digits}g}"


def tau_rms(row):
    return math.hypot(num(row["rms_tau_1_Nm"]), num(row["rms_tau_2_Nm"]))


def cell(row, metric):
    if row["status"] != "ok":
        return "diverged"
    return metric(row)


def study_section(results, name, title, param_text, unit):
    path, keys, rows = read_sweep(results, name)
    param = keys[0]
    values = list(dict.fromkeys(r[param] for r in rows))
    variants = list(dict.fromkeys(variant_name(r) for r in rows))
    by = {(variant_name(r), r[param]): r for r in rows}
    out = [f"## {title}", "",
           f"`configs/beyond/{name}.yaml` — swept: `{param}` ({param_text}, {unit}); "
           f"{len(rows)} runs of {rows[0]['iteration']} laps; numbers from the last lap "
           f"(`results/beyond/{name}/sweep.csv`).", "",
           f"![{name}](../results/beyond/figures/{name}.png)", ""]

    def table(caption, metric):
        out.append(f"{caption}:")
        out.append("")
        out.append(f"| controller \\ {param_text} ({unit}) | " + " | ".join(values) + " |")
        out.append("|---|" + "---|" * len(values))
        for v in variants:
            cells = []
            for x in values:
                r = by.get((v, x))
                cells.append("" if r is None else (cell(r, metric) if r["status"] == "ok" else "diverged"))
            out.append(f"| {v} | " + " | ".join(cells) + " |")
        out.append("")

    table("Max end-effector position error in the last lap, mm", lambda r: fmt(num(r["max_pos_err_m"]), 1e3))
    table("RMS torque ‖τ‖ in the last lap (both joints; commanded), N·m", lambda r: fmt(tau_rms(r)))
    if "saturated_time_1_s" in rows[0]:
        table("Time joint 1 spent saturated in the last lap, s (lap time 12 s)",
              lambda r: fmt(num(r["saturated_time_1_s"]), 1.0, 3))

    def compare(a, b):
        lower = similar = higher = 0
        for x in values:
            ra, rb = by.get((a, x)), by.get((b, x))
            if ra is None or rb is None:
                continue
            ea = num(ra["max_pos_err_m"]) if ra["status"] == "ok" else math.inf
            eb = num(rb["max_pos_err_m"]) if rb["status"] == "ok" else math.inf
            if ea < BETTER * eb:
                lower += 1
            elif eb < BETTER * ea:
                higher += 1
            else:
                similar += 1
        n = lower + similar + higher
        return f"- {a} against {b}: lower error at {lower} of {n} values, similar at {similar}, higher at {higher}."

    out.append(f"Comparisons (rule: \"lower\" = max position error below {BETTER}× the other's; a diverged run counts as infinite):")
    out.append("")
    cmac = [v for v in variants if v.startswith("method 3")]
    others = [v for v in variants if not v.startswith("method 3")]
    for a in cmac:
        gain = a.rsplit("gain ", 1)[-1]
        for b in others:
            if ", gain " in b and not b.endswith(f"gain {gain}"):
                continue  # controllers with a gain are compared at the same gain only
            out.append(compare(a, b))
    plain = [v for v in cmac if "e-mod" not in v and "deadzone" not in v]
    for a in [v for v in cmac if v not in plain]:
        gain = a.rsplit("gain ", 1)[-1]
        for b in plain:
            if b.endswith(f"gain {gain}"):
                out.append(compare(a, b))
    out.append("")
    return out


def report(results):
    lines = ["# Beyond the thesis", "",
             "<!-- Generated by scripts/beyond_report.py from results/beyond/ (scripts/beyond); "
             "edit docs/beyond-discussion.md, not this file. -->", "",
             "The thesis claims its controller compensates \"structured and unstructured uncertainties\" "
             "and adapts to a payload the arm picks up and drops off, but simulates none of them. "
             "These studies add each one (all are `plant:` options, docs/config.md) and compare the "
             "proposed controller (forward-dynamics CMAC, method 3) with and without a robust weight "
             "update against computed torque with the nominal model and the Slotine–Li adaptive "
             "controller. Every controller starts from the nominal model (m1 = m2 = 0.6 kg, no payload) "
             "and runs 50 laps of the thesis's square. The discussion follows the tables; in short, "
             "method 3 keeps its advantage only over computed torque at the same small gain, loses to "
             "Slotine–Li except where noise or saturation hurt Slotine–Li more, and cannot hold a "
             "vertical arm unless C_F starts from the model (an option beyond the thesis, study d3) "
             "and the model is right.", ""]
    for name, title, param_text, unit in STUDIES:
        if not os.path.isfile(os.path.join(results, name, "sweep.csv")):
            raise SystemExit(f"beyond_report: {results}/{name}/sweep.csv is missing (run scripts/beyond)")
        lines += study_section(results, name, title, param_text, unit)
    discussion = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "docs", "beyond-discussion.md")
    if os.path.isfile(discussion):
        with open(discussion) as f:
            lines += [f.read().rstrip("\n")]
    return "\n".join(lines) + "\n"


def main():
    return generated_report.main(__doc__, report, "beyond_report", "scripts/beyond")


if __name__ == "__main__":
    sys.exit(main())
