"""What a car tells its agent, built in one place for the single env and every car of the batched env: the
observation with its sensor noise and delay (``Readout``), and the info of a step from the engine's INFO row
(``step_info``, one car; ``batch_step_info``, a batch as Gymnasium's vector envs give infos).

The single env is a batch of one: the same code draws its noise from its generator and keeps its delay line,
so car i of a batch and a single env of the same seed observe the same numbers, to the bit.
"""

from __future__ import annotations

import numpy as np

from . import layout as L


class Readout:
    """Observation noise and delay for ``n_cars`` cars whose first ``n_sensors`` observation entries are sensors.

    Args:
        n_cars: cars of the batch (1 for the single env).
        n_sensors: sensor entries at the start of each observation (noise and delay apply to these only; the
            last action and the speed are exact and current).
        obs_noise: standard deviation of the Gaussian noise added to each sensor entry [scale units].
        obs_delay: the sensor entries are those of this many control steps before; the first ones after a
            reset repeat the reset's reading.
    """

    def __init__(self, n_cars: int, n_sensors: int, obs_noise: float = 0.0, obs_delay: int = 0):
        self.n_sensors, self.obs_noise, self.obs_delay = n_sensors, obs_noise, obs_delay
        self._past = np.zeros((n_cars, obs_delay + 1, n_sensors)) if obs_delay else None  # oldest first

    def observe(self, OBS: np.ndarray, cars, rngs, fresh) -> np.ndarray:
        """The observations (float32, a row per car of ``cars``) from the engine's ``OBS`` rows: each car's
        sensors with its own noise (``rngs[i]``, car i's generator) and delay. ``cars``: indices (a row each), or
        one car's index (its observation alone, as the single env returns it);
        ``fresh``: a bool for every car of ``cars``, or a bool mask over all cars, for the cars whose episode
        starts here (their delay line fills with this reading)."""
        if not (self.obs_noise > 0 or self.obs_delay):
            return OBS[cars].astype(np.float32)
        one = np.ndim(cars) == 0
        idx = np.atleast_1d(np.arange(OBS.shape[0])[cars])
        obs = OBS[idx]  # a copy (fancy index): the engine's rows stay as it wrote them
        n = self.n_sensors
        if self.obs_noise > 0:  # each car's own generator, drawn in car order
            for k, i in enumerate(idx):
                obs[k, :n] += self.obs_noise * rngs[i].standard_normal(n)
            np.clip(obs, -L.OBS_CLIP, L.OBS_CLIP, out=obs)
        if self.obs_delay:
            new = np.full(idx.size, fresh) if isinstance(fresh, bool) else np.asarray(fresh)[idx]
            past = self._past
            old = idx[~new]
            past[old, :-1] = past[old, 1:]
            past[old, -1] = obs[~new, :n]
            past[idx[new]] = obs[new, None, :n]
            obs[:, :n] = past[idx, 0]
        obs = obs.astype(np.float32)
        return obs[0] if one else obs


def termination_text(code: int, time_s: float) -> str:
    """What ended the episode (``layout.TERMINATIONS``), with the time of a solver failure."""
    return L.TERMINATIONS[code] + (f" at t = {time_s:.6f} s" if code == L.T_SOLVER else "")


def step_info(row: np.ndarray, mode: str, road, road_class: str) -> dict:
    """The info dict of one car's step from its INFO row: the reward terms under ``rewards`` (and the constrained
    mode's ``comfort_excess``), every ``layout.INFO_KEYS`` value, the road class where the car is, and at an
    episode's end the termination and the ledger."""
    values = row.tolist()
    rewards = {k: values[c] for k, c in L.TERM_KEYS}
    if mode == "constrained":
        rewards["comfort_excess"] = values[L.I_EXCESS]
    info = {"rewards": rewards, **{k: values[c] for k, c in L.INFO_KEYS}}
    info["road_class"] = road.class_at(values[L.I_XPOS]) if road.kind == "mixed" else road_class
    code = int(values[L.I_CODE])
    if code != L.T_NONE:
        info["termination"] = termination_text(code, values[L.I_TIME])
    if code != L.T_NONE or values[L.I_TRUNC] > 0.0:
        info.update({k: values[c] for k, c in L.LEDGER_KEYS})
    return info


def batch_step_info(INFO: np.ndarray, moving: np.ndarray, mode: str, episodes) -> dict:
    """The infos of a batch's step as Gymnasium's vector envs give them: each key an array over the cars with
    a ``_key`` mask of the cars it holds for (``moving``: the cars that stepped), the same values as
    ``step_info`` gives each car. ``episodes[i]``: car i's episode (its road and class)."""
    n = INFO.shape[0]
    stepped = np.zeros(n, dtype=bool)
    stepped[moving] = True
    out = {}
    for key, col in L.INFO_KEYS:
        out[key], out["_" + key] = INFO[:, col].copy(), stepped.copy()
    rewards = {k: INFO[:, c].copy() for k, c in L.TERM_KEYS}
    if mode == "constrained":
        rewards["comfort_excess"] = INFO[:, L.I_EXCESS].copy()
    for k in list(rewards):
        rewards["_" + k] = stepped.copy()
    out["rewards"], out["_rewards"] = rewards, stepped.copy()
    classes = np.array([ep.road_class for ep in episodes], dtype=object)
    for i in moving:  # a mixed road's class where the car is
        road = episodes[i].road
        if road.kind == "mixed":
            classes[i] = road.class_at(INFO[i, L.I_XPOS])
    out["road_class"], out["_road_class"] = classes, stepped.copy()
    codes = INFO[:, L.I_CODE]
    term = stepped & (codes != L.T_NONE)
    ended = term | (stepped & (INFO[:, L.I_TRUNC] > 0.0))
    if term.any():
        out["termination"] = np.array([termination_text(int(codes[i]), INFO[i, L.I_TIME]) if term[i] else None
                                       for i in range(n)], dtype=object)
        out["_termination"] = term
    if ended.any():
        for key, col in L.LEDGER_KEYS:
            out[key], out["_" + key] = INFO[:, col].copy(), ended.copy()
    return out
