#!/usr/bin/env python3
"""Claim-by-claim reproduction report of the thesis (SPEC §9), computed from a results tree.

    scripts/python scripts/claims.py RESULTS_DIR --write docs/REPRODUCTION.md
    scripts/python scripts/claims.py RESULTS_DIR --check docs/REPRODUCTION.md   # exit 1 if stale

RESULTS_DIR is laid out as `fdcmac run configs/thesis/*.yaml --out RESULTS_DIR` and
`fdcmac run configs/thesis/explain/*.yaml --out RESULTS_DIR/explain` leave it (scripts/reproduce
does both; explain/ holds the single-hypothesis runs and the hypothesis search's sweeps). Every number in the report is read from those files; every verdict comes from the
explicit rule printed beside it, so the report cannot drift from the stored results.
"""
import functools
import itertools
import json
import math
import os
import sys

import generated_report

from fdcmac.results import read_rows  # scripts/python puts python/ on the path


# ---------------------------------------------------------------- reading results

read_csv = read_rows


@functools.lru_cache(maxsize=None)
def laps(run_dir):
    """iterations.csv as a list of dicts of floats (empty cells -> nan); read once per run."""
    rows = read_csv(os.path.join(run_dir, "iterations.csv"))
    return [{k: float(v) if v != "" else math.nan for k, v in r.items()} for r in rows]


def trace(run_dir, lap):
    rows = read_csv(os.path.join(run_dir, "trace.csv"))
    return [{k: float(v) for k, v in r.items()} for r in rows if int(float(r["iteration"])) == lap]


def sweep_rows(results, name):
    return read_csv(os.path.join(results, name, "sweep.csv"))


class Runs:
    """Run directories by thesis config name, with optional substitutes (a hypothesis's runs)."""

    def __init__(self, results, substitute=None, traced=True):
        self.results, self.substitute = results, substitute or {}
        self.traced = traced  # False: the substitutes' traces are not stored (the search)

    def __call__(self, name):
        return self.substitute.get(name, os.path.join(self.results, name))


def learning_to_error(run_dir, it, lap, traced):
    """C_M's mean ‖learning term‖ / mean ‖η‖ over lap `lap` (an index into `it`, Fig 5.3): from
    the stored trace (every 10th step) if `traced`, else from the lap's means over every control
    step (iterations.csv's mean_*_norm_cm; the search stores no traces)."""
    if traced:
        rows = trace(run_dir, int(it[lap]["iteration"]))
        return (sum(r["learning_norm_cm"] for r in rows) / len(rows)) / (sum(r["eta_norm_cm"] for r in rows) / len(rows))
    return it[lap]["mean_learning_norm_cm"] / it[lap]["mean_eta_norm_cm"]


def tau_rms(lap_row):
    """RMS of ‖τ‖ over the lap (both joints)."""
    return math.hypot(lap_row["rms_tau_1_Nm"], lap_row["rms_tau_2_Nm"])


def q_rms(lap_row):
    """RMS of ‖e1‖ over the lap (both joints), rad."""
    return math.hypot(lap_row["rms_q_err_1_rad"], lap_row["rms_q_err_2_rad"])


def cm(x):
    return f"{100 * x:.3g} cm"


def within_factor(value, target, factor=2.0):
    return target / factor <= value <= target * factor


# ---------------------------------------------------------------- one claim = checks

class Claim:
    def __init__(self, cid, statement, figures):
        self.cid, self.statement, self.figures = cid, statement, figures
        self.checks = []   # (what the thesis says, what we measured, rule, passed)
        self.notes = []

    def check(self, thesis, measured, rule, passed):
        self.checks.append((thesis, measured, rule, bool(passed)))

    def verdict(self):
        passed = sum(c[3] for c in self.checks)
        if passed == len(self.checks):
            return "reproduced"
        return "partly" if passed else "not reproduced"


def claim_c1(res, run):
    c = Claim("C1", "Method 1: estimates do not approach the real M⁻¹; lap RMS erratic, no convergence in 50 laps; "
              "position error up to ~10 cm", "Figs 5.1, 5.2, 5.8 (§5.1, 5.4)")
    it = laps(run("method1"))
    first, last = it[0], it[-1]
    c.check("Ĉ_M does not approach M⁻¹", f"RMS ‖Ĉ_M − M⁻¹‖: lap 1 {first['rms_cmac_m_err']:.3g}, lap 50 {last['rms_cmac_m_err']:.3g}",
            "lap 50 ≥ ½ × lap 1", last["rms_cmac_m_err"] >= 0.5 * first["rms_cmac_m_err"])
    c.check("no convergence in 50 laps", f"RMS ‖e1‖: lap 1 {q_rms(first):.3g} rad, lap 50 {q_rms(last):.3g} rad",
            "lap 50 ≥ ½ × lap 1", q_rms(last) >= 0.5 * q_rms(first))
    tail = [q_rms(r) for r in it[9:]]
    mean = sum(tail) / len(tail)
    spread = math.sqrt(sum((x - mean) ** 2 for x in tail) / len(tail)) / mean
    c.check("lap RMS erratic", f"laps 10–50: RMS ‖e1‖ varies by {100 * spread:.2g} % (std/mean)",
            "std/mean > 5 %", spread > 0.05)
    worst = max(r["max_pos_err_m"] for r in it)
    c.check("position error up to ~10 cm", f"max over laps {cm(worst)}; lap 50 {cm(last['max_pos_err_m'])}",
            "max within ×/÷ 2 of 10 cm", within_factor(worst, 0.10))
    c.notes.append(f"The projection rejects {int(last['projection_rejections'])} of {int(last['samples'])} C_M updates "
                   "in lap 50: the state-error update drives Ĉ_M to the positive-definiteness floor and holds it there, "
                   "so the run is steady rather than erratic.")
    return c


def claim_c2(res, run):
    c = Claim("C2", "Method 2: both networks converge to the model estimate; learning term dominates lap 1, balances "
              "the error term by lap 50; RMS steady but not improving much; position error up to ~20 cm",
              "Figs 5.3, 5.4, 5.5, 5.8 (§5.2, 5.4)")
    traced = run.traced
    run = run("method2")
    it = laps(run)
    first, last = it[0], it[-1]
    c.check("C_M converges to the model estimate", f"RMS ‖Ĉ_M − M⁻¹‖ (M⁻¹ = g without payload): lap 1 {first['rms_cmac_m_err']:.3g}, "
            f"lap 50 {last['rms_cmac_m_err']:.3g}", "lap 50 < lap 1 / 10", last["rms_cmac_m_err"] < first["rms_cmac_m_err"] / 10)
    c.check("C_F converges to the model estimate", f"RMS ‖Ĉ_F − (−M⁻¹V)‖: lap 1 {first['rms_cmac_f_err']:.3g}, lap 50 "
            f"{last['rms_cmac_f_err']:.3g} rad/s²", "lap 50 < lap 1", last["rms_cmac_f_err"] < first["rms_cmac_f_err"])

    r1, r50 = learning_to_error(run, it, 0, traced), learning_to_error(run, it, -1, traced)
    c.check("learning term dominates in lap 1", f"C_M: mean ‖learning‖ / mean ‖η‖ = {r1:.3g} in lap 1",
            "ratio > 1", r1 > 1)
    c.check("learning and error terms balance by lap 50", f"the same ratio is {r50:.3g} in lap 50", "ratio within [0.1, 10]",
            0.1 <= r50 <= 10)
    c.check("RMS steady but not improving much", f"RMS ‖e1‖: lap 1 {q_rms(first):.3g} rad, lap 50 {q_rms(last):.3g} rad",
            "lap 50 ≥ ½ × lap 1", q_rms(last) >= 0.5 * q_rms(first))
    c.check("position error up to ~20 cm", f"lap 50 max {cm(last['max_pos_err_m'])}", "within ×/÷ 2 of 20 cm",
            within_factor(last["max_pos_err_m"], 0.20))
    return c


def claim_c3(res, run):
    c = Claim("C3", "Method 3: Ĉ_M → M⁻¹, Ĉ_F does not (acts like integral action); RMS falls and settles within "
              "~10–20 laps; position error ≈ 1.5 cm; less torque at the end than methods 1–2",
              "Figs 5.6, 5.7, 5.8, 5.9, 5.10, 6.1 (§5.3, 6.1, 8.1)")
    it = laps(run("method3"))
    m2 = laps(run("method2"))
    m1 = laps(run("method1"))
    first, last = it[0], it[-1]
    c.check("Ĉ_M → M⁻¹", f"RMS ‖Ĉ_M − M⁻¹‖: lap 1 {first['rms_cmac_m_err']:.3g}, lap 50 {last['rms_cmac_m_err']:.3g}",
            "lap 50 < lap 1 / 10", last["rms_cmac_m_err"] < first["rms_cmac_m_err"] / 10)
    c.check("Ĉ_F does not converge to −M⁻¹V", f"lap-50 RMS ‖Ĉ_F − (−M⁻¹V)‖ {last['rms_cmac_f_err']:.3g} rad/s² "
            f"(method 2, supervised: {m2[-1]['rms_cmac_f_err']:.3g})", "> 2 × method 2's",
            last["rms_cmac_f_err"] > 2 * m2[-1]["rms_cmac_f_err"])
    settled = next(i + 1 for i in range(len(it)) if all(abs(q_rms(r) - q_rms(last)) <= 0.1 * q_rms(last) for r in it[i:]))
    c.check("RMS falls and settles within ~10–20 laps", f"RMS ‖e1‖ lap 1 {q_rms(first):.3g} rad → lap 50 {q_rms(last):.3g} rad; "
            f"within 10 % of its lap-50 value from lap {settled} on", "lap 50 < ½ × lap 1 and settled by lap 20",
            q_rms(last) < 0.5 * q_rms(first) and settled <= 20)
    c.check("position error ≈ 1.5 cm", f"lap 50 max {cm(last['max_pos_err_m'])}", "within ×/÷ 2 of 1.5 cm",
            within_factor(last["max_pos_err_m"], 0.015))
    c.check("less torque at the end than methods 1–2", f"lap-50 RMS ‖τ‖: method 3 {tau_rms(last):.4g}, method 1 "
            f"{tau_rms(m1[-1]):.4g}, method 2 {tau_rms(m2[-1]):.4g} N·m", "method 3 lowest",
            tau_rms(last) < min(tau_rms(m1[-1]), tau_rms(m2[-1])))
    return c


def claim_c4(res, run):
    c = Claim("C4", "Computed torque, real model: k = 0.5 → position error up to 17.5 cm, no improvement over laps; "
              "k = 5 → ≈ 1.5 cm with larger initial torque", "Figs 6.1, 6.2, 6.3 (§6.1)")
    k05, k5 = laps(run("ct_real_k0.5")), laps(run("ct_real_k5"))
    c.check("k = 0.5: position error up to 17.5 cm", f"lap 50 max {cm(k05[-1]['max_pos_err_m'])}", "within ×/÷ 2 of 17.5 cm",
            within_factor(k05[-1]["max_pos_err_m"], 0.175))
    c.check("k = 0.5: no improvement over laps", f"max position error lap 1 {cm(k05[0]['max_pos_err_m'])}, lap 50 "
            f"{cm(k05[-1]['max_pos_err_m'])}", "lap 50 ≥ 0.8 × lap 1", k05[-1]["max_pos_err_m"] >= 0.8 * k05[0]["max_pos_err_m"])
    c.check("k = 5: ≈ 1.5 cm", f"lap 50 max {cm(k5[-1]['max_pos_err_m'])}", "within ×/÷ 2 of 1.5 cm",
            within_factor(k5[-1]["max_pos_err_m"], 0.015))
    big = max(k5[0]["max_tau_1_Nm"], k5[0]["max_tau_2_Nm"])
    small = max(k05[0]["max_tau_1_Nm"], k05[0]["max_tau_2_Nm"])
    c.check("k = 5: larger initial torque", f"lap-1 max \\|τ\\|: k = 5 {big:.4g} N·m, k = 0.5 {small:.4g} N·m",
            "k = 5 larger by > 1 %", big > 1.01 * small)
    return c


def claim_c5(res, run):
    c = Claim("C5", "Method 3 at k = 0.5 needs less RMS torque than computed torque at 0.5 and 5, initially and "
              "after convergence", "Fig 6.3 (§6.1)")
    # The single runs; ch6_compare (Figs 6.1–6.3) holds the same three configurations.
    m3, ct05, ct5 = laps(run("method3")), laps(run("ct_real_k0.5")), laps(run("ct_real_k5"))
    for lap, label in ((0, "lap 1"), (-1, "lap 50")):
        mine, a, b = tau_rms(m3[lap]), tau_rms(ct05[lap]), tau_rms(ct5[lap])
        c.check(f"less RMS torque in {label}", f"RMS ‖τ‖: method 3 {mine:.5g}, CT k = 0.5 {a:.5g}, CT k = 5 {b:.5g} N·m",
                "method 3 below both", mine < min(a, b))
    return c


def claim_c6(res, run):
    c = Claim("C6", "Payload 0–2 kg: model-estimate error grows with payload, similar for k = 0.5, 1, 5; method 3 "
              "position error stays small for all three gains while computed torque degrades sharply at small gain",
              "Figs 6.4, 6.5 (§6.2)")
    rows = sweep_rows(res, "ch6_payload")
    gains = sorted({float(r["controller.gain"]) for r in rows})
    payloads = sorted({float(r["arm.payload"]) for r in rows})

    def value(kind, gain, payload, col):
        for r in rows:
            if r["controller.type"] == kind and float(r["controller.gain"]) == gain and float(r["arm.payload"]) == payload:
                return float(r[col])
        raise SystemExit(f"claims: ch6_payload has no {kind} gain {gain} payload {payload}")

    g_err = {g: [value("forward_cmac", g, p, "rms_model_est_err") for p in payloads] for g in gains}
    grows = all(all(b > a for a, b in zip(v, v[1:])) for v in g_err.values())
    spread = max((max(g_err[g][i] for g in gains) - min(g_err[g][i] for g in gains)) / max(g_err[g][i] for g in gains)
                 for i in range(1, len(payloads)))
    c.check("model-estimate error grows with payload", "lap-50 RMS ‖g − M⁻¹‖ at 2 kg: " +
            ", ".join(f"k = {g:g}: {g_err[g][-1]:.3g}" for g in gains), "increasing in payload for every gain", grows)
    c.check("… and is similar for the three gains", f"largest relative spread across gains: {100 * spread:.2g} %",
            "< 10 %", spread < 0.10)
    worst = {g: max(value("forward_cmac", g, p, "max_pos_err_m") for p in payloads) for g in gains}
    c.check("method 3 position error stays small for all gains", "largest lap-50 max position error over 0–2 kg: " +
            ", ".join(f"k = {g:g}: {cm(worst[g])}" for g in gains), "≤ 3 cm for every gain", max(worst.values()) <= 0.03)
    ct = value("computed_torque", gains[0], payloads[-1], "max_pos_err_m")
    m3 = value("forward_cmac", gains[0], payloads[-1], "max_pos_err_m")
    c.check("computed torque degrades sharply at small gain", f"at k = {gains[0]:g}, 2 kg: computed torque {cm(ct)}, "
            f"method 3 {cm(m3)}", "computed torque > 3 × method 3", ct > 3 * m3)
    return c


# ---------------------------------------------------------------- explanations

HYPOTHESES = [
    ("no_ff", "no q̈d feed-forward (`controller.feedforward: false`)"),
    ("mass_error", "the controller's model underestimates m2 by 0.5 kg (`arm.payload: 0.5`, `controller.model: nominal`)"),
    ("tc50ms", "control period 50 ms instead of 1 ms (`sim.control_period: 0.05`)"),
]
SUBSTITUTED = ["ct_real_k0.5", "ct_real_k5", "method2", "method3"]


def hypothesis_claims(res):
    """Claims C2–C5 re-evaluated with the explain/ runs of each hypothesis in place of the originals."""
    out = []
    for key, text in HYPOTHESES:
        sub = {name: os.path.join(res, "explain", f"{name}__{key}") for name in SUBSTITUTED}
        if not all(os.path.isfile(os.path.join(d, "iterations.csv")) for d in sub.values()):
            continue
        run = Runs(res, sub)
        out.append((key, text, [f(res, run) for f in (claim_c2, claim_c3, claim_c4, claim_c5)]))
    return out


# ---------------------------------------------------------------- the hypothesis search

# The search's factors: (label, the swept key). Each factor's first level in its sweep is the
# thesis configs' value, so the first combination is the default.
FACTORS = [
    ("q̈d feed-forward", "controller.feedforward"),
    ("m2 error (kg)", "arm.payload"),
    ("Tc (s)", "sim.control_period"),
    ("C_M projection", "controller.projection"),
    ("C_F supervision", "controller.cmac_f_supervision"),
    ("method-1 β", "controller.beta"),
]
# Each thesis config the claims read -> (its search sweep, the swept keys that select its run
# (the others do not enter it), fixed values of other swept keys).
SEARCH_RUNS = {
    "method1": ("search_method1", ["controller.feedforward", "arm.payload", "sim.control_period", "controller.projection",
                                   "controller.beta"], {}),
    "method2": ("search_method2", ["controller.feedforward", "arm.payload", "sim.control_period", "controller.projection",
                                   "controller.cmac_f_supervision"], {}),
    "method3": ("search_method3", ["controller.feedforward", "arm.payload", "sim.control_period", "controller.projection"], {}),
    "ct_real_k0.5": ("search_ct", ["controller.feedforward", "arm.payload", "sim.control_period"], {"controller.gain": "0.5"}),
    "ct_real_k5": ("search_ct", ["controller.feedforward", "arm.payload", "sim.control_period"], {"controller.gain": "5"}),
}
# The runs each claim reads (C6 reads the payload sweep, which the search leaves as it is).
CLAIM_READS = {"C1": ["method1"], "C2": ["method2"], "C3": ["method1", "method2", "method3"],
               "C4": ["ct_real_k0.5", "ct_real_k5"], "C5": ["method3", "ct_real_k0.5", "ct_real_k5"]}
CLAIMS_C1_C5 = (claim_c1, claim_c2, claim_c3, claim_c4, claim_c5)


def beta_label(text, first):
    """A method-1 β level as its multiple of Table 4.1's (the first level)."""
    ratio = json.loads(text)[0] / json.loads(first)[0]
    return "Table 4.1" if ratio == 1 else f"×{ratio:.3g}"


class Search:
    """The search sweeps of RESULTS/explain: every combination of the factors' levels, each
    with the run that stands in for every thesis config."""

    def __init__(self, res):
        self.res = res
        self.sweeps = {}
        for name, _, _ in SEARCH_RUNS.values():
            path = os.path.join(res, "explain", name, "sweep.csv")
            if not os.path.isfile(path):
                self.levels = None
                return
            self.sweeps[name] = sweep_rows(os.path.join(res, "explain"), name)
        self.levels = {}
        for _, key in FACTORS:
            seen = []
            for rows in self.sweeps.values():
                for r in rows:
                    if key in r and r[key] not in seen:
                        seen.append(r[key])
            self.levels[key] = seen
        self.runs = sum(len(rows) for rows in self.sweeps.values())

    def available(self):
        return self.levels is not None

    def level_text(self, key, value):
        if key == "controller.beta":
            return beta_label(value, self.levels[key][0])
        return {"true": "on", "false": "off"}.get(value, value)

    def combinations(self):
        keys = [key for _, key in FACTORS]
        for values in itertools.product(*(self.levels[k] for k in keys)):
            yield dict(zip(keys, values))

    def row(self, config, combo):
        sweep, keys, fixed = SEARCH_RUNS[config]
        want = dict(fixed, **{k: combo[k] for k in keys})
        for r in self.sweeps[sweep]:
            if all(r[k] == v for k, v in want.items()):
                return r
        raise SystemExit(f"claims: {sweep} has no run with {want}")

    def run_dir(self, config, combo):
        return os.path.join(self.res, "explain", SEARCH_RUNS[config][0], self.row(config, combo)["run_dir"])


@functools.lru_cache(maxsize=None)
def diverged(run_dir):
    with open(os.path.join(run_dir, "summary.json")) as f:
        summary = json.load(f)
    if summary["status"] == "ok":
        return None
    if summary["status"] == "failed":  # completed, but off its path (docs/outputs.md, Status)
        return f"failed: last-lap RMS position error {summary['failure']['rms_pos_err_m']:.3g} m"
    return f"diverged in lap {summary['iterations_recorded']}"


def search_claims(res, search, combo, base):
    """C1–C5 with the combination's runs in place of the thesis runs (C6 as in `base`). A claim
    that reads a diverged run fails every check: the thesis's runs completed their 50 laps."""
    sub = {name: search.run_dir(name, combo) for name in SEARCH_RUNS}
    run = Runs(res, sub, traced=False)
    out = []
    for f, cid in zip(CLAIMS_C1_C5, ("C1", "C2", "C3", "C4", "C5")):
        broken = [f"{name} {why}" for name in CLAIM_READS[cid] for why in [diverged(sub[name])] if why]
        if broken:
            c = Claim(cid, base[cid].statement, base[cid].figures)
            for t, _, r, _ in base[cid].checks:
                c.check(t, "; ".join(broken), r, False)
            out.append(c)
        else:
            out.append(f(res, run))
    out.append(base["C6"])
    return out


def passes(claims):
    return sum(sum(x[3] for x in c.checks) for c in claims)


# C5 under each torque measure: (name, column or function of a lap row, the "initial" and the
# "after convergence" lap).
def _tau_norm(col):
    return lambda r: r[col]


TORQUE_MEASURES = [
    ("RMS ‖τ‖ over the lap (C5's rule)", tau_rms, "lap 1", "lap 50"),
    ("RMS ‖τ‖ over the lap's first second", _tau_norm("rms_tau_norm_first_second_Nm"), "lap 1", "lap 50"),
    ("peak ‖τ‖ over the lap", _tau_norm("max_tau_norm_Nm"), "lap 1", "lap 50"),
    ("RMS ‖τ‖ over all laps so far", _tau_norm("rms_tau_norm_all_laps_Nm"), "lap 1", "laps 1–50"),
]


def torque_statements(search, combo, measure):
    """Under `measure`: (method 3, CT 0.5, CT 5) initially and at the end; whether method 3 is
    below both at both times (C5) and whether CT's initial torque grows from k = 0.5 to 5 by
    > 1 % (§6.1: "the initial applied torque increased"). None if a run diverged."""
    dirs = [search.run_dir(n, combo) for n in ("method3", "ct_real_k0.5", "ct_real_k5")]
    if any(diverged(d) for d in dirs):
        return None
    values = [(measure(laps(d)[0]), measure(laps(d)[-1])) for d in dirs]
    (m0, m1), (a0, a1), (b0, b1) = values
    return values, m0 < min(a0, b0) and m1 < min(a1, b1), b0 > 1.01 * a0


def combo_cells(search, combo):
    return [search.level_text(key, combo[key]) for _, key in FACTORS]


def render_search(res, base_claims):
    search = Search(res)
    if not search.available():
        return []
    base = {c.cid: c for c in base_claims}
    default_total = passes(base_claims)
    results = []
    for i, combo in enumerate(search.combinations()):
        claims = search_claims(res, search, combo, base)
        results.append((passes(claims), i, combo, claims))
    ranked = sorted(results, key=lambda x: (-x[0], x[1]))
    n_checks = sum(len(c.checks) for c in base_claims)
    first = results[0]
    for name in SEARCH_RUNS:  # the default combination's runs are the thesis runs
        mine, theirs = laps(search.run_dir(name, first[2])), laps(os.path.join(res, name))
        if len(mine) != len(theirs) or any(a[k] != b[k] for a, b in zip(mine, theirs) for k in b):
            raise SystemExit(f"claims: the search's default {name} run differs from results/thesis/{name}")
    if first[0] != default_total:
        raise SystemExit(f"claims: the search's default combination passes {first[0]} checks, the thesis runs {default_total}")

    L = ["", "## Hypothesis search", "",
         f"`configs/thesis/explain/search_*.yaml` ({search.runs} runs) vary every assumption below at once. For each "
         "thesis config a claim reads, the search runs it over the factors that enter it (computed torque: feed-forward, "
         "mass error, Tc; method 3 also the projection; method 2 also C_F's supervision; method 1 the projection and β), and each "
         "combination of all six factors takes, for every config, its run at the combination's levels. C1–C5 are then "
         "evaluated by the rules above; C6 reads the payload sweep, which the search does not vary, so its checks count "
         "the same in every combination. A claim that reads a diverged run fails all its checks.", ""]
    L += ["| factor | levels (first = the thesis configs') |", "|---|---|"]
    for label, key in FACTORS:
        L.append(f"| {label} (`{key}`) | " + ", ".join(search.level_text(key, v) for v in search.levels[key]) + " |")
    L += ["", f"{len(results)} combinations. The default combination passes {default_total} of {n_checks} checks, "
          "as above (its runs are the thesis configs' runs again, without traces: C2's ratio of the learning to the error "
          "term is taken over every control step of the lap instead of every 10th)."]
    L += ["", "Runs that diverged (a claim reading one fails all its checks), by sweep and by level:", "",
          "| sweep | runs | diverged | diverged runs per level |", "|---|---|---|---|"]
    for sweep, rows in search.sweeps.items():
        bad = [r for r in rows if r["status"] != "ok"]
        per = "; ".join(f"{label}: " + ", ".join(f"{search.level_text(key, v)} {sum(1 for r in bad if r[key] == v)}"
                                                 for v in search.levels[key])
                        for label, key in FACTORS if key in rows[0])
        L.append(f"| `{sweep}` | {len(rows)} | {len(bad)} | {per} |")
    hist = {}
    for total, *_ in results:
        hist[total] = hist.get(total, 0) + 1
    L += ["", "Combinations by checks passed: " + ", ".join(f"{t} checks: {hist[t]}" for t in sorted(hist, reverse=True)) + "."]

    top = 15
    L += ["", f"### Ranked combinations (the best {min(top, len(ranked))}; ties in sweep order)", "",
          "| rank | " + " | ".join(label for label, _ in FACTORS) + " | C1 | C2 | C3 | C4 | C5 | C6 | checks |",
          "|" + "---|" * (len(FACTORS) + 8)]
    for rank, (total, i, combo, claims) in enumerate(ranked[:top], 1):
        cells = combo_cells(search, combo) + [f"{sum(x[3] for x in c.checks)}/{len(c.checks)}" for c in claims]
        L.append(f"| {rank} | " + " | ".join(cells) + f" | {total} |")

    total, _, combo, claims = ranked[0]
    ties = sum(1 for r in ranked if r[0] == total)
    desc = ", ".join(f"{label} {search.level_text(key, combo[key])}" for label, key in FACTORS)
    L += ["", "### The best assumption set", "",
          f"{desc}: {total} of {n_checks} checks (default: {default_total})" +
          (f"; {ties} combinations tie at {total}, this is the first in sweep order" if ties > 1 else "") +
          ". What it still fails:", "", "| claim | check | measured | rule |", "|---|---|---|---|"]
    for c in claims:
        L += [f"| {c.cid} | {t} | {m} | {r} |" for t, m, r, p in c.checks if not p]

    L += ["", "### Each check the default fails: does any combination pass it?", "",
          "| claim | check | combinations passing it | the best-ranked of them (its checks) |", "|---|---|---|---|"]
    for ci, c in enumerate(base_claims):
        for k, (t, _, _, p) in enumerate(c.checks):
            if p:
                continue
            passing = [r for r in ranked if r[3][ci].checks[k][3]]
            best = (", ".join(f"{label} {search.level_text(key, passing[0][2][key])}" for label, key in FACTORS) +
                    f" ({passing[0][0]})") if passing else "none"
            L.append(f"| {c.cid} | {t} | {len(passing)} of {len(results)} | {best} |")

    L += ["", "### One factor at a time", "",
          "Each level changed alone from the default combination:", "",
          "| factor | level | C1 | C2 | C3 | C4 | C5 | C6 | checks (default " + str(default_total) + ") |", "|---|---|---|---|---|---|---|---|---|"]
    by_combo = {tuple(r[2].items()): r for r in results}
    default = first[2]
    for label, key in FACTORS:
        for v in search.levels[key][1:]:
            r = by_combo.get(tuple(dict(default, **{key: v}).items()))
            if r is None:
                continue
            L.append(f"| {label} | {search.level_text(key, v)} | " +
                     " | ".join(f"{sum(x[3] for x in c.checks)}/{len(c.checks)}" for c in r[3]) + f" | {r[0]} |")

    L += ["", "### C5 under each torque measure", "",
          "C5 (§6.1: \"the torque applied at all time, including the initial torque and the torque after the system has "
          "converged, for the proposed method is lower than the other two cases\") and §6.1's \"the initial applied torque "
          "increased when the feedback gain was increased from 0.5 to 5\" (C4's last check), under each measure, for the "
          "default combination and counted over all evaluated combinations:", "",
          "| measure | initial: method 3, CT k = 0.5, CT k = 5 (N·m) | end: the same | default: method 3 lowest at both | "
          "default: CT's initial torque grows with k | combinations with method 3 lowest at both | … and with both statements |",
          "|---|---|---|---|---|---|---|"]
    fits = []
    for name, measure, first_lap, last_lap in TORQUE_MEASURES:
        st = torque_statements(search, default, measure)
        both = lowest = 0
        for _, _, combo_i, _ in results:
            r = torque_statements(search, combo_i, measure)
            if r is None:
                continue
            lowest += r[1]
            both += r[1] and r[2]
        if st is None:
            L.append(f"| {name} | diverged | | | | {lowest} | {both} |")
            continue
        (m0, m1), (a0, a1), (b0, b1) = st[0]
        L.append(f"| {name} | {first_lap}: {m0:.4g}, {a0:.4g}, {b0:.4g} | {last_lap}: {m1:.4g}, {a1:.4g}, {b1:.4g} | "
                 f"{'yes' if st[1] else 'no'} | {'yes' if st[2] else 'no'} | {lowest} of {len(results)} | {both} |")
        fits.append((both, lowest, name))
    best_fit = max(fits)
    named = " and ".join(n for b, l, n in fits if (b, l) == best_fit[:2])
    if best_fit[0] > 0:
        L += ["", f"The measure that fits §6.1's wording best (the most combinations with both statements, ties by the "
              f"most with method 3 lowest): {named}, {best_fit[0]} combinations with both."]
    else:
        L += ["", f"No measure makes both statements of §6.1 hold in any combination. The nearest fit (the most "
              f"combinations with method 3 lowest at both times): {named}, {best_fit[1]} combinations."]
    return L


# ---------------------------------------------------------------- the report

HEADER = """# Reproducing the thesis: claim by claim

Generated by `scripts/claims.py` from the stored results in `results/thesis/` (made by
`scripts/reproduce`); do not edit by hand — CI checks that this file matches the results.
Claims are those of SPEC §9. A claim is **reproduced** when every check below passes,
**partly** when some do, **not reproduced** when none do. Each check states its rule; thesis
numbers read off figures are taken as reproduced within a factor of 2 (×/÷ 2), since the
figures are missing and the thesis leaves step size, control period and CMAC sizes unstated
([E12], docs/cmac-sizing.md).
"""

EXPLAIN = """
## Candidate explanations, tested

Where a claim does not reproduce, `configs/thesis/explain/<config>__<hypothesis>.yaml` changes
one thing in `ct_real_k0.5`, `ct_real_k5`, `method2` and `method3` (SPEC §9: a model mass error,
no q̈d feed-forward, a longer control period), and claims C2–C5 are re-evaluated with those runs
in their place, by the same rules. A hypothesis that turns a failing check into a passing one
while keeping the others is a candidate explanation of the thesis's numbers."""


def render(res):
    run = Runs(res)
    claims = [f(res, run) for f in (claim_c1, claim_c2, claim_c3, claim_c4, claim_c5, claim_c6)]
    lines = [HEADER, "## Summary\n", "| claim | verdict | checks passed |", "|---|---|---|"]
    for c in claims:
        lines.append(f"| {c.cid} | {c.verdict()} | {sum(x[3] for x in c.checks)} of {len(c.checks)} |")
    for c in claims:
        lines += ["", f"## {c.cid}: {c.verdict()}", "", f"Thesis ({c.figures}): {c.statement}.", "",
                  "| the thesis says | we measured | rule | passes |", "|---|---|---|---|"]
        lines += [f"| {t} | {m} | {r} | {'yes' if p else 'no'} |" for t, m, r, p in c.checks]
        lines += [""] + [f"- {n}" for n in c.notes] if c.notes else []
    hyps = hypothesis_claims(res)
    if hyps:
        lines.append(EXPLAIN)
        lines += ["", "| hypothesis | " + " | ".join(c.cid for c in claims[1:5]) + " |", "|---|---|---|---|---|"]
        base = {c.cid: c for c in claims}
        for key, text, hc in hyps:
            cells = [f"{c.verdict()} ({sum(x[3] for x in c.checks)} of {len(c.checks)}; was {sum(x[3] for x in base[c.cid].checks)})"
                     for c in hc]
            lines.append(f"| {text} | " + " | ".join(cells) + " |")
        for key, text, hc in hyps:
            lines += ["", f"### Hypothesis `{key}`: {text}", "", "| claim | check | measured with the hypothesis | passes (was) |",
                      "|---|---|---|---|"]
            for c in hc:
                for (t, m, r, p), (_, _, _, was) in zip(c.checks, base[c.cid].checks):
                    lines.append(f"| {c.cid} | {t} | {m} | {'yes' if p else 'no'} ({'yes' if was else 'no'}) |")
    lines += render_search(res, claims)
    text = "\n".join(lines) + "\n"
    notes_path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "docs", "reproduction-discussion.md")
    if os.path.isfile(notes_path):
        text += "\n" + open(notes_path).read()
    return text


def main():
    return generated_report.main(__doc__, render, "claims", "scripts/reproduce")


if __name__ == "__main__":
    sys.exit(main())
