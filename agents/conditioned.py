"""One policy for several ride limits: ``python train.py --ride-limit 1.0 1.1 1.2 1.3``.

The ride-limit recipe (``agents.ride_limit``) trains one unit a limit. With several limits ``train.py`` trains
one *limit-conditioned* policy instead (Abels et al., "Dynamic weights in multi-objective deep reinforcement
learning", ICML 2019, condition the policy on the preference; here the preference is the ride limit): the
policy sees the limit it is asked to hold as one more observation entry, and each limit keeps what the recipe
gives a unit of its own:

- **its base**: the baseline ``choose_base`` picks at that limit; the policy's action is a residual on the base
  of the limit it is asked to hold (``agents.residual``);
- **its multiplier**: a PID Lagrangian a limit (``agents.multiplier``), set from the deterministic policy's ride
  at that limit on the periodic evaluation roads;
- **its cars**: car ``i`` of the batched training env holds limit ``i mod K`` all run (64 cars, 4 limits: 16
  each), so every update sees every limit.

The best model is the evaluation with the most power over the limits (their mean) whose ride is within each
limit, else the least total excess. Between two trained limits the policy is asked the limit itself and acts
on the base of the nearest trained limit below it.

- ``LimitConditioned``: the zoo ``env_wrapper`` of a conditioned unit (so ``rl_zoo3.enjoy`` plays it, at the
  ``limit`` of its ``config.yml``), with the batched-env form ``vec_env_wrapper`` (training) and the
  controller form ``controller`` (``augment`` the observation, ``compose`` the action; evaluation);
- ``PerCarMultiplier``: the limits' multipliers as one value a car, for ``agents.lagrangian.RideConstraint``;
- ``ConditionedHooks``: the recipe as ``agents.training.TrainingHooks``.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import gymnasium as gym
import numpy as np

from .hooks import TrainingHooks
from .residual import Residual

WRAPPER = "agents.conditioned.LimitConditioned"  # its name in a run's config.yml


def conditioned_wrapper(bases, limits, scale: float) -> dict:
    """The ``env_wrapper`` entry (rl-baselines3-zoo's form) of a limit-conditioned unit: one base a limit
    (``agents.ride_limit.base_entry`` of each limit's ``pick_base``)."""
    return {WRAPPER: {"limits": [float(v) for v in limits], "bases": list(bases), "scale": float(scale)}}


def limit_feature(limit: float) -> float:
    """The observation entry a conditioned policy reads: the ride limit less 1 (0 at the passive damper's ride)."""
    return float(limit) - 1.0


def check_limits(limits) -> list[float]:
    """Several ride limits, each checked (``agents.multiplier.check_limit``), sorted, without repeats."""
    from .multiplier import check_limit

    if isinstance(limits, (int, float)) or not hasattr(limits, "__iter__"):
        raise ValueError(f"limits = {limits!r} must be a list of ride limits")
    out = sorted({check_limit(v) for v in limits})
    if len(out) < 2:
        raise ValueError(f"limits = {list(limits)!r}: a conditioned policy needs at least two different ride limits")
    return out


def base_index(limits, limit: float) -> int:
    """Which trained limit's base a policy asked ``limit`` acts on: the nearest at or below it; ``limit`` outside
    the trained range is refused by name."""
    lo, hi = limits[0], limits[-1]
    if not (isinstance(limit, (int, float)) and math.isfinite(limit) and lo - 1e-9 <= limit <= hi + 1e-9):
        raise ValueError(f"limit = {limit!r} is outside the range this policy was trained on, [{lo:g}, {hi:g}]")
    return max(k for k, v in enumerate(limits) if v <= limit + 1e-9)


class LimitInput:
    """The controller form of one conditioned unit asked ``limit``: ``augment(obs)`` appends the limit entry
    (one observation or a batch), ``compose(raw_obs, action)`` adds the action to its base's
    (``agents.residual.Residual``)."""

    extra_inputs = 1  # observation entries the policy reads beyond the env's

    def __init__(self, env, limits, bases, scale: float = 1.0, limit: float | None = None):
        self.limits = check_limits(limits)
        if len(bases) != len(self.limits):
            raise ValueError(f"bases: one a limit ({len(self.limits)} limits, {len(bases)} bases)")
        self.limit = self.limits[0] if limit is None else float(limit)
        self.base = dict(bases[base_index(self.limits, self.limit)])  # {"rule": ..., **its settings}
        settings = {k: v for k, v in self.base.items() if k != "rule"}
        self.residual = Residual(env, self.base["rule"], scale, **settings)
        self.feature = np.float32(limit_feature(self.limit))

    def augment(self, observation) -> np.ndarray:
        obs = np.asarray(observation, dtype=np.float32)
        return np.concatenate([obs, np.full(obs.shape[:-1] + (1,), self.feature, dtype=np.float32)], axis=-1)

    def compose(self, observation, residual) -> np.ndarray:
        return self.residual.compose(observation, residual)


def _augmented_space(space: gym.spaces.Box, limits) -> gym.spaces.Box:
    """``space`` with the limit entry appended, bounded by the sorted ``limits``' entries."""
    lo, hi = limit_feature(limits[0]), limit_feature(limits[-1])
    return gym.spaces.Box(np.append(space.low, np.float32(lo)), np.append(space.high, np.float32(hi)),
                          dtype=space.dtype)


class LimitConditioned(gym.Wrapper):
    """One env played by a conditioned unit asked ``limit`` (default: the first of ``limits``): the observation
    gains the limit entry (``limit_feature``), the action is a residual on the base of that limit. ``bases``:
    one ``{"rule": ..., **settings}`` a limit (``agents.ride_limit.base_wrapper``'s kwargs)."""

    def __init__(self, env, limits, bases, scale: float = 1.0, limit: float | None = None):
        super().__init__(env)
        self.input = LimitInput(env.unwrapped, limits, bases, scale, limit)
        self.observation_space = _augmented_space(env.observation_space, self.input.limits)
        self._obs = None

    def reset(self, **kwargs):
        obs, info = self.env.reset(**kwargs)
        self._obs = obs
        return self.input.augment(obs), info

    def step(self, action):
        if self._obs is None:
            raise RuntimeError("call reset() before step()")
        obs, reward, terminated, truncated, info = self.env.step(self.input.compose(self._obs, action))
        self._obs = obs
        return self.input.augment(obs), reward, terminated, truncated, info

    @staticmethod
    def controller(env, limits, bases, scale: float = 1.0, limit: float | None = None) -> LimitInput:
        return LimitInput(env, limits, bases, scale, limit)

    @staticmethod
    def vec_env_wrapper(venv, env, limits, bases, scale: float = 1.0, limit: float | None = None):
        """The training form on a stable-baselines3 ``VecEnv``: car ``i`` holds limit ``i mod K`` (``limit`` is
        not used: every limit is trained). stable-baselines3 is imported here."""
        from stable_baselines3.common.vec_env import VecEnvWrapper

        lims = check_limits(limits)
        inputs = [LimitInput(env, lims, bases, scale, v) for v in lims]
        groups = [np.arange(k, venv.num_envs, len(lims)) for k in range(len(lims))]
        feature = np.array([inputs[i % len(lims)].feature for i in range(venv.num_envs)], dtype=np.float32)
        space = _augmented_space(venv.observation_space, lims)

        class VecLimitConditioned(VecEnvWrapper):
            def __init__(self):
                super().__init__(venv, observation_space=space)
                self._obs = None

            def _augment(self, obs):
                return np.concatenate([obs, feature[:, None]], axis=1)

            def reset(self):
                self._obs = self.venv.reset()
                return self._augment(self._obs)

            def step_async(self, actions):
                if self._obs is None:
                    raise RuntimeError("call reset() before step()")
                out = np.empty_like(actions, dtype=np.float32)
                for inp, idx in zip(inputs, groups):
                    out[idx] = inp.compose(self._obs[idx], actions[idx])
                self.venv.step_async(out)

            def step_wait(self):
                obs, rewards, dones, infos = self.venv.step_wait()
                self._obs = obs  # SB3's same-step reset: after a done, the next episode's first observation
                for i, info in enumerate(infos):
                    if "terminal_observation" in info:
                        info["terminal_observation"] = np.append(info["terminal_observation"], feature[i])
                return self._augment(obs), rewards, dones, infos

        return VecLimitConditioned()


class PerCarMultiplier:
    """The limits' multipliers (``PIDLagrangian`` each) as ``value``, one a car (car ``i`` holds limit
    ``i mod K``), for ``RideConstraint``; ``observe`` counts every car's steps in each (their histories' steps
    are the run's)."""

    def __init__(self, multipliers, n_envs: int):
        self.multipliers, self.n = list(multipliers), int(n_envs)
        self._k = np.arange(self.n) % len(self.multipliers)

    @property
    def value(self) -> np.ndarray:
        return np.array([m.value for m in self.multipliers])[self._k]

    def observe(self, ride2) -> None:
        for m in self.multipliers:
            m.observe(ride2)


def limit_key(limit: float) -> str:
    """A limit in column names (``power_w@1.10``), as the sweep names its cells."""
    return f"{limit:.2f}"


def score(evaluation: dict, limits) -> float:
    """A conditioned checkpoint's score from its evaluation's columns: the mean power [W] over the limits if the
    ride bound is within each limit, else minus the total excess."""
    keys = [limit_key(v) for v in limits]
    excess = sum(max(0.0, evaluation[f"ride_bound@{k}"] - v) for k, v in zip(keys, limits))
    return float(np.mean([evaluation[f"power_w@{k}"] for k in keys])) if excess == 0.0 else -float(excess)


class ConditionedHooks(TrainingHooks):
    """The conditioned recipe (module docstring) as ``train()``'s hooks: each periodic evaluation plays the
    evaluation roads once a limit (the policy asked that limit, on that limit's base), corrects that limit's
    multiplier from its ride and writes each limit's figures as columns of ``evaluations.csv``
    (``power_w@1.10``, ``ride@1.10``, ``lambda@1.10``). ``env``: one unwrapped env of the run (the layout the
    bases read)."""

    by_road = True

    def __init__(self, algo: str, multipliers, comfort_weight: float, passive_accel, env, limits, bases,
                 scale: float, margin_se: float = 0.0, reference=None, power_weight: float = 1.0,
                 balance: bool = False, gamma: float = 0.99):
        from .ride_limit import RideLimitHooks

        self.limits = check_limits(limits)
        self.algo, self.multipliers = algo, list(multipliers)
        # one limit's hooks each: the ride, its standard error and its bound, the multiplier's correction
        self.per_limit = [RideLimitHooks(algo, m, comfort_weight, passive_accel, margin_se, reference, power_weight)
                          for m in self.multipliers]
        self.inputs = [LimitInput(env, self.limits, bases, scale, v) for v in self.limits]
        self.w_env, self.reference, self.power_weight = float(comfort_weight), reference, float(power_weight)
        self.multiplier = None  # set in wrap_venv (the cars' count)
        self.balance, self.gamma = bool(balance), float(gamma)
        if self.balance and algo == "sac":  # its replay buffer re-weights the constraint's own rewards at sampling
            raise ValueError("balance_limits: true is for PPO; SAC's relabelling replay buffer needs the ride "
                             "constraint's rewards unscaled (set balance_limits: false)")

    def evaluate(self, run) -> dict:
        rows = []
        for hooks, inp in zip(self.per_limit, self.inputs):
            res = run(lambda ctrl, inp=inp: _Asked(ctrl, inp), [inp.compose])
            hooks.on_evaluation(res)  # that limit's ride, its bound, and its multiplier corrected
            rows.append(res)
        out = {k: float(np.mean([r[k] for r in rows])) for k in
               ("mean_reward", "std_reward", "mean_power_w", "rms_body_accel_mps2", "ride_vs_passive",
                "ride_worst_class", "ride_vs_passive_runs")}
        for lim, r in zip(self.limits, rows):
            key = limit_key(lim)
            out[f"power_w@{key}"], out[f"ride@{key}"] = r["mean_power_w"], r["ride_vs_passive_runs"]
            out[f"ride_bound@{key}"], out[f"lambda@{key}"] = r["ride_bound"], r["ride_lambda"]
        return out

    def score(self, evaluation) -> float:
        return score(evaluation, self.limits)

    def wrap_venv(self, venv, run_dir):
        from .lagrangian import RideConstraint

        self.multiplier = PerCarMultiplier(self.multipliers, venv.num_envs)
        venv = RideConstraint(venv, self.multiplier, self.w_env, self.reference, self.power_weight)
        return balanced(venv, len(self.limits), self.gamma) if self.balance else venv

    def algo_kwargs(self, run_dir):
        from .lagrangian import algo_kwargs_for

        return algo_kwargs_for(self.algo, self.multiplier)

    def callbacks(self, run_dir):
        return [_LimitsLog(self.limits, self.multipliers, Path(run_dir) / "lagrange.csv")]


def balanced(venv, n_limits: int, gamma: float):
    """``balance_limits``: each limit's rewards over the running standard deviation of its cars' discounted
    returns (SB3 VecNormalize's reward scaling, one a limit), so that the limit whose rewards vary most (a large
    multiplier weighing a rough ride) does not outweigh the others in the shared, advantage-normalised update."""
    from stable_baselines3.common.running_mean_std import RunningMeanStd
    from stable_baselines3.common.vec_env import VecEnvWrapper

    class LimitsBalanced(VecEnvWrapper):
        def __init__(self):
            super().__init__(venv)
            self.k = np.arange(venv.num_envs) % n_limits
            self.rms = [RunningMeanStd(shape=()) for _ in range(n_limits)]
            self.ret = np.zeros(venv.num_envs)

        def reset(self):
            self.ret[:] = 0.0
            return self.venv.reset()

        def step_wait(self):
            obs, rewards, dones, infos = self.venv.step_wait()
            self.ret = self.ret * gamma + rewards
            for g, rms in enumerate(self.rms):
                rms.update(self.ret[self.k == g])
            std = np.sqrt(np.array([rms.var for rms in self.rms]) + 1e-8)[self.k]
            self.ret[np.asarray(dones, dtype=bool)] = 0.0
            return obs, (np.asarray(rewards) / std).astype(np.float32), dones, infos

    return LimitsBalanced()


class _Asked:
    """A controller (the model behind its normaliser) asked one limit: it reads the observation with the limit
    entry appended."""

    def __init__(self, ctrl, inp: LimitInput):
        self.ctrl, self.inp = ctrl, inp

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        return self.ctrl.predict(self.inp.augment(obs), state=state, episode_start=episode_start,
                                 deterministic=deterministic)


def _LimitsLog(limits, multipliers, path: Path):  # noqa: N802 (SB3 imported here)
    from stable_baselines3.common.callbacks import BaseCallback

    class LimitsLog(BaseCallback):
        """Each limit's multiplier and the ride it was corrected with, to TensorBoard and ``lagrange.csv``
        (``limit, timesteps, lambda, ride_bound``)."""

        def __init__(self):
            super().__init__()
            self._logged = 0

        def _on_step(self) -> bool:
            n = len(multipliers[0].history)
            if n > self._logged:
                self._logged = n
                for lim, m in zip(limits, multipliers):
                    self.logger.record(f"constraint/lambda@{limit_key(lim)}", m.value)
                    self.logger.record(f"constraint/ride_bound@{limit_key(lim)}", m.last_ride)
                with open(path, "w", newline="") as f:
                    w = csv.writer(f)
                    w.writerow(["limit", "timesteps", "lambda", "ride_bound"])
                    for lim, m in zip(limits, multipliers):
                        w.writerows([lim, *row] for row in m.history)
            return True

    return LimitsLog()
