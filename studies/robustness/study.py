"""Robustness to the car: ``python -m studies.robustness.study`` writes ``docs/evaluation/ROBUSTNESS.md``.

The shipped SAC of ``RHESSemiActive-v0`` was trained on the nominal car. Is it still ahead of the fixed
setting on cars it has not seen, and does a SAC trained with ``randomize=`` (a new car every episode) do
better there? Every controller drives the same held-out roads with the same randomised cars: ``randomize=``
draws the car from the env's generator after the road, so the reset seed fixes both, whatever the controller
does. Differences are paired road by road (and car by car).

    python -m studies.robustness.study                       # score the shipped SAC and the shipped robust SAC
    python -m studies.robustness.study --train               # first train the robust SAC (train.py, ~4 min) and ship it
    python -m studies.robustness.study --seeds 2 --classes C --out /tmp/rob   # a quick look

The randomisation ranges (``RANGES``) are a passenger car's plausible spread: body mass from the driver alone
to a full load, tyre stiffness over the inflation range, the generator constant and the motor displacement of
neighbouring catalogue sizes.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

from agents.controllers import ControllerSpec
from agents.harness import build, play
from agents.seeds import HELD_OUT_SEED, offset
from agents.models import PRETRAINED
from agents.stats import ci95, paired

from .report import markdown

ENV_ID = "RHESSemiActive-v0"
RANGES = {  # [unit]: the field's own unit in RHESParams
    "car__m_s": (300.0, 450.0),  # [kg] body mass (nominal 360)
    "car__k_t": (150e3, 210e3),  # [N/m] tyre stiffness (nominal 180e3)
    "generator__k_g": (0.25, 0.35),  # [V s/rad] generator constant (nominal 0.3)
    "motor__displacement": (5.0e-6, 6.5e-6),  # [m^3/rev] motor displacement (nominal 5.7 cc)
}
ROBUST_DIR = PRETRAINED / "robust"  # the shipped robust SAC: robust/sac/RHESSemiActive-v0_1/
SEED_OFFSET = offset("robustness")  # held-out roads of this study: HELD_OUT_SEED + SEED_OFFSET + k (not docs/evaluation's)


def controllers(robust_path: Path) -> list[ControllerSpec]:
    return [
        ControllerSpec.sb3(str(PRETRAINED / "sac" / f"{ENV_ID}_1"), "sac", label="SAC (nominal car)"),
        ControllerSpec.sb3(str(robust_path), "sac", label="SAC (randomised cars)"),
        ControllerSpec.fixed(load=200.0, bypass=0.5),
        ControllerSpec.rule("SkyhookRule", hard_load=200.0, soft_load=500.0, hard_bypass=0.25, soft_bypass=1.0),
        ControllerSpec.passive(),
    ]


def car_of(params) -> dict:
    """The randomised fields of an episode's car, {"car__m_s": value, ...}."""
    out = {}
    for key in RANGES:
        sub, name = key.split("__")
        out[key] = float(getattr(getattr(params, sub), name))
    return out


def score(specs, classes, seeds, progress=True) -> dict:
    """{controller: {class: [record dict per road]}} on randomised cars."""
    import gymnasium as gym
    from tqdm.auto import tqdm

    import rhes_gym  # noqa: F401

    out: dict = {}
    bar = tqdm(total=len(specs) * len(classes) * seeds, desc="robustness", unit="ep", disable=not progress)
    for spec in specs:
        kw = {"randomize": dict(RANGES)}
        if spec.family == "passive":
            kw["damper"] = "passive"
        env = gym.make(ENV_ID, **kw)
        ctrl = build(spec, env)
        for cls in classes:
            recs = out.setdefault(spec.name, {}).setdefault(cls, [])
            for k in range(seeds):
                rec, _ = play(env, ctrl, cls, 10.0, HELD_OUT_SEED + SEED_OFFSET + k, spec, ENV_ID)
                d = rec.to_dict()
                d["car"] = car_of(env.unwrapped.episode_params)
                recs.append(d)
                bar.update()
        env.close()
    bar.close()
    return out


def summary(results: dict, classes) -> list[dict]:
    rows = []
    ref = "SAC (nominal car)"
    fixed = next(n for n in results if n.startswith("fixed"))
    for cls in classes:
        for name, by_cls in results.items():
            recs = by_cls[cls]
            rw = [r["reward"] for r in recs]
            row = {"controller": name, "road_class": cls, "episodes": len(recs), "mean_reward": float(np.mean(rw)),
                   "ci95_reward": ci95(rw), "mean_power_w": float(np.mean([r["mean_power_w"] for r in recs])),
                   "rms_body_accel_mps2": float(np.mean([r["rms_body_accel_mps2"] for r in recs])),
                   "end_stop_hits": int(sum(r["end_stop_hits"] for r in recs))}
            for other, key in ((fixed, "vs_fixed"), (ref, "vs_nominal_sac")):
                if other != name:
                    p = paired(rw, [r["reward"] for r in results[other][cls]])
                    row[key] = {"mean": p.mean, "ci95": p.ci95, "se": p.se}
            rows.append(row)
    return rows


def train_robust(timesteps: int | None, seed: int, log_dir: str, progress: bool = True) -> Path:
    from agents.ship import ship
    from agents.training import train

    run = train(ENV_ID, "sac", timesteps, seed, None, log_dir, {"randomize": {k: list(v) for k, v in RANGES.items()}},
                progress=progress, run_name=f"robust_sac_s{seed}")
    return ship(run, dest_root=ROBUST_DIR)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--train", action="store_true", help="train and ship the robust SAC first")
    ap.add_argument("--timesteps", type=int, default=None, help="its training steps (default: sac.yml's)")
    ap.add_argument("--log-dir", default="runs")
    ap.add_argument("--robust-model", default=str(ROBUST_DIR / "sac" / f"{ENV_ID}_1"))
    ap.add_argument("--classes", default="BC")
    ap.add_argument("--seeds", type=int, default=20, help="held-out roads (and cars) per class")
    ap.add_argument("--out", default="docs/evaluation")
    ap.add_argument("--no-progress", action="store_true")
    args = ap.parse_args(argv)
    command = "python -m studies.robustness.study " + " ".join(argv if argv is not None else sys.argv[1:])
    t0 = time.perf_counter()
    robust = Path(args.robust_model)
    if args.train:
        robust = train_robust(args.timesteps, 0, args.log_dir, progress=not args.no_progress)
    if not robust.exists():
        print(f"robustness: error: robust_model = {str(robust)!r} does not exist; run with --train first",
              file=sys.stderr)
        return 2
    classes = list(args.classes.replace(",", ""))
    specs = controllers(robust)
    t1 = time.perf_counter()
    results = score(specs, classes, args.seeds, progress=not args.no_progress)
    rows = summary(results, classes)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    from rhes_gym import __version__

    (out / "robustness.json").write_text(json.dumps({"rhes_gym_version": __version__, "ranges": RANGES, "summary": rows,
                                                     "records": results}, indent=1))
    text = markdown(rows, classes, args.seeds, time.perf_counter() - t1, command.strip(), ENV_ID, RANGES)
    (out / "ROBUSTNESS.md").write_text(text)
    print(text)
    print(f"wrote {out / 'ROBUSTNESS.md'} and {out / 'robustness.json'} ({time.perf_counter() - t0:.0f} s)")
    return 0 if all(math.isfinite(r["mean_reward"]) for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
