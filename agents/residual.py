"""A residual policy: the learned action is a correction added to a base controller's action (an on/off rule or
a fixed setting).

A policy trained from scratch starts at a random point of the power/comfort plane and, at ride limits near
the passive damper's, settles far below the skyhook rule (docs/FRONT.md: SAC 0.75 W against the rule's
3.46 W on class C at ride 1.0). With the action a correction to the rule's,

    env action = clip(rule(observation) + scale * a, -1, 1)     (a in [-1, 1]^n, the policy's action)

a policy whose deterministic action is 0 *is* the rule (SB3's SAC and PPO start near 0), so learning starts at
the rule's point and can only move from it where the reward pays. With a fixed setting as the base
(``rule="FixedSetting"``, its ``load`` and ``bypass``), learning starts on the fixed front. The rule sees the observation the policy
sees (with the env's noise and delay, as a real controller would), so the composition is a controller, not
a change of the plant. ``scale`` = 1 reaches from the rule's "hard" bypass (25 % open, action 0.26 at the
study's opening exponent 3) down to closed and from its "soft" one (fully open) down to 12.5 %.

The same composition serves three places:

- ``ResidualRule``: a Gymnasium wrapper of one env, named in a model's ``config.yml`` as rl-baselines3-zoo's
  ``env_wrapper``, so ``python -m rl_zoo3.enjoy`` plays a shipped residual policy unchanged;
- ``ResidualRule.vec_env_wrapper``: the same on a stable-baselines3 ``VecEnv`` of the batched engine (train.py);
- ``Residual``: a controller (SB3's ``predict``) around a policy, for the harness's batched evaluation.
"""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np

from rhes_gym import baselines

RULES = ("SkyhookRule", "GroundhookRule", "SkyhookADDRule", "FixedSetting")  # the base: a rule or a fixed setting
SCALE_RANGE = (0.0, 2.0)  # [-] the residual's reach, in units of the action range's half-width


class Residual:
    """``rule(obs) + scale * a`` clipped to [-1, 1], on one observation or a batch; with ``policy`` (anything with
    SB3's ``predict``), itself a controller whose action is the composition."""

    def __init__(self, env, rule: str = "SkyhookRule", scale: float = 1.0, policy=None, **rule_kwargs):
        if rule not in RULES:
            raise ValueError(f"rule = {rule!r} is not valid; choose one of {RULES}")
        if not (isinstance(scale, (int, float)) and math.isfinite(scale) and SCALE_RANGE[0] < scale <= SCALE_RANGE[1]):
            raise ValueError(f"scale = {scale!r} is outside its valid range ({SCALE_RANGE[0]:g}, {SCALE_RANGE[1]:g}]")
        self.rule = getattr(baselines, rule)(env, **rule_kwargs)
        self.scale = float(scale)
        self.policy = policy

    def compose(self, observation, residual) -> np.ndarray:
        """The env's action for this observation and this residual action (float32, in [-1, 1])."""
        base, _ = self.rule.predict(observation)
        a = np.asarray(residual, dtype=np.float32)
        if a.shape != base.shape:
            raise ValueError(f"residual action of shape {a.shape} does not match the rule's {base.shape}")
        if not np.all(np.isfinite(a)):
            raise ValueError(f"residual action = {a.tolist()} is not finite; valid range [-1, 1]")
        return np.clip(base + self.scale * np.clip(a, -1.0, 1.0), -1.0, 1.0).astype(np.float32)

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        if self.policy is None:
            raise RuntimeError("Residual.predict needs a policy: Residual(env, ..., policy=model)")
        a, state = self.policy.predict(observation, state=state, episode_start=episode_start,
                                       deterministic=deterministic)
        return self.compose(observation, a), state


class ResidualRule(gym.Wrapper):
    """One env whose action is a correction to ``rule``'s (module docstring); the spaces are the env's.

    ``env_wrapper: [{agents.residual.ResidualRule: {rule: SkyhookRule, scale: 1.0}}]`` in a zoo config."""

    def __init__(self, env, rule: str = "SkyhookRule", scale: float = 1.0, **rule_kwargs):
        super().__init__(env)
        self.residual = Residual(env.unwrapped, rule, scale, **rule_kwargs)
        self._obs = None

    def reset(self, **kwargs):
        obs, info = self.env.reset(**kwargs)
        self._obs = obs
        return obs, info

    def step(self, action):
        if self._obs is None:
            raise RuntimeError("call reset() before step()")
        obs, reward, terminated, truncated, info = self.env.step(self.residual.compose(self._obs, action))
        self._obs = obs
        return obs, reward, terminated, truncated, info

    @staticmethod
    def controller(env, rule: str = "SkyhookRule", scale: float = 1.0, **rule_kwargs) -> Residual:
        """The composition alone (``Residual.compose``), for a controller that acts through this wrapper."""
        return Residual(env, rule, scale, **rule_kwargs)

    @staticmethod
    def vec_env_wrapper(venv, env, rule: str = "SkyhookRule", scale: float = 1.0, **rule_kwargs):
        """The same on a stable-baselines3 ``VecEnv`` (``env``: one unwrapped env of the same kwargs, for the
        rule's layout). stable-baselines3 is imported here."""
        from stable_baselines3.common.vec_env import VecEnvWrapper

        residual = Residual(env, rule, scale, **rule_kwargs)

        class VecResidualRule(VecEnvWrapper):
            def __init__(self):
                super().__init__(venv)
                self.residual, self._obs = residual, None

            def reset(self):
                self._obs = self.venv.reset()
                return self._obs

            def step_async(self, actions):
                if self._obs is None:
                    raise RuntimeError("call reset() before step()")
                self.venv.step_async(self.residual.compose(self._obs, actions))

            def step_wait(self):
                obs, rewards, dones, infos = self.venv.step_wait()
                self._obs = obs  # SB3's same-step reset: after a done, the next episode's first observation
                return obs, rewards, dones, infos

        return VecResidualRule()
