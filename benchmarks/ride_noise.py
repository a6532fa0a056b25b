"""How noisy is the ride a policy is trained on? Per road class, the episode ride the env's reward weighs (its
comfort term: RMS body acceleration over the env's passive normaliser, ``EpisodeRecord.ride_vs_passive``) of
the skyhook rule the residual policies start from, and of a neighbour rule, on the same random roads: the
spread of the episode's ride^2 across roads, the paired difference, and how many episodes resolve that
difference at two standard errors, on independent roads and on the same roads. On mixed roads also with every
step over its own segment class's normaliser (``mixed per segment``: the training ride of
``benchmarks/front_per_class.py --ride segment``).

    python benchmarks/ride_noise.py [--classes C,D,mixed] [--roads 32] [--neighbour-hard 0.1] [--cpus 2]
                                    [--json docs/front/ride_noise.json]

Why it is asked (docs/FRONT.md, *The front per road class*): the class-specialised units trained on mixed roads
ride rougher as they train, while those trained on class D get softer. A mixed road is 25 m segments of random
classes A-D (``RHESEnv.mixed_segment``) under one passive normaliser from their mean roughness, so its episode
ride varies with the draw of segments far more than a class D road's does, which leaves a policy gradient
that must tell two nearby policies apart less to go on. That this is why those units drift is a hypothesis
the figures allow, not one they prove: held to each segment's own normaliser (``--ride segment``), the ride
spreads more still, and those units drifted as before.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from agents.controllers import ControllerSpec  # noqa: E402
from agents.front import CLASSES, ENV_ID, FRONT_ENV_KWARGS  # noqa: E402
from agents.harness import Episode, env_kwargs, run_episodes  # noqa: E402
from agents.reports.front import ride_noise_table  # noqa: E402

SEED = 900_000  # road seeds SEED + k: none of the study's selection, held-out or checkpoint roads
BASE_HARD = 0.25  # the residual policies' base: agents.baselines.SkyhookRule's defaults (hard 25 % open)


def rules(neighbour_hard: float) -> dict:
    """The base rule and its neighbour (hard opening ``neighbour_hard`` instead of 25 %)."""
    return {"rule": ControllerSpec.rule("SkyhookRule"),
            "neighbour": ControllerSpec.rule("SkyhookRule", hard_bypass=float(neighbour_hard))}


def dispersion(base: np.ndarray, other: np.ndarray) -> dict:
    """Episode ride^2 of two controllers on the same roads (arrays of rides): the base's mean and spread, the
    paired difference, and the episodes that resolve it at two standard errors (independent roads: the
    difference of two means, 8 s^2 / d^2 episodes each; the same roads: 4 s_d^2 / d^2)."""
    a, b = base ** 2, other ** 2
    d = b - a
    sd, sd_d, mean_d = float(a.std(ddof=1)), float(d.std(ddof=1)), float(d.mean())
    return {"roads": len(a), "ride": float(np.sqrt(a.mean())), "ride2_mean": float(a.mean()), "ride2_sd": sd,
            "ride2_cv": sd / float(a.mean()), "difference_mean": mean_d, "difference_sd": sd_d,
            "episodes_unpaired": 8.0 * sd ** 2 / mean_d ** 2 if mean_d else float("inf"),
            "episodes_paired": 4.0 * sd_d ** 2 / mean_d ** 2 if mean_d else float("inf")}


def segment_rides(spec: ControllerSpec, roads: int) -> np.ndarray:
    """Each mixed road's episode ride with every step over its own segment class's normaliser
    (``agents.front.segment_normalisers``, the training ride of ``--ride segment``), not over the road's one
    pair: one env, step by step, as the constraint sees the steps."""
    from ride_by_segment import segment_steps

    from agents.front import segment_normalisers
    from agents.harness import build

    refs = segment_normalisers(FRONT_ENV_KWARGS)
    steps = segment_steps(lambda env: build(spec, env), roads, seed=SEED)
    return np.array([np.sqrt(np.mean(a2 / np.array([refs[c] for c in classes]) ** 2)) for classes, a2 in steps])


def measure(classes, roads: int, neighbour_hard: float, cpus: int, progress: bool = True) -> dict:
    """``dispersion`` per class, and on mixed roads also over the segments' normalisers (``mixed per segment``)."""
    specs = rules(neighbour_hard)
    kw = env_kwargs(**FRONT_ENV_KWARGS)
    eps = [Episode(ENV_ID, spec, c, 10.0, SEED + k, kw) for spec in specs.values() for c in classes
           for k in range(roads)]
    recs = run_episodes(eps, cpus, progress, desc="ride noise")
    out = {}
    for c in classes:
        ride = {name: np.array([r.ride_vs_passive for r in recs if r.road_class == c and r.controller == spec.name])
                for name, spec in specs.items()}
        out[c] = dispersion(ride["rule"], ride["neighbour"])
    if "mixed" in classes:
        out["mixed per segment"] = dispersion(*(segment_rides(specs[n], roads) for n in ("rule", "neighbour")))
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--classes", default="C,D,mixed", help="road classes, comma-separated (of A-D and mixed)")
    ap.add_argument("--roads", type=int, default=32, help="random roads per class (at least 3)")
    ap.add_argument("--neighbour-hard", type=float, default=0.1,
                    help="the neighbour rule's hard bypass opening [-] (the base's: 0.25)")
    ap.add_argument("--cpus", type=int, default=2)
    ap.add_argument("--json", default=None, help="also write the figures here")
    ap.add_argument("--no-progress", action="store_true")
    args = ap.parse_args(argv)
    classes = [c.strip() for c in args.classes.split(",") if c.strip()]
    for c in classes:
        if c not in CLASSES:
            ap.error(f"--classes: {c!r} is not one of {', '.join(CLASSES)}")
    if not classes:
        ap.error("--classes names no class")
    if args.roads < 3:
        ap.error(f"--roads {args.roads} is outside its valid range [3, inf)")
    if not 0.0 <= args.neighbour_hard <= 1.0 or args.neighbour_hard == BASE_HARD:
        ap.error(f"--neighbour-hard {args.neighbour_hard:g} is outside its valid range [0, 1] without "
                 f"{BASE_HARD:g} (the base rule's own)")
    if args.cpus < 1:
        ap.error(f"--cpus {args.cpus} is outside its valid range [1, inf)")
    if args.json and not Path(args.json).parent.is_dir():
        ap.error(f"--json = {args.json!r}: the folder {str(Path(args.json).parent)!r} does not exist")
    out = measure(classes, args.roads, args.neighbour_hard, args.cpus, not args.no_progress)
    print(f"the skyhook rule (hard {BASE_HARD:g}) and its neighbour (hard {args.neighbour_hard:g}), "
          f"{args.roads} roads a class at 10 m/s (seeds {SEED}+k), ride in the env's normaliser:")
    print("\n".join(ride_noise_table(out)))
    if args.json:
        command = "python benchmarks/ride_noise.py " + " ".join(argv if argv is not None else sys.argv[1:])
        Path(args.json).write_text(json.dumps({"command": command.strip(), "seed": SEED,
                                               "neighbour_hard": args.neighbour_hard, "classes": out},
                                              indent=1) + "\n")
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
