"""The ride constraint's multiplier: the PID Lagrangian method (Stooke, Achiam & Abbeel, ICML 2020).

Plain Python and numpy, no stable-baselines3, so that ``train.py`` and ``evaluate.py`` check a ride limit and
the recipe's gains before torch loads (seconds). The SB3 side of the constraint (the reward the multiplier
weighs, SAC's replay buffer) is ``agents.lagrangian``; the recipe that uses both is ``agents.ride_limit``.
"""

from __future__ import annotations

import math

import numpy as np

LIMIT_RANGE = (0.5, 3.0)  # [-] ride limits, times the passive damper's RMS body acceleration
GAIN_RANGE = (0.0, 1e3)  # [-] each PID gain
INITIAL_RANGE = (0.0, 1e3)  # [-] the multiplier's start


def check_limit(limit) -> float:
    lo, hi = LIMIT_RANGE
    if isinstance(limit, bool) or not isinstance(limit, (int, float)) or not (math.isfinite(limit) and lo <= limit <= hi):
        raise ValueError(f"ride_limit = {limit!r} is outside its valid range [{lo:g}, {hi:g}] (times the passive "
                         "damper's RMS body acceleration)")
    return float(limit)


class PIDLagrangian:
    """The ride constraint's multiplier by the PID Lagrangian method (Stooke et al. 2020, Algorithm 2).

    Each ``correct(ride)`` is one update from a measured ride (RMS over passive) with the violation
    ``e = ride^2 / L^2 - 1`` (the mean cost over its limit, less 1):

        I      <- max(0, I + e)
        lambda <- max(0, K_P e + K_I I + K_D max(0, ride^2 - ride_prev^2) / L^2)

    Plain dual ascent is the ``K_P = K_D = 0`` case, whose multiplier lags the ride and oscillates across the
    limit; the proportional term answers a violation at once and the derivative one a rising ride. ``initial``
    sets the integral so that the first multiplier is ``initial``. ``observe`` (the training steps' ride, which
    ``RideConstraint`` reports) only counts steps: the multiplier follows the evaluated ride alone."""

    def __init__(self, limit: float, kp: float, ki: float, kd: float, initial: float = 1.0):
        self.limit = check_limit(limit)
        for name, v in (("kp", kp), ("ki", ki), ("kd", kd)):
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not GAIN_RANGE[0] <= v <= GAIN_RANGE[1]:
                raise ValueError(f"{name} = {v!r} is outside its valid range [{GAIN_RANGE[0]:g}, {GAIN_RANGE[1]:g}]")
        if isinstance(initial, bool) or not isinstance(initial, (int, float)) or not INITIAL_RANGE[0] <= initial <= INITIAL_RANGE[1]:
            raise ValueError(f"initial = {initial!r} is outside its valid range [{INITIAL_RANGE[0]:g}, {INITIAL_RANGE[1]:g}]")
        if initial > 0 and ki == 0:
            raise ValueError(f"initial = {initial!r} needs ki > 0 (the start is held in the integral term)")
        self.kp, self.ki, self.kd = float(kp), float(ki), float(kd)
        self.integral = float(initial) / self.ki if self.ki > 0 else 0.0
        self.value = float(initial)
        self.last_ride = math.nan
        self._prev_cost: float | None = None
        self.steps = 0
        self.history: list[tuple[int, float, float]] = []  # (training steps seen, lambda, evaluated ride)

    def observe(self, ride2) -> None:
        self.steps += int(np.size(ride2))

    def correct(self, ride: float) -> None:
        if not (isinstance(ride, (int, float)) and math.isfinite(ride) and ride >= 0.0):
            raise ValueError(f"ride = {ride!r} must be finite and >= 0 (times the passive RMS)")
        cost = float(ride) ** 2 / self.limit**2
        e = cost - 1.0
        self.integral = max(0.0, self.integral + e)
        rise = 0.0 if self._prev_cost is None else max(0.0, cost - self._prev_cost)
        self._prev_cost = cost
        self.value = max(0.0, self.kp * e + self.ki * self.integral + self.kd * rise)
        self.last_ride = float(ride)
        self.history.append((self.steps, self.value, self.last_ride))
