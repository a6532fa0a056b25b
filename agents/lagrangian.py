"""The ride constraint inside SB3 training: the reward the multiplier weighs, and SAC's replay buffer.

The env's weighted reward summed over an episode is ``sum P/P_road - w sum (a/a_passive)^2 + ...``: a weight
``w`` picks one point of the power/comfort trade-off, but only a point on the *convex hull* of what the
policies reach, and which one depends on the roads. A ride limit ``L`` (RMS body acceleration at most ``L``
times the passive damper's, over an episode) is what a user states. Its Lagrangian relaxation is the same
weighted reward with the weight as a multiplier ``lambda`` adapted during training:

    reward = (power + lambda * comfort + travel + end_stop) / (1 + lambda)   (comfort = -(a / a_passive)^2)

The division by ``1 + lambda`` keeps the reward's scale bounded whatever the multiplier (the same optimum): the
front study's PPO at limit 1.0 without it drove lambda to 1000 and still rode at 1.23-1.25 times passive, its
policy gradient lost beside the value loss under the shared gradient-norm clip (docs/FRONT.md). The limit is on
the episode's ride (the RMS over an episode is the root of the mean of the per-step squares), not each step's:
the env's ``reward_mode="constrained"`` limits every 10 ms step and makes a policy timid.

- ``agents.multiplier.PIDLagrangian``: the multiplier, set from a measured ride by the PID Lagrangian method
  (Stooke, Achiam & Abbeel, ICML 2020); plain dual ascent is its integral-only case. It is kept apart, without
  SB3, so that a ride limit is checked before torch loads.
- ``RideConstraint``: an SB3 ``VecEnvWrapper`` that re-weights the env's reward with the current multiplier,
  every road's terms over one reference pair of normalisers; it adds ``ride2`` (the step's cost, the ride^2
  the multiplier weighs) and ``ride_lambda`` to every info.
- ``RelabelledReplayBuffer``: for SAC, a replay buffer that stores each transition's reward without its
  comfort part and its ``ride2``, and re-weights them with the multiplier *at sampling time*, so old
  transitions do not carry stale weights.

``agents.ride_limit`` is the recipe that uses them (``train.py --ride-limit``).
"""

from __future__ import annotations

import numpy as np
from stable_baselines3.common.buffers import ReplayBuffer
from stable_baselines3.common.type_aliases import ReplayBufferSamples
from stable_baselines3.common.vec_env import VecEnvWrapper


def ride2_of(infos) -> np.ndarray:
    """Each car's step ride^2, ``(a_rms / a_passive)^2``, from SB3 infos (``rhes_gym.vector.as_sb3``'s keys)."""
    return np.array([(i["body_accel_rms_mps2"] / i["passive_accel_rms_mps2"]) ** 2 for i in infos])


class RideConstraint(VecEnvWrapper):
    """The env's reward with ``multiplier.value`` in place of its comfort weight (module docstring). Needs the
    infos of ``rhes_gym.vector.as_sb3`` (or of the single env): ``power_w``, ``road_power_w``,
    ``body_accel_rms_mps2`` and ``passive_accel_rms_mps2`` of the step. ``multiplier``: anything with ``value``
    and ``observe(ride2)`` (``PIDLagrangian``).

    ``reference`` (``rhes_gym``'s ``Normalisers``, with ``power_weight``, the env's) aligns the reward with
    what a ride limit is scored on, the pooled power (mean watts over roads) and the pooled ride (the ratio of
    mean RMS accelerations over roads, ``agents.ride_limit.ride_and_error``). The env normalises each road by
    its own pair, and on mixed roads those vary with the segments' draw (over 16 evaluation roads the passive
    RMS 4.4 times, the input power 19 times), so a smooth road's watt would weigh up to 19 times a rough
    one's. With it, the power term is every road's ``P / P_ref`` and the step's cost
    ``(a / a_passive)^2 a_passive / a_ref``: a road's episode cost is ``ride^2 a_passive / a_ref``, whose
    gradient in its RMS acceleration, ``2 ride / a_ref``, is nearly the same on every road at a ride near 1, as
    the pooled ride's is (``(a / a_ref)^2`` would weigh the rough roads by their RMS, ``(a / a_passive)^2`` the
    smooth ones by its inverse). On one ISO class every road's pair is the reference
    (``RHESEnv.mean_normalisers``): the reward is then the env's bit for bit."""

    def __init__(self, venv, multiplier, env_comfort_weight: float, reference=None, power_weight: float = 1.0):
        super().__init__(venv)
        self.multiplier, self.w_env = multiplier, float(env_comfort_weight)
        self.reference, self.w_power = reference, float(power_weight)

    def reset(self):
        return self.venv.reset()

    def step_wait(self):
        obs, rewards, dones, infos = self.venv.step_wait()
        lam = np.asarray(self.multiplier.value, dtype=float)  # one value, or one a car (agents.conditioned)
        ride2 = ride2_of(infos)  # over each road's own passive RMS: minus the env's comfort term, removed below
        rewards = np.asarray(rewards)
        cost = ride2
        if self.reference is not None:
            p_road = np.array([i["road_power_w"] for i in infos])
            share = np.array([i["power_w"] for i in infos]) / p_road  # the env's power term (unclipped)
            # the power term over the reference: + w_p P/P_road (P_road/P_ref - 1); 0 where P_road is P_ref
            rewards = rewards + self.w_power * share * (p_road / self.reference.road_power - 1.0)
            # the cost linear in each road's RMS near ride 1 (docstring); a factor 1 where a_passive is a_ref
            cost = ride2 * np.array([i["passive_accel_rms_mps2"] / self.reference.passive_accel for i in infos])
        # the env's reward with -w_env ride2 replaced by -lambda cost, scaled by 1 / (1 + lambda)
        rewards = ((rewards + self.w_env * ride2 - lam * cost) / (1.0 + lam)).astype(np.float32)
        for i, c, lam_i in zip(infos, cost, np.broadcast_to(lam, cost.shape)):
            i["ride2"], i["ride_lambda"] = float(c), float(lam_i)
        self.multiplier.observe(cost)
        return obs, rewards, dones, infos


class RelabelledReplayBuffer(ReplayBuffer):
    """A replay buffer that re-weights the comfort part of each stored reward with the multiplier's value when
    it is sampled (``reward = (base - lambda * ride2) / (1 + lambda)``, ``base`` the reward without its comfort
    part)."""

    def __init__(self, *args, multiplier=None, **kwargs):
        super().__init__(*args, **kwargs)
        if multiplier is None:
            raise ValueError("RelabelledReplayBuffer needs multiplier= (the RideConstraint's Multiplier)")
        self.multiplier = multiplier
        self.ride2 = np.zeros((self.buffer_size, self.n_envs), dtype=np.float32)

    def add(self, obs, next_obs, action, reward, done, infos) -> None:
        ride2 = np.array([i["ride2"] for i in infos], dtype=np.float32)
        lam = np.array([i["ride_lambda"] for i in infos], dtype=np.float32)
        self.ride2[self.pos] = ride2
        base = np.asarray(reward) * (1.0 + lam) + lam * ride2  # undo RideConstraint's weighting: the base
        super().add(obs, next_obs, action, base, done, infos)

    def _get_samples(self, batch_inds, env=None) -> ReplayBufferSamples:
        env_indices = np.random.randint(0, high=self.n_envs, size=(len(batch_inds),))
        if self.optimize_memory_usage:
            next_obs = self._normalize_obs(self.observations[(batch_inds + 1) % self.buffer_size, env_indices, :], env)
        else:
            next_obs = self._normalize_obs(self.next_observations[batch_inds, env_indices, :], env)
        lam = self.multiplier.value
        if np.ndim(lam):  # one a car (agents.conditioned)
            lam = np.asarray(lam, dtype=np.float32)[env_indices]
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


def algo_kwargs_for(algo: str, multiplier) -> dict:
    """The algorithm arguments a ride constraint needs: for SAC, the relabelling replay buffer on ``multiplier``
    (its ``value`` one number or one a car); PPO, on-policy, needs none."""
    if algo != "sac":
        return {}
    return {"replay_buffer_class": RelabelledReplayBuffer, "replay_buffer_kwargs": {"multiplier": multiplier}}
