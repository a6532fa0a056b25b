"""Copy a trained run into ``agents/pretrained/<env_id>/<algo>/``: ``python -m agents.ship RUN_DIR [--final]``.

Ships the best model of the run (``--final``: the final one) with its observation normaliser and the run's
``config.yml``, and writes ``record.yml``: the deterministic episode reward on one held-out road, which
``tests/test_agents.py`` checks the shipped model reproduces.
"""

from __future__ import annotations

import argparse
import shutil
from pathlib import Path

import yaml

from .controllers import ControllerSpec
from .harness import HELD_OUT_SEED, Episode, run_episode
from .models import PRETRAINED

RECORD_ROAD = {"road_class": "C", "speed": 10.0, "seed": HELD_OUT_SEED}


def ship(run_dir, final: bool = False, dest_root: Path = PRETRAINED) -> Path:
    run_dir = Path(run_dir)
    cfg_path = run_dir / "config.yml"
    if not cfg_path.is_file():
        raise FileNotFoundError(f"run_dir = {str(run_dir)!r} has no config.yml (not a train.py run)")
    cfg = yaml.safe_load(cfg_path.read_text())
    stem = "final_model" if final else "best_model"
    dest = dest_root / cfg["env_id"] / cfg["algo"]
    dest.mkdir(parents=True, exist_ok=True)
    shutil.copy(run_dir / f"{stem}.zip", dest / "model.zip")
    norm = run_dir / f"{stem}.vecnormalize.pkl"
    if norm.exists():
        shutil.copy(norm, dest / "model.vecnormalize.pkl")
    cfg["shipped_from"] = {"run": run_dir.name, "model": stem}
    (dest / "config.yml").write_text(yaml.safe_dump(cfg, sort_keys=False))
    ep = Episode(cfg["env_id"], ControllerSpec.sb3(str(dest / "model.zip"), cfg["algo"]), **RECORD_ROAD)
    rec = run_episode(ep)
    record = {**RECORD_ROAD, "episode_reward": rec.reward, "mean_power_w": rec.mean_power_w,
              "rms_body_accel_mps2": rec.rms_body_accel_mps2}
    (dest / "record.yml").write_text(yaml.safe_dump(record, sort_keys=False))
    return dest


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("--final", action="store_true", help="ship the final model instead of the best")
    args = ap.parse_args(argv)
    dest = ship(args.run_dir, args.final)
    print(f"shipped {args.run_dir} -> {dest}: " + yaml.safe_dump(yaml.safe_load((dest / 'record.yml').read_text())))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
