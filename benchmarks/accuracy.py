"""The fast solver's errors against the stored reference, per case, at several tolerances, with its speed.

    python benchmarks/accuracy.py [--rtol 1e-3 1e-4] [--load-jump resolve settle] [--fuzz-steps 1000000]

Each case runs through ``simulate`` and through the envs' compiled step: every case alone in the single env's
serial call, and all of them as the cars of one batch in the batched env's parallel call (the two must agree
bitwise; the table shows the batch). Reads tests/data/reference_runs.json (regenerate with
benchmarks/make_reference_data.py).

Then the ledger, fuzzed (``rhes_gym.accuracy.ledger_fuzz``): ``--fuzz-steps`` car-steps over classes A-H at
5-40 m/s with extreme, bang-bang and random actions on three action modes, and every episode's own
``ledger_residual_rel`` against the budget, by how the episode ended (about 3 minutes for 10^6 steps on 2
cores; ``--fuzz-steps 0`` skips it).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from rhes_gym.accuracy import (BUDGET, LEDGER_BUDGET, cases, fuzz_summary, ledger_fuzz, relative_errors, run_case,
                               run_cases_engine)
from rhes_gym.solvers import LOAD_JUMPS

DATA = Path(__file__).resolve().parents[1] / "tests" / "data" / "reference_runs.json"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rtol", type=float, nargs="*", default=[1e-3, 1e-4])
    ap.add_argument("--load-jump", nargs="+", default=["resolve", "settle"], choices=LOAD_JUMPS,
                    help="how the fast solver integrates a change of the load (default: both, one table each)")
    ap.add_argument("--fuzz-steps", type=int, default=1_000_000,
                    help="car-steps of the ledger fuzz (default 10^6; 0 skips it)")
    ap.add_argument("--fuzz-seed", type=int, default=1)
    args = ap.parse_args()
    if args.fuzz_steps < 0:
        ap.error(f"--fuzz-steps = {args.fuzz_steps} is outside its valid range [0, inf)")
    ref = json.loads(DATA.read_text())["cases"]
    budget = ", ".join(f"{k} {100 * v:g} %" for k, v in BUDGET.items())
    print(f"budget: {budget}, ledger residual {LEDGER_BUDGET:g} of the road work")
    names, specs = zip(*cases())
    for jump, rtol in ((j, r) for j in args.load_jump for r in args.rtol):
        paths = {"simulate": [run_case(spec, "fast", rtol=rtol, load_jump=jump) for spec in specs],
                 "batched env": run_cases_engine(list(specs), rtol, batched=True, load_jump=jump)}
        single = run_cases_engine(list(specs), rtol, batched=False, load_jump=jump)
        same = all({k: v for k, v in a.items() if k != "wall_time_s"} == {k: v for k, v in b.items() if k != "wall_time_s"}
                   for a, b in zip(single, paths["batched env"]))
        for path, results in paths.items():
            _table(f"fast solver at rtol {rtol:g}, load_jump={jump!r}, through {path}", names, results, ref)
        print(f"  single env's serial call and the batched env's parallel call: "
              f"{'bitwise identical' if same else 'DIFFERENT'} on every case")
    if args.fuzz_steps:
        fuzz(args.fuzz_steps, args.fuzz_seed)


def fuzz(steps: int, seed: int) -> bool:
    """The ledger fuzz's table: episodes and the worst |ledger_residual_rel| by how they ended."""
    print(f"\nthe ledger, fuzzed: {steps:,} car-steps, seed {seed} (every episode's own ledger_residual_rel)")
    episodes = ledger_fuzz(steps, seed=seed, progress=lambda g, n: print(f"  group {g}/{n}", end="\r", flush=True))
    print()
    print(f"  {'ended by':55s} {'episodes':>8s} {'worst':>9s}  its setting")
    ok = True
    for kind, row in sorted(fuzz_summary(episodes).items()):
        w = row["worst"]
        ok &= abs(w["ledger_residual_rel"]) <= LEDGER_BUDGET
        print(f"  {kind:55s} {row['episodes']:8d} {w['ledger_residual_rel']:+9.1e}  {w['mode']}, class "
              f"{w['road_class']}, {w['speed_mps']:.1f} m/s, {w['pattern']}, {w['steps']} steps")
    print(f"  {len(episodes)} episodes: {'every one within' if ok else 'NOT ALL within'} {LEDGER_BUDGET:g}")
    return ok


def _table(title: str, names, results, ref) -> None:
    print(f"\n{title}: error against the reference [%], ledger residual, wall time")
    print(f"  {'case':26s} {'power':>8s} {'rms acc':>8s} {'|force|':>8s} {'ledger':>9s} {'wall s':>7s} {'ref s':>7s}")
    worst = {k: 0.0 for k in BUDGET}
    worst_ledger = 0.0
    for name, fast in zip(names, results):
        err = relative_errors(fast, ref[name]["summary"])
        for k in BUDGET:
            worst[k] = max(worst[k], abs(err[k]))
        worst_ledger = max(worst_ledger, abs(err["ledger_residual_rel"]))
        print(f"  {name:26s} {100 * err['mean_power_w']:+8.4f} {100 * err['rms_body_accel_mps2']:+8.4f} "
              f"{100 * err['mean_abs_damping_force_n']:+8.4f} {err['ledger_residual_rel']:9.1e} "
              f"{fast['wall_time_s']:7.2f} {ref[name]['summary']['wall_time_s']:7.1f}")
    ok = all(worst[k] <= BUDGET[k] for k in BUDGET) and worst_ledger <= LEDGER_BUDGET
    print(f"  worst: power {100 * worst['mean_power_w']:.4f} %, rms accel {100 * worst['rms_body_accel_mps2']:.4f} %, "
          f"|force| {100 * worst['mean_abs_damping_force_n']:.4f} %, ledger {worst_ledger:.1e}: "
          f"{'within' if ok else 'OUTSIDE'} the budget")

if __name__ == "__main__":
    main()
