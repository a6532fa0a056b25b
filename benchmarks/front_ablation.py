"""Which settings of the learned-front study matter: one ride-limited SAC trial per variant, side by side.

    python benchmarks/front_ablation.py [--limit 1.3] [--timesteps 40000] [--seed 0] [--exponents 1 3]
                                        [--initial 0.05] [--out runs/front_ablation]

Each variant trains ``agents.front``'s trial (``ConstraintHooks``: the episode-level Lagrangian ride limit,
SAC's relabelling replay buffer) with one bypass curve, ``opening = ((a + 1) / 2)^x``, and prints its
periodic evaluations (the 8 evaluation roads of train.py over classes A-D and mixed: power [W], ride over the
passive damper's) and the multiplier's path. The variants run one after the other on one core each
(``NUMBA_NUM_THREADS=1``), so their wall times compare.
"""

from __future__ import annotations

import argparse
import csv
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--limit", type=float, default=1.3, help="ride limit (times the passive RMS; default 1.3)")
    ap.add_argument("--timesteps", type=int, default=40_000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--exponents", type=float, nargs="+", default=[1.0, 3.0], help="bypass curves to compare")
    ap.add_argument("--initial", type=float, default=None, help="the multiplier's start (default the study's)")
    ap.add_argument("--out", default=str(ROOT / "runs" / "front_ablation"))
    args = ap.parse_args(argv)

    import agents.front as F
    from agents.training import train

    for x in args.exponents:
        if not 1.0 <= x <= 5.0:
            ap.error(f"--exponents {x} is outside its valid range [1, 5]")
    for x in args.exponents:
        hooks = F.ConstraintHooks("sac", args.limit, 1.0, initial=args.initial or F.DUAL["initial"])
        t0 = time.perf_counter()
        run = train(F.ENV_ID, "sac", args.timesteps, args.seed, None, args.out, {"opening_exponent": x},
                    F.SCRATCH_HYPERPARAMS["sac"], progress=False, run_name=f"limit{args.limit:g}_x{x:g}_s{args.seed}",
                    hooks=hooks)
        print(f"\nopening exponent {x:g}, ride limit {args.limit:g}: {time.perf_counter() - t0:.0f} s")
        print(f"{'steps':>8} {'power [W]':>10} {'ride':>7} {'score':>7}")
        with open(run / "evaluations.csv") as f:
            for r in csv.DictReader(f):
                print(f"{int(r['timesteps']):8d} {float(r['mean_power_w']):10.2f} {float(r['ride_vs_passive']):7.3f} "
                      f"{float(r['score']):7.2f}")
        print("multiplier (steps, lambda, training ride):",
              ", ".join(f"({s}, {lam:.3f}, {ride:.3f})" for s, lam, ride in hooks.multiplier.history[::2]))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
