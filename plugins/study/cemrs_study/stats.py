"""The study's statistics: paired and unpaired rank tests, rank-biserial effects with bootstrap
confidence intervals, Holm's correction and the paper's marks.

Two sides of a comparison pair when their runs worked the same corrupted scenario (same
scenario, type and seed; the factor not compared held fixed): the Wilcoxon signed-rank test
on the differences. Only where no run pairs is the Mann-Whitney U (rank-sum) test used.
Every number is deterministic: the bootstrap draws from a fixed seed, so the same runs give
the same confidence intervals.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

# scipy and numpy are imported in the functions that use them: not when the CLI starts.

ZERO_METHOD = "pratt"  # zero differences are ranked with the others, then their ranks dropped
BOOTSTRAP_SEED = 0  # every comparison's bootstrap starts from this seed: same runs, same CI
BOOTSTRAP_RESAMPLES = 9999
CONFIDENCE = 0.95
MARKS = ((0.001, "***"), (0.01, "**"), (0.05, "*"))  # the paper's marks, on the Holm-adjusted p


def mark(p: float | None) -> str | None:
    """'***' p < 0.001, '**' p < 0.01, '*' p < 0.05, 'n.s.' otherwise; None without a p."""
    if p is None:
        return None
    return next((m for limit, m in MARKS if p < limit), "n.s.")


def holm(ps: Sequence[float | None]) -> list[float | None]:
    """Holm's step-down adjustment of ``ps`` (None: no test, not counted in the family).

    With the m p-values sorted p(1) <= ... <= p(m), the i-th adjusted is
    max over j <= i of min(1, (m - j + 1) p(j)): each is at least the one before it, so a
    hypothesis is rejected only when every smaller one is.
    """
    ran = sorted((p, i) for i, p in enumerate(ps) if p is not None)
    out: list[float | None] = [None] * len(ps)
    running = 0.0
    for rank, (p, i) in enumerate(ran):
        running = max(running, min(1.0, (len(ran) - rank) * p))
        out[i] = running
    return out


def _paired_effect(x: Any, y: Any, axis: int = -1) -> Any:
    """Matched-pairs rank-biserial r = (R+ - R-) / (R+ + R- + R0), the ranks of |x - y| with
    zero differences ranked too (Pratt's ranking: each tie or zero shrinks r towards 0).
    Without zeros it is the usual (R+ - R-) / (n(n+1)/2). Vectorised for the bootstrap."""
    import numpy as np
    from scipy.stats import rankdata

    d = np.asarray(x, dtype=float) - np.asarray(y, dtype=float)
    ranks = rankdata(np.abs(d), axis=axis)
    n = d.shape[axis]
    return (np.sum(ranks * (d > 0), axis=axis) - np.sum(ranks * (d < 0), axis=axis)) / (n * (n + 1) / 2)


def _cliffs_delta(x: Any, y: Any, axis: int = -1) -> Any:
    """Cliff's delta = rank-biserial 2U/(n_a n_b) - 1 = P(a > b) - P(a < b), from the joint ranks."""
    import numpy as np
    from scipy.stats import rankdata

    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    na, nb = x.shape[axis], y.shape[axis]
    ranks = rankdata(np.concatenate([x, y], axis=axis), axis=axis)
    u = np.sum(np.take(ranks, range(na), axis=axis), axis=axis) - na * (na + 1) / 2
    return 2 * u / (na * nb) - 1


def bootstrap_ci(data: tuple[Sequence[float], Sequence[float]], paired: bool) -> tuple[list[float] | None, str]:
    """95% CI of the effect: BCa over ``BOOTSTRAP_RESAMPLES`` resamples (of the pairs, or of
    each side), seeded; the percentile interval where BCa is undefined (every resample the same
    effect). None, and why, with fewer than two values a side."""
    import numpy as np
    from scipy.stats import bootstrap

    if min(len(data[0]), len(data[1])) < 2:
        return None, "fewer than two values a side"
    statistic = _paired_effect if paired else _cliffs_delta
    for method in ("BCa", "percentile"):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # a degenerate BCa warns and gives NaN: the percentile interval then
            res = bootstrap(data, statistic, paired=paired, vectorized=True, n_resamples=BOOTSTRAP_RESAMPLES,
                            confidence_level=CONFIDENCE, method=method, rng=np.random.default_rng(BOOTSTRAP_SEED))
        low, high = float(res.confidence_interval.low), float(res.confidence_interval.high)
        if math.isfinite(low) and math.isfinite(high):
            return [low, high], method
    return None, "the bootstrap gave no interval"


@dataclass(frozen=True)
class Outcome:
    """One test's result (None where it was not run, ``note`` saying why)."""

    test: str  # "wilcoxon" or "mannwhitneyu"
    method: str  # how the p was found: "exact", "permutation", "normal approximation"
    statistic: float | None
    p: float | None
    effect: float | None
    effect_ci: list[float] | None
    ci_method: str
    note: str = ""

    def as_dict(self) -> dict[str, Any]:
        return {"test": self.test, "p_method": self.method, "statistic": self.statistic, "p": self.p,
                "effect": self.effect, "effect_name": "rank-biserial r" if self.test == "wilcoxon" else "Cliff's delta",
                "effect_ci": self.effect_ci, "effect_ci_method": self.ci_method, "note": self.note}


EXACT_PAIRS = 300  # up to this many pairs the signed-rank p is exact; beyond, scipy's normal approximation


def signed_rank_p(d: Sequence[float]) -> tuple[float, float]:
    """R+ and the two-sided p of the Wilcoxon signed-rank test of differences ``d``, exact.

    Pratt's ranking: |d| is ranked with the zeros (ties get their average rank), then only the
    nonzero ranks are summed. Under the null each nonzero difference is as likely to have either
    sign, so R+ is a sum of a random subset of those ranks: its distribution, conditional on the
    ties and zeros seen, is built by convolution over twice the ranks (average ranks are halves).
    p = min(1, 2 min(P(R+ <= r), P(R+ >= r))), what scipy's exhaustive permutation test gives
    (scipy enumerates the 2^n sign flips only up to 13 pairs; this is as exact for any n).
    """
    import numpy as np
    from scipy.stats import rankdata

    d_arr = np.asarray(d, dtype=float)
    ranks = rankdata(np.abs(d_arr))
    doubled = np.rint(2 * ranks[d_arr != 0]).astype(int)
    r_plus = float(ranks[d_arr > 0].sum())
    dist = np.zeros(int(doubled.sum()) + 1)
    dist[0] = 1.0
    for r in doubled:  # each rank in R+ or not, with probability 1/2
        shifted = np.zeros_like(dist)
        shifted[r:] = dist[:-r]
        dist = 0.5 * (dist + shifted)
    t = int(round(2 * r_plus))
    p = min(1.0, 2 * min(float(dist[:t + 1].sum()), float(dist[t:].sum())))
    return r_plus, p


def signed_rank(a: Sequence[float], b: Sequence[float]) -> Outcome:
    """Wilcoxon signed-rank test of the pairs (a[i], b[i]), two-sided, zero differences by Pratt's
    method (``zero_method='pratt'``); the statistic is scipy's, min(R+, R-). The p is exact
    (``signed_rank_p``) up to ``EXACT_PAIRS`` pairs, else ``scipy.stats.wilcoxon``'s normal
    approximation corrected for ties and zeros."""
    d = [x - y for x, y in zip(a, b, strict=True)]
    if all(v == 0 for v in d):
        return Outcome("wilcoxon", "", None, None, None, None, "", f"every pair is equal ({len(d)} pairs)")
    n = len(d)
    if n <= EXACT_PAIRS:
        r_plus, p = signed_rank_p(d)
        statistic = min(r_plus, n * (n + 1) / 2 - _zero_ranks(d) - r_plus)
        magnitudes = [abs(v) for v in d]
        clean = 0 not in magnitudes and len(set(magnitudes)) == n
        method = "exact" if clean else "exact, conditional on the ties and zeros"
    else:
        from scipy.stats import wilcoxon

        result = wilcoxon(a, b, zero_method=ZERO_METHOD, alternative="two-sided", method="asymptotic")
        statistic, p, method = float(result.statistic), float(result.pvalue), "normal approximation"
    ci, ci_method = bootstrap_ci((a, b), paired=True)
    return Outcome("wilcoxon", method, statistic, p, float(_paired_effect(a, b)), ci, ci_method)


def _zero_ranks(d: Sequence[float]) -> float:
    """The ranks Pratt's method gives the zero differences (they are the smallest |d|)."""
    zeros = sum(1 for v in d if v == 0)
    return zeros * (zeros + 1) / 2


def rank_sum(a: Sequence[float], b: Sequence[float]) -> Outcome:
    """Mann-Whitney U of a against b, two-sided; U is a's. scipy's ``method='auto'``: exact when
    a side has at most 8 values and nothing is tied, else the normal approximation with the tie
    correction and continuity correction."""
    from scipy.stats import mannwhitneyu

    if len(set(a) | set(b)) == 1:
        return Outcome("mannwhitneyu", "", None, None, None, None, "", f"every value is {a[0]:g} on both sides")
    exact = min(len(a), len(b)) <= 8 and len(set(a) | set(b)) == len(a) + len(b)
    result = mannwhitneyu(a, b, alternative="two-sided", method="auto")
    ci, ci_method = bootstrap_ci((a, b), paired=False)
    return Outcome("mannwhitneyu", "exact" if exact else "normal approximation", float(result.statistic),
                   float(result.pvalue), float(_cliffs_delta(a, b)), ci, ci_method)
