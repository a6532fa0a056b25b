"""A control variate for training on random roads: shadow cars that drive each training car's road under the
base rule, whose reward is subtracted from the training car's.

On a random road most of a step's reward is the road's doing, not the policy's: a rough stretch brings a large
acceleration and a large harvest whatever the controller does. The policy gradient sees that as noise, and on
mixed roads it is large (``benchmarks/ride_noise.py``: telling the skyhook rule from a neighbour takes 434
episodes on independent mixed roads, 3.4 on the same roads). A *shadow* car starts every episode on the same road
at the same speed as its training car, from the same warmed-up state, and is driven by a fixed rule (the residual
policy's base). The training reward becomes

    r_t - r_t^shadow

with both rewards weighted alike (``agents.lagrangian.RideConstraint``: the same multiplier, the same ride
reference). The shadow's reward depends on the road alone, never on the policy's actions, and the road ahead
does not depend on them either, so the subtracted term has zero correlation with the score function
``grad log pi(a_t | s_t)`` given the state: the policy gradient keeps its expectation and loses the road's share of
its variance (the comparison on the same roads that ``benchmarks/ride_noise.py`` measures). The multiplier
still follows the training car's own ride, and evaluations and checkpoints are untouched: only what the
optimiser sees changes.

A shadow car whose episode ends before its training car's (an early termination) stops counting: its reward is
not subtracted until the training car's episode ends and both start the next road together.

Works on the batched engine only (``rhes_gym.vector``): the shadow cars are a second ``RHESVectorEnv`` of the
same kwargs, started with the reset options ``road``, ``speed`` and ``reset_mask``.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np

from agents.residual import Residual


def rule_of(wrapper: dict, env):
    """The base rule of a residual policy's ``env_wrapper`` entry (``{"agents.residual.ResidualRule": {...}}``),
    built for ``env``: the controller a zero residual plays."""
    (name, kwargs), = wrapper.items()
    if name != "agents.residual.ResidualRule":
        raise ValueError(f"env_wrapper {name!r}: a shadow plays a residual policy's base rule "
                         "(agents.residual.ResidualRule)")
    return Residual(env, **kwargs).rule  # the wrapper's own composition, its rule and settings checked there


def vector_env_of(venv):
    """The ``rhes_gym.vector.RHESVectorEnv`` inside an SB3 ``VecEnv`` chain (``as_sb3`` and its wrappers)."""
    from rhes_gym.vector import RHESVectorEnv

    seen = venv
    while seen is not None:
        env = getattr(seen, "env", None)
        if isinstance(getattr(env, "unwrapped", None), RHESVectorEnv):
            return env.unwrapped
        seen = getattr(seen, "venv", None)
    raise ValueError(f"venv = {venv!r} holds no RHESVectorEnv: a shadow needs the batched engine "
                     "(vec_env: batched, agents.training.make_training_env)")


class ShadowCars:
    """Cars that drive ``cars``' (an ``RHESVectorEnv``) roads under ``rule_wrapper``'s base rule (module
    docstring). ``env_id`` and ``env_kwargs``: the training cars' own."""

    def __init__(self, cars, env_id: str, env_kwargs: dict, rule_wrapper: dict):
        if getattr(cars.proto, "randomize", None):
            raise ValueError("randomize: a shadow car cannot copy a training car's drawn parameters; train without "
                             "randomize or without the shadow")
        self.cars = cars
        self.env = gym.make_vec(env_id, num_envs=cars.num_envs, **env_kwargs).unwrapped
        self.rule = rule_of(rule_wrapper, gym.make(env_id, **env_kwargs).unwrapped)
        self.obs = None
        self.live = np.zeros(cars.num_envs, dtype=bool)  # on its training car's road, counting

    def start(self, which) -> None:
        """Start the shadow cars ``which`` (indices) on their training cars' current episodes."""
        which = np.asarray(which, dtype=np.int64)
        if self.obs is None:  # the first reset must reset every car; it is redone car by car below
            self.obs, _ = self.env.reset(seed=0)
        for i in which:
            ep = self.cars.episode(int(i))
            mask = np.zeros(self.env.num_envs, dtype=bool)
            mask[i] = True
            self.obs, _ = self.env.reset(options={"road": ep.road, "speed": ep.speed, "reset_mask": mask})
        self.live[which] = True

    def step(self) -> tuple[np.ndarray, dict, np.ndarray]:
        """One step of every shadow car under the rule: its env rewards, its infos (Gymnasium's vector form) and
        which cars counted (live before the step and still stepped by it)."""
        actions, _ = self.rule.predict(self.obs)
        counted = self.live.copy()
        obs, rewards, term, trunc, infos = self.env.step(actions)
        stepped = infos["_body_accel_rms_mps2"]
        counted &= stepped
        self.live &= ~(term | trunc)  # ended before its training car: not counted until both start anew
        self.obs = obs
        return rewards, infos, counted
