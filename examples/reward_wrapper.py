"""A reward of your own over the env's physical figures: a Gymnasium wrapper.

    python examples/reward_wrapper.py [--budget 1.0] [--quick]

The env's reward is a weighted sum of named terms (``info["rewards"]``: power, comfort, travel, end_stop); its
info also carries the physical figures of every step (``power_w`` [W], ``body_accel_rms_mps2`` [m/s^2] over
the step, ``passive_accel_rms_mps2``: the passive damper's on this road, ``travel_m``, ...). This wrapper
rewards the energy harvested in the step [J] and charges for ride beyond a budget over the passive damper:
``reward = E_step - penalty * max(0, (a_rms / a_passive)^2 - budget^2)``. Any SB3 or RLlib agent trains on it
as on the env itself (``gymnasium.utils.env_checker.check_env`` passes).
"""

from __future__ import annotations

import argparse

import gymnasium as gym
import numpy as np

import rhes_gym  # noqa: F401


class HarvestWithRideBudget(gym.Wrapper):
    """Energy per step [J] minus ``penalty`` per unit of squared ride ratio beyond ``budget`` (1 = passive)."""

    def __init__(self, env: gym.Env, budget: float = 1.0, penalty: float = 10.0):
        super().__init__(env)
        if not 0.0 < budget <= 10.0:
            raise ValueError(f"budget = {budget!r} is outside its valid range (0, 10]")
        if not 0.0 <= penalty <= 1e6:
            raise ValueError(f"penalty = {penalty!r} is outside its valid range [0, 1e6]")
        self.budget, self.penalty = budget, penalty
        self.dt = env.unwrapped.dt  # [s] the control interval

    def step(self, action):
        obs, _, terminated, truncated, info = self.env.step(action)
        ride = info["body_accel_rms_mps2"] / info["passive_accel_rms_mps2"]
        reward = info["power_w"] * self.dt - self.penalty * max(0.0, ride**2 - self.budget**2)
        return obs, float(reward), terminated, truncated, info


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--budget", type=float, default=1.0, help="ride budget over the passive damper (default 1)")
    ap.add_argument("--quick", action="store_true", help="a short episode (CI)")
    args = ap.parse_args(argv)
    from gymnasium.utils.env_checker import check_env

    env = HarvestWithRideBudget(gym.make("RHESSemiActive-v0", road_classes="C",
                                         episode_length=20.0 if args.quick else 100.0), args.budget)
    check_env(env.unwrapped)
    for name, action in (("bypass open, load 500 ohm", [1.0, 1.0]), ("bypass shut, load 2 ohm", [-1.0, -1.0])):
        env.reset(seed=0)
        total, energy = 0.0, 0.0
        while True:
            _, reward, terminated, truncated, info = env.step(np.array(action, dtype=np.float32))
            total, energy = total + reward, energy + info["power_w"] * env.dt
            if terminated or truncated:
                break
        print(f"{name:26s}: harvested {energy:7.2f} J, wrapped reward {total:9.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
