"""Named reward terms and the normalisers that make them comparable across roads and speeds.

- ``power``: regenerated power (net of valve actuation) over the road's input power, ``P / P_road``.
  ``P_road = (pi/2) k_t Phi_eq v`` is the mean power the road puts into any quarter car (docs/MODEL.md); the
  regeneration cannot exceed it on average, so the term lies in [0, 1) on average.
- ``comfort``: minus the step's mean squared body acceleration over the passive damper's on the same road,
  ``-(a_rms / a_passive)^2``. ``a_passive`` is the linear quarter car of eq. 3 with c = 1400 N s/m, from its
  transfer function and the road's spectrum (no simulation needed, so it is defined for every road).
- ``travel``: minus the squared suspension travel over ``travel_scale`` (5 cm).
- ``end_stop``: minus ``end_stop_penalty`` on a hard end-stop impact (the episode then terminates).

``Phi_eq`` is the class's ``Phi(Omega_0)`` for ISO roads, the length-weighted mean of its segments' values
on a mixed road, and, for a measured profile, the value with the same input power (``Road.input_power``).

Why one pair per mixed road rather than the current segment's: the body carries a rough segment's motion
for about a second into the next one, and dividing it by a smoother class's ``a_passive^2`` (up to 64 times
smaller from D to A) made the transitions dominate the episode's comfort term (a passive damper scored
-4.6 per step instead of -1). Both ``P_road`` and ``a_passive^2`` are linear in ``Phi(Omega_0)``, so the
mean value makes the episode's terms the ratios of its mean power and mean squared acceleration to the
passive damper's on the same road.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from . import validation
from .params import QuarterCar
from .road import OMEGA_MAX, OMEGA_MIN, Road, iso_phi0

TRAVEL_SCALE = 0.05  # [m]
REWARD_TERMS = ("power", "comfort", "travel", "end_stop")
REWARD_MODES = ("weighted", "constrained")
WEIGHT_MAX = 1e6  # the largest weight or penalty accepted


@dataclass(frozen=True)
class RewardSpec:
    """How the named terms make the reward (the env's ``power_weight`` ... ``constraint_penalty`` kwargs).

    - ``mode="weighted"``: ``power_weight * power + comfort_weight * comfort + travel_weight * travel +
      end_stop``.
    - ``mode="constrained"``: ``power - constraint_penalty * max(0, -comfort - comfort_limit^2) + end_stop``:
      harvest as much as possible while the step's ride stays within ``comfort_limit`` times the passive
      damper's RMS acceleration.

    ``end_stop_penalty`` is the size of the ``end_stop`` term on a hard impact (``step_terms``).
    """

    power_weight: float = 1.0
    comfort_weight: float = 0.02
    travel_weight: float = 0.0
    end_stop_penalty: float = 10.0
    mode: str = "weighted"
    comfort_limit: float = 1.0
    constraint_penalty: float = 1.0

    def __post_init__(self):
        for name in ("power_weight", "comfort_weight", "travel_weight", "end_stop_penalty", "constraint_penalty"):
            object.__setattr__(self, name, validation.number(name, getattr(self, name), 0.0, WEIGHT_MAX))
        object.__setattr__(self, "comfort_limit", validation.number("comfort_limit", self.comfort_limit, 0.01, 100.0))
        validation.choice("reward_mode", self.mode, REWARD_MODES)

    def replace(self, **changes) -> "RewardSpec":
        """A copy with some fields changed (validated like the original)."""
        return dataclasses.replace(self, **changes)

    def comfort_excess(self, terms: Mapping[str, float]) -> float:
        """How far the step's ride is beyond the limit: max(0, (a / a_passive)^2 - comfort_limit^2)."""
        return max(0.0, -terms["comfort"] - self.comfort_limit**2)

    def combine(self, terms: Mapping[str, float]) -> float:
        """The reward of the terms of one step; in the weighted mode also of terms summed over an episode
        (it is linear in them), which is how episodes are re-scored at other weights."""
        if self.mode == "weighted":
            return (self.power_weight * terms["power"] + self.comfort_weight * terms["comfort"]
                    + self.travel_weight * terms["travel"] + terms["end_stop"])
        return terms["power"] - self.constraint_penalty * self.comfort_excess(terms) + terms["end_stop"]


@functools.lru_cache(maxsize=256)
def _passive_accel_sq_per_phi0(speed: float, m_s: float, m_us: float, k_s: float, k_t: float, c: float) -> float:
    """Mean squared body acceleration [m^2/s^4] of the passive quarter car per unit Phi(Omega_0) [m^3],
    for a waviness-2 road band-limited to [0.02 pi, 6 pi] rad/m at ``speed``."""
    # Displacement PSD in time (one-sided, per rad/s): Phi(w / v) / v = Phi0 v / w^2 for waviness 2.
    w = np.geomspace(speed * OMEGA_MIN, speed * OMEGA_MAX, 20001)
    s = 1j * w
    # eq. (3): body and wheel; transfer from road height to body acceleration
    den = (m_s * s**2 + c * s + k_s) * (m_us * s**2 + c * s + k_s + k_t) - (c * s + k_s) ** 2
    h_x = (c * s + k_s) * k_t / den
    h_a = s**2 * h_x
    integrand = np.abs(h_a) ** 2 * speed / w**2
    return float(np.trapezoid(integrand, w))


def passive_accel_rms(car: QuarterCar, road_class: str | None, speed: float, phi0: float | None = None) -> float:
    """RMS body acceleration [m/s^2] of the passive damper on an ISO class (or an equivalent ``phi0``)."""
    phi0 = iso_phi0(road_class) if phi0 is None else phi0
    unit = _passive_accel_sq_per_phi0(float(speed), car.m_s, car.m_us, car.k_s, car.k_t, car.c)
    return math.sqrt(unit * phi0)


def equivalent_phi0(road: Road, speed: float, k_t: float) -> float:
    """Phi(Omega_0) [m^3] of a road: its ISO class's, the length-weighted mean of a mixed road's segments
    (module docstring), or, for any other profile, the value with the same input power."""
    if road.is_standard_iso:
        return iso_phi0(road.road_class)
    if road.kind == "mixed":
        total = sum(b - a for a, b, _ in road.segments)
        return sum((b - a) * iso_phi0(c) for a, b, c in road.segments) / total
    return 2.0 * road.input_power(speed, k_t) / (math.pi * k_t * speed)


class Normalisers:
    """Per-road reference values of the reward terms, one pair for the whole road: ``road_power`` [W], the
    road's input power, and ``passive_accel`` [m/s^2], the passive damper's RMS body acceleration."""

    def __init__(self, road: Road, speed: float, car: QuarterCar):
        self.road, self.speed, self.car = road, float(speed), car
        self.phi0 = equivalent_phi0(road, self.speed, car.k_t)
        self.road_power = max(0.5 * math.pi * car.k_t * self.phi0 * self.speed, 1e-9)
        self.passive_accel = max(passive_accel_rms(car, None, self.speed, self.phi0), 1e-9)


def step_terms(*, power_w: float, accel_ms: float, travel_m: float, hard_impact: bool, normalisers: "Normalisers",
               end_stop_penalty: float) -> dict:
    """The unweighted reward terms of one control step (see the module docstring): the step's net power [W],
    its mean squared body acceleration [m^2/s^4], the travel at its end [m], whether it ended in a hard
    impact, the road's normalisers and the penalty of a hard impact."""
    a_ref = normalisers.passive_accel
    return {
        "power": power_w / normalisers.road_power,
        "comfort": -accel_ms / (a_ref * a_ref),
        "travel": -((travel_m / TRAVEL_SCALE) ** 2),
        "end_stop": -end_stop_penalty if hard_impact else 0.0,
    }
