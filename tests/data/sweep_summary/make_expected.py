# Writes expected.json: the statistics of sweep.csv's groups, by numpy and scipy (not by fdcmac),
# for tests/unit/experiment/sweep_summary_test.cpp. Run with a python3 that has numpy and scipy:
#   /usr/bin/python3 tests/data/sweep_summary/make_expected.py
import csv, json, os
import numpy as np
from scipy import stats

here = os.path.dirname(os.path.abspath(__file__))
rows = list(csv.DictReader(open(os.path.join(here, "sweep.csv"))))
metrics = ["rms_q_err_1_rad", "max_tau_1_Nm", "rms_cmac_f_err"]
groups = {}
for r in rows:
    groups.setdefault(r["controller.gain"], []).append(r)
out = {}
for gain, runs in groups.items():
    g = {"runs": len(runs), "ok": sum(r["status"] == "ok" for r in runs),
         "diverged": sum(r["status"] == "diverged" for r in runs)}
    for m in metrics:
        x = np.array([float(r[m]) for r in runs if r["status"] == "ok" and r[m] != ""])
        if len(x) == 0:
            continue
        s = {"mean": float(x.mean()), "min": float(x.min()), "max": float(x.max())}
        if len(x) >= 2:
            sd = float(x.std(ddof=1))
            h = float(stats.t.ppf(0.975, len(x) - 1)) * sd / np.sqrt(len(x))
            s.update(std=sd, ci95_lo=s["mean"] - h, ci95_hi=s["mean"] + h)
        g[m] = s
    out[gain] = g
out["t975"] = {str(d): float(stats.t.ppf(0.975, d)) for d in (1, 2, 4, 19, 100)}
json.dump(out, open(os.path.join(here, "expected.json"), "w"), indent=1, sort_keys=True)
