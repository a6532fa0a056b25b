"""Does a unit's ride verdict rest on the draw of its held-out roads? ``python -m studies.front.road_draw --help``.

The acceptance reads a unit's ride on one fixed set of held-out roads (``evaluate.py --at-ride``: 100 a class,
200 mixed). This study drives each shipped ride-limit unit (``agents/pretrained/ride_limit/<class>_<limit>``,
every seed) and its record's family picks (the sweep records in ``docs/ride_limit/``: each family's best member riding at
or below the limit on the selection roads) beside the passive damper on four road sets:

- ``evaluation``: the recipe's periodic evaluation roads, the ones the unit's best checkpoint was picked on
  (``agents.training.eval_roads``' shared ones, as many as each run's ``eval_roads``);
- ``held_out``: the roads the record scores the unit on;
- ``fresh_a`` and ``fresh_b``: two independent sets of twice as many roads that no controller was trained,
  picked or scored on (``agents.seeds`` block ``road_draw``, its training side and its held-out side).

Per set it writes each seed's ride (mean RMS body acceleration over the passive damper's on those roads) and
its standard error (``agents.ride_limit.ride_and_error``), the unit's seed mean, its power, and each pick's ride
and power. Where the held-out roads read a unit no further from the fresh ones than the two fresh sets read it
from each other, the draw of the roads, not the recipe, decides on which side of its limit a unit that sits at
the limit lands.

    python -m studies.front.road_draw --json docs/ride_limit/road_draw/cells.json
    python -m studies.front.road_draw --cells C:1.1    # one cell, printed only
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

from .results import DRAW_SETS, RECORDS, SHIPPED, cells, load


def road_sets(cls: str, eval_roads: int, held_out: int) -> dict[str, list[tuple[str, int]]]:
    """The four sets' (class, seed) pairs for a unit of class ``cls`` (module docstring)."""
    from agents import at_ride
    from agents.seeds import cycled_roads

    fresh = 2 * (2 * held_out if cls == "mixed" else held_out)
    return {"evaluation": cycled_roads("training_eval", [cls], eval_roads),
            "held_out": [(cls, s) for s in at_ride.roads(cls, held_out, held_out=True)],
            "fresh_a": cycled_roads("road_draw", [cls], fresh, held_out=False),
            "fresh_b": cycled_roads("road_draw", [cls], fresh, held_out=True)}


def cell_record(cls: str, limit: float) -> dict:
    """The recorded comparison of the cell (``studies.front.results.load``'s records)."""
    recorded = cells(load())
    for c in recorded:
        if c["class"] == cls and abs(c["limit"] - limit) < 1e-9:
            return c["result"]
    have = ", ".join(f"{c['class']}:{c['limit']:g}" for c in recorded)
    raise ValueError(f"cell {cls}:{limit:g} is not recorded in {RECORDS}; recorded cells: {have}")


def measure(cls: str, limit: float, workers: int | None = None, progress: bool = True) -> dict:
    """The unit's and its record's picks' rides and powers on the four road sets (module docstring)."""
    from agents import at_ride
    from agents.controllers import ControllerSpec
    from agents.harness import Episode, env_kwargs as kw_tuple, run_episodes
    from agents.models import model_files
    from agents.ride_limit import ride_and_error

    from .sweep import unit_folder

    cell = cell_record(cls, limit)
    runs = at_ride.model_runs(SHIPPED / unit_folder(cls, limit))
    models = [model_files(r / f"{at_ride.ENV_ID}.zip") for r in runs]
    counts = {m.config["hyperparams"]["eval_roads"] for m in models}  # each run's own (its run.yml)
    if len(counts) != 1:
        raise ValueError(f"the runs of {cls} at {limit} were evaluated on different road counts {sorted(counts)}")
    eval_roads = counts.pop()
    names = {s.name: s for s in at_ride.baselines()}
    picks = [r for r in cell["rows"] if r["kind"] == "baseline" and r["unit"] in names]
    specs = [ControllerSpec.passive(), *[m.spec() for m in models], *[names[r["unit"]] for r in picks]]
    sets = road_sets(cls, eval_roads, cell["held_out_roads"])
    kw = kw_tuple(**cell["env_kwargs"])
    eps = [Episode(at_ride.ENV_ID, s, c, at_ride.SPEED, seed, kw) for name in DRAW_SETS for s in specs
           for c, seed in sets[name]]
    recs = iter(run_episodes(eps, workers, progress, desc=f"road draw {cls} {limit}"))
    out = {"class": cls, "limit": limit, "roads": {k: len(v) for k, v in sets.items()},
           "picks": [{"family": r["family"], "name": r["unit"]} for r in picks], "sets": {}}
    for name in DRAW_SETS:
        by = [[next(recs) for _ in sets[name]] for _ in specs]
        acc = [np.array([r.rms_body_accel_mps2 for r in rs]) for rs in by]
        power = [float(np.mean([r.mean_power_w for r in rs])) for rs in by]
        seeds = [ride_and_error(a, acc[0]) for a in acc[1:1 + len(models)]]
        out["sets"][name] = {
            "unit_ride": float(np.mean([r for r, _ in seeds])),
            "unit_power_w": float(np.mean(power[1:1 + len(models)])),
            "seed_rides": [r for r, _ in seeds], "seed_ride_se": [e for _, e in seeds],
            "pick_rides": [ride_and_error(a, acc[0])[0] for a in acc[1 + len(models):]],
            "pick_power_w": power[1 + len(models):]}
    return out


def main(argv=None) -> int:
    from .results import draw_table
    from .sweep import machine, parse_cells

    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cells", nargs="+", default=None, metavar="CLASS:LIMITS",
                    help="e.g. C:1.0,1.1 (default: every shipped unit with a record)")
    ap.add_argument("--json", default=None, metavar="PATH", help="write the figures here")
    ap.add_argument("--workers", type=int, default=None, help="processes (default: every core)")
    ap.add_argument("--no-progress", action="store_true")
    args = ap.parse_args(argv)
    if args.workers is not None and args.workers < 1:
        ap.error(f"--workers = {args.workers} must be at least 1")
    if args.cells is None:
        todo = [(c["class"], c["limit"]) for c in cells(load())]
    else:
        try:
            todo = parse_cells(args.cells)
            for cls, limit in todo:
                cell_record(cls, limit)
        except (ValueError, FileNotFoundError) as e:
            ap.error(str(e))
    t0, results = time.time(), []
    for cls, limit in todo:
        results.append(measure(cls, limit, args.workers, not args.no_progress))
        print(draw_table(results[-1:])[-1], flush=True)
    print("\n".join(draw_table(results)))
    if args.json:
        from rhes_gym import __version__

        given = argv if argv is not None else sys.argv[1:]
        record = {"command": "python -m studies.front.road_draw " + " ".join(given),
                  "version": __version__, "date": time.strftime("%Y-%m-%d"), "machine": machine(),
                  "wall_s": round(time.time() - t0, 1), "cells": results}
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps(record, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
