"""Learning curves of the training set-up before and after the batched engine: reward against wall time.

    python benchmarks/learning_curves.py                       # PPO and SAC, old and new, 3 seeds each (~70 min)
    python benchmarks/learning_curves.py --plot-only           # redraw from the runs already there

Each run is ``python train.py`` (alone on the machine: run nothing else beside it, the x axis is wall time) on
``RHESSemiActive-v0``: "new" with ``agents/hyperparams/<algo>.yml`` (the batched engine), "old" with
``benchmarks/learning_curves/before_<algo>.yml`` (rhes-gym 0.1's recipe on SB3's DummyVecEnv), and
"scratch" with ``benchmarks/learning_curves/scratch_<algo>.yml`` (the batched recipe before the policy's action
became a correction to a rule's: SAC's to the skyhook rule's, PPO's to the skyhook-ADD rule's). All evaluate on the same 8 fixed roads (classes A, B, C, D and mixed;
``eval_classes``), so their rewards compare. A run whose folder already holds ``run.yml`` with a wall time is
not trained again; a curve in ``--json`` whose run folder is not there (another machine's, or an earlier
sitting's) is kept as it is. Writes the figure and a JSON of every curve; ``--markdown`` prints the table for
docs/PERFORMANCE.md.
"""

from __future__ import annotations

import argparse
import csv
import json
import subprocess
import sys
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
EVAL_CLASSES = "eval_classes=[A,B,C,D,mixed]"


CONF_FILES = {"old": "before_{algo}.yml", "scratch": "scratch_{algo}.yml"}  # "new": agents/hyperparams
SETUPS = ("old", "scratch", "new")
COLORS = {"old": "0.55", "scratch": "C1", "new": "C0"}
LABELS = {"old": "old set-up (0.1)", "scratch": "batched, from scratch", "new": "new set-up"}


def setups_of(algo: str, setups) -> list[str]:
    """The set-ups among ``setups`` that ``algo`` has a recipe for."""
    here = ROOT / "benchmarks" / "learning_curves"
    return [s for s in setups if s not in CONF_FILES or (here / CONF_FILES[s].format(algo=algo)).is_file()]


def run_one(log_dir: Path, algo: str, setup: str, seed: int, max_minutes: float | None) -> Path:
    run = log_dir / algo / f"{setup}_s{seed}"
    done = run / "RHESSemiActive-v0" / "run.yml"
    if done.is_file() and "wall_time_s" in (yaml.safe_load(done.read_text()) or {}):
        print(f"{algo} {setup} seed {seed}: there already ({run})", flush=True)
        return run
    cmd = [sys.executable, str(ROOT / "train.py"), "--algo", algo, "--seed", str(seed), "--log-dir", str(log_dir),
           "--run-name", run.name, "--no-progress", "--hyperparams", EVAL_CLASSES]
    if setup in CONF_FILES:
        cmd += ["--conf-file", str(ROOT / "benchmarks" / "learning_curves" / CONF_FILES[setup].format(algo=algo))]
    if max_minutes:
        cmd += ["--max-minutes", str(max_minutes)]
    print(f"{algo} {setup} seed {seed}: {' '.join(cmd[1:])}", flush=True)
    t0 = time.time()
    subprocess.run(cmd, check=True, cwd=ROOT)
    print(f"  {time.time() - t0:.0f} s", flush=True)
    return run


def read_curve(run: Path) -> dict:
    with open(run / "evaluations.csv") as f:
        rows = list(csv.DictReader(f))
    cfg = yaml.safe_load((run / "RHESSemiActive-v0" / "run.yml").read_text())
    return {"wall_s": [float(r["wall_s"]) for r in rows], "timesteps": [int(r["timesteps"]) for r in rows],
            "mean_reward": [float(r["mean_reward"]) for r in rows], "total_wall_s": cfg.get("wall_time_s"),
            "trained_timesteps": cfg.get("trained_timesteps", cfg.get("timesteps")), "n_envs": cfg.get("n_envs"),
            "vec_env": cfg["hyperparams"].get("vec_env"), "residual": bool(cfg["hyperparams"].get("env_wrapper"))}


def gather(json_path: Path, log_dir: Path, algos, setups, seeds: int) -> dict:
    """The curves of the complete runs in ``log_dir``, over those already in ``json_path`` (a curve whose run
    folder is not there, another machine's or an earlier sitting's, is kept as it is)."""
    curves: dict = json.loads(json_path.read_text())["curves"] if json_path.is_file() else {}
    for algo in algos:
        for setup in setups_of(algo, setups):
            for seed in range(seeds):
                run = log_dir / algo / f"{setup}_s{seed}"
                cfg = run / "RHESSemiActive-v0" / "run.yml"
                if cfg.is_file() and "wall_time_s" in (yaml.safe_load(cfg.read_text()) or {}):  # complete runs
                    curves.setdefault(algo, {}).setdefault(setup, {})[str(seed)] = read_curve(run)
                elif str(seed) in curves.get(algo, {}).get(setup, {}):
                    print(f"{algo} {setup} seed {seed}: no run in {log_dir}, the curve in {json_path} kept")
    return curves


def references() -> dict:
    """Episode rewards of the baselines on the same 8 evaluation roads: {name: mean reward}."""
    import gymnasium as gym

    sys.path.insert(0, str(ROOT))
    import rhes_gym  # noqa: F401
    from agents.controllers import ControllerSpec, evaluation_heuristics
    from agents.harness import build, play
    from agents.training import eval_roads

    # the skyhook rules as evaluate.py scores them (the mode of RHESSemiActive-v0)
    rules = [s for s in evaluation_heuristics("load+bypass") if s.factory in ("SkyhookRule", "SkyhookADDRule")]
    out = {}
    for spec in (ControllerSpec.fixed(load=200.0, bypass=0.5), *rules, ControllerSpec.passive()):
        env = gym.make("RHESSemiActive-v0", **({"damper": "passive"} if spec.family == "passive" else {}))
        roads = eval_roads(env, 8, ["A", "B", "C", "D", "mixed"])
        ctrl = build(spec, env)
        out[spec.name] = sum(play(env, ctrl, c, None, s)[0].reward for c, s in roads) / len(roads)
    return out


def plot(curves: dict, path: Path, refs: dict | None = None) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), sharey=True)
    for ax, algo in zip(axes, ("ppo", "sac")):
        for setup in SETUPS:
            for k, (seed, c) in enumerate(sorted(curves.get(algo, {}).get(setup, {}).items())):
                ax.plot([w / 60 for w in c["wall_s"]], c["mean_reward"], color=COLORS[setup], lw=1.2,
                        marker="o", ms=2.5, label=LABELS[setup] if k == 0 else None)
        ax.axvline(10, color="k", lw=0.6, ls=":")
        for (name, value), ls in zip((refs or {}).items(), ("--", "-.", (0, (5, 1, 1, 1, 1, 1)), ":")):
            color = ("tab:green" if name.startswith("fixed") else "tab:purple" if "ADD" in name
                     else "tab:red" if "sky" in name else "k")
            ax.axhline(value, color=color, lw=0.9, ls=ls, label=name)
        ax.set_title(algo.upper())
        ax.set_xlabel("wall time [min]")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("mean episode reward, 8 fixed roads (A-D, mixed)")
    fig.suptitle("RHESSemiActive-v0: evaluation reward against wall time, one line per seed", fontsize=10)
    handles = {}
    for ax in axes:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(lab, h)
    fig.legend(list(handles.values()), list(handles), loc="lower center", ncol=4, fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.13, 1, 1))
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=130)


def markdown(curves: dict) -> str:
    lines = ["| algorithm | set-up | seed | envs | steps trained | wall time [s] | best eval reward | at [s] |",
             "|---|---|---|---|---|---|---|---|"]
    for algo in ("ppo", "sac"):
        for setup in SETUPS:
            for seed, c in sorted(curves.get(algo, {}).get(setup, {}).items()):
                k = max(range(len(c["mean_reward"])), key=c["mean_reward"].__getitem__)
                what = "batched, from scratch" if setup == "scratch" else \
                    f"{setup} ({c['vec_env']}{', residual' if c.get('residual') else ''})"
                lines.append(f"| {algo.upper()} | {what} | {seed} | {c['n_envs']} | "
                             f"{c['trained_timesteps']:,} | {c['total_wall_s']:.0f} | {c['mean_reward'][k]:.1f} | "
                             f"{c['wall_s'][k]:.0f} |")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--algos", default="ppo,sac")
    ap.add_argument("--setups", default="new,old,scratch")
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--old-max-minutes", type=float, default=None,
                    help="stop each old-set-up run after this wall time [min] (default: its full budget)")
    ap.add_argument("--log-dir", default=str(ROOT / "runs" / "learning_curves"))
    ap.add_argument("--out", default=str(ROOT / "docs" / "figures" / "learning_curves.png"))
    ap.add_argument("--json", default=str(ROOT / "docs" / "learning_curves.json"))
    ap.add_argument("--plot-only", action="store_true")
    ap.add_argument("--markdown", action="store_true", help="print the table for docs/PERFORMANCE.md")
    args = ap.parse_args(argv)
    log_dir = Path(args.log_dir)
    algos, setups = args.algos.split(","), args.setups.split(",")
    if not args.plot_only:
        for seed in range(args.seeds):
            for algo in algos:
                for setup in setups_of(algo, setups):
                    run_one(log_dir, algo, setup, seed, args.old_max_minutes if setup == "old" else None)
    json_path = Path(args.json)
    curves = gather(json_path, log_dir, algos, setups, args.seeds)
    refs = references()
    plot(curves, Path(args.out), refs)
    json_path.write_text(json.dumps({"curves": curves, "references": refs}, indent=1))
    print(f"wrote {args.out} and {args.json}")
    if args.markdown:
        print(markdown(curves))
    return 0


if __name__ == "__main__":
    sys.exit(main())
