"""The learned front as a sweep of ``train.py --ride-limit``: ``python -m studies.front.sweep --help``.

Trains one unit (``--seeds`` training seeds) per road class and ride limit with the ride-limit recipe
(``agents.ride_limit``: nothing here changes it), scores each cell with ``evaluate.py --at-ride``'s comparison
(``agents.at_ride``) on that class's held-out roads, writes every cell's record and ships the units in
rl-baselines3-zoo's layout. A run folder that holds its final model is not trained again, so a sweep may span
several invocations; ``--ray`` runs the trainings as Ray Tune trials (the ``[ray]`` extra), one at a time on a
2-core machine since each uses both cores (the batched engine's threads).

    python -m studies.front.sweep --cells C:1.0,1.1,1.2 mixed:1.0,1.1,1.2 B:1.0 D:1.0,1.1 --seeds 3 \\
        --runs runs/ride_limit --json docs/ride_limit/cells.json --ship agents/pretrained/ride_limit
    python -m studies.front.sweep --cells C:1.0 --seeds 1 --timesteps 4000 --runs /tmp/sweep   # a tiny run

A unit ships as ``<ship>/<class>_<limit>/ppo/RHESSemiActive-v0_<seed + 1>/`` with a replay record
(``agents.ship``); ``python evaluate.py --at-ride L --model <ship>/<class>_<limit> --road-classes <class>``
scores it again.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

from agents.at_ride import HELD_OUT_ROADS, SELECTION_ROADS

ENV_ID = "RHESSemiActive-v0"
ALGO = "ppo"


def parse_cells(items) -> list[tuple[str, float]]:
    """``C:1.0,1.1`` -> [("C", 1.0), ("C", 1.1)]; every limit checked."""
    from agents.multiplier import check_limit

    out = []
    for item in items:
        cls, sep, limits = item.partition(":")
        if not sep or not cls or not limits:
            raise ValueError(f"cell {item!r} must be CLASS:LIMIT[,LIMIT...] (e.g. C:1.0,1.1)")
        for text in limits.split(","):
            try:
                limit = float(text)
            except ValueError:
                raise ValueError(f"cell {item!r}: limit {text!r} is not a number") from None
            out.append((cls, check_limit(limit)))
    return out


def run_name(cls: str, limit: float, seed: int) -> str:
    return f"{cls}_{limit:.2f}_s{seed}"


def unit_folder(cls: str, limit: float) -> str:
    return f"{cls}_{limit:.2f}"


def train_cell(cls: str, limit: float, seed: int, runs: Path, timesteps: int | None, progress: bool,
               env_kwargs: dict | None = None, hyperparams: dict | None = None) -> Path:
    """One training of the recipe (skipped where its final model exists); returns its run folder."""
    from agents.training import train

    folder = runs / ALGO / run_name(cls, limit, seed)
    if (folder / f"{ENV_ID}.zip").is_file():
        return folder
    return train(ENV_ID, ALGO, timesteps, seed, None, runs, {**(env_kwargs or {}), "road_classes": cls},
                 hyperparams, progress=progress, run_name=run_name(cls, limit, seed), ride_limit=limit)


def _trial(config):  # one Ray Tune trial: one training (a module-level function, so Ray can pickle it)
    train_cell(config["cls"], config["limit"], config["seed"], Path(config["runs"]), config["timesteps"], False,
               config["env_kwargs"], config["hyperparams"])


def train_all(cells, seeds: int, runs: Path, timesteps: int | None, progress: bool, ray: bool,
              env_kwargs: dict | None = None, hyperparams: dict | None = None) -> None:
    jobs = [(c, lim, s) for c, lim in cells for s in range(seeds)]
    if not ray:
        for k, (c, lim, s) in enumerate(jobs):
            print(f"sweep: {k + 1}/{len(jobs)} {run_name(c, lim, s)}", flush=True)
            train_cell(c, lim, s, runs, timesteps, progress, env_kwargs, hyperparams)
        return
    try:
        from ray import tune
    except ImportError:
        raise ValueError("--ray needs Ray Tune: pip install -e \".[ray]\"") from None
    common = {"runs": str(runs.resolve()), "timesteps": timesteps, "env_kwargs": env_kwargs or {},
              "hyperparams": hyperparams or {}}
    space = tune.grid_search([{"cls": c, "limit": lim, "seed": s, **common} for c, lim, s in jobs])
    # one trial at a time: each uses both cores of a 2-core machine (the batched engine's threads)
    tuner = tune.Tuner(tune.with_resources(_trial, {"cpu": os.cpu_count() or 1}), param_space=space,
                       run_config=tune.RunConfig(storage_path=str((runs / "ray").resolve()), verbose=0))
    results = tuner.fit()
    failed = [r for r in results if r.error is not None]
    if failed:
        raise ValueError(f"{len(failed)} of {len(jobs)} Ray Tune trials failed; the first: {failed[0].error}")


def evaluate_cells(cells, seeds: int, runs: Path, held_out: int, selection: int, progress: bool,
                   env_kwargs: dict | None = None) -> list[dict]:
    """Each cell's comparison at its limit on its class (``agents.at_ride.run``)."""
    from agents import at_ride

    out = []
    for cls, limit in cells:
        unit = [runs / ALGO / run_name(cls, limit, s) for s in range(seeds)]
        t0 = time.time()
        res = at_ride.run(limit, [unit], ENV_ID, [cls], selection, held_out, env_kwargs, progress=progress,
                          names=[unit_folder(cls, limit)])
        res["eval_s"] = round(time.time() - t0, 1)
        res["train_s"] = [_wall(r) for r in unit]
        out.append(res)
    return out


def _wall(run_dir: Path) -> float | None:
    import yaml

    path = run_dir / ENV_ID / "run.yml"
    return yaml.safe_load(path.read_text()).get("wall_time_s") if path.is_file() else None


def ship_all(cells, seeds: int, runs: Path, dest: Path) -> list[Path]:
    from agents.ship import ship

    out = []
    for cls, limit in cells:
        for s in range(seeds):
            out.append(ship(runs / ALGO / run_name(cls, limit, s), dest_root=dest / unit_folder(cls, limit), exp_id=s + 1))
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cells", nargs="+", required=True, metavar="CLASS:LIMITS", help="e.g. C:1.0,1.1 mixed:1.0")
    ap.add_argument("--seeds", type=int, default=3, help="training seeds a cell (default 3)")
    ap.add_argument("--runs", default="runs/ride_limit", help="the run folders (default runs/ride_limit)")
    ap.add_argument("--timesteps", type=int, default=None, help="env steps a run (default: the recipe's)")
    ap.add_argument("--held-out", type=int, default=HELD_OUT_ROADS,
                    help=f"held-out roads a class (mixed: twice; default {HELD_OUT_ROADS})")
    ap.add_argument("--selection", type=int, default=SELECTION_ROADS,
                    help=f"selection roads a class (mixed: twice; default {SELECTION_ROADS})")
    ap.add_argument("--json", default=None, metavar="PATH", help="write every cell's comparison here")
    ap.add_argument("--ship", default=None, metavar="DEST", help="ship the units under DEST (zoo layout)")
    ap.add_argument("--no-evaluation", action="store_true",
                    help="train what is missing (and ship with --ship) without scoring the cells")
    ap.add_argument("--ray", action="store_true", help="train on Ray Tune (the [ray] extra)")
    ap.add_argument("--env-kwarg", action="append", default=[], metavar="KEY=VALUE",
                    help="an env kwarg for training and scoring (VALUE parsed as YAML; repeatable)")
    ap.add_argument("--hyperparams", nargs="+", default=[], metavar="KEY=VALUE",
                    help="override the recipe's hyperparameters (VALUE parsed as YAML): for tiny runs, not the recipe")
    ap.add_argument("--no-progress", action="store_true")
    args = ap.parse_args(argv)
    from agents.training import key_values

    try:
        env_kwargs = key_values(args.env_kwarg, "--env-kwarg")
        hyperparams = key_values(args.hyperparams, "--hyperparams")
        cells = parse_cells(args.cells)
        if not 1 <= args.seeds <= 20:
            raise ValueError(f"seeds = {args.seeds!r} is outside its valid range [1, 20]")
        runs = Path(args.runs)
        train_all(cells, args.seeds, runs, args.timesteps, not args.no_progress, args.ray, env_kwargs, hyperparams)
        results = [] if args.no_evaluation else evaluate_cells(cells, args.seeds, runs, args.held_out,
                                                                args.selection, not args.no_progress, env_kwargs or None)
    except (ValueError, FileNotFoundError) as exc:
        print(f"sweep: error: {exc}", file=sys.stderr)
        return 2
    from agents.reports import at_ride as R

    for res in results:
        print(R.markdown(res), "\n")
    if args.json and results:
        command = "python -m studies.front.sweep " + " ".join(argv if argv is not None else sys.argv[1:])
        path = Path(args.json)
        path.parent.mkdir(parents=True, exist_ok=True)
        import rhes_gym

        path.write_text(json.dumps({"command": command, "version": rhes_gym.__version__, "date": time.strftime("%Y-%m-%d"),
                                    "machine": machine(), "cells": results}, indent=1, default=str))
        print(f"wrote {path}")
    if args.ship:
        for p in ship_all(cells, args.seeds, runs, Path(args.ship)):
            print(f"shipped {p}")
    return 0


def machine() -> str:
    """The scoring host as a user page names it: architecture, cores and the CPU's model where Linux says it."""
    import os
    import platform

    model = ""
    try:
        with open("/proc/cpuinfo") as f:
            model = next((line.split(":", 1)[1].strip() for line in f if line.startswith("model name")), "")
    except OSError:
        pass
    return f"{platform.machine()}, {os.cpu_count()} cores" + (f" ({model})" if model else "")


if __name__ == "__main__":
    sys.exit(main())
