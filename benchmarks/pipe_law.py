"""Eq. (18)'s laminar pipe law against Churchill's friction factor, valid through the laminar-turbulent
transition: does the law matter for what the model reports?

    python benchmarks/pipe_law.py [--rtol 1e-6] [--jobs 2]

Runs the cases of Section 4 (``rhes_gym.paper.section4_cases``) and rougher, faster and larger-flow ones
with both laws (the fast solver at a tight tolerance; both from the same rest start) and prints, per case,
the mean regenerated power, the mean absolute damping force, their change with Churchill's law, the pipe's
share of the road work and the largest Reynolds number of the motor flow. The decision rule (docs/MODEL.md):
keep the laminar law if mean power and damping force change by under 1 % in every case.
"""

from __future__ import annotations

import argparse
import math
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from rhes_gym import Road, simulate
from rhes_gym.paper import LENGTH, SPEED, Case, section4_cases

EXTRA = [
    Case("rough", "D, 20 m/s", road_class="D"),
    Case("rough", "D, 12 cc", road_class="D", displacement_cc=12.0),
    Case("rough", "E, 12 cc", road_class="E", displacement_cc=12.0),
]
SPEEDS = {"D, 20 m/s": 20.0}


def run(args):
    case, law, rtol = args
    params = case.params().replace(valves__pipe_law=law)
    speed = SPEEDS.get(case.value, SPEED)
    road = Road.iso8608(case.road_class, LENGTH * speed / SPEED, seed=case.seed)
    tr = simulate(params, road, speed, case.load_ohm, solver="fast", rtol=rtol, sample_interval=2e-3)
    s = tr.summary()
    re = params.valves.reynolds_per_flow(params.cylinder.nu) * np.abs(params.motor.d_rad * tr.omega)
    return s["mean_power_w"], s["mean_abs_damping_force_n"], tr.energy["pipe"] / tr.energy["road_work"], re.max()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rtol", type=float, default=1e-6)
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    cases = section4_cases() + EXTRA
    jobs = [(c, law, args.rtol) for c in cases for law in ("laminar", "churchill")]
    with ProcessPoolExecutor(args.jobs) as pool:
        res = list(pool.map(run, jobs))
    print(f"fast solver at rtol {args.rtol:g}; 100 m (200 m at 20 m/s) of the study road, 20 ohm unless stated")
    print(f"{'case':28s} {'P lam W':>9s} {'P Ch W':>9s} {'dP %':>7s} {'|F| lam N':>10s} {'|F| Ch N':>9s} "
          f"{'dF %':>7s} {'pipe share':>10s} {'Re max':>7s}")
    worst_p = worst_f = 0.0
    for k, case in enumerate(cases):
        (pl, fl, sl, rl), (pc, fc, _, _) = res[2 * k], res[2 * k + 1]
        dp, df = 100 * (pc / pl - 1), 100 * (fc / fl - 1)
        worst_p, worst_f = max(worst_p, abs(dp)), max(worst_f, abs(df))
        label = f"{case.study} {case.value} ({case.road_class}, {case.displacement_cc:g} cc)"
        print(f"{label:28s} {pl:9.3f} {pc:9.3f} {dp:+7.3f} {fl:10.1f} {fc:9.1f} {df:+7.3f} {sl:10.4f} {rl:7.0f}")
    verdict = "keep the laminar law" if max(worst_p, worst_f) < 1.0 else "switch to Churchill's law"
    print(f"largest change: mean power {worst_p:.3f} %, mean |damping force| {worst_f:.3f} %: {verdict}")
    if not math.isfinite(worst_p):
        raise SystemExit(1)


if __name__ == "__main__":
    main()
