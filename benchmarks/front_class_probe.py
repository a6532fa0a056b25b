"""Why the learned front's residual SAC at a high ride limit softens past its base: the roads it trains on.

    python benchmarks/front_class_probe.py [--limit 1.3] [--classes C C,D,mixed] [--seed 0]
                                           [--timesteps 60000] [--loads 100 150 175 200]
                                           [--out runs/front_class_probe] [--json docs/front/class_probe.json]

``agents.front``'s residual trials at limits 1.2 and 1.3 act on a fixed setting (``residual_base``) and train,
under the episode-level ride constraint, on classes A-D and mixed together. This script first measures the
base's ride over the passive damper's on each class (4 training roads a class, 10 m/s; and over the whole
mix, as the constraint's multiplier sees it), then trains the same trial (the front's recipe, one seed) with
the training and periodic-evaluation roads restricted to each given set of classes, and scores each policy
and its base on the front's held-out roads of classes C, D and mixed (20, 20 and 40 roads), paired, beside
the fixed front traced finer in load than the study's grid (``--loads``, bypass closed).
Two trainings run side by side, one core each; a trained run folder is reused. A probe: one seed each.
"""

from __future__ import annotations

import argparse
import functools
import json
import multiprocessing
import os
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

CLASSES = ("A", "B", "C", "D", "mixed")
SCORED = {"C": 20, "D": 20, "mixed": 40}  # held-out roads a class: the front study's


def _base_spec(limit: float):
    from agents.controllers import ControllerSpec
    from agents.front import residual_base

    (_, kw), = residual_base(limit).items()
    return ControllerSpec.fixed(load=kw["load"], bypass=kw["bypass"])


def base_ride(limit: float) -> dict:
    """The base's ride over the passive damper's per class on training roads, and over the whole mix (the
    root of the mean squared per-road ratio, as the multiplier's window averages ride^2)."""
    from agents.controllers import ControllerSpec
    from agents.front import ENV_ID, FRONT_ENV_KWARGS
    from agents.harness import TRAIN_SEED, Episode, env_kwargs, run_episodes

    roads = [(c, TRAIN_SEED + 500 + k) for c in CLASSES for k in range(4)]
    base = run_episodes([Episode(ENV_ID, _base_spec(limit), c, 10.0, s, env_kwargs(**FRONT_ENV_KWARGS))
                         for c, s in roads], 2, False)
    passive = run_episodes([Episode(ENV_ID, ControllerSpec.passive(), c, 10.0, s) for c, s in roads], 2, False)
    out = {}
    for c in CLASSES:
        b = [r for r, (cc, _) in zip(base, roads) if cc == c]
        p = [r for r, (cc, _) in zip(passive, roads) if cc == c]
        accel = np.mean([r.rms_body_accel_mps2 for r in b]) / np.mean([r.rms_body_accel_mps2 for r in p])
        out[c] = {"ride": float(accel), "env_ride": float(np.mean([r.ride_vs_passive for r in b])),
                  "power_w": float(np.mean([r.mean_power_w for r in b]))}
    out["mix"] = {"env_ride": float(np.sqrt(np.mean([r.ride_vs_passive ** 2 for r in base])))}
    return out


def train_probe(classes: list[str], limit: float, seed: int, timesteps: int, out: Path) -> tuple[str, float]:
    """The front's residual trial at ``limit`` trained on ``classes`` only (a complete run folder is reused);
    its best model's path and its training's wall time [s]."""
    os.environ.setdefault("NUMBA_NUM_THREADS", "1")
    import gymnasium as gym

    import rhes_gym  # noqa: F401
    from agents.front import ENV_ID, ConstraintHooks, Trial
    from agents.training import train

    trial = Trial("sac", limit, seed, timesteps, residual=True)
    name = f"residual_{limit:.2f}_{'-'.join(classes)}_s{seed}"
    run = out / "sac" / name
    if not (run / "best_model.zip").is_file():
        hooks = ConstraintHooks("sac", limit, gym.spec(ENV_ID).kwargs.get("comfort_weight", 1.0))
        train(ENV_ID, "sac", timesteps, seed, None, out, {**trial.env_kwargs, "road_classes": classes},
              {**trial.hyperparams, "eval_classes": classes}, progress=False, run_name=name, hooks=hooks)
    import yaml

    wall = yaml.safe_load((run / ENV_ID / "run.yml").read_text())["wall_time_s"]
    return str(run / "best_model.zip"), float(wall)  # the training's own wall time (a reused run's too)


@functools.lru_cache(maxsize=None)
def held_out(spec, road_class: str) -> tuple:
    """``spec``'s records on the front's held-out roads of ``road_class`` (each controller played once: the
    passive damper without the front's bypass curve, every other controller with it)."""
    from agents.front import ENV_ID, FRONT_ENV_KWARGS, SEED_BASE
    from agents.harness import HELD_OUT_SEED, Episode, env_kwargs, run_episodes

    kw = () if spec.family == "passive" else env_kwargs(**FRONT_ENV_KWARGS)
    seeds = [HELD_OUT_SEED + SEED_BASE + k for k in range(SCORED[road_class])]
    return tuple(run_episodes([Episode(ENV_ID, spec, road_class, 10.0, sd, kw) for sd in seeds], 2, False))


def _power_ride(spec, road_class: str) -> dict:
    """Mean power [W] and ride (mean RMS body acceleration over the passive damper's) on the held-out roads."""
    from agents.controllers import ControllerSpec

    recs, passive = held_out(spec, road_class), held_out(ControllerSpec.passive(), road_class)
    accel = np.mean([r.rms_body_accel_mps2 for r in recs]) / np.mean([r.rms_body_accel_mps2 for r in passive])
    return {"power_w": float(np.mean([r.mean_power_w for r in recs])), "ride": float(accel)}


def score(path: str, limit: float) -> dict:
    """The policy and its base on the front's held-out roads of classes C, D and mixed: power, ride, paired."""
    from agents.controllers import ControllerSpec

    policy, base, out = ControllerSpec.sb3(path, "sac"), _base_spec(limit), {}
    for c in SCORED:
        row = {"policy": _power_ride(policy, c), "base": _power_ride(base, c)}
        d = np.array([a.mean_power_w - b.mean_power_w for a, b in zip(held_out(policy, c), held_out(base, c))])
        row["policy_minus_base_w"] = float(d.mean())
        row["ci95_w"] = float(1.96 * d.std(ddof=1) / np.sqrt(d.size))
        out[c] = row
    return out


def fixed_line(loads) -> dict:
    """Fixed loads with the bypass closed on the same held-out roads: power [W] and ride per class."""
    from agents.controllers import ControllerSpec

    return {c: {f"{load:g} ohm": _power_ride(ControllerSpec.fixed(load=load, bypass=0.0), c) for load in loads}
            for c in SCORED}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--limit", type=float, default=1.3, help="ride limit with a fixed-setting base (1.2 or 1.3)")
    ap.add_argument("--classes", nargs="+", default=["C", "C,D,mixed"], help="training class sets to probe")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--timesteps", type=int, default=60_000)
    ap.add_argument("--loads", type=float, nargs="+", default=[100.0, 150.0, 175.0, 200.0],
                    help="fixed loads [ohm], bypass closed, traced on the same held-out roads")
    ap.add_argument("--out", default=str(ROOT / "runs" / "front_class_probe"))
    ap.add_argument("--json", default=None, help="also write the results here")
    args = ap.parse_args(argv)
    from agents.front import RESIDUAL_BASES

    if args.limit not in RESIDUAL_BASES:
        ap.error(f"--limit {args.limit} has no fixed-setting base; choose one of {sorted(RESIDUAL_BASES)}")
    sets = [[c.strip() for c in s.split(",") if c.strip()] for s in args.classes]
    for s in sets:
        for c in s:
            if c not in CLASSES:
                ap.error(f"--classes: {c!r} is not one of {', '.join(CLASSES)}")
    command = "python benchmarks/front_class_probe.py " + " ".join(argv if argv is not None else sys.argv[1:])
    result = {"command": command.strip(), "limit": args.limit, "base": _base_spec(args.limit).name,
              "base_ride_on_training_roads": base_ride(args.limit)}
    print(f"the base ({result['base']}) on the training roads, ride over passive:")
    for c, r in result["base_ride_on_training_roads"].items():
        print(f"  {c:5s} " + ", ".join(f"{k} {v:.3f}" for k, v in r.items()))
    out = Path(args.out)
    with ProcessPoolExecutor(max_workers=2, mp_context=multiprocessing.get_context("spawn")) as pool:
        trained = list(pool.map(train_probe, sets, [args.limit] * len(sets), [args.seed] * len(sets),
                                [args.timesteps] * len(sets), [out] * len(sets)))
    result["probes"] = []
    for s, (path, wall) in zip(sets, trained):
        held = score(path, args.limit)
        result["probes"].append({"train_classes": s, "seed": args.seed, "timesteps": args.timesteps,
                                 "train_s": round(wall), "held_out": held})
        print(f"trained on {','.join(s)} ({wall:.0f} s); held out, policy against its base:")
        for c, r in held.items():
            print(f"  {c:5s} {r['policy']['power_w']:6.2f} W at ride {r['policy']['ride']:.3f} | base "
                  f"{r['base']['power_w']:6.2f} W at {r['base']['ride']:.3f} | {r['policy_minus_base_w']:+.2f} "
                  f"+- {r['ci95_w']:.2f} W")
    result["fixed_closed_on_held_out"] = fixed_line(args.loads)
    print("fixed loads, bypass closed, held out:")
    for c, rows in result["fixed_closed_on_held_out"].items():
        print(f"  {c:5s} " + "; ".join(f"{k} {r['power_w']:.2f} W at {r['ride']:.3f}" for k, r in rows.items()))
    if args.json:
        Path(args.json).write_text(json.dumps(result, indent=1) + "\n")
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
