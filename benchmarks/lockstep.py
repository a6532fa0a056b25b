"""How evenly a batch's cars spend their solver attempts: what stepping cars side by side in lanes could give.

    python benchmarks/lockstep.py [--cars 256] [--intervals 600] [--markdown PATH] [--plot PATH]

A vectorised engine (SIMD lanes across cars in a struct of arrays, or a GPU warp of threads) takes one
attempt of the RODAS4 step (accepted or rejected) in all its k lanes at once. Two ways to feed the lanes:

- **lock-step groups**: a group of k cars runs through the control interval together, and every lane takes
  attempts until the group's car with the most has finished, the others idling. The lanes' work is k times
  the group's largest count;
- **refilled lanes**: a lane whose car has finished its interval takes the batch's next car (its state
  gathered into the lane), so lanes idle only at the interval's end while the last cars finish. The lanes'
  work is k times the interval's makespan (greedy list scheduling in the batch's order).

The cars' own work is the sum of their counts; its ratio to the lanes' work, the lanes' efficiency, caps
what k lanes can give: at most k x efficiency times one car's rate, before a lane-attempt costs more than a
scalar one (vector versions of ``exp``, ``pow`` and ``tanh``, masked stores, the refill's gather).

The counts are the batched env's own (the fast solver's per-car statistics ``ST_STEPS`` and ``ST_REJECTED``,
read before and after each compiled call of all live cars), on the ids' default roads at their default
speed, with three action patterns: a new random action every interval, a slow random walk (as a trained
policy's action moves), and a fixed mid-range action. Cars whose episode ends drop out; the run stops when
half have. The groups are consecutive cars, and, as a second reading, the cars sorted by their previous
interval's count before they are grouped (a scheduler that regroups cars each interval). Counts, not times:
the machine's load does not enter.
"""

from __future__ import annotations

import argparse
import heapq
import platform
import sys
import time

import gymnasium as gym
import numpy as np

import rhes_gym
from rhes_gym import layout as E
from rhes_gym.solvers import fast as F

GROUPS = (4, 8, 32)  # AVX2 float64 lanes, AVX-512 lanes, a GPU warp
PATTERNS = ("random", "walk", "fixed")
THREAD_SHARE = 32  # a thread's cars at the batched env's 64 cars on 2 threads


def attempt_counts(env_id: str, n: int, intervals: int, pattern: str, seed: int = 0) -> np.ndarray:
    """Attempts of each car in each interval, an (intervals, n) array, NaN where a car had ended (fewer rows
    once half the cars have ended)."""
    if pattern not in PATTERNS:
        raise ValueError(f"pattern = {pattern!r} is not valid; choose one of {', '.join(PATTERNS)}")
    envs = gym.make_vec(env_id, num_envs=n, num_threads=1).unwrapped
    envs.reset(seed=seed)
    space = envs.action_space
    rng = np.random.default_rng(seed)
    low, high = space.low.astype(float), space.high.astype(float)
    a = rng.uniform(low, high) if pattern != "fixed" else np.broadcast_to((low + high) / 2, low.shape).copy()
    for _ in range(4):  # past the first steps' start-up
        envs.step(a.astype(space.dtype))
    cars = envs.cars
    envs._set_threads()
    counts = np.full((intervals, n), np.nan)
    for i in range(intervals):
        if pattern == "random":
            a = rng.uniform(low, high)
        elif pattern == "walk":  # about a tenth of the range per interval, reflected at its ends
            a = a + 0.1 * (high - low) * rng.standard_normal(a.shape) / 2
            a = np.where(a > high, 2 * high - a, a)
            a = np.clip(np.where(a < low, 2 * low - a, a), low, high)
        live = cars.all_cars[cars.SC[:, E.SC_DONE] == 0.0]
        if live.size < n // 2:
            counts = counts[:i]
            break
        before = cars.ST[live, F.ST_STEPS] + cars.ST[live, F.ST_REJECTED]
        cars.step(live, np.clip(a, -1.0, 1.0))
        counts[i, live] = cars.ST[live, F.ST_STEPS] + cars.ST[live, F.ST_REJECTED] - before
    envs.close()
    return counts


def efficiency(counts: np.ndarray, k: int, regroup: bool = False) -> float:
    """Sum of the live cars' attempts over k times the sum of their groups' largest, over all intervals;
    ``regroup``: the cars sorted by their previous interval's count before grouping."""
    own = lock = 0.0
    prev = None
    for row in counts:
        idx = np.flatnonzero(~np.isnan(row))
        if regroup and prev is not None:
            idx = idx[np.argsort(np.nan_to_num(prev[idx], nan=0.0), kind="stable")]
        c = row[idx]
        m = c.size // k * k  # whole groups only
        if m == 0:
            continue
        own += c[:m].sum()
        lock += k * c[:m].reshape(-1, k).max(axis=1).sum()
        prev = row
    return own / lock


def refilled(counts: np.ndarray, k: int, share: int | None = None) -> float:
    """The same ratio for k lanes that each take the batch's next car as soon as theirs has finished its
    interval (in the batch's order), so a lane idles only at the interval's end, while the last cars finish;
    ``share``: the batch split into consecutive shares of that many cars, one a thread, each on its own k lanes."""
    own = lanes_work = 0.0
    for row in counts:
        live = row[~np.isnan(row)]
        for part in ([live] if share is None else [live[j:j + share] for j in range(0, live.size, share)]):
            if part.size < k:
                continue
            free = [0.0] * k  # when each lane is next free, in attempts from the interval's start
            for c in part:
                heapq.heapreplace(free, free[0] + c)
            own += part.sum()
            lanes_work += k * max(free)
    return own / lanes_work


def plot(counts: dict, path: str, caption: str) -> None:
    """Left: how many attempts a car takes in an interval (a histogram per id). Right: the lanes' efficiency
    against their number, in lock-step groups and refilled, on the whole batch and on a thread's share."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    lanes = (1, 2, 4, 8, 16, 32)
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.2))
    for (env_id, c), colour in zip(counts.items(), ("C0", "C1")):
        live = c[~np.isnan(c)]
        ax.hist(live, bins=np.arange(0.5, min(live.max(), 80) + 1.5), histtype="step", color=colour,
                label=f"{env_id} (mean {live.mean():.1f}, median {np.median(live):.0f})")
        bx.plot(lanes, [efficiency(c, k) for k in lanes], "o-", color=colour, label=f"{env_id}, lock-step groups")
        bx.plot(lanes, [refilled(c, k) for k in lanes], "s--", color=colour, label=f"{env_id}, refilled lanes")
        bx.plot(lanes, [refilled(c, k, share=THREAD_SHARE) for k in lanes], "^:", color=colour,
                label=f"{env_id}, refilled, {THREAD_SHARE} cars a thread")
    ax.set(xlabel="a car's RODAS4 attempts in one 10 ms interval", ylabel="car-intervals", yscale="log",
           title="attempts per interval, random actions")
    ax.legend(fontsize=8)
    bx.set(xscale="log", xticks=lanes, xticklabels=[str(k) for k in lanes], ylim=(0, 1.05), xlabel="lanes",
           ylabel="efficiency: the cars' attempts / the lanes' work", title="what the lanes keep busy")
    bx.legend(fontsize=7, loc="lower left")
    fig.text(0.01, 0.01, caption, fontsize=7, color="0.4")
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _tree() -> str:
    """This checkout's commit (with "+" where it has changes), or "not a git checkout"."""
    import subprocess
    from pathlib import Path

    try:
        run = lambda *a: subprocess.run(["git", *a], capture_output=True, text=True, check=True,
                                        cwd=Path(__file__).parent).stdout.strip()
        return run("rev-parse", "--short", "HEAD") + ("+" if run("status", "--porcelain", "--untracked-files=no") else "")
    except (OSError, subprocess.CalledProcessError):
        return "not a git checkout"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cars", type=int, default=256)
    ap.add_argument("--intervals", type=int, default=600)
    ap.add_argument("--markdown", metavar="PATH", help="write the tables as markdown")
    ap.add_argument("--plot", metavar="PATH", help="draw the random actions' counts and efficiencies (a PNG)")
    args = ap.parse_args(argv)
    if args.cars < 2 * max(GROUPS):
        raise SystemExit(f"--cars = {args.cars} is outside its valid range [{2 * max(GROUPS)}, inf)")
    if args.intervals < 2:
        raise SystemExit(f"--intervals = {args.intervals} is outside its valid range [2, inf)")
    rows, drawn = [], {}
    for env_id in ("RHES-v0", "RHESSemiActive-v0"):
        for pattern in PATTERNS:
            t0 = time.perf_counter()
            c = attempt_counts(env_id, args.cars, args.intervals, pattern)
            if pattern == "random":
                drawn[env_id] = c
            live = c[~np.isnan(c)]
            row = {"env": env_id, "pattern": pattern, "intervals": len(c), "mean": float(live.mean()),
                   "median": float(np.median(live)), "p95": float(np.percentile(live, 95)), "max": float(live.max()),
                   "thread": refilled(c, 4, share=THREAD_SHARE)}
            for k in GROUPS:
                row[f"lock{k}"], row[f"sorted{k}"] = efficiency(c, k), efficiency(c, k, regroup=True)
                row[f"refill{k}"] = refilled(c, k)
            rows.append(row)
            print(f"{env_id} {pattern}: {len(c)} intervals, {time.perf_counter() - t0:.0f} s", file=sys.stderr)
    lines = [f"| env | actions | a car's attempts per interval: mean, median, 95th percentile, max | "
             + " | ".join(f"lock-step, {k} lanes" for k in GROUPS) + " | "
             + " | ".join(f"refilled, {k} lanes" for k in GROUPS) + f" | refilled, 4 lanes, {THREAD_SHARE} cars |",
             "|" + "---|" * (3 + 2 * len(GROUPS) + 1)]
    for r in rows:
        lines.append(f"| {r['env']} | {r['pattern']} | {r['mean']:.1f}, {r['median']:.0f}, {r['p95']:.0f}, "
                     f"{r['max']:.0f} | " + " | ".join(f"{r[f'lock{k}']:.2f}" for k in GROUPS) + " | "
                     + " | ".join(f"{r[f'refill{k}']:.2f}" for k in GROUPS) + f" | {r['thread']:.2f} |")
    def spread(k):
        lo, hi = (f(r[f"sorted{k}"] - r[f"lock{k}"] for r in rows) for f in (min, max))
        return f"{lo:+.2f} at {k}" if f"{lo:+.2f}" == f"{hi:+.2f}" else f"{lo:+.2f} to {hi:+.2f} at {k}"

    sorted_ = ", ".join(spread(k) for k in GROUPS)
    footer = (f"\nLock-step groups with the cars sorted by their previous interval's count first: {sorted_} lanes "
              f"against the batch's order. The refilled lanes take the\n"
              f"cars in the batch's order; \"{THREAD_SHARE} cars\": a thread's share at 64 cars on 2 threads.\n\n`python benchmarks/lockstep.py --cars {args.cars} --intervals "
              f"{args.intervals}`, {time.strftime('%Y-%m-%d')}, {platform.machine()}, rhes-gym "
              f"{rhes_gym.__version__} ({_tree()}), {args.cars} cars on one thread.")
    text = "\n".join(lines) + "\n" + footer
    print(text)
    if args.plot:
        plot(drawn, args.plot, footer.strip().split("\n")[-1])
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(text + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
