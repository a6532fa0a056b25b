"""Statistics shared by the studies: confidence intervals, paired differences, power/comfort fronts.

Every comparison between controllers in this project is paired: both drive the same roads, and what is
reported is the mean of the per-road differences with its standard error or 95 % interval.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


def t_quantile(df: int, level: float = 0.95) -> float:
    from scipy import stats

    return float(stats.t.ppf(0.5 + level / 2.0, df))


def ci95(values) -> float:
    """95 % confidence half-width of the mean (Student t), 0 for fewer than two values."""
    v = np.asarray(values, dtype=float)
    if v.size < 2:
        return 0.0
    return t_quantile(v.size - 1) * float(v.std(ddof=1)) / math.sqrt(v.size)


@dataclass(frozen=True)
class Paired:
    """The mean of paired differences a - b, its standard error, its 95 % half-width and mean / SE."""

    mean: float
    se: float
    ci95: float
    n: int

    @property
    def z(self) -> float | None:
        return self.mean / self.se if self.se > 0 and math.isfinite(self.se) else None


def paired(a, b) -> Paired:
    """Paired difference of two equally long sequences (the same roads, in the same order)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if a.shape != b.shape or a.ndim != 1:
        raise ValueError(f"paired samples must be two 1-D sequences of one length, got {a.shape} and {b.shape}")
    d = a - b
    if d.size < 2:
        return Paired(float(d.mean()) if d.size else math.nan, math.nan, math.nan, int(d.size))
    se = float(d.std(ddof=1) / math.sqrt(d.size))
    return Paired(float(d.mean()), se, t_quantile(d.size - 1) * se, int(d.size))


def pareto_front(points: dict) -> list[str]:
    """Names of the non-dominated points (more power, less acceleration), by increasing power; a point is
    a dict with ``power_w`` and ``accel_mps2``."""
    names = sorted(points, key=lambda n: (points[n]["power_w"], -points[n]["accel_mps2"]))
    front = []
    for n in names:
        p = points[n]
        dominated = any(q["power_w"] >= p["power_w"] and q["accel_mps2"] <= p["accel_mps2"]
                        and (q["power_w"] > p["power_w"] or q["accel_mps2"] < p["accel_mps2"])
                        for q in points.values())
        if not dominated:
            front.append(n)
    return front


def front_accel_at(points: dict, front: list[str], power: float) -> float:
    """The front's acceleration at a power (linear between front points; NaN beyond its range)."""
    pw = np.array([points[n]["power_w"] for n in front])
    ac = np.array([points[n]["accel_mps2"] for n in front])
    if power > pw.max():
        return math.nan
    if power <= pw.min():
        return float(ac[0])
    return float(np.interp(power, pw, ac))
