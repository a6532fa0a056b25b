"""Train an SB3 controller on an RHES env: ``python train.py --help``.

    python train.py                                   # PPO on RHESSemiActive-v0, the shipped recipe
    python train.py --env RHES-v0 --algo sac --timesteps 100000 --seed 1 --n-envs 8 --log-dir runs/
    python train.py --road-classes BC --speed 8 15 --comfort-weight 2.0
    python train.py --ride-limit 1.0 --road-classes C   # the most power at a ride no rougher than passive
    python train.py --ride-limit 1.0 1.1 1.2 1.3 --road-classes C   # one policy, the limit an input

Writes a run in rl-baselines3-zoo's layout, ``<log-dir>/<algo>/<env>_<n>/`` (n counts up): best_model.zip
(the best on the periodic evaluation) with its observation normaliser, ``<env>.zip`` (the final model), the
``<env>/`` folder (args.yml, config.yml and vecnormalize.pkl as the zoo writes them, run.yml: the resolved
configuration), evaluations.csv and TensorBoard logs (``tb/``); ``rl_zoo3.enjoy -f <log-dir>`` plays it. The
logic lives in ``agents/training.py``; hyperparameters in ``agents/hyperparams/{ppo,sac}.yml``.
"""

from __future__ import annotations

import argparse
import sys


def parse_args(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--env", default="RHESSemiActive-v0", help="env id (default RHESSemiActive-v0)")
    ap.add_argument("--algo", default="ppo", choices=["ppo", "sac"])
    ap.add_argument("--timesteps", type=int, default=None, help="env steps (default: the hyperparameter file's)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--n-envs", type=int, default=None, help="parallel envs (default: the hyperparameter file's)")
    ap.add_argument("--log-dir", default="runs")
    ap.add_argument("--run-name", default=None, help="run folder name under <log-dir>/<algo>/ (default <env>_<n>)")
    ap.add_argument("--conf-file", default=None, metavar="PATH",
                    help="hyperparameter file (default agents/hyperparams/<algo>.yml; the zoo's format)")
    ap.add_argument("--ride-limit", type=float, nargs="+", default=None, metavar="L",
                    help="train for the most power at a ride of at most L times the passive damper's RMS body "
                    "acceleration on the training classes' roads: a residual on the best skyhook-ADD rule at L, a "
                    "PID Lagrangian multiplier, the best model the most power within L (agents/ride_limit.py; "
                    "hyperparameters agents/hyperparams/ride_limit/<algo>.yml). Several limits (e.g. 1.0 1.1 1.2 "
                    "1.3): one policy that takes the limit as an input, for all of them (agents/conditioned.py)")
    ap.add_argument("--no-progress", action="store_true", help="no progress bar")
    ap.add_argument("--max-minutes", type=float, default=None, help="stop training after this much wall time [min]")
    ap.add_argument("--hyperparams", nargs="+", default=[], metavar="KEY=VALUE",
                    help="override hyperparameters of the yml file, VALUE parsed as YAML (e.g. n_steps=128)")
    g = ap.add_argument_group("env kwargs (default: the registered env's)")
    g.add_argument("--road-classes", default=None, help="ISO classes to draw from: BCD, mixed, or a comma list such as A,B,C,D,mixed")
    g.add_argument("--speed", type=float, nargs="+", default=None, help="speed [m/s], or a low high range")
    g.add_argument("--comfort-weight", type=float, default=None)
    g.add_argument("--power-weight", type=float, default=None)
    g.add_argument("--reward-mode", choices=["weighted", "constrained"], default=None)
    g.add_argument("--comfort-limit", type=float, default=None, help="ride limit over the passive damper's RMS")
    g.add_argument("--sensors", choices=["full", "car"], default=None)
    g.add_argument("--obs-noise", type=float, default=None)
    g.add_argument("--env-kwarg", action="append", default=[], metavar="KEY=VALUE",
                   help="any other env kwarg, VALUE parsed as YAML (repeatable)")
    return ap.parse_args(argv)


def _pairs(items, flag) -> dict:
    from agents.training import key_values

    try:
        return key_values(items, flag)
    except ValueError as exc:
        raise SystemExit(str(exc)) from None


def env_kwargs_from(args) -> dict:

    kw = {}
    if args.road_classes is not None:  # "BCD", "mixed", or a comma list such as "A,B,C,D,mixed"
        rc = args.road_classes
        kw["road_classes"] = rc.split(",") if "," in rc else rc
    if args.speed is not None:
        if len(args.speed) > 2:
            raise SystemExit(f"--speed takes one value or a low high pair, got {args.speed}")
        kw["speed"] = args.speed[0] if len(args.speed) == 1 else list(args.speed)
    for name in ("comfort_weight", "power_weight", "reward_mode", "comfort_limit", "sensors", "obs_noise"):
        v = getattr(args, name)
        if v is not None:
            kw[name] = v
    kw.update(_pairs(args.env_kwarg, "--env-kwarg"))
    return kw


def main(argv=None) -> int:
    args = parse_args(argv)
    from agents.training import train

    try:
        run_dir = train(args.env, args.algo, args.timesteps, args.seed, args.n_envs, args.log_dir,
                        env_kwargs_from(args), _pairs(args.hyperparams, "--hyperparams"),
                        progress=not args.no_progress, run_name=args.run_name, conf_file=args.conf_file,
                        max_minutes=args.max_minutes, ride_limit=args.ride_limit)
    except (ValueError, TypeError, FileNotFoundError) as exc:
        print(f"train.py: error: {exc}", file=sys.stderr)
        return 2
    print(f"trained: {run_dir} (best_model.zip, {args.env}.zip, {args.env}/, evaluations.csv, tb/)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
