"""What an evaluation episode costs: one by one (``harness.run_episode``) against one batch of roads
(``harness.run_batch``), measured in one run on one core.

    python benchmarks/eval_speed.py [--roads 20] [--model PATH]

For a fixed setting, the skyhook rule and (given ``--model``, default: the shipped ride-limit unit of class C
at ride 1.0, seed 1, a residual PPO) an SB3 policy, each on ``--roads`` class C roads at 10 m/s of ``RHESSemiActive-v0`` (1000 steps
each), without and with the W_k replay: seconds per episode both ways and their ratio. The batch runs on
one thread, as each of the evaluation's worker processes does. Every studies' ``run_episodes`` (evaluate.py,
the authority and front studies) plays its episodes in such batches.
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

os.environ.setdefault("OMP_NUM_THREADS", "1")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--roads", type=int, default=20, help="class C roads per case (default 20)")
    default = ROOT / "agents" / "pretrained" / "ride_limit" / "C_1.00" / "ppo" / "RHESSemiActive-v0_1"
    ap.add_argument("--model", default=str(default / "RHESSemiActive-v0.zip"), help="an SB3 model (zip)")
    args = ap.parse_args(argv)
    if args.roads < 1:
        ap.error(f"--roads {args.roads} is outside its valid range [1, inf)")

    import torch

    from agents.controllers import ControllerSpec
    from agents.harness import HELD_OUT_SEED, Episode, env_kwargs, run_batch, run_episode
    from agents.models import model_files

    torch.set_num_threads(1)
    cases = [("fixed 200 ohm, bypass 0.1", ControllerSpec.fixed(load=200.0, bypass=0.1), ()),
             ("skyhook 0.1/1", ControllerSpec.rule("SkyhookRule", hard_load=200.0, soft_load=500.0, hard_bypass=0.1,
                                                    soft_bypass=1.0), ())]
    if Path(args.model).is_file():
        files = model_files(args.model)
        cases.append((f"{files.algo.upper()} policy", ControllerSpec.sb3(args.model, files.algo, label="policy"),
                      env_kwargs(**files.env_kwargs)))
    print(f"{platform.node()}, {os.cpu_count()} cores, python {platform.python_version()}; "
          f"{args.roads} class C roads a case, RHESSemiActive-v0, one core")
    print(f"{'controller':28s} {'W_k':>4s} {'one by one [s/ep]':>18s} {'batch [s/ep]':>13s} {'ratio':>6s}")
    for name, spec, kw in cases:
        for wk in (False, True):
            eps = [Episode("RHESSemiActive-v0", spec, "C", 10.0, HELD_OUT_SEED + k, kw, wk=wk)
                   for k in range(args.roads)]
            run_episode(eps[0])  # compiled code and the controller loaded
            run_batch(eps[:2])
            t0 = time.perf_counter()
            for e in eps:
                run_episode(e)
            one = (time.perf_counter() - t0) / len(eps)
            t0 = time.perf_counter()
            run_batch(eps, threads=1)
            batch = (time.perf_counter() - t0) / len(eps)
            print(f"{name:28s} {'yes' if wk else 'no':>4s} {one:18.3f} {batch:13.3f} {one / batch:6.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
