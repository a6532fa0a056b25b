"""An episode-level ride constraint for SB3 training: harvest the most with the ride at or below a limit.

The env's weighted reward summed over an episode is ``sum P/P_road - w sum (a/a_passive)^2 + ...``: a weight
``w`` picks one point of the power/comfort trade-off, but only a point on the *convex hull* of what the
policies reach, and which one depends on the roads. A ride limit ``L`` (RMS body acceleration at most ``L``
times the passive damper's, over an episode) is what a user states. Its Lagrangian relaxation is the same
weighted reward with the weight as a multiplier ``lambda`` adapted during training by dual ascent:

    reward  = (power + lambda * comfort + travel + end_stop) / (1 + lambda)   (comfort = -(a / a_passive)^2)
    log lambda += rate * (mean ride^2 over the last window / L^2 - 1)

so ``lambda`` rises while the policy rides rougher than the limit and falls while it rides softer. The
division by ``1 + lambda`` keeps the reward's scale bounded whatever the multiplier (the same optimum): without
it, PPO at limit 1.0 drove lambda to its bound of 1000 and still rode at 1.23-1.25 times passive over 1 M
steps, its policy gradient lost beside the value loss under the shared gradient-norm clip. The mean
is over steps, so it is the episode-level ride (the RMS over an episode is the root of the mean of the
per-step squares), not each step's (the env's ``reward_mode="constrained"`` limits every 10 ms step and
makes a policy timid).

- ``RideConstraint``: an SB3 ``VecEnvWrapper`` that re-weights the env's reward with the current multiplier
  and updates it; it adds ``ride2`` (the step's ``(a/a_passive)^2``) and ``ride_lambda`` to every info.
- ``ClassMultipliers``: one multiplier per road class (the step's ``road_class`` info), so the limit holds on
  each class rather than on their pool; ``RideConstraint`` and ``RelabelledReplayBuffer`` take it in place of
  a ``Multiplier`` (``studies/front/per_class.py`` measures it).
- ``RelabelledReplayBuffer``: for SAC, a replay buffer that stores each transition's reward without its
  comfort part and its ``ride2``, and re-weights them with the multiplier *at sampling time*, so old
  transitions do not carry stale weights.
- ``MultiplierCallback``: logs ``lambda`` and the window's ride to TensorBoard and to ``lagrange.csv``.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
from stable_baselines3.common.buffers import ReplayBuffer
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.type_aliases import ReplayBufferSamples
from stable_baselines3.common.vec_env import VecEnvWrapper

from rhes_gym.road import COMMON_CLASSES

LAMBDA_RANGE = (1e-3, 1e3)  # the multiplier's bounds [-]


class Multiplier:
    """The Lagrange multiplier of the ride limit, in log space (dual ascent on the window's mean ride^2)."""

    def __init__(self, limit: float, initial: float = 1.0, rate: float = 0.05, window: int | None = 20_000):
        """``window``: training steps per dual step; None: none from the training steps, the multiplier moves only
        by ``correct`` (a ride measured elsewhere, such as the deterministic policy's)."""
        if not 0.1 <= limit <= 10.0:
            raise ValueError(f"ride limit = {limit!r} is outside its valid range [0.1, 10] (times the passive RMS)")
        if not LAMBDA_RANGE[0] <= initial <= LAMBDA_RANGE[1]:
            raise ValueError(f"initial multiplier = {initial!r} is outside its valid range {LAMBDA_RANGE}")
        self.limit, self.rate = float(limit), float(rate)
        self.window = None if window is None else int(window)
        self.value = float(initial)
        self._sum, self._n = 0.0, 0
        self.last_ride = math.nan  # RMS ride over passive of the last full window
        self.history: list[tuple[int, float, float]] = []  # (steps seen, lambda, window ride)
        self.steps = 0

    def observe(self, ride2: np.ndarray) -> None:
        """Add the steps' ride^2 (one per car); update the multiplier at every full window."""
        self._sum += float(np.sum(ride2))
        self._n += int(np.size(ride2))
        self.steps += int(np.size(ride2))
        if self.window is not None and self._n >= self.window:
            self._dual_step(self._sum / self._n)
            self._sum, self._n = 0.0, 0

    def correct(self, ride: float) -> None:
        """One dual step from a ride measured elsewhere (RMS over passive), such as the deterministic policy's on
        the periodic evaluation roads: the multiplier then follows the ride that is scored, not the training
        steps' (their action noise rides rougher)."""
        if not (math.isfinite(ride) and ride >= 0.0):
            raise ValueError(f"ride = {ride!r} must be finite and >= 0 (times the passive RMS)")
        self._dual_step(float(ride) ** 2)

    def _dual_step(self, mean_ride2: float) -> None:
        self.last_ride = math.sqrt(mean_ride2)
        step = self.rate * (mean_ride2 / self.limit**2 - 1.0)
        self.value = float(np.clip(self.value * math.exp(np.clip(step, -1.0, 1.0)), *LAMBDA_RANGE))
        self.history.append((self.steps, self.value, self.last_ride))


class ClassMultipliers:
    """One ``Multiplier`` per road class: the ride limit holds on each class's steps, not on their pool.

    A pooled limit over classes A-D is a limit on a mean in which class A weighs the most: the fixed front's
    setting at 1.3 on classes C and D (200 ohm, bypass closed: 1.25-1.28 times passive on the study's held-out
    roads) rides 1.82 times passive on class A and 1.53 on B, so its pooled ride over A-D is 1.49 and a pooled
    multiplier softens the policy on every class. The study's ride levels are per class; so are these
    multipliers. A step's class is its info's ``road_class`` (on a mixed road the segment's class, its ride
    still over the whole road's passive pair)."""

    def __init__(self, limit: float, classes=COMMON_CLASSES, **kwargs):
        self.classes = tuple(classes)
        if not self.classes or len(set(self.classes)) != len(self.classes):
            raise ValueError(f"classes = {classes!r} must name each road class once")
        self.by_class = {c: Multiplier(limit, **kwargs) for c in self.classes}
        self.limit = self.by_class[self.classes[0]].limit

    def code(self, road_classes) -> np.ndarray:
        """Each step's class index (into ``classes``) from its ``road_class``."""
        try:
            return np.array([self.classes.index(c) for c in road_classes], dtype=np.int64)
        except ValueError:
            raise ValueError(f"a step's road_class is not one of this constraint's classes {self.classes}: "
                             f"{sorted(set(road_classes) - set(self.classes))}") from None

    def values(self, codes) -> np.ndarray:
        """The multiplier of each step's class (``codes`` from ``code``)."""
        table = np.array([self.by_class[c].value for c in self.classes])
        return table[np.asarray(codes, dtype=np.int64)]

    def observe(self, ride2: np.ndarray, codes) -> None:
        codes = np.asarray(codes, dtype=np.int64)
        for k, c in enumerate(self.classes):
            sel = codes == k
            if sel.any():
                self.by_class[c].observe(np.asarray(ride2)[sel])

    @property
    def value(self) -> float:  # the largest: what a log of one figure shows
        return max(m.value for m in self.by_class.values())

    @property
    def last_ride(self) -> float:  # the roughest class's last window
        rides = [m.last_ride for m in self.by_class.values() if not math.isnan(m.last_ride)]
        return max(rides) if rides else math.nan

    @property
    def history(self) -> list[tuple[int, str, float, float]]:
        """(steps of that class seen, class, lambda, window ride), each class's updates in order."""
        return [(s, c, v, r) for c, m in self.by_class.items() for s, v, r in m.history]


def _lambdas(multiplier, infos) -> tuple[np.ndarray, np.ndarray | None]:
    """Each car's multiplier for this step and its class codes (None for a pooled ``Multiplier``)."""
    if isinstance(multiplier, ClassMultipliers):
        codes = multiplier.code([i["road_class"] for i in infos])
        return multiplier.values(codes), codes
    return np.full(len(infos), multiplier.value), None


def ride2_of(infos) -> np.ndarray:
    """Each car's step ride^2, ``(a_rms / a_passive)^2``, from SB3 infos (``rhes_gym.vector.as_sb3``'s keys)."""
    return np.array([(i["body_accel_rms_mps2"] / i["passive_accel_rms_mps2"]) ** 2 for i in infos])


class RideConstraint(VecEnvWrapper):
    """The env's reward with ``multiplier.value`` in place of its comfort weight (module docstring). Needs the
    infos of ``rhes_gym.vector.as_sb3`` (or of the single env): ``body_accel_rms_mps2`` and
    ``passive_accel_rms_mps2`` of the step.

    ``reference_accel`` [m/s^2]: the constrained step ride is ``(a_rms / reference_accel)^2`` instead of the env's
    ``(a_rms / a_passive)^2``, one reference for every road. The env's normaliser differs by road (on a mixed road
    an analytic pair from its segments' mean roughness), so its ride weighs a smooth road's steps above a rough
    one's; over one reference the episodes' mean is the mean square acceleration over the passive damper's, the
    ride of a set of roads as the front study scores it, which the rough roads dominate.

    ``reference_accel`` a ``{road class: m/s^2}`` mapping: each step over its own class's reference (its info's
    ``road_class``; on a mixed road the segment's). Measured (benchmarks/ride_noise.py), it does not make a mixed
    road's episode ride steadier: the skyhook rule's episode ride^2 spreads with a coefficient of variation of
    0.458 against 0.198 over the road's one normaliser (0.031 on class D roads), since a smooth segment's
    steps carry the body's response to the rough segment before it."""

    def __init__(self, venv, multiplier: Multiplier, env_comfort_weight: float,
                 reference_accel: float | dict | None = None, shadow=None):
        super().__init__(venv)
        self.shadow = shadow  # studies.front.shadow.ShadowCars: its weighted reward is subtracted (a control variate)
        self.multiplier, self.w_env = multiplier, float(env_comfort_weight)
        refs = {} if reference_accel is None else (
            {f"reference_accel[{c!r}]": v for c, v in reference_accel.items()} if isinstance(reference_accel, dict)
            else {"reference_accel": reference_accel})
        for name, ref in refs.items():
            if not (isinstance(ref, (int, float)) and math.isfinite(ref) and ref > 0.0):
                raise ValueError(f"{name} = {ref!r} m/s^2 must be finite and above 0")
        self.reference_accel = dict(reference_accel) if isinstance(reference_accel, dict) else reference_accel

    def _reference(self, info) -> float:
        if not isinstance(self.reference_accel, dict):
            return self.reference_accel
        try:
            return self.reference_accel[info["road_class"]]
        except KeyError:
            raise ValueError(f"a step's road_class {info.get('road_class')!r} has no reference_accel (it has "
                             f"{', '.join(map(str, self.reference_accel))})") from None

    def reset(self):
        obs = self.venv.reset()
        if self.shadow is not None:
            self.shadow.start(np.arange(self.num_envs))
        return obs

    def _weighted(self, rewards, infos, lam):
        """The env's reward with ``-w_env env_ride2`` replaced by ``-lambda ride2``, scaled by 1 / (1 + lambda), and
        the step's ride^2 over the constraint's reference."""
        env_ride2 = ride2_of(infos)
        ride2 = env_ride2 if self.reference_accel is None else np.array(
            [(i["body_accel_rms_mps2"] / self._reference(i)) ** 2 for i in infos])
        return (np.asarray(rewards) + self.w_env * env_ride2 - lam * ride2) / (1.0 + lam), ride2

    def step_wait(self):
        obs, rewards, dones, infos = self.venv.step_wait()
        lam, codes = _lambdas(self.multiplier, infos)
        rewards, ride2 = self._weighted(rewards, infos, lam)
        if self.shadow is not None:  # the same weighting of the shadow cars' steps on the same roads, subtracted
            s_rewards, s_infos, counted = self.shadow.step()
            rows = [{k: s_infos[k][i] for k in ("body_accel_rms_mps2", "passive_accel_rms_mps2", "road_class")}
                    if counted[i] else {"body_accel_rms_mps2": 0.0, "passive_accel_rms_mps2": 1.0,
                                        "road_class": infos[i]["road_class"]} for i in range(self.num_envs)]
            s_weighted, _ = self._weighted(s_rewards, rows, lam)
            rewards = rewards - np.where(counted, s_weighted, 0.0)
            if dones.any():
                self.shadow.start(np.flatnonzero(dones))
        rewards = rewards.astype(np.float32)
        for k, (i, r2) in enumerate(zip(infos, ride2)):
            i["ride2"], i["ride_lambda"] = float(r2), float(lam[k])
            if codes is not None:
                i["ride_class"] = int(codes[k])
        if codes is None:
            self.multiplier.observe(ride2)
        else:
            self.multiplier.observe(ride2, codes)
        return obs, rewards, dones, infos


class RelabelledReplayBuffer(ReplayBuffer):
    """A replay buffer that re-weights the comfort part of each stored reward with the multiplier's value when
    it is sampled (``reward = (base - lambda * ride2) / (1 + lambda)``, ``base`` the reward without its comfort
    part)."""

    def __init__(self, *args, multiplier: Multiplier | None = None, **kwargs):
        super().__init__(*args, **kwargs)
        if multiplier is None:
            raise ValueError("RelabelledReplayBuffer needs multiplier= (the RideConstraint's Multiplier)")
        self.multiplier = multiplier
        self.ride2 = np.zeros((self.buffer_size, self.n_envs), dtype=np.float32)
        self.ride_class = np.zeros((self.buffer_size, self.n_envs), dtype=np.int64)  # ClassMultipliers' codes

    def add(self, obs, next_obs, action, reward, done, infos) -> None:
        ride2 = np.array([i["ride2"] for i in infos], dtype=np.float32)
        lam = np.array([i["ride_lambda"] for i in infos], dtype=np.float32)
        self.ride2[self.pos] = ride2
        if isinstance(self.multiplier, ClassMultipliers):
            self.ride_class[self.pos] = [i["ride_class"] for i in infos]
        base = np.asarray(reward) * (1.0 + lam) + lam * ride2  # undo RideConstraint's weighting: the base
        super().add(obs, next_obs, action, base, done, infos)

    def _get_samples(self, batch_inds, env=None) -> ReplayBufferSamples:
        env_indices = np.random.randint(0, high=self.n_envs, size=(len(batch_inds),))
        if self.optimize_memory_usage:
            next_obs = self._normalize_obs(self.observations[(batch_inds + 1) % self.buffer_size, env_indices, :], env)
        else:
            next_obs = self._normalize_obs(self.next_observations[batch_inds, env_indices, :], env)
        if isinstance(self.multiplier, ClassMultipliers):  # each transition's own class's multiplier, today's
            lam = self.multiplier.values(self.ride_class[batch_inds, env_indices])
        else:
            lam = self.multiplier.value
        rewards = ((self.rewards[batch_inds, env_indices] - lam * self.ride2[batch_inds, env_indices])
                   / (1.0 + lam)).reshape(-1, 1)
        data = (
            self._normalize_obs(self.observations[batch_inds, env_indices, :], env),
            self.actions[batch_inds, env_indices, :],
            next_obs,
            (self.dones[batch_inds, env_indices] * (1 - self.timeouts[batch_inds, env_indices])).reshape(-1, 1),
            self._normalize_reward(rewards, env),
        )
        return ReplayBufferSamples(*tuple(map(self.to_torch, data)))


class MultiplierCallback(BaseCallback):
    """Logs the multiplier and the window's ride; writes ``lagrange.csv`` (steps, lambda, ride) at the end."""

    def __init__(self, multiplier: Multiplier, path: Path | None = None):
        super().__init__()
        self.multiplier, self.path, self._logged = multiplier, path, 0

    def _on_step(self) -> bool:
        if len(self.multiplier.history) > self._logged:
            self._logged = len(self.multiplier.history)
            self.logger.record("constraint/lambda", self.multiplier.value)
            self.logger.record("constraint/ride_vs_passive", self.multiplier.last_ride)
        return True

    def _on_training_end(self) -> None:
        if self.path is not None:
            with open(self.path, "w", newline="") as f:
                w = csv.writer(f)
                per_class = isinstance(self.multiplier, ClassMultipliers)
                w.writerow(["timesteps", *(["road_class"] if per_class else []), "lambda", "ride_vs_passive"])
                w.writerows(self.multiplier.history)
