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

SEED = 910_000  # road seeds SEED + k: none of the study's selection, held-out or checkpoint roads
CLASSES = "ABCD"


def accel_by_class(make, roads: int, passive: bool = False) -> dict:
    """{class: the steps' mean square body acceleration [m^2/s^4] on that class's segments, and their count} over
    ``roads`` mixed roads; ``make(env)`` builds the controller for the env."""
    import gymnasium as gym

    import rhes_gym  # noqa: F401

    kw = {**FRONT_ENV_KWARGS, "road_classes": "mixed", **({"damper": "passive"} if passive else {})}
    env = gym.make(ENV_ID, **kw)
    ctrl = make(env.unwrapped)
    sums = {c: [0.0, 0] for c in CLASSES}
    for k in range(roads):
        obs, _ = env.reset(seed=SEED + k)
        done = False
        while not done:
            obs, _, term, trunc, info = env.step(ctrl.predict(obs)[0])
            s = sums[info["road_class"]]
            s[0] += info["body_accel_rms_mps2"] ** 2  # the step's integral of a^2 over its length
            s[1] += 1
            done = term or trunc
    env.close()
    return {c: {"a2": s[0] / s[1] if s[1] else float("nan"), "steps": s[1]} for c, s in sums.items()}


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
    print("| controller | pooled | " + " | ".join(CLASSES) + " |")
    print("|---|---|" + "---|" * len(CLASSES))
    for name, r in out.items():
        cells = [f"{r['by_class'][c]['ride']:.3f} ({100 * r['by_class'][c]['share']:.0f} %)"
                 if c in r["by_class"] else "-" for c in CLASSES]
        print(f"| {name} | {r['pooled']:.3f} | " + " | ".join(cells) + " |")
    if args.json:
        command = "python benchmarks/ride_by_segment.py " + " ".join(argv if argv is not None else sys.argv[1:])
        Path(args.json).write_text(json.dumps({"command": command.strip(), "seed": SEED, "roads": args.roads,
                                               "controllers": out}, indent=1) + "\n")
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
