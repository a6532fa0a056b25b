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


# ------------------------------------------------------------------- units of several training seeds
BOOTSTRAP = 2000  # draws of the two-level bootstrap


def seed_weights(n_seeds: int, rng, draws: int = BOOTSTRAP) -> np.ndarray:
    """The first level of the two-level bootstrap: (draws, n_seeds) weights, each row one draw of the training
    seeds with replacement (``weights @ per_seed_values`` is that draw's seed mean, road by road)."""
    picks = rng.integers(0, n_seeds, (draws, n_seeds))
    return np.stack([np.bincount(d, minlength=n_seeds) for d in picks]) / n_seeds


def two_level_difference(a, b, rng, draws: int = BOOTSTRAP) -> tuple[float, float, float]:
    """The mean paired difference of two units on the same roads and its 95 % interval: ``a`` and ``b`` are
    (seeds x roads) arrays (a baseline: one row), the difference of their seed means road by road, bootstrapped
    over each unit's training seeds and then over the roads. Returns (mean, low, high)."""
    a, b = np.atleast_2d(np.asarray(a, float)), np.atleast_2d(np.asarray(b, float))
    if a.shape[1] != b.shape[1]:
        raise ValueError(f"paired units must share their roads: {a.shape[1]} against {b.shape[1]}")
    diff = a.mean(0) - b.mean(0)
    n = diff.size
    d = seed_weights(a.shape[0], rng, draws) @ a - seed_weights(b.shape[0], rng, draws) @ b  # (draws, roads)
    stats = np.take_along_axis(d, rng.integers(0, n, (draws, n)), axis=1).mean(1)
    lo, hi = np.percentile(stats, [2.5, 97.5])
    return float(diff.mean()), float(lo), float(hi)


def two_level_ratio(a, reference, rng, draws: int = BOOTSTRAP) -> tuple[float, float, float]:
    """A unit's mean over a reference's mean on the same roads (a ride: mean RMS acceleration over the passive
    damper's) and its 95 % interval, bootstrapped over the unit's seeds and then the roads (both means on the
    same resampled roads). ``a``: (seeds x roads); ``reference``: (roads,). Returns (ratio, low, high)."""
    a, ref = np.atleast_2d(np.asarray(a, float)), np.asarray(reference, float)
    n = ref.size
    w = seed_weights(a.shape[0], rng, draws) @ a  # (draws, roads)
    idx = rng.integers(0, n, (draws, n))
    stats = np.take_along_axis(w, idx, axis=1).mean(1) / ref[idx].mean(1)
    lo, hi = np.percentile(stats, [2.5, 97.5])
    return float(a.mean(0).mean() / ref.mean()), float(lo), float(hi)


# ------------------------------------------------------------ a family's front at a unit's own ride
def front_indices(points: list[tuple[float, float]]) -> list[int]:
    """The indices of the points (ride, power) on their Pareto front (each harvests more than every softer
    one), by increasing ride."""
    order = sorted(range(len(points)), key=lambda i: (points[i][0], -points[i][1]))
    front, best = [], -math.inf
    for i in order:
        if points[i][1] > best:
            front.append(i)
            best = points[i][1]
    return front


def read_front(rides, powers, ride: float, max_gap: float = math.inf) -> tuple[float, int, int, float]:
    """A front's power at ``ride``: the Pareto front of the points (``front_indices``), read linearly between its
    two members around ``ride`` where they ride at most ``max_gap`` apart, else (and beyond the roughest member)
    the softer one's power; softer than every member, the softest's. Returns (power, a, b, weight of a) with a
    and b indices into the points (a == b: a member's own power)."""
    pts = list(zip((float(r) for r in rides), (float(p) for p in powers)))
    front = front_indices(pts)
    k = max(int(np.searchsorted([pts[i][0] for i in front], ride, side="right")) - 1, 0)
    a, b = front[k], front[min(k + 1, len(front) - 1)]
    (r_a, p_a), (r_b, p_b) = pts[a], pts[b]
    if a == b or r_b - r_a > max_gap or ride <= r_a:
        return p_a, a, a, 1.0
    w = (r_b - ride) / (r_b - r_a)
    return w * p_a + (1.0 - w) * p_b, a, b, w


def front_difference(power, accel, passive, members: list[tuple], rng, draws: int = BOOTSTRAP,
                     max_gap: float = math.inf) -> dict | None:
    """A unit's paired power difference to a baseline family's front at the unit's own ride, with its 95 %
    interval (the two-level bootstrap of ``two_level_difference``: the unit's seeds, then the roads).

    ``power``, ``accel``: the unit's (seeds x roads) mean power [W] and RMS body acceleration [m/s^2];
    ``passive``: the passive damper's RMS body acceleration on the same roads; ``members``: the family's
    controllers as (name, accel (roads,), power (roads,)). The family's front is the Pareto front of its
    members' figures on these roads (ride: mean RMS acceleration over the passive damper's), read at the unit's
    ride by ``read_front``: linearly between the two front members around it, the figures of a member tuned
    between them, where their rides are at most ``max_gap`` apart; where they are further apart (a straight
    line there would stand for members nobody measured) and beyond the roughest member, the softer member's
    power (``"staircase": True``). Each draw reads the front again on its roads (its own members around the
    unit's ride in that draw). None when the unit rides softer than every member."""
    power, accel = np.atleast_2d(np.asarray(power, float)), np.atleast_2d(np.asarray(accel, float))
    passive = np.asarray(passive, float)
    ref = passive.mean()
    m_acc = np.array([np.asarray(a, float) for _, a, _ in members])  # (members, roads)
    m_pw = np.array([np.asarray(p, float) for _, _, p in members])
    shapes = {power.shape[1], accel.shape[1], passive.size, m_acc.shape[-1], m_pw.shape[-1]}
    if not members or len(shapes) != 1 or m_acc.ndim != 2 or m_pw.ndim != 2:
        raise ValueError(f"the unit, the passive damper and the family's members ({len(members)}) must share their "
                         f"roads: road counts {sorted(shapes)}")
    ride = float(accel.mean(0).mean() / ref)
    rides = m_acc.mean(1) / ref
    if ride < rides.min():  # the front's softest member is the softest of all
        return None
    p_front, ia, ib, weight = read_front(rides, m_pw.mean(1), ride, max_gap)
    n = passive.size
    idx = rng.integers(0, n, (draws, n))
    w = seed_weights(power.shape[0], rng, draws)
    r_ref = passive[idx].mean(1)
    d_ride = np.take_along_axis(w @ accel, idx, axis=1).mean(1) / r_ref
    d_pw = np.take_along_axis(w @ power, idx, axis=1).mean(1)
    d_rides = m_acc[:, idx].mean(2) / r_ref  # (members, draws)
    d_pows = m_pw[:, idx].mean(2)
    f_pw = np.array([read_front(d_rides[:, j], d_pows[:, j], d_ride[j], max_gap)[0] for j in range(draws)])
    lo, hi = np.percentile(d_pw - f_pw, [2.5, 97.5])
    return {"between": [members[ia][0], members[ib][0]], "weight": float(weight), "staircase": ia == ib,
            "front_power_w": float(p_front), "mean": float(power.mean(0).mean() - p_front), "lo": float(lo),
            "hi": float(hi)}


# ------------------------------------------------------------------------------ a front's hypervolume
def hypervolume(points, ride_ref: float, power_ref: float = 0.0) -> float:
    """The hypervolume [W] of (ride, power) points in the power/comfort plane (less ride and more power are
    better) against the reference point (``ride_ref``, ``power_ref``): the area of the set of (ride, power) that
    some point rides softer than and harvests more than, within ride <= ``ride_ref`` and power >= ``power_ref``.
    Points beyond the reference add nothing; a larger hypervolume is a front that dominates more. For a front
    read at limits ``L_1 < ... < L_n = ride_ref`` it sums each point's power over the ride up to the next one."""
    pts = sorted((float(r), float(p)) for r, p in points if r <= ride_ref and p > power_ref)
    area, best = 0.0, power_ref
    for k, (r, p) in enumerate(pts):
        best = max(best, p)
        nxt = pts[k + 1][0] if k + 1 < len(pts) else ride_ref
        area += (best - power_ref) * (nxt - r)
    return float(area)
