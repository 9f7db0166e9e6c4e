import json
import math
import os

import pytest

from fdcmac import stats
from conftest import ROOT

EXPECTED = os.path.join(ROOT, "tests", "data", "sweep_summary", "expected.json")


def test_t_quantiles_are_the_table_values():
    # textbook two-sided 95 % values (e.g. NIST/SEMATECH e-Handbook, table of t critical values)
    for dof, t in [(1, 12.706), (2, 4.303), (4, 2.776), (19, 2.093), (100, 1.984)]:
        assert stats.t_quantile(0.975, dof) == pytest.approx(t, abs=5e-4)
    e = json.load(open(EXPECTED))["t975"]
    for dof, t in e.items():
        assert stats.t_quantile(0.975, int(dof)) == pytest.approx(t, rel=1e-12)


def test_mean_ci_is_the_summary_interval_of_fdcmac():
    """The interval `fdcmac summarize` writes (tests/data/sweep_summary) for the gain-5 group's
    four ok runs of max_tau_1_Nm: 0.5, 0.5625, 0.5625, 0.625 (sweep.csv)."""
    e = json.load(open(EXPECTED))["5"]["max_tau_1_Nm"]
    import csv
    rows = list(csv.DictReader(open(os.path.join(ROOT, "tests", "data", "sweep_summary", "sweep.csv"))))
    values = [float(r["max_tau_1_Nm"]) for r in rows
              if r["controller.gain"] == "5" and r["status"] == "ok"]
    mean, half = stats.mean_ci(values)
    assert mean == pytest.approx(e["mean"], rel=1e-14)
    assert mean - half == pytest.approx(e["ci95_lo"], rel=1e-12)
    assert mean + half == pytest.approx(e["ci95_hi"], rel=1e-12)


def test_mean_ci_of_equal_values_and_too_few():
    assert stats.mean_ci([0.1, 0.1, 0.1]) == (0.1, 0.0)
    m, h = stats.mean_ci([2.0, float("nan")])
    assert m == 2.0 and math.isnan(h)


def test_paired_t_is_scipys_ttest_rel():
    # scipy.stats.ttest_rel([1..5], [1.5, 2.2, 3.9, 4.1, 5.8]): t = -3.1623, p = 0.034109
    n, diff, half, p = stats.paired_t([1, 2, 3, 4, 5], [1.5, 2.2, 3.9, 4.1, 5.8])
    assert n == 5 and diff == pytest.approx(-0.5, abs=1e-12)
    assert p == pytest.approx(0.03410942316740964, rel=1e-9)
    # half-width: t_{0.975,4} s/√n with s = 0.35355… (the differences -0.5, -0.2, -0.9, -0.1, -0.8)
    assert half == pytest.approx(2.7764451051977987 * 0.3535533905932738 / math.sqrt(5), rel=1e-9)
