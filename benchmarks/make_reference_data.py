"""Regenerate tests/data/reference_runs.json: the reference solver on every accuracy-budget case.

    python benchmarks/make_reference_data.py [--jobs 2] [--cases E-impact G-impact]

Twenty runs of 10 s each and four impact runs of 0.27-0.69 s with scipy Radau at rtol 1e-9 (roughly a minute
each on this machine); both cores by default. ``--cases`` re-runs the named cases only and keeps the others.
"""

from __future__ import annotations

import argparse
import json
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from rhes_gym.accuracy import cases, run_case

OUT = Path(__file__).resolve().parents[1] / "tests" / "data" / "reference_runs.json"


def _one(item):
    name, spec = item
    t0 = time.perf_counter()
    summary = run_case(spec, "reference")
    return name, spec, summary, time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--cases", nargs="+", default=None, metavar="NAME", help="re-run these cases only")
    args = ap.parse_args()
    from tqdm import tqdm

    items = cases()
    names = [name for name, _ in items]
    old = json.loads(OUT.read_text()) if args.cases and OUT.exists() else {"cases": {}}
    if args.cases:
        unknown = sorted(set(args.cases) - set(names))
        if unknown:
            ap.error(f"--cases {', '.join(unknown)}: not a case; the cases are {', '.join(names)}")
        items = [item for item in items if item[0] in args.cases]
    records = {k: v for k, v in old["cases"].items() if k in names}
    t0 = time.perf_counter()
    with ProcessPoolExecutor(args.jobs) as pool:
        for name, spec, summary, wall in tqdm(pool.map(_one, items), total=len(items), desc="reference runs"):
            records[name] = {"spec": spec, "summary": summary}
            tqdm.write(f"{name}: {wall:.1f} s, mean power {summary['mean_power_w']:.4f} W")
    OUT.parent.mkdir(parents=True, exist_ok=True)
    command = "python benchmarks/make_reference_data.py" + (" --cases " + " ".join(args.cases) if args.cases else "")
    meta = {"solver": "reference (scipy Radau, rtol 1e-9)", "command": command,
            "made": time.strftime("%Y-%m-%d"), "wall_time_s": round(time.perf_counter() - t0, 1)}
    if args.cases:
        meta["earlier"] = {k: old[k] for k in ("command", "made", "wall_time_s") if k in old}
    records = {name: records[name] for name in names}  # the cases' own order
    OUT.write_text(json.dumps({**meta, "cases": records}, indent=1))
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
