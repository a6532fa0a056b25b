"""Env steps per second in one run: Pendulum-v1, the single env, SyncVectorEnv, the batched env, the reference.

    python benchmarks/env_speed.py [--seconds 3] [--repeats 3] [--no-startup] [--markdown PATH]
                                   [--baseline REV | none] [--rounds 15] [--paired-only]

Every rate is random actions every 10 ms (``--fixed`` rows: a constant mid-range action), counted in env
steps (car-steps for the vector envs) per second of wall time, the best of ``--repeats`` runs of about
``--seconds`` each, all measured in this one run and given as a ratio to the single ``RHES-v0`` env. The
single envs go through ``gym.make`` with its default wrappers (OrderEnforcing, PassiveEnvChecker, TimeLimit);
the vector envs through ``gym.make_vec`` (``vectorization_mode="sync"`` for SyncVectorEnv). The envs run as
made, so the fast solver takes a load change's electrical transient as a closed-form layer
(``rhes_gym.solvers.fast.settle_current``, its default from rhes-gym 0.5.0); the ``load_jump='resolve'`` rows
integrate it, as every solver did before 0.5.0. Then where the
batched env's time goes (solver attempts per interval, the cost of one, the Python around the compiled call),
and the time a fresh process takes to make the env and take its first step, with an empty numba cache (cold)
and with the compiled code cached. ``--markdown PATH`` writes the tables for docs/PERFORMANCE.md.

Against an earlier revision (``--baseline REV``, default ``af7382a``: the tree issue 11's "today" was
measured on, before the batched engine): that revision is exported from git into a temporary folder and its
single env, and this tree's single env and batched env at 64 cars, each as it is and with
``load_jump='resolve'``, and the single env's engine step call alone (its steps over the time inside that call:
the single env's ceiling with no Python around the core), run in worker processes that take turns, ``--rounds``
rounds of one second each (the baseline compiles its own numba cache first, about a minute). A ratio is the
median of the rounds' paired ratios, so a machine that slows down for a while slows every worker's round alike
(the table above times its rows one after another). ``--baseline none`` skips it; ``--paired-only`` runs nothing
else.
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
from rhes_gym import layout as E
from rhes_gym.solvers import fast as F

CARS = (1, 8, 64, 256)
# the fast solver integrating a load change's electrical transient, its default before rhes-gym 0.5.0
RESOLVE = {"load_jump": "resolve"}


def _timed(step, n_per_call: int, seconds: float) -> float:
    """Calls of ``step`` (each ``n_per_call`` env steps) for about ``seconds``: env steps per second."""
    step()  # compiled code loaded, caches warm
    calls, t0 = 0, time.perf_counter()
    while True:
        step()
        calls += 1
        if calls % 16 == 0 and time.perf_counter() - t0 > seconds:
            break
    return calls * n_per_call / (time.perf_counter() - t0)


def single(env_id: str, seconds: float, fixed: bool = False, **kwargs) -> float:
    env = gym.make(env_id, **kwargs)
    env.reset(seed=0)
    env.action_space.seed(0)
    rng = np.random.default_rng(0)
    low, high = env.action_space.low, env.action_space.high
    mid = ((low + high) / 2).astype(env.action_space.dtype)
    actions = [mid if fixed else rng.uniform(low, high).astype(env.action_space.dtype) for _ in range(4096)]
    k = [0]

    def step():
        _, _, term, trunc, _ = env.step(actions[k[0] % 4096])
        k[0] += 1
        if term or trunc:
            env.reset()

    rate = _timed(step, 1, seconds)
    env.close()
    return rate


def vector(env_id: str, n: int, seconds: float, **kwargs) -> float:
    envs = gym.make_vec(env_id, num_envs=n, **kwargs)
    envs.reset(seed=0)
    rng = np.random.default_rng(0)
    space = envs.action_space
    actions = [rng.uniform(space.low, space.high).astype(space.dtype) for _ in range(64)]
    k = [0]

    def step():
        envs.step(actions[k[0] % 64])
        k[0] += 1

    rate = _timed(step, n, seconds)
    envs.close()
    return rate


def where_time_goes(env_id: str, n: int, threads: int, seconds: float, **kwargs) -> dict:
    """The batched env's car-interval: solver attempts (accepted + rejected RODAS4 steps), the compiled call's
    time per car-interval and per attempt, and the env's time around it (Python: actions, infos, resets)."""
    envs = gym.make_vec(env_id, num_envs=n, num_threads=threads, **kwargs).unwrapped
    envs.reset(seed=0)
    rng = np.random.default_rng(0)
    space = envs.action_space
    actions = rng.uniform(space.low, space.high, size=(64,) + space.shape).astype(space.dtype)
    for a in actions[:4]:
        envs.step(a)
    cars = envs.cars
    envs._set_threads()
    mapped = np.clip(actions.astype(float), -1.0, 1.0)
    before = cars.ST[:, F.ST_STEPS] + cars.ST[:, F.ST_REJECTED]
    moving = cars.all_cars
    calls, k, t0 = 0, 0, time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        live = moving[cars.SC[:, E.SC_DONE] == 0.0]  # the kernel alone: cars at their episode's end drop out
        if live.size < n // 2:
            break
        cars.step(live, mapped[k % 64])  # a new random action batch every call
        calls += live.size
        k += 1
    kernel_s = time.perf_counter() - t0
    attempts = float(np.sum(cars.ST[:, F.ST_STEPS] + cars.ST[:, F.ST_REJECTED] - before))
    env_rate = vector(env_id, n, seconds, num_threads=threads, **kwargs)
    kernel_us = kernel_s / calls * 1e6
    return {"attempts": attempts / calls, "kernel_us": kernel_us, "attempt_us": kernel_s * 1e6 / attempts,
            "env_us": 1e6 / env_rate, "python_us": 1e6 / env_rate - kernel_us, "threads": threads}


BASELINE = "af7382a"  # the tree issue 11 measured its "today" on (13,900 steps/s then), before the batched engine
WORKER = r"""
import ast, sys, time
import numpy as np, gymnasium as gym, rhes_gym
tree, env_id, kwargs = sys.argv[1], sys.argv[2], ast.literal_eval(sys.argv[3])
if not rhes_gym.__file__.startswith(tree):
    raise SystemExit(f"rhes_gym imported from {rhes_gym.__file__}, not from {tree}")
cars = kwargs.pop("num_envs", 0)  # > 0: the batched env of that many cars (it resets its cars itself)
call_only = kwargs.pop("call_only", False)  # the single env's steps over the time inside its engine's step alone
env = gym.make_vec(env_id, num_envs=cars, **kwargs) if cars else gym.make(env_id, **kwargs)
env.reset(seed=0)
inside = [0.0]
if call_only:  # the engine the first reset made, which later resets keep
    engine = env.unwrapped._engine
    engine_step = engine.step
    def timed_step(*a):
        t = time.perf_counter()
        out = engine_step(*a)
        inside[0] += time.perf_counter() - t
        return out
    engine.step = timed_step
low, high = env.action_space.low, env.action_space.high
actions = np.random.default_rng(0).uniform(low, high, size=(256 if cars else 4096,) + low.shape).astype(low.dtype)
for a in actions[:300]:
    env.step(a)
k = 0
print("ready", flush=True)
for line in sys.stdin:
    t0, n, inside[0] = time.perf_counter(), 0, 0.0
    while time.perf_counter() - t0 < float(line):
        _, _, term, trunc, _ = env.step(actions[k % len(actions)])
        k += 1
        n += max(cars, 1)
        if not cars and (term or trunc):
            env.reset()
    print(n / (inside[0] if call_only else time.perf_counter() - t0), flush=True)
"""


def repository_root(rev: str) -> str:
    """The top of this git checkout, after checking that ``rev`` names a commit in it (a ValueError that says
    what is wrong otherwise)."""
    here = os.path.dirname(os.path.abspath(__file__))
    top = subprocess.run(["git", "rev-parse", "--show-toplevel"], capture_output=True, text=True, cwd=here)
    if top.returncode:
        raise ValueError(f"--baseline = {rev!r} needs a git checkout of rhes-gym ({top.stderr.strip()}); "
                         "--baseline none skips the comparison")
    known = subprocess.run(["git", "rev-parse", "--verify", "--quiet", f"{rev}^{{commit}}"], capture_output=True,
                           cwd=top.stdout.strip())
    if known.returncode:
        raise ValueError(f"--baseline = {rev!r} is not a revision of this repository")
    return top.stdout.strip()


def export_revision(rev: str, folder: str) -> str:
    """``rev`` of this repository's history as a plain tree in ``folder`` (git archive), its compiled core built in
    place where it has one (from rhes-gym 0.6.0; else it would run on numba): its path."""
    archive = subprocess.run(["git", "archive", rev], capture_output=True, check=True, cwd=repository_root(rev))
    subprocess.run(["tar", "-x", "-C", folder], input=archive.stdout, check=True)
    if os.path.exists(os.path.join(folder, "rhes_gym", "native", "rhes_core.c")):
        print(f"building {rev}'s compiled core ...", flush=True)
        subprocess.run([sys.executable, "setup.py", "-q", "build_ext", "--inplace"], cwd=folder, check=True,
                       capture_output=True)
    return folder


def paired_rates(workers, rounds: int, seconds: float) -> list[list[float]]:
    """Env steps per second of each worker ``(tree, env_id, kwargs, environment)``, random actions: the single env
    through ``gym.make``, or with ``num_envs`` in ``kwargs`` the batched env (car-steps per second); ``environment``:
    variables set for it (``RHES_GYM_ENGINE``). The workers take turns for ``rounds`` rounds of ``seconds``; one
    list of rates each."""
    procs = []
    try:
        for tree, env_id, kwargs, extra in workers:
            env = dict(os.environ, PYTHONPATH=tree, **extra)
            p = subprocess.Popen([sys.executable, "-c", WORKER, tree, env_id, repr(kwargs)], stdin=subprocess.PIPE,
                                 stdout=subprocess.PIPE, text=True, env=env, cwd=tempfile.gettempdir())
            if p.stdout.readline().strip() != "ready":
                raise RuntimeError(f"the worker for {tree} did not start (exit code {p.wait()})")
            procs.append(p)
        rates = [[] for _ in procs]
        for _ in range(rounds):
            for p, out in zip(procs, rates):
                p.stdin.write(f"{seconds}\n")
                p.stdin.flush()
                out.append(float(p.stdout.readline()))
        return rates
    finally:
        for p in procs:
            p.stdin.close()
            p.wait()


def against_baseline(rev: str, env_id: str, rounds: int, threads: int) -> list[tuple[str, float, float, float]]:
    """Taking turns: the single env of ``rev`` (and its batched env, where ``rev`` has one), and this tree's
    single env and batched env (64 cars on ``threads`` threads), each as it is and with ``load_jump='resolve'``,
    the single env's steps over the time inside its engine's step call alone (the rate it would reach with no
    Python around the compiled call and no resets: its ceiling on this core), and on the numba kernels
    (``RHES_GYM_ENGINE=numba``, where this tree has the compiled core). (what, median rate, median paired ratio
    to ``rev``'s env of the same kind (single or batched; its single env where it has no batched one), median
    paired ratio to this tree's single env) for each."""
    import statistics

    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    batched = {"num_envs": 64, "num_threads": threads}
    with tempfile.TemporaryDirectory() as folder:
        old = export_revision(rev, folder)
        old_batched = os.path.exists(os.path.join(old, "rhes_gym", "vector.py"))
        # (what, tree, kwargs, the kind of rev's env its ratio is to, environment)
        single, vec = "single", ("batched" if old_batched else "single")
        runs = [(f"{env_id} at {rev}, gym.make", old, {}, single, {}),
                (f"{env_id}, gym.make", here, {}, single, {}),
                (f"{env_id}, gym.make, its engine's step call alone", here, {"call_only": True}, single, {}),
                (f"{env_id}, gym.make, load_jump='resolve'", here, RESOLVE, single, {}),
                (f"{env_id}, batched, 64 cars, {threads} threads", here, batched, vec, {}),
                (f"{env_id}, batched, 64 cars, {threads} threads, load_jump='resolve'", here, {**batched, **RESOLVE},
                 vec, {})]
        rev_rows = {"single": 0}  # where rev's own envs are among the runs
        if old_batched:
            rev_rows["batched"] = len(runs)
            runs.append((f"{env_id} at {rev}, batched, 64 cars, {threads} threads", old, batched, vec, {}))
        if os.path.exists(os.path.join(here, "rhes_gym", "native", "rhes_core.c")):
            numba = {"RHES_GYM_ENGINE": "numba"}
            runs += [(f"{env_id}, gym.make, numba kernels", here, {}, single, numba),
                     (f"{env_id}, batched, 64 cars, {threads} threads, numba kernels", here, batched, vec, numba)]
        rates = paired_rates([(tree, env_id, kw, extra) for _, tree, kw, _, extra in runs], rounds, 1.0)

    def ratio(r, to):
        return statistics.median([a / b for a, b in zip(r, to)])

    return [(what, statistics.median(r), ratio(r, rates[rev_rows[kind]]), ratio(r, rates[1]))
            for (what, _, _, kind, _), r in zip(runs, rates)]


FIRST_STEP = (
    "import time; t0 = time.perf_counter(); import gymnasium as gym; import rhes_gym; "
    "env = gym.make('{env}'); env.reset(seed=0); env.step(env.action_space.sample()); "
    "print(time.perf_counter() - t0)"
)


def first_step_seconds(env_id: str, cache_dir: str, engine: str = "c") -> float:
    """A fresh process's import, ``gym.make``, reset and first step [s], with numba's cache in ``cache_dir``, on the
    compiled core (``engine="c"``, numba's fallback where it is not built) or on the numba kernels."""
    env = dict(os.environ, NUMBA_CACHE_DIR=cache_dir, RHES_GYM_ENGINE=engine)
    out = subprocess.run([sys.executable, "-c", FIRST_STEP.format(env=env_id)], env=env, capture_output=True,
                         text=True, check=True)
    return float(out.stdout.strip().splitlines()[-1])


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--env", default="RHES-v0")
    ap.add_argument("--seconds", type=float, default=3.0, help="wall time of one measurement [s]")
    ap.add_argument("--repeats", type=int, default=3, help="measurements per row; the best is kept")
    ap.add_argument("--no-startup", action="store_true", help="skip the fresh-process start-up timings")
    ap.add_argument("--markdown", default=None, metavar="PATH", help="write the tables as markdown here")
    ap.add_argument("--baseline", default=BASELINE, metavar="REV",
                    help=f"git revision whose single env is timed in turns with this tree's (default {BASELINE}, "
                    "the tree of issue 11's 'today'); 'none' skips it")
    ap.add_argument("--rounds", type=int, default=15, help="rounds of one second per worker against --baseline")
    ap.add_argument("--paired-only", action="store_true",
                    help="only the envs taking turns against --baseline (no table, no start-up timings)")
    args = ap.parse_args(argv)
    if args.paired_only and args.baseline == "none":
        ap.error("--paired-only needs a --baseline revision")
    if args.rounds < 1:
        ap.error(f"--rounds = {args.rounds} must be at least 1")
    if args.baseline != "none":
        try:  # before the long table, not after it
            repository_root(args.baseline)
        except ValueError as e:
            ap.error(str(e))
    import numba

    cores = os.cpu_count()
    machine = (f"{platform.machine()}, {cores} cores, python {platform.python_version()}, numpy {np.__version__}, "
               f"numba {numba.__version__}, gymnasium {gym.__version__}")
    print(f"machine: {machine}")

    def best(fn, *a, **kw):
        return max(fn(*a, **kw) for _ in range(args.repeats))

    threads = min(2, numba.config.NUMBA_NUM_THREADS)
    if args.paired_only:
        paired = paired_section(args, threads)
        if args.markdown:
            write_markdown(args.markdown, machine, None, None, None, None, argv, paired, args)
        return

    rows = []  # (what, env steps/s)
    sec = args.seconds
    rows.append(("Pendulum-v1, gym.make", best(single, "Pendulum-v1", sec)))
    base = best(single, args.env, sec)
    rows.append((f"{args.env}, gym.make, random actions", base))
    rows.append((f"{args.env}, gym.make, fixed action", best(single, args.env, sec, fixed=True)))
    rows.append(("RHESSemiActive-v0, gym.make, random actions", best(single, "RHESSemiActive-v0", sec)))
    rows.append((f"{args.env}, gym.make, random actions, load_jump='resolve'", best(single, args.env, sec, **RESOLVE)))
    rows.append(("RHESSemiActive-v0, gym.make, random actions, load_jump='resolve'",
                 best(single, "RHESSemiActive-v0", sec, **RESOLVE)))
    rows.append((f"{args.env}, SyncVectorEnv, 8 envs", best(vector, args.env, 8, sec, vectorization_mode="sync")))
    for n in CARS:
        for threads in (1, 2):
            if threads <= numba.config.NUMBA_NUM_THREADS:
                rows.append((f"{args.env}, batched, {n} car{'s' * (n > 1)}, {threads} thread{'s' * (threads > 1)}",
                             best(vector, args.env, n, sec, num_threads=threads)))
    rows.append((f"{args.env}, batched, 64 cars, {threads} thread{'s' * (threads > 1)}, load_jump='resolve'",
                 best(vector, args.env, 64, sec, num_threads=threads, **RESOLVE)))
    rows.append((f"{args.env}, gym.make, reference solver", best(single, args.env, sec / 3, solver="reference")))
    width = max(len(r[0]) for r in rows)
    print(f"\n{'':{width}s} {'steps/s':>10s} {'x single':>9s}")
    for what, rate in rows:
        print(f"{what:{width}s} {rate:10.0f} {rate / base:9.3g}")

    parts = where_time_goes(args.env, 64, threads, sec)
    print(f"\nwhere a car-interval's time goes ({args.env}, batched, 64 cars, {threads} threads, random actions):")
    print(f"  solver attempts per 10 ms interval   {parts['attempts']:7.2f}  (accepted + rejected RODAS4 steps)")
    print(f"  compiled call per car-interval       {parts['kernel_us']:7.2f} us")
    print(f"    per attempt                        {parts['attempt_us']:7.2f} us  (wall time over {threads} threads)")
    print(f"  env step per car-interval            {parts['env_us']:7.2f} us")
    print(f"    Python around the call             {parts['python_us']:7.2f} us")
    parts["resolve_attempts"] = where_time_goes(args.env, 64, threads, sec, **RESOLVE)["attempts"]
    print(f"  with load_jump='resolve': {parts['resolve_attempts']:.2f} solver attempts per interval")
    paired = paired_section(args, threads) if args.baseline != "none" else None
    startup = None
    if not args.no_startup:
        from rhes_gym import native

        with tempfile.TemporaryDirectory() as cache, tempfile.TemporaryDirectory() as numba_cache:
            startup = (first_step_seconds(args.env, cache), first_step_seconds(args.env, cache),
                       first_step_seconds(args.env, numba_cache, "numba"), first_step_seconds(args.env, numba_cache,
                                                                                             "numba"))
        print(f"\nfresh process, import, make the env and take its first step ({native.ENGINE} engine):")
        print(f"  cold (empty numba cache)  {startup[0]:6.1f} s")
        print(f"  numba's cache filled      {startup[1]:6.1f} s")
        print("on the numba kernels (RHES_GYM_ENGINE=numba, the fallback without a C compiler):")
        print(f"  cold (empty numba cache)  {startup[2]:6.1f} s")
        print(f"  compiled code cached      {startup[3]:6.1f} s")
    if args.markdown:
        write_markdown(args.markdown, machine, rows, base, parts, startup, argv, paired, args)


def paired_section(args, threads: int):
    print(f"\nin turns against {args.baseline}, {args.rounds} rounds of 1 s each (the baseline compiles its numba "
          "cache first):")
    paired = against_baseline(args.baseline, args.env, args.rounds, threads)
    width = max(len(p[0]) for p in paired)
    print(f"  {'':{width}s} {'steps/s':>10s} {'x ' + args.baseline + ' (same kind)':>24s} {'x single':>9s}")
    for what, rate, to_rev, to_single in paired:
        print(f"  {what:{width}s} {rate:10.0f} {to_rev:24.3f} {to_single:9.3f}")
    return paired


def write_markdown(path, machine, rows, base, parts, startup, argv, paired=None, args=None) -> None:
    command = "python benchmarks/env_speed.py " + " ".join(argv if argv is not None else sys.argv[1:])
    lines = [f"Measured {time.strftime('%Y-%m-%d')} by `{command.strip()}` on {machine}."]
    if rows:
        lines += ["", "| env | steps/s | x single env |", "|---|---:|---:|"]
        lines += [f"| {what} | {rate:,.0f} | {rate / base:.3g} |" for what, rate in rows]
    if parts:
        lines += ["", f"Where a car-interval's time goes (batched, 64 cars, {parts['threads']} threads): "
                  f"{parts['attempts']:.2f} solver attempts per 10 ms interval, {parts['kernel_us']:.2f} us in the "
                  f"compiled call ({parts['attempt_us']:.2f} us per attempt), {parts['python_us']:.2f} us of Python "
                  f"around it; {parts['resolve_attempts']:.2f} attempts with `load_jump='resolve'`."]
    if paired:
        lines += ["", f"Taking turns with {args.baseline} (the baseline tree), {args.rounds} rounds of 1 s "
                  "each (median rate; median of the rounds' paired ratios), random actions:", "",
                  f"| env | steps/s | x the same kind of env at {args.baseline} | x single env |", "|---|---:|---:|---:|"]
        lines += [f"| {what} | {rate:,.0f} | {to_rev:.3f} | {to_single:.3f} |"
                  for what, rate, to_rev, to_single in paired]
    if startup:
        lines += ["", f"Fresh process to the first step (import, make, reset, step): {startup[0]:.1f} s with an empty "
                  f"numba cache, {startup[1]:.1f} s with it filled; on the numba kernels (RHES_GYM_ENGINE=numba) "
                  f"{startup[2]:.1f} s cold and {startup[3]:.1f} s with their compiled code cached."]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"\nwrote {path}")


if __name__ == "__main__":
    main()
