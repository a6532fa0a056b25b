"""The trade-off the default reward weights make on RHES-v0: a sweep of fixed loads on classes B, C and D.

    python -m studies.reward_weights.study [--seeds 4] [--loads 13] [--weights 0.01 0.02 0.05]

For each class and fixed load, runs the env (10 m/s, 100 m after a 10 m warm-up) on held-out seeds and
prints the mean episode power and comfort terms, the episode reward at the default comfort weight (and at
the others asked for), and the best fixed load per class.
"""

from __future__ import annotations

import argparse

import gymnasium as gym
import numpy as np

import rhes_gym  # noqa: F401  (registers the envs)


def sweep(road_class: str, loads, seeds, env_id: str = "RHES-v0", **kwargs):
    """Mean per-episode sums of the power and comfort terms for each fixed load: arrays (n_loads, 2)."""
    env = gym.make(env_id, **kwargs)
    out = np.zeros((len(loads), 2))
    for i, load in enumerate(loads):
        a = env.unwrapped.action_of(load, env.unwrapped.valve, env.unwrapped.bypass).astype(np.float32)
        for seed in seeds:
            env.reset(seed=seed, options={"road_class": road_class})
            done = False
            while not done:
                _, _, term, trunc, info = env.step(a)
                out[i, 0] += info["rewards"]["power"]
                out[i, 1] += info["rewards"]["comfort"]
                done = term or trunc
    return out / len(seeds)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seeds", type=int, default=4)
    ap.add_argument("--loads", type=int, default=13)
    ap.add_argument("--weights", type=float, nargs="*", default=[0.01, 0.05])
    args = ap.parse_args()
    default_w = gym.make("RHES-v0").unwrapped.reward_spec.comfort_weight
    weights = [default_w] + [w for w in args.weights if w != default_w]
    loads = np.geomspace(2.0, 500.0, args.loads)
    seeds = list(range(10_000, 10_000 + args.seeds))
    print(f"RHES-v0 fixed-load sweep, 10 m/s, {args.seeds} held-out seeds per class; reward = power + w comfort")
    for cls in "BCD":
        terms = sweep(cls, loads, seeds)
        print(f"\nclass {cls}: load [ohm] | power term | comfort term | " + " | ".join(f"reward w={w:g}" for w in weights))
        for load, (pw, cf) in zip(loads, terms):
            print(f"  {load:7.1f} | {pw:8.2f} | {cf:9.1f} | " + " | ".join(f"{pw + w * cf:9.2f}" for w in weights))
        for w in weights:
            r = terms[:, 0] + w * terms[:, 1]
            k = int(np.argmax(r))
            inside = 0 < k < len(loads) - 1
            print(f"  w = {w:g}: best fixed load {loads[k]:.1f} ohm (reward {r[k]:.2f}), "
                  f"{'strictly inside' if inside else 'at the edge of'} the range")


if __name__ == "__main__":
    main()
