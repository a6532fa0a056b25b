"""Ship a trained run as a controller: ``python -m agents.ship RUN_DIR [--final] [--dest agents/pretrained]``.

Copies the best model of a train.py run (``--final``: the final one) into rl-baselines3-zoo's layout,
``<dest>/<algo>/<env_id>_1/<env_id>.zip`` with ``<env_id>/{args.yml, config.yml, vecnormalize.pkl, run.yml}``
beside it (and the run's ``evaluations.csv`` and ``lagrange.csv``, its training trace, where it has them), and
writes ``<env_id>/record.yml``: the deterministic episode reward on one held-out road, which
``tests/test_agents.py`` checks the shipped model reproduces. ``rl_zoo3.enjoy -f <dest>`` plays it.

A policy replays its record bitwise only on a host whose torch dispatches to the same CPU kernels
(``agents.models.policy_host``); ``python -m agents.ship --re-record FOLDER`` plays every record under FOLDER on
this host and adds its reward to the record's ``replays``, so that the test checks this host to 1e-6 as well.
After a change of the simulator that moves episodes (said in the CHANGELOG), ``--remake FOLDER`` plays every
record under FOLDER again and writes it anew on this host, printing how far each moved.
"""

from __future__ import annotations

import argparse
import shutil
import sys
from pathlib import Path

import yaml

from .controllers import ControllerSpec
from .harness import HELD_OUT_SEED, Episode, env_kwargs, run_episode
from .models import PRETRAINED, _read_yaml, model_files, policy_host, recorded_rewards

RECORD_ROAD = {"road_class": "C", "speed": 10.0, "seed": HELD_OUT_SEED}
TRACES = ("evaluations.csv", "lagrange.csv")  # the periodic evaluations and, under a ride limit, the multiplier
TRAINING_ONLY = ("road_classes", "randomize")  # env kwargs of the training distribution, not of the record road
ROOT = Path(__file__).resolve().parents[1]


def run_params(run_dir: Path) -> tuple[dict, Path]:
    """A run's args.yml and its ``<env_id>/`` folder; a clear error if ``run_dir`` is not a run."""
    found = sorted(run_dir.glob("*/args.yml"))
    if len(found) != 1:
        raise FileNotFoundError(f"run_dir = {str(run_dir)!r} is not a train.py run (no <env_id>/args.yml in it)")
    return _read_yaml(found[0]), found[0].parent


def record_kwargs(args: dict) -> dict:
    """The env kwargs a model must be played with (its args.yml's, but the road classes of training: the record
    road fixes its class, and the nominal car: a record plays no ``randomize``), such as the front's
    ``opening_exponent``."""
    return {k: v for k, v in (args.get("env_kwargs") or {}).items() if k not in TRAINING_ONLY}


def _in_repo(path) -> str:
    """A path relative to the repository where it lies inside it (a shipped file names no machine's paths)."""
    full = Path(path).resolve()
    return (full.relative_to(ROOT) if full.is_relative_to(ROOT) else full).as_posix()


def ship(run_dir, final: bool = False, dest_root: Path = PRETRAINED, exp_id: int = 1) -> Path:
    """Ship ``run_dir`` under ``dest_root``; returns the shipped folder ``<dest_root>/<algo>/<env_id>_<exp_id>``
    (the zoo's ``--exp-id``)."""
    run_dir = Path(run_dir)
    args, params = run_params(run_dir)
    env_id, algo = args["env"], args["algo"]
    src_zip = run_dir / (f"{env_id}.zip" if final else "best_model.zip")
    src_norm = params / "vecnormalize.pkl" if final else run_dir / "best_model.vecnormalize.pkl"
    if not src_zip.is_file():
        raise FileNotFoundError(f"{src_zip} does not exist")
    dest = Path(dest_root) / algo / f"{env_id}_{int(exp_id)}"
    if dest.exists():
        shutil.rmtree(dest)
    (dest / env_id).mkdir(parents=True)
    shutil.copy(src_zip, dest / f"{env_id}.zip")
    if src_norm.exists():
        shutil.copy(src_norm, dest / env_id / "vecnormalize.pkl")
    for name in ("args.yml", "config.yml"):
        shutil.copy(params / name, dest / env_id / name)
    for name in TRACES:  # the run's training trace, where it has one
        if (run_dir / name).is_file():
            shutil.copy(run_dir / name, dest / env_id / name)
    run = _read_yaml(params / "run.yml") if (params / "run.yml").is_file() else {}
    run["shipped_from"] = {"run": _in_repo(run_dir), "model": src_zip.name}
    if run.get("conf_file"):
        run["conf_file"] = _in_repo(run["conf_file"])
    (dest / env_id / "run.yml").write_text(yaml.safe_dump(run, sort_keys=False))
    kwargs = record_kwargs(args)
    ep = Episode(env_id, ControllerSpec.sb3(str(dest / f"{env_id}.zip"), algo), **RECORD_ROAD,
                 env_kwargs=env_kwargs(**kwargs))
    rec = run_episode(ep)
    record = {**RECORD_ROAD, **({"env_kwargs": kwargs} if kwargs else {}), "episode_reward": rec.reward,
              "mean_power_w": rec.mean_power_w, "rms_body_accel_mps2": rec.rms_body_accel_mps2,
              "host": policy_host()}
    (dest / env_id / "record.yml").write_text(yaml.safe_dump(record, sort_keys=False))
    return dest


def replay_record(zip_path: Path) -> tuple[dict, float]:
    """A shipped model's record and the episode reward it replays to on this host."""
    files = model_files(zip_path)
    record = _read_yaml(files.params_dir / "record.yml")
    ep = Episode(files.env_id, files.spec(), record["road_class"], record["speed"], record["seed"],
                 env_kwargs(**record.get("env_kwargs", {})))
    return record, run_episode(ep).reward


def re_record(root: Path) -> list[tuple[Path, float]]:
    """Every shipped model under ``root`` replayed on this host, its reward added to its record's ``replays``
    (a host the record already names must replay it to 1e-6: a ValueError says which model did not); the
    models with their relative difference from the reward first recorded."""
    host, out = policy_host(), []
    for rec_path in sorted(Path(root).rglob("record.yml")):
        zip_path = rec_path.parent.parent / f"{rec_path.parent.name}.zip"
        record, reward = replay_record(zip_path)
        known = recorded_rewards(record)
        if host in known and abs(reward - known[host]) > 1e-6 * max(1.0, abs(known[host])):
            raise ValueError(f"{zip_path} replays to {reward!r} on {host!r}, its record says {known[host]!r}: "
                             "the model or the simulator changed since it was recorded")
        if host not in known:
            record["replays"] = {**(record.get("replays") or {}), host: reward}
            rec_path.write_text(yaml.safe_dump(record, sort_keys=False))
        out.append((zip_path, abs(reward - record["episode_reward"]) / max(1.0, abs(record["episode_reward"]))))
    return out


def remake(root: Path) -> list[tuple[Path, float]]:
    """Every shipped record under ``root`` played again with its env kwargs on this simulator and host, and
    written anew (its earlier hosts' ``replays`` dropped: they replayed the simulator before); the models with
    the relative change of their reward."""
    out = []
    for rec_path in sorted(Path(root).rglob("record.yml")):
        zip_path = rec_path.parent.parent / f"{rec_path.parent.name}.zip"
        files = model_files(zip_path)
        old = _read_yaml(rec_path)
        ep = Episode(files.env_id, files.spec(), old["road_class"], old["speed"], old["seed"],
                     env_kwargs(**old.get("env_kwargs", {})))
        rec = run_episode(ep)
        record = {k: old[k] for k in ("road_class", "speed", "seed", "env_kwargs") if k in old}
        record.update({"episode_reward": rec.reward, "mean_power_w": rec.mean_power_w,
                       "rms_body_accel_mps2": rec.rms_body_accel_mps2, "host": policy_host()})
        rec_path.write_text(yaml.safe_dump(record, sort_keys=False))
        out.append((zip_path, abs(rec.reward - old["episode_reward"]) / max(1.0, abs(old["episode_reward"]))))
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir", nargs="?", help="the train.py run to ship")
    ap.add_argument("--final", action="store_true", help="ship the final model instead of the best")
    ap.add_argument("--dest", default=str(PRETRAINED), help="folder of shipped models (default agents/pretrained)")
    again = ap.add_mutually_exclusive_group()
    again.add_argument("--re-record", metavar="FOLDER", help="replay every shipped record under FOLDER on this host "
                       "and add its reward to the record (instead of shipping a run)")
    again.add_argument("--remake", metavar="FOLDER", help="play every shipped record under FOLDER again and write "
                       "it anew on this host, after a change of the simulator (instead of shipping a run)")
    args = ap.parse_args(argv)
    for flag, folder, action, what in (("--re-record", args.re_record, re_record, "first recorded"),
                                       ("--remake", args.remake, remake, "recorded before")):
        if folder is None:
            continue
        if not Path(folder).is_dir():
            ap.error(f"{flag} {folder!r} is not a folder")
        rows = action(Path(folder))
        for path, rel in rows:
            print(f"{rel:9.2e}  {path}")
        worst = max((r for _, r in rows), default=0.0)
        print(f"{len(rows)} records replayed on {policy_host()}; largest relative difference from the reward "
              f"{what}: {worst:.2e}")
        return 0
    if args.run_dir is None:
        ap.error("give the run folder to ship (or --re-record FOLDER, or --remake FOLDER)")
    try:
        dest = ship(args.run_dir, args.final, Path(args.dest))
    except FileNotFoundError as exc:
        print(f"agents.ship: error: {exc}", file=sys.stderr)
        return 2
    env_id = dest.name.rsplit("_", 1)[0]
    print(f"shipped {args.run_dir} -> {dest}: " + yaml.safe_dump(_read_yaml(dest / env_id / "record.yml")))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
