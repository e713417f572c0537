"""The tests every comparison of methods uses (docs/model.md 8.11): Welch's t-test and the
Mann-Whitney U test (two-tailed), the difference of the means with its 95% confidence interval
(Welch's degrees of freedom), and Holm's correction over the comparisons of one table. Student's
t on a handful of bounded runs with ties overstates; so neither test assumes equal variances
and one assumes no normality."""

import numpy as np
from scipy import stats

SIGNIFICANCE = 0.05


def compare(a, b, names=("NEAT-M", "NEAT")):
    """Runs a of the first method against b of the second: the higher mean, the difference of
    the means (a - b) with its 95% CI, Welch's t and p, Mann-Whitney's U and p. The p values
    are None when there is nothing to test ("n too small", "no spread to test")."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    higher = names[0] if a.mean() > b.mean() else names[1] if b.mean() > a.mean() else "equal"
    out = {"higher": higher, "diff": float(a.mean() - b.mean()), "ci": None, "t": None,
           "p_welch": None, "u": None, "p_mw": None, "why": None}
    if min(len(a), len(b)) < 2:
        out["why"] = "n too small"
        return out
    va, vb = a.var(ddof=1) / len(a), b.var(ddof=1) / len(b)
    if va + vb == 0:
        out["why"] = "no spread to test"
        return out
    t, p = stats.ttest_ind(a, b, equal_var=False)
    df = (va + vb) ** 2 / (va ** 2 / (len(a) - 1) + vb ** 2 / (len(b) - 1))
    half = stats.t.ppf(0.975, df) * np.sqrt(va + vb)
    u, p_mw = stats.mannwhitneyu(a, b, alternative="two-sided")
    out.update(t=float(t), p_welch=float(p), u=float(u), p_mw=float(p_mw),
               ci=(out["diff"] - float(half), out["diff"] + float(half)))
    return out


def holm(pvalues):
    """Holm's step-down adjustment of a family of p values (None stays None): the k-th smallest
    of m is multiplied by m - k + 1, made monotone, capped at 1."""
    known = sorted((p, i) for i, p in enumerate(pvalues) if p is not None)
    adjusted = [None] * len(pvalues)
    running = 0.0
    for k, (p, i) in enumerate(known):
        running = max(running, min(1.0, (len(known) - k) * p))
        adjusted[i] = running
    return adjusted


def verdict(c, p_adjusted):
    """Which method is better after the correction: the higher one if both adjusted tests say
    so at 0.05, else neither."""
    if c["why"]:
        return c["why"]
    return c["higher"] if p_adjusted < SIGNIFICANCE else "neither (not significant)"
