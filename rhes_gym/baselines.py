"""Baseline controllers that follow stable-baselines3's ``predict(obs, state, episode_start, deterministic)``.

Each is built from the env it drives (``env.unwrapped`` of ``gym.make``), from which it reads the action
inputs, the load range and the observation layout; ``predict`` accepts one observation or a batch (a
vector env's), and returns ``(actions, state)`` like an SB3 policy, so one evaluation routine scores SB3
models and baselines alike.

- ``FixedSetting``: a constant load (ohm) and valve / bypass openings.
- ``SkyhookRule``: on/off skyhook. Where the body's absolute velocity and the suspension's rate have the
  same sign, a damper force opposing the rate also opposes the body's motion: damp hard (low load, bypass
  closed). Elsewhere it would push the body: go soft (high load, bypass open).
- ``GroundhookRule``: the same with the wheel's velocity (road holding rather than comfort).
- ``SkyhookADDRule``: mixed skyhook / acceleration-driven damper (Savaresi & Spelta 2007): skyhook's condition
  where the body moves slowly against its acceleration, the ADD condition (damp hard where the body's
  acceleration and the suspension's rate have the same sign) where it moves fast. Not in the paper; the
  textbook rule for comfort at every frequency, and the one that rides softer than the passive damper on
  mixed roads (docs/FRONT.md).
- ``PressureRule``: open the bypass when the motor-line pressure exceeds a threshold (force limiting).
"""

from __future__ import annotations

import math

import numpy as np


def _layout(env):
    env = getattr(env, "unwrapped", env)
    for attr in ("action_inputs", "load_range", "observation_names"):
        if not hasattr(env, attr):
            raise ValueError(f"env {env!r} is not an RHES env (it has no {attr!r})")
    return env


def action_for(env, load: float | None = None, valve: float | None = None, bypass: float | None = None):
    """The action in [-1, 1] of ``env`` that commands this load [ohm] and these openings [0-1] (None: the
    env's held value), range-checked, as float32."""
    env = _layout(env)
    lo, hi = env.load_range
    given = {"load": load, "valve": valve, "bypass": bypass}
    values = {name: getattr(env, name) if v is None else v for name, v in given.items()}
    for name in env.action_inputs:
        v = values[name]
        if name == "load" and not (math.isfinite(v) and lo <= v <= hi):
            raise ValueError(f"load = {v!r} ohm is outside the env's range [{lo:g}, {hi:g}]")
        if name != "load" and not (math.isfinite(v) and 0.0 <= v <= 1.0):
            raise ValueError(f"{name} = {v!r} is outside its valid range [0, 1]")
    return env.action_of(values["load"], values["valve"], values["bypass"]).astype(np.float32)


class _Baseline:
    kind = "heuristic"

    def __init__(self, env):
        self.env = _layout(env)
        self.names = list(self.env.observation_names)

    def _index(self, name):
        if name not in self.names:
            raise ValueError(f"{type(self).__name__} needs the observation {name!r}; the env has {self.names}")
        return self.names.index(name)

    def _actions(self, obs):  # obs: (n, n_obs) -> (n, n_act)
        raise NotImplementedError

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        obs = np.asarray(observation, dtype=np.float32)
        single = obs.ndim == 1
        batch = obs[None, :] if single else obs
        actions = self._actions(batch).astype(np.float32)
        return (actions[0] if single else actions), state


class FixedSetting(_Baseline):
    """A fixed load [ohm] and valve / bypass openings (the engineer's choice without feedback)."""

    kind = "fixed"

    def __init__(self, env, load: float | None = None, valve: float | None = None, bypass: float | None = None):
        super().__init__(env)
        self.load, self.valve, self.bypass = load, valve, bypass
        self._action = action_for(self.env, load, valve, bypass)

    def _actions(self, obs):
        return np.repeat(self._action[None, :], obs.shape[0], axis=0)

    def __repr__(self):
        parts = [f"{k}={v:g}" for k, v in (("load", self.load), ("valve", self.valve), ("bypass", self.bypass))
                 if v is not None]
        return f"FixedSetting({', '.join(parts)})"


class _TwoState(_Baseline):
    """Switch between a hard and a soft setting on a sign condition of two observations.

    The defaults are the best on/off skyhook on the bypass of the authority study (docs/CONTROL.md): load
    200 ohm, bypass 25 % open when hard and fully open when soft. Inputs that are not actions of the env's
    mode are ignored (the env holds them)."""

    velocity = "body_velocity"

    def __init__(self, env, hard_load: float = 200.0, soft_load: float = 500.0, hard_bypass: float = 0.25,
                 soft_bypass: float = 1.0, hard_valve: float | None = None, soft_valve: float | None = None):
        super().__init__(env)
        self._hard = action_for(self.env, hard_load, hard_valve, hard_bypass)
        self._soft = action_for(self.env, soft_load, soft_valve, soft_bypass)
        self._iv = self._index(self.velocity)
        self._ir = self._index("travel_rate")

    def _actions(self, obs):
        hard = self._hard_condition(obs[:, self._iv], obs[:, self._ir])
        return np.where(hard[:, None], self._hard[None, :], self._soft[None, :])


class SkyhookRule(_TwoState):
    """On/off skyhook: hard when body velocity and suspension rate have the same sign."""

    velocity = "body_velocity"

    @staticmethod
    def _hard_condition(v, rate):
        return v * rate > 0.0


class GroundhookRule(_TwoState):
    """On/off groundhook: hard when wheel velocity and suspension rate have opposite signs."""

    velocity = "wheel_velocity"

    @staticmethod
    def _hard_condition(v, rate):
        return v * rate < 0.0


CROSSOVER_RANGE = (0.0, 50.0)  # [Hz] SkyhookADDRule's crossover frequency


class SkyhookADDRule(_TwoState):
    """Mixed skyhook-ADD (S. M. Savaresi, C. Spelta, "Mixed sky-hook and ADD: approaching the filtering limits of
    a semi-active suspension", ASME J. Dyn. Syst. Meas. Control 129(4), 382-392, 2007), on the env's sensors.

    Hard when ``(a^2 <= (2 pi f)^2 v^2 and v * rate > 0) or (a^2 > (2 pi f)^2 v^2 and a * rate > 0)``, with ``a`` the
    body's acceleration [m/s^2], ``v`` its absolute velocity [m/s], ``rate`` the suspension's [m/s] and ``f`` =
    ``crossover_hz``: below the crossover the body's motion is slow and skyhook damps it; above it a harder damper
    lowers the body's acceleration at once exactly when ``a * rate > 0`` (the damper's force on the body is
    ``-c * rate``), the acceleration-driven damper (ADD). ``crossover_hz`` 0 is ADD alone, a large one skyhook
    alone. The hard and soft settings are ``_TwoState``'s; ``agents.ride_limit.base_grid`` sweeps them."""

    def __init__(self, env, crossover_hz: float = 1.5, **settings):
        lo, hi = CROSSOVER_RANGE
        if not (isinstance(crossover_hz, (int, float)) and math.isfinite(crossover_hz) and lo <= crossover_hz <= hi):
            raise ValueError(f"crossover_hz = {crossover_hz!r} Hz is outside its valid range [{lo:g}, {hi:g}]")
        super().__init__(env, **settings)
        from .layout import SENSOR_SCALE

        self.crossover_hz = float(crossover_hz)
        self._ia = self._index("body_accel")  # beside _TwoState's body velocity and suspension rate
        # the observation is each sensor over its scale: back to m/s and m/s^2 for the crossover test
        self._sa, self._sv = SENSOR_SCALE["body_accel"], SENSOR_SCALE["body_velocity"]

    def _actions(self, obs):
        a, v, rate = obs[:, self._ia] * self._sa, obs[:, self._iv] * self._sv, obs[:, self._ir]
        w = 2.0 * math.pi * self.crossover_hz  # [rad/s]
        hard = np.where(a * a <= w * w * v * v, v * rate > 0.0, a * rate > 0.0)
        return np.where(hard[:, None], self._hard[None, :], self._soft[None, :])


class PressureRule(_Baseline):
    """Open the bypass when the motor-line gauge pressure exceeds ``threshold`` [Pa]."""

    def __init__(self, env, threshold: float = 5e5, load: float = 20.0):
        super().__init__(env)
        if "bypass" not in self.env.action_inputs:
            raise ValueError("PressureRule drives the bypass: use an action mode with 'bypass'")
        from .layout import SENSOR_SCALE

        self._threshold = threshold / SENSOR_SCALE["p_m"]
        self._ip = self._index("p_m")
        self._closed = action_for(self.env, load, None, 0.0)
        self._open = action_for(self.env, load, None, 1.0)

    def _actions(self, obs):
        relieve = obs[:, self._ip] > self._threshold
        return np.where(relieve[:, None], self._open[None, :], self._closed[None, :])
