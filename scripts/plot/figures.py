#!/usr/bin/env python3
"""All 15 thesis figures (5.1-5.10, 6.1-6.5) as fig5_1.png ... fig6_5.png and .pdf, from a
results tree as `fdcmac run configs/thesis/*.yaml --out RESULTS_DIR` leaves it: the run
directories method1, method2, method3 and the sweeps ch6_compare and ch6_payload. Prints each
path written; a figure whose inputs are missing is reported and the rest are still made
(exit status 1 then).

  scripts/figures RESULTS_DIR [--out FIG_DIR]      (default FIG_DIR: RESULTS_DIR/figures)
"""

import argparse
import concurrent.futures
import functools
import os
import sys

import estimates
import fdcmac
from fdcmac import labels, style
import lap_traces
import per_iteration
import sweep_metric
import weight_terms


def title(number, caption, note=""):
    return f"Figure {number}: {caption}" + (f"\n({note})" if note else "")


def last_lap(run):
    return run.laps([-1])[0][0]


def thesis_figures(results):
    """[(file stem, function making the figure)], in figure order."""

    @functools.lru_cache(maxsize=None)
    def run(name):
        return fdcmac.Run(os.path.join(results, name))

    @functools.lru_cache(maxsize=None)
    def sweep(name):
        return fdcmac.Sweep(os.path.join(results, name))

    def methods():
        return [run(f"method{k}") for k in (1, 2, 3)]

    def compare():  # ch. 6.1: the proposed method against computed torque with the real model
        s = sweep("ch6_compare")
        return [s.select(**{"controller.type": "forward_cmac", "controller.gain": 0.5}),
                s.select(**{"controller.type": "computed_torque", "controller.gain": 0.5}),
                s.select(**{"controller.type": "computed_torque", "controller.gain": 5})]

    def est(number, k, caption):  # caption: "{last}" stands for the last traced lap, "50th"
        r = run(f"method{k}")
        caption = caption.format(last=labels.ordinal(last_lap(r)))
        return estimates.plot(r, (1, -1), title(number, caption, labels.run_label(r)))

    def rms(number, runs, caption, quantity="errors"):
        return per_iteration.plot(runs, per_iteration.QUANTITIES[quantity], title(number, caption))

    def torque(number, joint):
        runs = methods()
        caption = (f"Comparing the amount of torque required for joint {joint} to achieve the "
                   "performance illustrated in 5.8")
        return lap_traces.plot(runs, f"tau_{joint}_Nm", (1, -1), title(number, caption), stack=True)

    def position(number, runs, caption):
        return lap_traces.plot(runs, "pos_err_m", (-1,), title(
            number, caption, r"end-effector position error $\|p - p_d\|$ in the last lap, "
                             f"{last_lap(runs[0])}"))

    def payload(number, caption, ys, where, note):
        return sweep_metric.plot(sweep("ch6_payload"), "arm.payload", ys, where,
                                 title(number, caption, note))

    return [
        ("fig5_1", lambda: est("5.1", 1, "Comparing method 1 CMAC estimates with their actual "
                                         "values for the 1st and {last} iteration")),
        ("fig5_2", lambda: rms("5.2", [run("method1")],
                               "RMS error of the angles and angular velocities for the Method 1")),
        ("fig5_3", lambda: weight_terms.plot(run("method2"), (1, -1), title(
            "5.3", "Comparing method 2 values of the state error term with the learning term in "
                   "the weight update", f"{labels.run_label(run('method2'))}; laps 1 and "
                                        f"{last_lap(run('method2'))}"))),
        ("fig5_4", lambda: est("5.4", 2, "Comparing method 2 CMAC estimates with their actual "
                                         "values for the 1st and {last} iteration")),
        ("fig5_5", lambda: rms("5.5", [run("method2")],
                               "RMS error of the angles and angular velocities for the Method 2")),
        ("fig5_6", lambda: est("5.6", 3, "Comparing CMAC method 3 estimates with their actual "
                                         "values for the 1st and {last} iterations")),
        ("fig5_7", lambda: rms("5.7", [run("method3")],
                               "RMS error of the angles and angular velocities for the Method 3")),
        ("fig5_8", lambda: position("5.8", methods(),
                                    "Comparing the performance of the three methods")),
        ("fig5_9", lambda: torque("5.9", 1)),
        ("fig5_10", lambda: torque("5.10", 2)),
        ("fig6_1", lambda: rms("6.1", compare(), "Comparison between the RMS error of the angles "
                               "and angular velocities of the proposed method with a computed "
                               "torque controller")),
        ("fig6_2", lambda: position("6.2", compare(), "Comparing the position error of the "
                                    "proposed method with a computed torque controller after "
                                    "convergence")),
        ("fig6_3", lambda: rms("6.3", compare(), "Comparing the required RMS torque for the "
                               "proposed and the computed torque scheme", "torque")),
        ("fig6_4", lambda: payload("6.4", "Norm of the error between the terms in the model "
                                   "estimate and real model of the inertia matrix for different "
                                   "mass uncertainties / payloads", ["rms_model_est_err"],
                                   {"controller.type": "forward_cmac"},
                                   r"RMS over the final iteration of $\|g - M^{-1}\|_F$; "
                                   "the proposed method, FD-CMAC method 3")),
        ("fig6_5", lambda: payload("6.5", "position error of the end-effector for different "
                                   "payloads/mass uncertainties",
                                   ["max_pos_err_m", "rms_pos_err_m"],
                                   {}, "max and RMS over the final iteration; computed torque with "
                                       "the nominal model")),
    ]


# stem -> (the configs that made its inputs, one line on what it shows): docs/figures.md
SHEET = {
    "fig5_1": ("method1", "Method 1: the CMAC estimates of M⁻¹ and −M⁻¹V beside their true values, first and last lap"),
    "fig5_2": ("method1", "Method 1: RMS angle and angular velocity errors of both joints, lap by lap"),
    "fig5_3": ("method2", "Method 2: the state-error term against the learning term of the weight update, first and last lap"),
    "fig5_4": ("method2", "Method 2: the CMAC estimates beside their true values, first and last lap"),
    "fig5_5": ("method2", "Method 2: RMS angle and angular velocity errors, lap by lap"),
    "fig5_6": ("method3", "Method 3: the CMAC estimates beside their true values, first and last lap"),
    "fig5_7": ("method3", "Method 3: RMS angle and angular velocity errors, lap by lap"),
    "fig5_8": ("method1 method2 method3", "The three methods' end-effector position error within the last lap"),
    "fig5_9": ("method1 method2 method3", "Joint 1 torque of the three methods in the first and last lap"),
    "fig5_10": ("method1 method2 method3", "Joint 2 torque of the three methods in the first and last lap"),
    "fig6_1": ("ch6_compare", "FD-CMAC method 3 against computed torque (real model, gains 0.5 and 5): RMS errors lap by lap"),
    "fig6_2": ("ch6_compare", "The same three controllers' position error within the last lap"),
    "fig6_3": ("ch6_compare", "The same three controllers' RMS torque of both joints, lap by lap"),
    "fig6_4": ("ch6_payload", "The model estimate's error ‖g − M⁻¹‖ in the last lap against the payload, FD-CMAC method 3"),
    "fig6_5": ("ch6_payload", "Computed torque (nominal model): last-lap max and RMS position error against the payload"),
}


def make_one(results, out, stem):
    """Makes and saves one figure: (the paths written, or None, the error text)."""
    make = dict(thesis_figures(results))[stem]
    try:
        return style.save(make(), os.path.join(out, stem), quiet=True), None
    except fdcmac.DataError as e:
        return None, str(e)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("results", metavar="RESULTS_DIR",
                   help="where `fdcmac run configs/thesis/*.yaml --out RESULTS_DIR` wrote")
    p.add_argument("--out", metavar="FIG_DIR",
                   help="where the figures go (default: RESULTS_DIR/figures)")
    p.add_argument("--only", nargs="+", metavar="FIG", help="make only these, e.g. fig5_1 fig6_4")
    p.add_argument("-j", "--jobs", type=int, default=os.cpu_count() or 1,
                   help="figures made in parallel (default: the number of cores)")
    a = p.parse_args(argv)
    out = a.out or os.path.join(a.results, "figures")
    stems = [stem for stem, _ in thesis_figures(a.results) if not a.only or stem in a.only]
    with concurrent.futures.ProcessPoolExecutor(max(1, a.jobs)) as pool:
        results = (pool.map if a.jobs > 1 else map)(make_one, [a.results] * len(stems),
                                                    [out] * len(stems), stems)
        failures = 0
        for stem, (paths, error) in zip(stems, results):
            if error:
                failures += 1
                print(f"figures: {stem}: {error}", file=sys.stderr)
            else:
                print("\n".join(paths), flush=True)
    if failures:
        sys.exit(f"figures: {failures} of {len(stems)} figures not made")


if __name__ == "__main__":
    main()
