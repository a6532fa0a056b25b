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
from numba import njit

from . import validation
from . import validation as V
from .params import QuarterCar
from .road import OMEGA_MAX, OMEGA_MIN, Road, iso_phi0

TRAVEL_SCALE = 0.05  # [m]
REWARD_TERMS = ("power", "comfort", "travel", "end_stop")
REWARD_MODES = ("weighted", "constrained")
WEIGHT_MAX = 1e6  # the largest weight or penalty accepted
# Each term of a step is clipped to +-REWARD_TERM_BOUND (a step then worth ten thousand steps of the passive
# damper's ride; on ISO roads A-H at 5-40 m/s the largest seen is 1.2e3, in the step of a hard impact), so no
# step's reward exceeds sum(weights) * REWARD_TERM_BOUND + end_stop_penalty in size.
REWARD_TERM_BOUND = 1e4
CONCENTRATION_WINDOW = 0.1  # share of the scored time ...
CONCENTRATION_LIMIT = 0.5  # ... that may hold at most this share of a measured road's passive ride
PASSIVE_LOAD = 20.0  # [ohm] held in a passive run (the passive model has no generator: any value)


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

    def as_vector(self) -> np.ndarray:
        """The spec as the compiled kernels read it (SPEC_* slots)."""
        v = np.zeros(N_SPEC)
        v[S_PW], v[S_CW], v[S_TW], v[S_PEN] = self.power_weight, self.comfort_weight, self.travel_weight, self.end_stop_penalty
        v[S_MODE] = REWARD_MODES.index(self.mode)
        v[S_LIMIT], v[S_CPEN] = self.comfort_limit, self.constraint_penalty
        return v

    def combine(self, terms: Mapping[str, float]) -> float:
        """The reward of the terms of one step; in the weighted mode also of terms summed over an episode
        (it is linear in them), which is how episodes are re-scored at other weights."""
        return float(combine_kernel.py_func(np.array([terms[k] for k in REWARD_TERMS]), self.as_vector())[0])

    def comfort_excess(self, terms: Mapping[str, float]) -> float:
        """How far the step's ride is beyond the limit: max(0, (a / a_passive)^2 - comfort_limit^2)."""
        return float(combine_kernel.py_func(np.array([terms[k] for k in REWARD_TERMS]), self.as_vector())[1])


# Slots of the terms and of the spec in the compiled kernels
T_POWER, T_COMFORT, T_TRAVEL, T_END = range(4)  # REWARD_TERMS
S_PW, S_CW, S_TW, S_PEN, S_MODE, S_LIMIT, S_CPEN = range(7)
N_SPEC = 7


@njit(cache=True, error_model="numpy")
def combine_kernel(terms, spec):
    """The reward of the terms (T_* slots) under the spec (S_* slots), and the constrained mode's excess."""
    excess = -terms[T_COMFORT] - spec[S_LIMIT] ** 2
    excess = excess if excess > 0.0 else 0.0
    if spec[S_MODE] < 0.5:  # weighted
        r = spec[S_PW] * terms[T_POWER] + spec[S_CW] * terms[T_COMFORT] + spec[S_TW] * terms[T_TRAVEL] + terms[T_END]
        return r, excess
    return terms[T_POWER] - spec[S_CPEN] * excess + terms[T_END], excess


@njit(cache=True, error_model="numpy")
def terms_kernel(power_w, accel_ms, travel_m, hard_impact, road_power, passive_accel, end_stop_penalty, out):
    """The unweighted terms of one step into ``out`` (T_* slots), each clipped to +-REWARD_TERM_BOUND; a
    step that left the model's validity (non-finite power or acceleration) scores only the end-stop penalty."""
    b = REWARD_TERM_BOUND
    if not (math.isfinite(power_w) and math.isfinite(accel_ms)):
        out[T_POWER] = out[T_COMFORT] = out[T_TRAVEL] = 0.0
        out[T_END] = -end_stop_penalty
        return
    pt = power_w / road_power
    out[T_POWER] = b if pt > b else (-b if pt < -b else pt)
    ct = -accel_ms / (passive_accel * passive_accel)
    out[T_COMFORT] = ct if ct > -b else -b
    tt = -((travel_m / TRAVEL_SCALE) ** 2)
    out[T_TRAVEL] = tt if tt > -b else -b
    out[T_END] = -end_stop_penalty if hard_impact else 0.0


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


def equivalent_phi0(road: Road) -> float:
    """Phi(Omega_0) [m^3] of a standard ISO road (its class's) or of a mixed road (the length-weighted mean of
    its segments', module docstring)."""
    if road.is_standard_iso:
        return iso_phi0(road.road_class)
    if road.kind == "mixed":
        total = sum(b - a for a, b, _ in road.segments)
        return sum((b - a) * iso_phi0(c) for a, b, c in road.segments) / total
    raise ValueError(f"a {road.kind} road has no ISO roughness; its normalisers come from a passive run")


class NoNormaliser(ValueError):
    """A road whose passive run gives no meaningful reward normaliser (flat, or flat but for an event)."""


class Normalisers:
    """The reference values of the reward terms, one pair for the whole road: ``road_power`` [W], the road's
    input power, and ``passive_accel`` [m/s^2], the passive damper's RMS body acceleration; ``source`` says
    where they come from ("iso", "mixed", "passive run", "given")."""

    def __init__(self, road_power: float, passive_accel: float, source: str):
        self.road_power = V.number("road_power_w", road_power, 0.0, 1e7, "W", lo_open=True)
        self.passive_accel = V.number("passive_accel_mps2", passive_accel, 0.0, 1e4, "m/s^2", lo_open=True)
        self.source = source

    @classmethod
    def of_iso(cls, phi0: float, speed: float, car: QuarterCar, source: str = "iso") -> "Normalisers":
        """The analytic pair of a waviness-2 road of roughness ``phi0`` [m^3] at ``speed`` [m/s]."""
        return cls(0.5 * math.pi * car.k_t * phi0 * speed, passive_accel_rms(car, None, speed, phi0), source)

    @classmethod
    def given(cls, value, speed: float, car: QuarterCar) -> "Normalisers":
        """From a reset option: an ISO class letter (its analytic pair at this speed) or a dict with
        ``road_power_w`` and ``passive_accel_mps2``."""
        if isinstance(value, str):
            return cls.of_iso(iso_phi0(value), speed, car, "given")
        if isinstance(value, Mapping) and set(value) == {"road_power_w", "passive_accel_mps2"}:
            return cls(value["road_power_w"], value["passive_accel_mps2"], "given")
        raise ValueError(f"options['normalisers'] = {value!r} must be an ISO class such as 'C' or a dict with keys "
                         "'road_power_w' [W] and 'passive_accel_mps2' [m/s^2]")

    @classmethod
    def for_road(cls, road: Road, speed: float, params, t_start: float, t_end: float, steps: int) -> "Normalisers":
        """The pair of a road driven at ``speed`` [m/s], scored from ``t_start`` to ``t_end`` [s] in ``steps``
        control intervals: analytic for ISO and mixed roads, else from the profile itself (``passive_run``)."""
        if road.is_standard_iso or road.kind == "mixed":
            return cls.of_iso(equivalent_phi0(road), speed, params.car, "iso" if road.is_standard_iso else "mixed")
        return passive_run(road, float(speed), params, float(t_start), float(t_end), int(steps))


@functools.lru_cache(maxsize=32)
def passive_run(road: Road, speed: float, params, t_start: float, t_end: float, steps: int) -> Normalisers:
    """The normalisers of a measured profile, exactly as their definition reads: the mean power the road puts
    into the car with the passive damper and that car's RMS body acceleration, over the scored part of the
    drive (from a rest start on the road, the warm-up driven but not scored; the fast solver). Refused, with
    ``NoNormaliser``, where they would mean nothing: no road input, or a ride carried by one event (the
    roughest CONCENTRATION_WINDOW of the scored time holding more than CONCENTRATION_LIMIT of the squared
    acceleration; a stationary road holds about that window's share)."""
    from . import model as M
    from .kernels import road_inputs
    from .solvers import FastSolver

    p = M.pack(params, "passive")
    sol = FastSolver(p, road, speed)
    sol.reset(M.rest_state(p, road_inputs(0.0, road.knots, road.z, road.dz, road.x_start, speed)[0]))
    if t_start > 0.0:
        sol.advance(t_start, PASSIVE_LOAD, 1.0, 0.0)
    times = np.linspace(t_start, t_end, steps + 1)[1:]
    acc2, work = np.empty(steps), 0.0
    for k, t in enumerate(times):
        sol.q[:] = 0.0
        sol.advance(t, PASSIVE_LOAD, 1.0, 0.0)
        acc2[k] = sol.q[M.Q_ACC2]
        work += sol.q[M.E_ROAD]
    duration = t_end - t_start
    total = float(acc2.sum())
    if not (work > 0.0 and total > 0.0):
        raise NoNormaliser(f"the road puts {work:.3g} J into the passive car and shakes it by {total:.3g} m^2/s^3: "
                           "a flat road has no reward normaliser")
    window = max(1, int(round(CONCENTRATION_WINDOW * steps)))
    share = float(np.max(np.convolve(acc2, np.ones(window), "valid"))) / total
    if share > CONCENTRATION_LIMIT:
        raise NoNormaliser(f"{100 * share:.0f} % of the passive damper's squared acceleration falls in "
                           f"{window * duration / steps:.2g} s ({100 * CONCENTRATION_WINDOW:.0f} % of the scored "
                           "time): the road is flat but for an event, and gives no meaningful reward normaliser")
    return Normalisers(work / duration, math.sqrt(total / duration), "passive run")


def step_terms(*, power_w: float, accel_ms: float, travel_m: float, hard_impact: bool, normalisers: "Normalisers",
               end_stop_penalty: float) -> dict:
    """The unweighted reward terms of one control step (see the module docstring): the step's net power [W],
    its mean squared body acceleration [m^2/s^4], the travel at its end [m], whether it ended in a hard
    impact, the road's normalisers and the penalty of a hard impact (``terms_kernel``, as the env computes
    them; the kernel's own code, run by Python: nothing to compile for one step)."""
    out = np.empty(len(REWARD_TERMS))
    terms_kernel.py_func(power_w, accel_ms, travel_m, hard_impact, normalisers.road_power, normalisers.passive_accel,
                 end_stop_penalty, out)
    return dict(zip(REWARD_TERMS, out.tolist()))
