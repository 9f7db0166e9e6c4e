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
import json
import math
import os
import sys

import generated_report

from fdcmac import labels, stats  # scripts/python puts python/ on the path
from fdcmac.results import read_config, read_rows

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
# Sections after (f), (g), (h), (i) and (j), in the same form.
LATE_STUDIES = [
    ("k_model_perturbation", "(k) A perturbed nominal model: each of m1, m2, l1, l2 × its own uniform factor in 1 ± p",
     "perturbation fraction p", "—"),
]
BETTER = 0.9  # "lower" means below 0.9× the other's value; within ±10 % counts as "similar"
ALPHA = 0.05  # significance level of the paired t tests of replicated studies (two-sided)


CONTROLLER_KEYS = ("controller.type", "controller.gain", "controller.method", "controller.cmac_f_prior")


def read_sweep(results, name):
    path = os.path.join(results, name, "sweep.csv")
    rows = read_rows(path)
    if not rows:
        raise SystemExit(f"beyond_report: {path} has no runs")
    keys = list(rows[0].keys())
    keys = keys[: keys.index("status")]
    for r in rows:
        # a run of a sweep that does not sweep the controller keys still has them in its config
        config = read_config(os.path.join(results, name, r["run_dir"], "config.yaml"))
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
    if kind in labels.CONTROLLER_NAMES:
        label = labels.CONTROLLER_NAMES[kind]
        return f"{label.report}, gain {gain}" if label.uses_gain else label.report
    return kind


def fmt(v, scale=1.0, digits=3):
    if math.isnan(v):
        return "—"
    return f"{v * scale:.{digits}g}"


def tau_rms(row):
    return math.hypot(num(row["rms_tau_1_Nm"]), num(row["rms_tau_2_Nm"]))


def cell(row, metric):
    """The metric of an ok run; a failed run's (it completed, off its path) marked so; "diverged"."""
    if row["status"] == "failed":
        return f"failed: {metric(row)}"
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


def count_lower(by, a, b, values):
    """(lower, similar, higher): at how many of `values` variant a's last-lap max position error is
    below BETTER× b's, within, or above (a diverged run counts as infinite; a missing pair is skipped)."""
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
    return lower, similar, higher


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


def paired_outcome(a, b):
    """The paired t test of a − b over the replicates (stats.paired_t) as (outcome, n, mean
    difference, its 95 % CI half-width, p as text); outcome "lower", "same" (not significant at
    ALPHA) or "higher"."""
    n, diff, half, p = stats.paired_t(a, b)
    outcome = "same" if not (p < ALPHA) else "lower" if diff < 0 else "higher"
    p_text = "p < 1e-15" if p < 1e-15 else f"p = {p:.2g}"  # 1 − CDF underflows below
    return outcome, n, diff, half, p_text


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
            mean, half = stats.mean_ci(vals)
            t = "diverged" if diverged == len(vals) else f"{fmt(mean, scale)} ± {fmt(half, scale, 2)}"
            return t + (f" ({diverged} diverged)" if 0 < diverged < len(vals) else "")
        out.extend(variant_table(f"{caption}, mean ± 95 % CI half-width over the replicates (Student t)",
                                 param_text, unit, values, variants, text))

    error = lambda r: num(r["max_pos_err_m"])  # noqa: E731
    table("Max end-effector position error in the last lap, mm", error, 1e3)
    table("RMS torque ‖τ‖ in the last lap (both joints; commanded), N·m", tau_rms)

    def compare(a, b):
        counts = {"lower": 0, "same": 0, "higher": 0}
        worst = ""
        for x in values:
            ea, eb = ok_values(by.get((a, x), {}), error), ok_values(by.get((b, x), {}), error)
            outcome, n, diff, half, p_text = paired_outcome(ea, eb)
            counts[outcome] += 1
            if x == values[-1]:
                worst = (f"; at {x} {unit}: {fmt(diff, 1e3)} ± {fmt(half, 1e3, 2)} mm ({p_text}, {n} pairs)"
                         if n >= 2 else f"; at {x} {unit}: {n} pairs with both ok")
        return (f"- {a} against {b}: significantly lower error at {counts['lower']} of {len(values)} values, no significant "
                f"difference at {counts['same']}, significantly higher at {counts['higher']}{worst}.")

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
            return "" if r is None else cell(r, metric)
        out.extend(variant_table(caption, param_text, unit, values, variants, text))

    table("Max end-effector position error in the last lap, mm", lambda r: fmt(num(r["max_pos_err_m"]), 1e3))
    table("RMS torque ‖τ‖ in the last lap (both joints; commanded), N·m", lambda r: fmt(tau_rms(r)))
    if "saturated_time_1_s" in rows[0]:
        table("Time joint 1 spent saturated in the last lap, s (lap time 12 s)",
              lambda r: fmt(num(r["saturated_time_1_s"]), 1.0, 3))

    def compare(a, b):
        lower, similar, higher = count_lower(by, a, b, values)
        n = lower + similar + higher
        return f"- {a} against {b}: lower error at {lower} of {n} values, similar at {similar}, higher at {higher}."

    out.append(f"Comparisons (rule: \"lower\" = max position error below {BETTER}× the other's; a diverged run counts as infinite):")
    out.append("")
    out += [compare(a, b) for a, b in compared_pairs(variants)]
    out.append("")
    return out


# (f): the three sweeps of the generalization study and the new paths' names in their configs
GENERALIZATION = ("f_generalization", "f_generalization_scratch", "f_generalization_payload")
NEW_PATHS = (("circle", "circle through the square's corners"), ("figure_eight", "figure-eight (Gerono)"),
             ("random", "random min-jerk (seed 1)"))


def laps_of(results, study, run_dir):
    return read_rows(os.path.join(results, study, run_dir, "iterations.csv"))


def kind_in(text):
    return next((k for k, _ in NEW_PATHS if f"path: {k}" in text), None)


def generalization_section(results):
    """(f): lap 1 and lap 10 on the new path for each case, the Ĉ_M error there and the fraction
    of C_M's active rows the square trained; the statements follow from the printed rules."""
    for name in GENERALIZATION:
        if not os.path.isfile(os.path.join(results, name, "sweep.csv")):
            raise SystemExit(f"beyond_report: {results}/{name}/sweep.csv is missing (run scripts/beyond)")
    transfer = read_rows(os.path.join(results, GENERALIZATION[0], "sweep.csv"))
    scratch = read_rows(os.path.join(results, GENERALIZATION[1], "sweep.csv"))
    payload = read_rows(os.path.join(results, GENERALIZATION[2], "sweep.csv"))
    switch = 50  # laps on the square before the new path (configs/beyond/f_generalization.yaml)
    cases = {}  # (kind, case) -> [lap rows on the new path]
    square_last = None
    for r in transfer:
        laps = laps_of(results, GENERALIZATION[0], r["run_dir"])
        square_last = laps[switch - 1] if len(laps) >= switch else square_last
        frozen = r.get("controller.learning_until", "0") not in ("", "0")
        cases[(kind_in(r["task.path_schedule"]), "frozen" if frozen else "on")] = laps[switch:]
    for r in scratch:
        kind = kind_in(r["task"])
        cases[(kind, "scratch" if r["controller.type"] == "forward_cmac" else "ct")] = laps_of(results, GENERALIZATION[1], r["run_dir"])
    for r in payload:
        frozen = r.get("controller.learning_until", "0") not in ("", "0")
        cases[("payload", "frozen" if frozen else "on")] = laps_of(results, GENERALIZATION[2], r["run_dir"])[switch:]
    case_names = {"on": "method 3 from the square, learning on", "frozen": "method 3 from the square, frozen",
                  "scratch": "method 3 from scratch", "ct": "computed torque (nominal model), gain 0.5"}

    def at(kind, case, lap, column, scale=1.0):
        laps = cases.get((kind, case), [])
        if lap > len(laps) or column not in laps[lap - 1] or laps[lap - 1][column] == "":
            return math.nan
        return num(laps[lap - 1][column]) * scale

    out = ["## (f) Generalization: a path the networks have not seen", "",
           "`configs/beyond/f_generalization.yaml`: method 3 (nominal model, gain 0.5) runs 50 laps of the square, then 10 laps "
           "of a new path without any reset (`task.path_schedule`), learning on or frozen after lap 50 "
           "(`controller.learning_until: 50`); `f_generalization_scratch.yaml` runs the same paths from the first lap "
           "(method 3 from scratch, computed torque); `f_generalization_payload.yaml` keeps the square and adds a 1 kg "
           "payload from lap 51 instead. Every new path has the square's 12 s lap and starts at rest where the square "
           "stops. \"lap k\" is the k-th lap on the new path (lap 50 + k of a transfer run). ‖Ĉ_M − M⁻¹‖ is the lap's RMS "
           "of `rms_cmac_m_err`; in a frozen run lap 1 is the learned Ĉ_M on the new path before any learning there. "
           "\"trained\" is `cmac_m_trained_fraction`: of the lap's active C_M rows, the fraction updated in an earlier lap.", "",
           "![f_generalization](../results/beyond/figures/f_generalization.png)", "",
           "![f_generalization_laps](../results/beyond/figures/f_generalization_laps.png)", ""]
    if square_last is not None:
        out += [f"On the square at lap 50: RMS / max position error {fmt(num(square_last['rms_pos_err_m']), 1e3)} / "
                f"{fmt(num(square_last['max_pos_err_m']), 1e3)} mm, ‖Ĉ_M − M⁻¹‖ {fmt(num(square_last['rms_cmac_m_err']))} "
                "1/(kg·m²).", ""]
    out += ["| new path | controller | lap 1: RMS / max error (mm) | lap 10: RMS / max error (mm) | "
            "‖Ĉ_M − M⁻¹‖ lap 1 (1/(kg·m²)) | trained, lap 1 |", "|---|---|---|---|---|---|"]
    rows_of = [(k, text) for k, text in NEW_PATHS] + [("payload", "the square with 1 kg (a new payload, not a new path)")]
    for kind, text in rows_of:
        for case in ("on", "frozen", "scratch", "ct"):
            if (kind, case) not in cases:
                continue
            err = lambda lap: f"{fmt(at(kind, case, lap, 'rms_pos_err_m', 1e3))} / {fmt(at(kind, case, lap, 'max_pos_err_m', 1e3))}"
            out.append(f"| {text} | {case_names[case]} | {err(1)} | {err(10)} | {fmt(at(kind, case, 1, 'rms_cmac_m_err'))} | "
                       f"{fmt(at(kind, case, 1, 'cmac_m_trained_fraction'), 1.0, 2)} |")
    out.append("")

    def ratio_range(num_case, den_case, lap, column, den_lap=None):
        ratios = [at(k, num_case, lap, column) / at(k, den_case, den_lap or lap, column) for k, _ in NEW_PATHS]
        ratios = [x for x in ratios if not math.isnan(x)]
        return (min(ratios), max(ratios)) if ratios else (math.nan, math.nan)

    def span(lo_hi):
        lo, hi = lo_hi
        return f"{lo:.2g}×" if f"{lo:.2g}" == f"{hi:.2g}" else f"{lo:.2g}–{hi:.2g}×"

    on1 = ratio_range("on", "scratch", 1, "rms_pos_err_m")
    on10 = ratio_range("on", "scratch", 10, "rms_pos_err_m")
    fr1 = ratio_range("frozen", "scratch", 1, "rms_pos_err_m")
    fr10 = ratio_range("frozen", "scratch", 10, "rms_pos_err_m")
    cm_fr = ratio_range("frozen", "scratch", 1, "rms_cmac_m_err")
    trained = [at(k, "frozen", 1, "cmac_m_trained_fraction") for k, _ in NEW_PATHS]

    def verdict(lo_hi):
        lo, hi = lo_hi
        if hi < BETTER:
            return "lower"
        if lo > 1.0 / BETTER:
            return "higher"
        return "mixed or similar"

    out += [f"What the numbers say (rule: \"lower\" = below {BETTER}× on every new path, \"higher\" = above 1/{BETTER}×; "
            "ratios are to method 3 from scratch on the same path, by RMS position error unless said):", "",
            f"- Learning on, the square's networks give a {verdict(on1)} first-lap error than fresh ones "
            f"({span(on1)}), and by lap 10 the difference is {verdict(on10)} ({span(on10)}).",
            f"- Frozen after lap 50, the first lap on the new path is {verdict(fr1)} ({span(fr1)}) and lap 10 "
            f"{verdict(fr10)} ({span(fr10)}) than from scratch"
            + ("; frozen, the error does not shrink from lap 1 to lap 10 on any new path." if all(
                at(k, "frozen", 10, "rms_pos_err_m") >= BETTER * at(k, "frozen", 1, "rms_pos_err_m") for k, _ in NEW_PATHS)
               else "."),
            f"- Frozen on the new path, the learned Ĉ_M is {span(cm_fr)} as far from M⁻¹ as the untrained network in its "
            f"first lap (whose output is the constant it starts from: {verdict(cm_fr)}), with "
            f"{fmt(min(trained), 100, 2)}–{fmt(max(trained), 100, 2)} % of the rows the new path activates trained on the "
            "square. (Both are measured along the states each run visits.)"
            + (" So the square's weights are not M⁻¹ off the square; a likely reason: a row's weights fit the square's "
               "states through its cell, not M⁻¹ over the cell. What carries over is a head start for learning, not a model."
               if cm_fr[0] > 1.0 / BETTER else ""),
            f"- Computed torque with the nominal model (here the exact model: no payload) at the same gain tracks every new "
            f"path to {fmt(max(at(k, 'ct', 1, 'max_pos_err_m', 1e3) for k, _ in NEW_PATHS))} mm from the first lap.",
            f"- A 1 kg payload on the known square, learning on: lap 1 RMS {fmt(at('payload', 'on', 1, 'rms_pos_err_m', 1e3))} mm "
            f"({fmt(at('payload', 'frozen', 1, 'rms_pos_err_m', 1e3))} mm frozen), "
            + ("more than on any new path" if at("payload", "on", 1, "rms_pos_err_m") > max(
                at(k, "on", 1, "rms_pos_err_m") for k, _ in NEW_PATHS) else "not more than on every new path")
            + f" ({fmt(max(at(k, 'on', 1, 'rms_pos_err_m', 1e3) for k, _ in NEW_PATHS))} mm at most)"
            + (": for these networks a change of the dynamics costs more than a change of the path." if at(
                "payload", "on", 1, "rms_pos_err_m") > max(at(k, "on", 1, "rms_pos_err_m") for k, _ in NEW_PATHS) else "."),
            ""]
    return out


# (g): the thesis's chapter-6 question on other arms (issue 15 item 6): (directory, arm, lap time)
OTHER_ARMS = (("g_three_link", "the three-link planar arm (horizontal)"), ("g_ur5", "the UR5 (vertical, gravity 9.81 m/s²)"))


def other_arm_variant(row):
    """Method 3 in the thesis's form, method 3 started from the model, or computed torque."""
    gain = row.get("controller.gain", "")
    if row.get("controller.type") == "computed_torque":
        return f"computed torque (nominal), gain {gain}"
    if row.get("controller.cmac_m_prior", "none") == "model":
        return f"method 3 from the model (tuned C_F), gain {gain}"
    return f"method 3 (thesis form), gain {gain}"


def divergence_text(results, name, row):
    with open(os.path.join(results, name, row["run_dir"], "summary.json")) as f:
        summary = json.load(f)
    d = summary.get("divergence") or {}
    if summary.get("status") == "failed":
        e = summary.get("failure") or {}
        return f"failed (RMS {fmt(e.get('rms_pos_err_m', math.nan), 1e3)} > {fmt(e.get('fail_error_m', math.nan), 1e3)})"
    return f"diverged (lap {d.get('iteration', '?')}, t = {d.get('t_s', math.nan):.3g} s)" if d else "diverged"


def other_arm_section(results, name, arm):
    """(g) for one arm: last-lap and lap-1 max tool position error per payload, RMS torque, and the
    comparison of each method-3 variant with computed torque at the same gain."""
    path, keys, rows = read_sweep(results, name)
    payloads = list(dict.fromkeys(r["arm.payload"] for r in rows))
    variants = list(dict.fromkeys(other_arm_variant(r) for r in rows))
    by = {(other_arm_variant(r), r["arm.payload"]): r for r in rows}
    laps = {id(r): laps_of(results, name, r["run_dir"]) for r in rows}
    lap_count = max(int(r["iteration"]) for r in rows if r["status"] == "ok")
    out = [f"### {arm}", "",
           f"`configs/beyond/{name}.yaml` — swept: `arm.payload` (kg, at the tool, unknown to the nominal model) × "
           f"controller × gain; {len(rows)} runs of {lap_count} laps (`results/beyond/{name}/sweep.csv`).", "",
           f"![{name}](../results/beyond/figures/{name}.png)", "",
           f"![{name}_laps](../results/beyond/figures/{name}_laps.png)", ""]

    def text(v, x, lap):
        r = by.get((v, x))
        if r is None:
            return ""
        if r["status"] != "ok":
            return divergence_text(results, name, r)
        rows_ = laps[id(r)]
        return fmt(num(rows_[lap]["max_pos_err_m"]), 1e3)

    out.extend(variant_table("Max tool position error in lap 1, mm", "payload", "kg", payloads, variants,
                             lambda v, x: text(v, x, 0)))
    out.extend(variant_table(f"Max tool position error in the last lap (lap {lap_count}), mm", "payload", "kg", payloads,
                             variants, lambda v, x: text(v, x, -1)))

    def torque(v, x):
        r = by.get((v, x))
        if r is None or r["status"] != "ok":
            return "—"
        k, total = 1, 0.0
        while f"rms_tau_{k}_Nm" in r:
            total += num(r[f"rms_tau_{k}_Nm"]) ** 2
            k += 1
        return fmt(math.sqrt(total))
    out.extend(variant_table("RMS torque ‖τ‖ in the last lap (all joints; commanded), N·m", "payload", "kg", payloads,
                             variants, torque))
    out.append(f"Comparisons (rule: \"lower\" = last-lap max position error below {BETTER}× the other's; a diverged "
               "run counts as infinite):")
    out.append("")
    for a in [v for v in variants if v.startswith("method 3")]:
        gain = a.rsplit("gain ", 1)[-1]
        b = f"computed torque (nominal), gain {gain}"
        lower, similar, higher = count_lower(by, a, b, payloads)
        out.append(f"- {a} against {b}: lower error at {lower} of {lower + similar + higher} payloads, similar at "
                   f"{similar}, higher at {higher}.")
    out.append("")
    return out


def other_arms_section(results):
    out = ["## (g) Other arms: method 3 against computed torque with a payload the model does not know", "",
           "The thesis's chapter-6 question (gains 0.5, 1, 5; payloads 0–2 kg) on the n-joint arms of issue 15, on a "
           "joint-space task (`joint_task`: a min-jerk swing between two configurations and back, 6 s a lap). Three "
           "controllers per gain: method 3 as the thesis defines it (Ĉ_M starts at I, Ĉ_F at 0, Table 4.1's gains); "
           "method 3 started from the nominal model (`cmac_m_prior: model`, `cmac_f_prior: model`) with C_F over the "
           "joint angles only and β_F = 5000, ν_F = 0 (the changes the UR5 needed, see the discussion); computed torque "
           "with the nominal model. Numbers are the tool position's max error, from each run's iterations.csv.", ""]
    for name, arm in OTHER_ARMS:
        if not os.path.isfile(os.path.join(results, name, "sweep.csv")):
            raise SystemExit(f"beyond_report: {results}/{name}/sweep.csv is missing (run scripts/beyond)")
        out += other_arm_section(results, name, arm)
    return out


# (h): ILC against method 3 (configs/beyond/h_ilc.yaml): the payload is picked up at CHANGE_LAP
ILC_STUDY = "h_ilc"
CHANGE_LAP = 26


def ilc_variant(row):
    return "ILC (computed-torque feedback)" if row.get("controller.type") == "ilc" else "method 3"


def ilc_section(results):
    """(h): max position error at laps 1, 25, 26 and 50 per controller and payload, mean ± CI over
    the replicates, and paired t tests of ILC against method 3 at the same replicate."""
    path, keys, rows = read_sweep(results, ILC_STUDY)
    masses = list(dict.fromkeys(r["plant.payload_schedule.mass"] for r in rows))
    variants = list(dict.fromkeys(ilc_variant(r) for r in rows))
    reps = list(dict.fromkeys(r["replicate"] for r in rows))
    errors = {}  # (variant, mass) -> {replicate: [max_pos_err_m per lap]}
    for r in rows:
        laps = laps_of(results, ILC_STUDY, r["run_dir"])
        errors.setdefault((ilc_variant(r), r["plant.payload_schedule.mass"]), {})[r["replicate"]] = [
            num(lap["max_pos_err_m"]) for lap in laps]
    last = int(rows[0]["iteration"])  # laps per run (50 in the stored study)
    shown = sorted({lap for lap in (1, CHANGE_LAP - 1, CHANGE_LAP, last) if lap <= last})

    def at(v, x, lap):
        group = errors.get((v, x), {})
        return [e[lap - 1] if len(e) >= lap else math.nan for e in (group[k] for k in reps if k in group)]

    out = [f"## (h) Iterative learning control against method 3, a payload from lap {CHANGE_LAP}, sensor noise", "",
           f"`configs/beyond/{ILC_STUDY}.yaml` — swept: `plant.payload_schedule.mass` (the payload the models do not know, "
           f"carried from lap {CHANGE_LAP} on, kg) × controller; {len(rows)} runs ({len(masses) * len(variants)} settings × "
           f"{len(reps)} replicates of the sensor noise, the same for both controllers) of {last} laps. Both start from the "
           "nominal model at gain 0.5; ILC (docs/ilc.md) is computed torque with the nominal model plus the learned "
           "feed-forward, so its lap 1 is computed torque alone. Numbers from each run's iterations.csv "
           f"(`results/beyond/{ILC_STUDY}/`).", "",
           f"![{ILC_STUDY}](../results/beyond/figures/{ILC_STUDY}.png)", "",
           f"![{ILC_STUDY}_laps](../results/beyond/figures/{ILC_STUDY}_laps.png)", ""]
    for lap in shown:
        def text(v, x, lap=lap):
            mean, half = stats.mean_ci(at(v, x, lap))
            return f"{fmt(mean, 1e3)} ± {fmt(half, 1e3, 2)}"
        when = {1: "lap 1", CHANGE_LAP - 1: f"lap {lap}, the last before the payload",
                CHANGE_LAP: f"lap {lap}, the first with the payload"}.get(lap, f"lap {lap}, the last")
        out.extend(variant_table(f"Max end-effector position error in {when}, mm, mean ± 95 % CI half-width over the "
                                 "replicates (Student t)", "payload from lap 26", "kg", masses, variants, text))
    out.append(f"Comparisons (paired t test over the {len(reps)} replicates of the difference ILC − method 3 in max "
               f"position error, two-sided, {ALPHA:g} level; the difference with its 95 % CI):")
    out.append("")
    a, b = "ILC (computed-torque feedback)", "method 3"
    for lap in [lap for lap in shown if lap >= CHANGE_LAP - 1]:
        parts = []
        counts = {"lower": 0, "same": 0, "higher": 0}
        for x in masses:
            outcome, n, diff, half, p_text = paired_outcome(at(a, x, lap), at(b, x, lap))
            counts[outcome] += 1
            parts.append(f"{x} kg: {fmt(diff, 1e3)} ± {fmt(half, 1e3, 2)} mm ({p_text})")
        out.append(f"- lap {lap}: ILC significantly lower at {counts['lower']} of {len(masses)} payloads, no significant "
                   f"difference at {counts['same']}, significantly higher at {counts['higher']}; " + "; ".join(parts) + ".")
    out.append("")
    return out


# (i) and (j): one arm from a description, four controllers, a payload sweep and replicates:
# (directory, section title, what the model error is)
DESCRIBED_ARM_STUDIES = (
    ("i_ur5_descriptions", "(i) Model error between published descriptions: the UR5 of ROS-Industrial, "
     "modelled by the UR5 of Universal Robots' DH table",
     "The plant is `configs/robots/ur5_ros_industrial.urdf`, every controller's nominal model "
     "`configs/robots/ur5.urdf` (`model.description`): the same masses and kinematics, M̂'s wrist entries "
     "14–90× too small and Ĝ 3–7 % off on joints 2 and 3 and 1.3 N·m on joint 4; on top a payload at the tool the models do not know, joint "
     "friction (viscous and Coulomb) and sensor noise (q: 1e-4 rad, q̇: 1e-3 rad/s). The lap is a joint-space "
     "swing (6 s)."),
    ("j_panda_cartesian", "(j) A 7-joint arm on a Cartesian path in a vertical plane: the Panda with a payload",
     "The Franka Emika Panda (`configs/robots/franka_panda.urdf`, to the flange) draws the thesis's 0.2 m square "
     "in 6 s a lap in the vertical x–z plane of its base under gravity, the flange's orientation held "
     "(redundant IK); the nominal model is the same description without the payload at the flange; sensor "
     "noise as (i)."),
)


def described_variant(row):
    kind = row.get("controller.type", "")
    gain = row.get("controller.gain", "")
    if kind == "forward_cmac":
        return f"method 3 from the model, gain {gain}"
    if kind == "ilc":
        return f"ILC (computed-torque feedback), gain {gain}"
    return variant_name(row)


def tau_norm_all(row):
    """RMS of ‖τ‖ over every joint of the arm (rms_tau_<k>_Nm, k = 1, 2, …)."""
    k, total = 1, 0.0
    while f"rms_tau_{k}_Nm" in row:
        total += num(row[f"rms_tau_{k}_Nm"]) ** 2
        k += 1
    return math.sqrt(total)


def described_arm_section(results, name, title, what):
    """(i) or (j): max tool position error in lap 1 and the last lap and the last lap's RMS torque,
    mean ± CI over the replicates per controller and payload; paired t tests of method 3 against
    each other controller at the same replicate (last lap), and of ILC against computed torque."""
    path, keys, rows = read_sweep(results, name)
    payloads = list(dict.fromkeys(r["arm.payload"] for r in rows))
    variants = list(dict.fromkeys(described_variant(r) for r in rows))
    reps = list(dict.fromkeys(r["replicate"] for r in rows))
    by = {}  # (variant, payload) -> {replicate: (row, its laps)}
    for r in rows:
        by.setdefault((described_variant(r), r["arm.payload"]), {})[r["replicate"]] = (r, laps_of(results, name, r["run_dir"]))
    last = max(int(r["iteration"]) for r in rows if r["status"] == "ok")

    def values(v, x, metric):
        group = by.get((v, x), {})
        return [metric(*group[k]) for k in reps if k in group]

    def lap_error(lap):
        def metric(r, laps):
            if r["status"] != "ok" or len(laps) < lap:
                return math.nan
            return num(laps[lap - 1]["max_pos_err_m"])
        return metric

    def last_torque(r, laps):
        return tau_norm_all(r) if r["status"] == "ok" else math.nan

    out = [f"## {title}", "",
           f"`configs/beyond/{name}.yaml` — swept: `arm.payload` (kg, at the tool, unknown to the models) × controller; "
           f"{len(rows)} runs ({len(payloads) * len(variants)} settings × {len(reps)} replicates of the sensor noise, the "
           f"same for every controller) of {last} laps. {what} Numbers from each run's iterations.csv "
           f"(`results/beyond/{name}/`).", "",
           f"![{name}](../results/beyond/figures/{name}.png)", "",
           f"![{name}_laps](../results/beyond/figures/{name}_laps.png)", ""]

    def table(caption, metric, scale):
        def text(v, x):
            vals = values(v, x, metric)
            bad = sum(1 for e in vals if math.isnan(e))
            if vals and bad == len(vals):
                return "diverged or failed"
            mean, half = stats.mean_ci(vals)
            return f"{fmt(mean, scale)} ± {fmt(half, scale, 2)}" + (f" ({bad} diverged or failed)" if bad else "")
        out.extend(variant_table(f"{caption}, mean ± 95 % CI half-width over the replicates (Student t)",
                                 "payload", "kg", payloads, variants, text))

    table("Max tool position error in lap 1, mm", lap_error(1), 1e3)
    table(f"Max tool position error in the last lap (lap {last}), mm", lap_error(last), 1e3)
    table("RMS torque ‖τ‖ in the last lap (all joints; commanded), N·m", last_torque, 1.0)
    out.append(f"Comparisons (paired t test over the {len(reps)} replicates of the difference a − b in the last lap's "
               f"max tool position error, two-sided, {ALPHA:g} level, at each payload; a pair with a diverged or failed run "
               "is left out; the difference with its 95 % CI):")
    out.append("")
    cmac = [v for v in variants if v.startswith("method 3")]
    pairs = [(a, b) for a in cmac for b in variants if b not in cmac]
    pairs += [(a, b) for a in variants if a.startswith("ILC") for b in variants if b.startswith("computed torque")]
    for a, b in pairs:
        counts = {"lower": 0, "same": 0, "higher": 0}
        parts = []
        for x in payloads:
            outcome, n, diff, half, p_text = paired_outcome(values(a, x, lap_error(last)), values(b, x, lap_error(last)))
            counts[outcome] += 1
            parts.append(f"{x} kg: {fmt(diff, 1e3)} ± {fmt(half, 1e3, 2)} mm ({p_text}, {n} pairs)")
        out.append(f"- {a} against {b}: significantly lower error at {counts['lower']} of {len(payloads)} payloads, no "
                   f"significant difference at {counts['same']}, significantly higher at {counts['higher']}; "
                   + "; ".join(parts) + ".")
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
    lines += generalization_section(results)
    lines += other_arms_section(results)
    lines += ilc_section(results)
    for name, title, what in DESCRIBED_ARM_STUDIES:
        if not os.path.isfile(os.path.join(results, name, "sweep.csv")):
            raise SystemExit(f"beyond_report: {results}/{name}/sweep.csv is missing (run scripts/beyond)")
        lines += described_arm_section(results, name, title, what)
    for name, title, param_text, unit in LATE_STUDIES:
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
