"""Where a fresh process's compile time goes on the numba kernels: numba's compile of each, from an empty cache.

    python benchmarks/compile_time.py [--env RHES-v0] [--batched] [--top 15] [--engine numba|c]

The numba kernels are the engine without a C compiler (``RHES_GYM_ENGINE=numba``, which this sets unless
``--engine c``); on the compiled core nothing compiles, and ``--engine c`` shows it.

Makes the env (``--batched``: ``gym.make_vec`` with 8 cars) in this process with ``NUMBA_CACHE_DIR`` set to a
new temporary folder, so nothing is loaded from a cache, takes one step, and prints the wall time to that
first step and each compiled function's own compile time (its compile minus that of the functions it
compiled on the way, from numba's ``numba:compile`` events), largest first. A kernel inlined with
``inline="always"`` is compiled into its callers and counts there. The figures are one process's, on a machine
that may be busy.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from collections import defaultdict


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--env", default="RHES-v0")
    ap.add_argument("--batched", action="store_true", help="a batched env (gym.make_vec, 8 cars)")
    ap.add_argument("--top", type=int, default=15, help="functions listed (default 15)")
    ap.add_argument("--engine", default="numba", choices=("numba", "c"),
                    help="numba: the numba kernels (default); c: the compiled core, where it is built")
    args = ap.parse_args(argv)
    if "numba" in sys.modules:
        raise RuntimeError("numba was imported before NUMBA_CACHE_DIR could be set")
    os.environ["NUMBA_CACHE_DIR"] = tempfile.mkdtemp(prefix="rhes_compile_")
    os.environ["RHES_GYM_ENGINE"] = args.engine
    from numba.core import event

    own, stack = defaultdict(float), []

    class Listener(event.Listener):
        def on_start(self, ev):
            stack.append((ev.data["dispatcher"].py_func.__qualname__, time.perf_counter()))

        def on_end(self, ev):
            name, t0 = stack.pop()
            took = time.perf_counter() - t0
            own[name] += took
            if stack:
                own[stack[-1][0]] -= took  # the caller's own time excludes this compile

    event.register("numba:compile", Listener())
    t0 = time.perf_counter()
    import gymnasium as gym

    import rhes_gym  # noqa: F401

    env = gym.make_vec(args.env, num_envs=8) if args.batched else gym.make(args.env)
    env.reset(seed=0)
    env.step(env.action_space.sample())
    wall = time.perf_counter() - t0
    total = sum(own.values())
    from rhes_gym import native

    print(f"{args.env}{' (batched, 8 cars)' if args.batched else ''}, {native.ENGINE} engine: first step {wall:.1f} s "
          f"after the start, {total:.1f} s of it compiling {len(own)} functions")
    for name, sec in sorted(own.items(), key=lambda kv: -kv[1])[: args.top if total > 0 else 0]:
        print(f"  {sec:6.2f} s  {100 * sec / total:5.1f} %  {name}")


if __name__ == "__main__":
    main()
