"""The statistics of the figures and reports, in one place: Student t confidence intervals of a
mean and the paired t test, from SciPy's t distribution (python3-scipy). fdcmac's own
`summarize` writes the same intervals (Boost.Math) into its sweep summaries; the tests compare
the two."""

import math

import numpy as np

SEED_KEYS = ("replicate", "seed")  # swept keys that make replicates, not settings


def _t():
    from scipy import stats  # on first use: importing it costs a third of a second
    return stats.t


def t_quantile(p, dof):
    """The p quantile of Student's t with dof degrees of freedom."""
    return float(_t().ppf(p, dof))


def _finite(values):
    return np.asarray([x for x in values if math.isfinite(x)], dtype=float)


def mean_sd(v):
    """Mean and sample std shifted by the first value (as fdcmac's sample_statistics): equal
    values give exactly their value and a std of exactly 0."""
    v = np.asarray(v, dtype=float)
    d = v - v[0]
    return float(v[0] + d.mean()), (float(d.std(ddof=1)) if len(v) >= 2 else math.nan)


def mean_ci(values, level=0.95):
    """(mean, half-width of the Student t confidence interval of the mean) of the finite values;
    half-width nan for fewer than two."""
    v = _finite(values)
    if len(v) == 0:
        return math.nan, math.nan
    mean, sd = mean_sd(v)
    if len(v) < 2:
        return mean, math.nan
    return mean, t_quantile(0.5 + level / 2, len(v) - 1) * sd / math.sqrt(len(v))


def pointwise_ci(arrays, level=0.95):
    """(mean, half-width) per position of equal-length arrays (one per replicate): the band of a
    replicated curve; half-width None for one array."""
    a = np.asarray(arrays, dtype=float)
    mean = a.mean(axis=0)
    if len(a) < 2:
        return mean, None
    return mean, t_quantile(0.5 + level / 2, len(a) - 1) * a.std(axis=0, ddof=1) / math.sqrt(len(a))


def paired_t(a, b):
    """Paired t test of a − b over replicates (pairs with a non-finite member left out):
    (n, mean difference, its 95 % CI half-width, two-sided p)."""
    d = np.asarray([x - y for x, y in zip(a, b) if math.isfinite(x) and math.isfinite(y)], dtype=float)
    n = len(d)
    if n < 2:
        return n, (float(d.mean()) if n else math.nan), math.nan, math.nan
    mean, sd = mean_sd(d)
    half = t_quantile(0.975, n - 1) * sd / math.sqrt(n)
    if sd == 0:
        return n, mean, half, (1.0 if mean == 0 else 0.0)
    t = mean / (sd / math.sqrt(n))
    return n, mean, half, float(2.0 * _t().sf(abs(t), n - 1))
