"""Where on a mixed road does a controller ride rough? On mixed roads (25 m segments of random classes A-D), each
controller's RMS body acceleration over the passive damper's on the same segments, per segment class, with each
class's share of the controller's acceleration energy, and pooled over the roads (the front study's ride).

    python benchmarks/ride_by_segment.py [--models runs/front_per_class/ppo/<run>/best_model.zip ...]
                                         [--roads 20] [--json docs/front/ride_by_segment.json]

The skyhook rule the residual policies start from is always played, and the passive damper as the reference.
Asked because the class-specialised units trained on mixed roads ride rougher as they train, and those trained
on class D alone ride softer on D but not on mixed roads (docs/FRONT.md, *How noisy the ride a policy trains
on is*). Each episode is played step by step on one env (a step's info names its segment's class).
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
from agents.front import ENV_ID, FRONT_ENV_KWARGS  # noqa: E402
from agents.reports.front import ride_by_segment_table  # noqa: E402

SEED = 910_000  # road seeds SEED + k: none of the study's selection, held-out or checkpoint roads
CLASSES = "ABCD"


def segment_steps(make, roads: int, seed: int = SEED, passive: bool = False) -> list[tuple[np.ndarray, np.ndarray]]:
    """Each of ``roads`` mixed roads (seeds ``seed`` + k) played step by step on one env: its steps' segment
    classes and mean square body accelerations [m^2/s^4] (each step's integral of a^2 over its length);
    ``make(env)`` builds the controller for the env, ``passive`` runs the env's passive damper."""
    import gymnasium as gym

    import rhes_gym  # noqa: F401

    kw = {**FRONT_ENV_KWARGS, "road_classes": "mixed", **({"damper": "passive"} if passive else {})}
    env = gym.make(ENV_ID, **kw)
    ctrl = make(env.unwrapped)
    out = []
    for k in range(roads):
        obs, _ = env.reset(seed=seed + k)
        classes, a2, done = [], [], False
        while not done:
            obs, _, term, trunc, info = env.step(ctrl.predict(obs)[0])
            classes.append(info["road_class"])
            a2.append(info["body_accel_rms_mps2"] ** 2)
            done = term or trunc
        out.append((np.array(classes), np.array(a2)))
    env.close()
    return out


def accel_by_class(make, roads: int, passive: bool = False) -> dict:
    """{class: the steps' mean square body acceleration [m^2/s^4] on that class's segments, and their count} over
    ``roads`` mixed roads (``segment_steps``)."""
    steps = segment_steps(make, roads, passive=passive)
    classes = np.concatenate([c for c, _ in steps])
    a2 = np.concatenate([a for _, a in steps])
    return {c: {"a2": float(a2[classes == c].mean()) if (classes == c).any() else float("nan"),
                "steps": int((classes == c).sum())} for c in CLASSES}


def rides(own: dict, passive: dict) -> dict:
    """Per class the ride over the passive damper's on the same segments and the class's share of the
    controller's acceleration energy; pooled, the ride over all steps."""
    energy = {c: own[c]["a2"] * own[c]["steps"] for c in CLASSES if own[c]["steps"]}
    total = sum(energy.values())
    pooled = np.sqrt(total / sum(passive[c]["a2"] * passive[c]["steps"] for c in energy))
    return {"pooled": float(pooled),
            "by_class": {c: {"ride": float(np.sqrt(own[c]["a2"] / passive[c]["a2"])), "share": energy[c] / total,
                             "steps": own[c]["steps"]} for c in energy}}


def measure(models, roads: int) -> dict:
    from agents.harness import build
    from agents.models import SB3Controller

    passive = accel_by_class(lambda env: build(ControllerSpec.passive(), env), roads, passive=True)
    rule = ControllerSpec.rule("SkyhookRule")
    out = {"skyhook rule (the residual base)": rides(accel_by_class(lambda env: build(rule, env), roads), passive)}
    for path in models:
        name = f"{Path(path).parent.name}/{Path(path).name}"
        out[name] = rides(accel_by_class(lambda env: SB3Controller(path, None, env), roads), passive)
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--models", nargs="*", default=[], help="SB3 model .zip files (train.py's run folders)")
    ap.add_argument("--roads", type=int, default=20, help="mixed roads (at least 1)")
    ap.add_argument("--json", default=None, help="also write the figures here")
    args = ap.parse_args(argv)
    if args.roads < 1:
        ap.error(f"--roads {args.roads} is outside its valid range [1, inf)")
    for m in args.models:
        if not Path(m).is_file():
            ap.error(f"--models: {m!r} does not exist")
    if args.json and not Path(args.json).parent.is_dir():
        ap.error(f"--json = {args.json!r}: the folder {str(Path(args.json).parent)!r} does not exist")
    out = measure(args.models, args.roads)
    print(f"{args.roads} mixed roads at 10 m/s (seeds {SEED}+k): ride over the passive damper's per segment class "
          "(the class's share of the controller's acceleration energy)")
    print("\n".join(ride_by_segment_table(out)))
    if args.json:
        command = "python benchmarks/ride_by_segment.py " + " ".join(argv if argv is not None else sys.argv[1:])
        Path(args.json).write_text(json.dumps({"command": command.strip(), "seed": SEED, "roads": args.roads,
                                               "controllers": out}, indent=1) + "\n")
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
