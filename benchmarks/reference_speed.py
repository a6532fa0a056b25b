"""Wall time and solver statistics of the reference solver (scipy Radau) on 10 s of class C at 10 m/s.

    python benchmarks/reference_speed.py [--class C] [--duration 10] [--rtol 1e-9]

Prints the wall time, the solver's work (right-hand sides, Jacobians, LU decompositions), the ledger
residual, and for comparison the fast solver on the same run (measured in the same process).
"""

from __future__ import annotations

import argparse
import platform
import time

import numpy as np

from rhes_gym import RHESParams, simulate
from rhes_gym.road import Road


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--class", dest="road_class", default="C")
    ap.add_argument("--duration", type=float, default=10.0, help="simulated time [s]")
    ap.add_argument("--rtol", type=float, default=None, help="reference tolerance (default 1e-9)")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()

    params = RHESParams()
    road = Road.iso8608(args.road_class, 10.0 * args.duration, seed=args.seed)
    simulate(params, road, 10.0, 20.0, duration=0.02, solver="fast")  # compile outside the timing
    simulate(params, road, 10.0, 20.0, duration=0.02, solver="reference")

    print(f"machine: {platform.processor() or platform.machine()}, python {platform.python_version()}, "
          f"numpy {np.__version__}")
    print(f"run: class {args.road_class}, {args.duration:g} s at 10 m/s, 20 ohm, 5.7 cc, 0.63 L, 20 bar")
    rows = []
    for solver, rtol in (("reference", args.rtol), ("fast", None)):
        t0 = time.perf_counter()
        tr = simulate(params, road, 10.0, 20.0, duration=args.duration, solver=solver, rtol=rtol)
        wall = time.perf_counter() - t0
        s = tr.summary()
        rows.append((solver, wall, s, tr.stats))
        print(f"\n{solver}: {wall:.2f} s wall for {args.duration:g} s simulated "
              f"({args.duration / wall:.3f} x real time)")
        print(f"  solver statistics: {tr.stats}")
        print(f"  mean power {s['mean_power_w']:.4f} W, RMS body accel {s['rms_body_accel_mps2']:.5f} m/s^2, "
              f"ledger residual {s['ledger_residual_rel']:.2e} of the road work")
    ref, fast = rows[0], rows[1]
    print(f"\nfast / reference wall-time ratio: 1 : {ref[1] / fast[1]:.0f}")
    for key in ("mean_power_w", "rms_body_accel_mps2", "mean_abs_damping_force_n"):
        print(f"  fast vs reference {key}: {100 * (fast[2][key] / ref[2][key] - 1):+.4f} %")


if __name__ == "__main__":
    main()
