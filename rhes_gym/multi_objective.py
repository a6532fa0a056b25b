"""The multi-objective form of the RHES envs, in MO-Gymnasium's convention: ``mo-RHES-v0`` and
``mo-RHESSemiActive-v0``.

The env is the scalar env's, with ``step`` returning the reward as a vector and ``reward_space`` the ``Box`` of
its entries (MO-Gymnasium, Felten et al. 2023: the objectives are maximised, each a step's term):

    0. ``power``:   the power share, P / P_road (the reward's power term, ``rhes_gym.rewards``)
    1. ``comfort``: minus the ride cost, -(a_rms / a_passive)^2 (``-info["cost"]``: its episode mean is minus
       the ride squared)
    2. ``penalty``: the travel and end-stop terms as the env weighs them, ``travel_weight * travel + end_stop``
       (0 on every step without a hard impact at the default ``travel_weight`` 0)

so MO-Gymnasium's ``LinearReward`` at ``reward_weights`` = (``power_weight``, ``comfort_weight``, 1) gives the
scalar env's reward back on every step. The third entry is there for that identity: with (power, comfort)
alone a step of a hard end-stop impact would lose its penalty. Only the weighted reward is linear in its
terms: ``reward_mode="constrained"`` is refused. Needs no MO-Gymnasium to run; ``mo_gymnasium.make`` (the
optional extra ``[mo]``) makes it with the env checker off, which a vector reward would fail::

    import mo_gymnasium as mo_gym, rhes_gym
    env = mo_gym.make("mo-RHESSemiActive-v0")
    scalar = mo_gym.wrappers.LinearReward(env, weight=env.unwrapped.reward_weights)
"""

from __future__ import annotations

import numpy as np
from gymnasium import spaces

from .env import RHESEnv
from .rewards import REWARD_TERM_BOUND

OBJECTIVES = ("power", "comfort", "penalty")


class MORHESEnv(RHESEnv):
    """``RHESEnv`` with a vector reward (module docstring); every kwarg as ``RHESEnv``'s."""

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        spec = self.reward_spec
        if spec.mode != "weighted":
            raise ValueError(f"reward_mode = {spec.mode!r}: the multi-objective form needs the weighted reward, "
                             "the one that is linear in its terms (valid: 'weighted')")
        bound = REWARD_TERM_BOUND
        pen = spec.travel_weight * bound + spec.end_stop_penalty
        self.reward_space = spaces.Box(low=np.array([-bound, -bound, -pen]), high=np.array([bound, 0.0, 0.0]),
                                       dtype=np.float64)
        self.reward_dim = len(OBJECTIVES)
        self.reward_weights = np.array([spec.power_weight, spec.comfort_weight, 1.0])

    def step(self, action):
        obs, _, terminated, truncated, info = super().step(action)
        t = info["rewards"]
        vector = np.array([t["power"], t["comfort"], self.reward_spec.travel_weight * t["travel"] + t["end_stop"]])
        return obs, vector, terminated, truncated, info
