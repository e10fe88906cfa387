"""Intervals of one controller's rates and means, and paired comparisons of two on the same fields
(docs/metrics.md).

Every controller of an evaluation flies the same fields, so differences are paired by episode:
bootstrap intervals of the mean difference over the fields both solve, and the exact McNemar
test of success (the two-sided binomial test on the discordant fields, through scipy's
``binomtest``: the test statsmodels' ``mcnemar(exact=True)`` computes, without its pandas
dependency).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["McNemar", "PairedDifference", "bootstrap_interval", "mcnemar", "paired_difference", "paired_rows",
           "wilson_interval"]


def wilson_interval(successes: int, n: int, z: float = 1.959963984540054) -> tuple[float, float]:
    """95 % Wilson score interval of a binomial rate."""
    if n == 0:
        return (float("nan"), float("nan"))
    p = successes / n
    denom = 1 + z**2 / n
    centre = (p + z**2 / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z**2 / (4 * n**2)) / denom
    return (max(0.0, centre - half), min(1.0, centre + half))


def bootstrap_interval(values: np.ndarray, n_boot: int = 2000, seed: int = 0) -> tuple[float, float]:
    """95 % percentile-bootstrap interval of the mean (seeded, so summaries are reproducible)."""
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    if v.size == 0:
        return (float("nan"), float("nan"))
    rng = np.random.default_rng(seed)
    means = rng.choice(v, size=(n_boot, v.size), replace=True).mean(axis=1)
    return (float(np.percentile(means, 2.5)), float(np.percentile(means, 97.5)))


def paired_rows(rows: list[dict[str, Any]], a: str, b: str) -> list[tuple[dict[str, Any], dict[str, Any]]]:
    """Rows of controllers ``a`` and ``b`` on the same (scenario, seed, episode), in episode order."""
    def keyed(name: str) -> dict[tuple, dict[str, Any]]:
        return {(r["scenario"], r["seed"], r["episode"]): r for r in rows if r["controller"] == name}

    ra, rb = keyed(a), keyed(b)
    return [(ra[k], rb[k]) for k in sorted(ra.keys() & rb.keys(), key=lambda k: (k[0], k[1], k[2]))]


@dataclass(frozen=True)
class PairedDifference:
    """Mean of ``b − a`` over the fields both solve, with its 95 % bootstrap interval, and the ratio
    of the means (b / a)."""

    key: str
    fields: int
    mean_a: float
    mean_b: float
    difference: float
    ci_low: float
    ci_high: float

    @property
    def ratio(self) -> float:
        return self.mean_b / self.mean_a if self.mean_a else float("nan")

    @property
    def significant(self) -> bool:
        """The interval excludes zero."""
        return bool(self.ci_low > 0 or self.ci_high < 0)


def paired_difference(rows: list[dict[str, Any]], a: str, b: str, key: str, n_boot: int = 2000,
                      seed: int = 0) -> PairedDifference:
    """``key`` of ``b`` minus that of ``a`` on the fields where both succeed."""
    pairs = [(x[key], y[key]) for x, y in paired_rows(rows, a, b) if x["success"] and y["success"]]
    va = np.array([p[0] for p in pairs], dtype=float)
    vb = np.array([p[1] for p in pairs], dtype=float)
    if not pairs:
        nan = float("nan")
        return PairedDifference(key, 0, nan, nan, nan, nan, nan)
    lo, hi = bootstrap_interval(vb - va, n_boot=n_boot, seed=seed)
    return PairedDifference(key, len(pairs), float(va.mean()), float(vb.mean()), float((vb - va).mean()), lo, hi)


@dataclass(frozen=True)
class McNemar:
    """Fields only ``a`` passes, only ``b`` passes, and the exact two-sided p-value."""

    key: str
    fields: int
    only_a: int
    only_b: int
    p_value: float


def mcnemar(rows: list[dict[str, Any]], a: str, b: str, key: str = "success") -> McNemar:
    """Exact McNemar test of the boolean column ``key`` (``success`` or ``safe_success``)."""
    from scipy.stats import binomtest

    pairs = paired_rows(rows, a, b)
    only_a = sum(bool(x[key]) and not bool(y[key]) for x, y in pairs)
    only_b = sum(bool(y[key]) and not bool(x[key]) for x, y in pairs)
    n = only_a + only_b
    p = 1.0 if n == 0 else float(binomtest(only_a, n, 0.5).pvalue)
    return McNemar(key, len(pairs), only_a, only_b, p)
