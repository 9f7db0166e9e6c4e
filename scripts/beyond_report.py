#!/usr/bin/env python3
"""The results part of docs/BEYOND.md, computed from a results tree of configs/beyond/ sweeps.

    scripts/python scripts/beyond_report.py RESULTS_DIR --write docs/BEYOND.md
    scripts/python scripts/beyond_report.py RESULTS_DIR --check docs/BEYOND.md   # exit 1 if stale

RESULTS_DIR is what `fdcmac run configs/beyond/*.yaml --out RESULTS_DIR` leaves (scripts/beyond
does it). Every number is read from the sweeps' sweep.csv (the last lap of every run); every
comparison comes from the rule printed beside it. A study with replicates (`seed: {count: N}`)
reports mean ± 95 % CI half-width (Student t) over its replicates and compares controllers by a
paired t test over the replicates (common random numbers: the same realisations for every
controller, docs/seeds.md). The hand-written discussion,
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
ALPHA = 0.05  # significance level of the paired t tests of replicated studies (two-sided)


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


def compared_pairs(variants):
    """The (a, b) controller pairs a study compares: each method-3 variant against every other
    controller at the same gain, and each robust method-3 variant against plain method 3."""
    pairs = []
    cmac = [v for v in variants if v.startswith("method 3")]
    others = [v for v in variants if not v.startswith("method 3")]
    for a in cmac:
        gain = a.rsplit("gain ", 1)[-1]
        for b in others:
            if ", gain " in b and not b.endswith(f"gain {gain}"):
                continue  # controllers with a gain are compared at the same gain only
            pairs.append((a, b))
    plain = [v for v in cmac if "e-mod" not in v and "deadzone" not in v]
    for a in [v for v in cmac if v not in plain]:
        gain = a.rsplit("gain ", 1)[-1]
        pairs += [(a, b) for b in plain if b.endswith(f"gain {gain}")]
    return pairs


def variant_table(caption, param_text, unit, values, variants, text):
    """A Markdown table, one row per controller variant, one column per swept value; text(v, x)
    is a cell."""
    return [f"{caption}:", "", f"| controller \\ {param_text} ({unit}) | " + " | ".join(values) + " |",
            "|---|" + "---|" * len(values)] + \
        [f"| {v} | " + " | ".join(text(v, x) for x in values) + " |" for v in variants] + [""]


def section_head(name, title, param, param_text, unit, runs_text, laps):
    return [f"## {title}", "",
            f"`configs/beyond/{name}.yaml` — swept: `{param}` ({param_text}, {unit}); "
            f"{runs_text} of {laps} laps; numbers from the last lap "
            f"(`results/beyond/{name}/sweep.csv`).", "",
            f"![{name}](../results/beyond/figures/{name}.png)", ""]


def replicated_section(name, title, param_text, unit, keys, rows):
    """A study with replicates: mean ± CI tables and paired t tests over the replicates."""
    param = keys[0]
    values = list(dict.fromkeys(r[param] for r in rows))
    variants = list(dict.fromkeys(variant_name(r) for r in rows))
    reps = list(dict.fromkeys(r["replicate"] for r in rows))
    by = {}
    for r in rows:
        by.setdefault((variant_name(r), r[param]), {})[r["replicate"]] = r
    out = section_head(name, title, param, param_text, unit,
                       f"{len(rows)} runs ({len(values) * len(variants)} settings × {len(reps)} replicates, "
                       f"each replicate its own random realisation, the same for every controller)",
                       rows[0]["iteration"])

    def ok_values(group, metric):
        return [metric(r) if r["status"] == "ok" else math.nan for r in (group[k] for k in reps if k in group)]

    def table(caption, metric, scale=1.0):
        def text(v, x):
            vals = ok_values(by.get((v, x), {}), metric)
            diverged = sum(1 for e in vals if math.isnan(e))
            mean, half = fdplot.mean_ci(vals)
            t = "diverged" if diverged == len(vals) else f"{fmt(mean, scale)} ± {fmt(half, scale, 2)}"
            return t + (f" ({diverged} diverged)" if 0 < diverged < len(vals) else "")
        out.extend(variant_table(f"{caption}, mean ± 95 % CI half-width over the replicates (Student t)",
                                 param_text, unit, values, variants, text))

    error = lambda r: num(r["max_pos_err_m"])  # noqa: E731
    table("Max end-effector position error in the last lap, mm", error, 1e3)
    table("RMS torque ‖τ‖ in the last lap (both joints; commanded), N·m", tau_rms)

    def compare(a, b):
        lower = same = higher = 0
        worst = ""
        for x in values:
            ea, eb = ok_values(by.get((a, x), {}), error), ok_values(by.get((b, x), {}), error)
            n, diff, half, p = fdplot.paired_t(ea, eb)
            if not (p < ALPHA):
                same += 1
            elif diff < 0:
                lower += 1
            else:
                higher += 1
            if x == values[-1]:
                p_text = "p < 1e-15" if p < 1e-15 else f"p = {p:.2g}"  # 1 − CDF underflows below
                worst = (f"; at {x} {unit}: {fmt(diff, 1e3)} ± {fmt(half, 1e3, 2)} mm ({p_text}, {n} pairs)"
                         if n >= 2 else f"; at {x} {unit}: {n} pairs with both ok")
        return (f"- {a} against {b}: significantly lower error at {lower} of {len(values)} values, no significant "
                f"difference at {same}, significantly higher at {higher}{worst}.")

    out.append(f"Comparisons (paired t test over the {len(reps)} replicates of the difference in max position "
               f"error, two-sided, {ALPHA:g} level, at each {param_text}; a pair with a diverged run is left out; "
               f"where the replicates are identical (no random element acts, e.g. a zero standard deviation) "
               f"the difference is exact and counts by its sign; the difference a − b at the largest value "
               f"with its 95 % CI):")
    out.append("")
    out += [compare(a, b) for a, b in compared_pairs(variants)]
    out.append("")
    return out


def study_section(results, name, title, param_text, unit):
    path, keys, rows = read_sweep(results, name)
    if "replicate" in keys:
        return replicated_section(name, title, param_text, unit, [k for k in keys if k != "replicate"], rows)
    param = keys[0]
    values = list(dict.fromkeys(r[param] for r in rows))
    variants = list(dict.fromkeys(variant_name(r) for r in rows))
    by = {(variant_name(r), r[param]): r for r in rows}
    out = section_head(name, title, param, param_text, unit, f"{len(rows)} runs", rows[0]["iteration"])

    def table(caption, metric):
        def text(v, x):
            r = by.get((v, x))
            return "" if r is None else (cell(r, metric) if r["status"] == "ok" else "diverged")
        out.extend(variant_table(caption, param_text, unit, values, variants, text))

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
    out += [compare(a, b) for a, b in compared_pairs(variants)]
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
