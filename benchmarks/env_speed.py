"""Env steps per second and start-up time, fast solver against the reference, measured in the same run.

    python benchmarks/env_speed.py [--env RHES-v0] [--steps 20000] [--ref-steps 200] [--repeats 3]

Random actions every 10 ms through ``gym.make`` with its default wrappers (OrderEnforcing,
PassiveEnvChecker, TimeLimit). Prints steps/s of the fast and the reference env and their ratio (best of
``--repeats``), then the time a fresh process takes to make the env and take its first step: cold (empty
numba cache) and with the compiled code cached.
"""

from __future__ import annotations

import argparse
import os
import platform
import subprocess
import sys
import tempfile
import time

import gymnasium as gym
import numpy as np

import rhes_gym  # noqa: F401


def steps_per_second(env_id: str, solver: str, n_steps: int, seed: int = 0) -> float:
    env = gym.make(env_id, solver=solver)
    env.reset(seed=seed)
    env.action_space.seed(seed)
    actions = [env.action_space.sample() for _ in range(n_steps)]
    env.step(actions[0])  # compile / warm caches outside the timing
    t0 = time.perf_counter()
    for a in actions:
        _, _, term, trunc, _ = env.step(a)
        if term or trunc:
            env.reset()
    return n_steps / (time.perf_counter() - t0)


FIRST_STEP = (
    "import time; t0 = time.perf_counter(); import gymnasium as gym; import rhes_gym; "
    "env = gym.make('{env}'); env.reset(seed=0); env.step(env.action_space.sample()); "
    "print(time.perf_counter() - t0)"
)


def first_step_seconds(env_id: str, cache_dir: str) -> float:
    env = dict(os.environ, NUMBA_CACHE_DIR=cache_dir)
    out = subprocess.run([sys.executable, "-c", FIRST_STEP.format(env=env_id)], env=env, capture_output=True,
                         text=True, check=True)
    return float(out.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--env", default="RHES-v0")
    ap.add_argument("--steps", type=int, default=20_000, help="fast-env steps per repeat")
    ap.add_argument("--ref-steps", type=int, default=200, help="reference-env steps per repeat")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--no-startup", action="store_true", help="skip the fresh-process start-up timings")
    args = ap.parse_args()

    print(f"machine: {platform.machine()}, {os.cpu_count()} cores, python {platform.python_version()}, "
          f"numpy {np.__version__}")
    fast = max(steps_per_second(args.env, "fast", args.steps, seed=r) for r in range(args.repeats))
    ref = max(steps_per_second(args.env, "reference", args.ref_steps, seed=r) for r in range(args.repeats))
    print(f"{args.env}, random actions, 10 ms control interval, gym.make default wrappers:")
    print(f"  fast solver      {fast:10.0f} steps/s")
    print(f"  reference solver {ref:10.1f} steps/s")
    print(f"  ratio            {fast / ref:10.0f} x")
    if not args.no_startup:
        with tempfile.TemporaryDirectory() as cache:
            cold = first_step_seconds(args.env, cache)
            warm = first_step_seconds(args.env, cache)
        print("fresh process, make the env and take its first step:")
        print(f"  cold (empty numba cache)  {cold:6.1f} s")
        print(f"  compiled code cached      {warm:6.1f} s")


if __name__ == "__main__":
    main()
