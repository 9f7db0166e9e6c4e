#!/usr/bin/env python3
"""Claim-by-claim reproduction report of the thesis (SPEC §9), computed from a results tree.

    scripts/python scripts/claims.py RESULTS_DIR --write docs/REPRODUCTION.md
    scripts/python scripts/claims.py RESULTS_DIR --check docs/REPRODUCTION.md   # exit 1 if stale

RESULTS_DIR is laid out as `fdcmac run configs/thesis/*.yaml --out RESULTS_DIR` and
`fdcmac run configs/thesis/explain/*.yaml --out RESULTS_DIR/explain` leave it (scripts/reproduce
does both). Every number in the report is read from those files; every verdict comes from the
explicit rule printed beside it, so the report cannot drift from the stored results.
"""
import math
import os
import sys

import generated_report

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "plot"))
import fdplot  # noqa: E402  (the one CSV reader; scripts/python provides matplotlib)


# ---------------------------------------------------------------- reading results

read_csv = fdplot.read_dicts


def laps(run_dir):
    """iterations.csv as a list of dicts of floats (empty cells -> nan)."""
    rows = read_csv(os.path.join(run_dir, "iterations.csv"))
    return [{k: float(v) if v != "" else math.nan for k, v in r.items()} for r in rows]


def trace(run_dir, lap):
    rows = read_csv(os.path.join(run_dir, "trace.csv"))
    return [{k: float(v) for k, v in r.items()} for r in rows if int(float(r["iteration"])) == lap]


def sweep_rows(results, name):
    return read_csv(os.path.join(results, name, "sweep.csv"))


class Runs:
    """Run directories by thesis config name, with optional substitutes (a hypothesis's runs)."""

    def __init__(self, results, substitute=None):
        self.results, self.substitute = results, substitute or {}

    def __call__(self, name):
        return self.substitute.get(name, os.path.join(self.results, name))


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
    run = run("method2")
    it = laps(run)
    first, last = it[0], it[-1]
    c.check("C_M converges to the model estimate", f"RMS ‖Ĉ_M − M⁻¹‖ (M⁻¹ = g without payload): lap 1 {first['rms_cmac_m_err']:.3g}, "
            f"lap 50 {last['rms_cmac_m_err']:.3g}", "lap 50 < lap 1 / 10", last["rms_cmac_m_err"] < first["rms_cmac_m_err"] / 10)
    c.check("C_F converges to the model estimate", f"RMS ‖Ĉ_F − (−M⁻¹V)‖: lap 1 {first['rms_cmac_f_err']:.3g}, lap 50 "
            f"{last['rms_cmac_f_err']:.3g} rad/s²", "lap 50 < lap 1", last["rms_cmac_f_err"] < first["rms_cmac_f_err"])

    def mean(rows, col):
        return sum(r[col] for r in rows) / len(rows)
    t1, t50 = trace(run, 1), trace(run, len(it))
    r1 = mean(t1, "learning_norm_cm") / mean(t1, "eta_norm_cm")
    r50 = mean(t50, "learning_norm_cm") / mean(t50, "eta_norm_cm")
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
    text = "\n".join(lines) + "\n"
    notes_path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "docs", "reproduction-discussion.md")
    if os.path.isfile(notes_path):
        text += "\n" + open(notes_path).read()
    return text


def main():
    return generated_report.main(__doc__, render, "claims", "scripts/reproduce")


if __name__ == "__main__":
    sys.exit(main())
