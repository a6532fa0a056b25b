"""A Ray Tune sweep over the comfort weight, ranked by physics instead of by episode return.

    pip install torch==2.13.0 && pip install -e ".[rllib]"     # RLlib pins gymnasium 1.2.2: its own venv
    python examples/rllib_tune.py --weights 0.02 0.2 1.0 --iterations 10 --ride-limit 1.0

The episode return of ``power_weight * P/P_road - comfort_weight * (a/a_passive)^2`` scales with the comfort
weight (the passive damper scores about -1000 w per episode), so ranking the trials of a sweep over w by
return ranks them by w, not by how good they are. Each trial here logs, through ``rllib_ppo.PhysicalMetrics``,
its mean regenerated power [W] and its ride (RMS body acceleration over the passive damper's on the same
roads); the trials are then ranked by power among those within ``--ride-limit``: the question a user of a
regenerative suspension asks. See docs/SCALING.md.
"""

from __future__ import annotations

import argparse
import math
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from rllib_ppo import config  # noqa: E402  (the same PPO recipe and callback)


def rank_by_physics(trials: list[dict], ride_limit: float) -> list[dict]:
    """Trials (dicts with ``power_w`` and ``ride_vs_passive``) sorted best first: those within the ride limit
    by power, then the others by ride. Each gets ``feasible``."""
    for t in trials:
        t["feasible"] = math.isfinite(t["ride_vs_passive"]) and t["ride_vs_passive"] <= ride_limit
    def key(t):
        ride = t["ride_vs_passive"] if math.isfinite(t["ride_vs_passive"]) else math.inf
        return (not t["feasible"], -t["power_w"] if t["feasible"] else ride)

    return sorted(trials, key=key)


def last_logged(result, key: str) -> float:
    """A trial's last logged value of an env-runner metric (iterations in which no episode ended log none)."""
    df = result.metrics_dataframe
    col = f"env_runners/{key}"
    if df is not None and col in df and df[col].notna().any():
        return float(df[col].dropna().iloc[-1])
    return float((result.metrics or {}).get("env_runners", {}).get(key, math.nan))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--env", default="rhes_gym:RHES-v0")
    ap.add_argument("--weights", type=float, nargs="+", default=[0.02, 0.2, 1.0], help="comfort weights to sweep")
    ap.add_argument("--iterations", type=int, default=10, help="training iterations per trial")
    ap.add_argument("--envs-per-runner", type=int, default=16)
    ap.add_argument("--episode-length", type=float, default=100.0, help="env kwarg episode_length [m]")
    ap.add_argument("--ride-limit", type=float, default=1.0, help="RMS body acceleration over the passive damper's")
    ap.add_argument("--storage", default=None, help="Tune's results folder (default: a temporary one)")
    args = ap.parse_args(argv)
    import ray
    from ray import tune

    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    cfg = config(args.env, env_runners=1, envs_per_runner=args.envs_per_runner,
                 env_config={"episode_length": args.episode_length,
                             "comfort_weight": tune.grid_search(list(args.weights))})
    storage = args.storage or tempfile.mkdtemp(prefix="rhes_tune_")
    tuner = tune.Tuner(
        "PPO", param_space=cfg,
        tune_config=tune.TuneConfig(max_concurrent_trials=1),  # one trial at a time: 2 cores, 1 runner + learner
        run_config=tune.RunConfig(stop={"training_iteration": args.iterations}, storage_path=str(Path(storage).resolve()),
                                  verbose=0),
    )
    grid = tuner.fit()
    trials = []
    for res in grid:
        trials.append({"comfort_weight": res.config["env_config"]["comfort_weight"],
                       **{k: last_logged(res, key) for k, key in (("return", "episode_return_mean"),
                                                                  ("power_w", "power_w"),
                                                                  ("ride_vs_passive", "ride_vs_passive"))}})
    ray.shutdown()
    ranked = rank_by_physics(trials, args.ride_limit)
    print(f"{'rank':>4s} {'weight':>7s} {'return':>9s} {'power W':>8s} {'ride/passive':>12s}  within {args.ride_limit:g}")
    for k, t in enumerate(ranked, 1):
        print(f"{k:4d} {t['comfort_weight']:7.3g} {t['return']:9.2f} {t['power_w']:8.3f} {t['ride_vs_passive']:12.3f}  "
              f"{'yes' if t['feasible'] else 'no'}")
    by_return = max(trials, key=lambda t: t["return"])
    print(f"by episode return the sweep would pick w = {by_return['comfort_weight']:g}; by physics, "
          f"w = {ranked[0]['comfort_weight']:g}")
    return 0 if all(math.isfinite(t["power_w"]) for t in trials) else 1


if __name__ == "__main__":
    raise SystemExit(main())
