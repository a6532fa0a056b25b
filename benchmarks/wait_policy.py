"""The batched env's OpenMP threads waiting passively (rhes_gym's default) against OpenMP's own default.

    python benchmarks/wait_policy.py [--cars 4 64] [--rounds 10] [--seconds 1]

``rhes_gym.native`` sets ``OMP_WAIT_POLICY=PASSIVE`` before OpenMP's runtime loads, unless it is set. This
measures why, with the batched env of ``--cars`` cars on the machine's cores (random actions). The other arm is
OpenMP's default, which spins a waiting thread for a while (GCC's libgomp: 300,000 spins) before it sleeps: its
workers load libgomp before rhes_gym, as a process that imported torch first does, so rhes_gym leaves the policy
alone (``rhes_gym.native.WAIT_POLICY`` says so; the script checks). Worker processes, one per arm, take turns,
``--rounds`` rounds of ``--seconds`` each, in three settings:

- alone: nothing else runs;
- beside a busy core: a plain Python loop keeps one core busy meanwhile (another program);
- two side by side: two workers of the same policy run at once (two ``train.py`` runs, pytest's workers), their
  car-steps summed.

A ratio is the median over the rounds of passive's rate over the default's in the same round, so a machine that
slows for a while slows both alike. Prints one table (car-steps per second, medians of the rounds).
"""

from __future__ import annotations

import argparse
import os
import platform
import subprocess
import sys
import time

import numpy as np

WORKER = r"""
import ctypes, sys, time
if sys.argv[2] == "default":
    ctypes.CDLL("libgomp.so.1")  # OpenMP's runtime loaded first, with its own default wait policy
import gymnasium as gym, numpy as np
import rhes_gym
from rhes_gym import native
cars = int(sys.argv[1])
envs = gym.make_vec("RHES-v0", num_envs=cars)
envs.reset(seed=0)
rng = np.random.default_rng(0)
actions = [rng.uniform(-1, 1, (cars, 1)).astype(np.float32) for _ in range(256)]
print("ready", native.WAIT_POLICY, flush=True)
k = 0
for line in sys.stdin:
    seconds = float(line)
    n, t0 = 0, time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        envs.step(actions[k % 256]); k += 1; n += 1
    print(n * cars / (time.perf_counter() - t0), flush=True)
"""
BUSY = "while True: pass"
POLICIES = ("passive", "default")
EXPECT = {"passive": "PASSIVE (rhes_gym's default)", "default": "the OpenMP runtime's default"}


def _worker(policy: str, cars: int) -> subprocess.Popen:
    env = {k: v for k, v in os.environ.items() if k not in ("OMP_WAIT_POLICY", "GOMP_SPINCOUNT")}
    p = subprocess.Popen([sys.executable, "-c", WORKER, str(cars), policy], env=env, stdin=subprocess.PIPE,
                         stdout=subprocess.PIPE, text=True)
    ready = p.stdout.readline().strip().split(maxsplit=1)
    if not ready or ready[0] != "ready" or not ready[1].startswith(EXPECT[policy]):
        raise RuntimeError(f"the {policy} worker did not start with its wait policy: {ready}")
    return p


def _measure(workers: list[subprocess.Popen], seconds: float) -> float:
    """Start every worker's round at once; their summed car-steps per second."""
    for w in workers:
        w.stdin.write(f"{seconds}\n")
        w.stdin.flush()
    return sum(float(w.stdout.readline()) for w in workers)


def run(cars: int, rounds: int, seconds: float) -> list[tuple[str, float, float, float]]:
    rows = []
    for setting in ("alone", "beside a busy core", "two side by side"):
        per = {pol: [_worker(pol, cars) for _ in range(2 if setting == "two side by side" else 1)] for pol in POLICIES}
        busy = subprocess.Popen([sys.executable, "-c", BUSY]) if setting == "beside a busy core" else None
        try:
            rates = {pol: [] for pol in POLICIES}
            for r in range(rounds):
                for pol in (POLICIES if r % 2 == 0 else POLICIES[::-1]):  # alternate who goes first
                    rates[pol].append(_measure(per[pol], seconds))
        finally:
            if busy is not None:
                busy.kill()
            for ws in per.values():
                for w in ws:
                    w.stdin.close()
                    w.wait(timeout=60)
        ratio = float(np.median(np.array(rates["passive"]) / np.array(rates["default"])))
        rows.append((setting, float(np.median(rates["passive"])), float(np.median(rates["default"])), ratio))
        print(f"  {cars} cars, {setting}: done", file=sys.stderr, flush=True)
    return rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cars", type=int, nargs="+", default=[4, 64])
    ap.add_argument("--rounds", type=int, default=10)
    ap.add_argument("--seconds", type=float, default=1.0)
    args = ap.parse_args(argv)
    for name in ("rounds", "seconds"):
        if not getattr(args, name) > 0:
            ap.error(f"--{name} = {getattr(args, name)} is outside its valid range (0, inf)")
    if any(c < 1 for c in args.cars):
        ap.error(f"--cars = {args.cars} has an entry outside its valid range [1, inf)")
    print(f"`python benchmarks/wait_policy.py --cars {' '.join(map(str, args.cars))} --rounds {args.rounds} "
          f"--seconds {args.seconds:g}`, {time.strftime('%Y-%m-%d')}, {platform.machine()}, {os.cpu_count()} cores, "
          f"python {platform.python_version()}; RHES-v0, batched, the machine's cores as threads, random actions\n")
    print("| cars | setting | passive [car-steps/s] | OpenMP's default [car-steps/s] | passive / default |")
    print("|---:|---|---:|---:|---:|")
    for cars in args.cars:
        for setting, p, a, ratio in run(cars, args.rounds, args.seconds):
            print(f"| {cars} | {setting} | {p:,.0f} | {a:,.0f} | {ratio:.2f} |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
