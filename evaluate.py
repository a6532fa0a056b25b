"""Score RL controllers against fixed settings, heuristics and the passive damper: ``python evaluate.py --help``.

    python evaluate.py                                # the shipped controllers, on both env ids
    python evaluate.py --env RHESSemiActive-v0 --model runs/ppo/RHESSemiActive-v0_1    # a run: its best model
    python evaluate.py --json results.json --out figures/
    python evaluate.py --at-ride 1.0 --model runs/ride_limit/ppo/C_1.0_s0 runs/ride_limit/ppo/C_1.0_s1 --road-classes C

``--at-ride L`` compares at equal ride instead (``agents/at_ride.py``): per class, each baseline family's (fixed
settings, skyhook, groundhook, skyhook-ADD, pressure rule) best member riding at or below L on selection roads,
scored with every model on held-out roads (100 a class, mixed roads 200, ``--seeds``), and each model's paired power
difference to each pick with its 95 % interval, and each family's front read at the model's own ride (is the model's
power more than its ride buys from the rules?); each ``--model`` flag is one unit, its paths its training seeds (a
zoo log folder counts every run in it). A limit-conditioned unit (``train.py --ride-limit L1 L2 ...``) is asked
``L``; with several units, each one's paired power difference to each other (a table, and ``vs_units`` in the JSON).
Writes ``at_ride_<L>.md`` and ``at_ride_<L>.png`` under ``--out``.

Every controller drives the same held-out roads: classes A-D, 20 roads each at 10 m/s and 5 at 20 m/s, and
40 mixed roads at 10 m/s (``--seeds``, ``--fast-seeds``, ``--mixed-seeds``). Prints one line per controller,
class and speed; draws power against comfort and time traces; ``--json`` writes every record. The logic
lives in ``agents/evaluation.py``, the report in ``agents/reports/evaluation.py``.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def main(argv=None) -> int:
    from agents import at_ride as A
    from agents import evaluation as E
    from agents.reports import evaluation as R

    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--env", nargs="+", default=list(E.ENV_IDS), help="env ids (default: both)")
    ap.add_argument("--model", nargs="+", action="append", default=None, metavar="PATH",
                    help="SB3 models (.zip) or run folders of train.py or rl-zoo3 (default: the shipped ones, "
                    "agents/pretrained/); with --at-ride, each --model flag is one unit of one or more runs")
    ap.add_argument("--at-ride", type=float, default=None, metavar="L",
                    help="compare at equal ride: each baseline family's best at a ride of at most L times the passive "
                    "damper's, and its front at each model's own ride, against the models, per road class "
                    "(--road-classes)")
    ap.add_argument("--road-classes", default="B,C,D,mixed",
                    help="with --at-ride: the classes, as BCD, mixed or a comma list (default B,C,D,mixed)")
    ap.add_argument("--selection-seeds", type=int, default=None,
                    help="with --at-ride: selection roads per class that pick each family's member (default "
                    f"{A.SELECTION_ROADS}; mixed roads twice as many)")
    ap.add_argument("--json", default=None, metavar="PATH", help="write every record here")
    ap.add_argument("--out", default="eval", help="folder for the figures (default eval/)")
    ap.add_argument("--seeds", type=int, default=None,
                    help=f"held-out roads per class at 10 m/s (default {E.SEEDS}; with --at-ride "
                    f"{A.HELD_OUT_ROADS}, mixed roads twice as many)")
    ap.add_argument("--fast-seeds", type=int, default=5, help="held-out roads per class at 20 m/s (default 5)")
    ap.add_argument("--mixed-seeds", type=int, default=40, help="held-out mixed roads at 10 m/s (default 40)")
    ap.add_argument("--train-seeds", type=int, default=5, help="training roads per class for the fixed sweep")
    ap.add_argument("--classes", default="ABCD")
    ap.add_argument("--workers", type=int, default=None, help="processes (default: all cores)")
    ap.add_argument("--env-kwarg", action="append", default=[], metavar="KEY=VALUE",
                    help="an env kwarg for every controller, VALUE parsed as YAML (repeatable); by default a model "
                    "is scored with the reward settings it was trained with, and so is every other controller")
    ap.add_argument("--no-progress", action="store_true")
    args = ap.parse_args(argv)
    import yaml

    overrides = {}
    for item in args.env_kwarg:
        key, sep, value = item.partition("=")
        if not sep or not key:
            ap.error(f"--env-kwarg {item!r} must be KEY=VALUE")
        overrides[key] = yaml.safe_load(value)
    if args.at_ride is not None:
        return _at_ride(ap, args, argv, overrides)
    args.seeds = E.SEEDS if args.seeds is None else args.seeds
    if args.model is not None:
        args.model = [p for group in args.model for p in group]
    for name in ("seeds", "fast_seeds", "mixed_seeds", "train_seeds"):
        v = getattr(args, name)
        lo = 1 if name in ("seeds", "train_seeds") else 0
        if v < lo:
            ap.error(f"--{name.replace('_', '-')} = {v} is outside its valid range [{lo}, inf)")
    models = None
    if args.model is not None:
        if len(args.env) != 1:
            ap.error("--model needs exactly one --env (the env the models were trained on)")
        models = {args.env[0]: args.model}
    try:
        result = E.evaluate(args.env, models, args.seeds, args.fast_seeds, args.mixed_seeds, args.train_seeds,
                            args.classes, args.workers, not args.no_progress, overrides=overrides)
    except (ValueError, TypeError, FileNotFoundError) as exc:
        print(f"evaluate.py: error: {exc}", file=sys.stderr)
        return 2
    for env_id in args.env:
        print(R.format_table(result["records"], env_id))
    print("\n".join(R.checks(result["records"])))
    command = "python evaluate.py " + " ".join(argv if argv is not None else sys.argv[1:])
    paths = R.write_outputs(result, Path(args.out), Path(args.json) if args.json else None, command.strip())
    print("\nwrote " + ", ".join(str(p) for p in paths))
    return 0


def _at_ride(ap, args, argv, overrides) -> int:
    from agents import at_ride as A
    from agents.reports import at_ride as R

    env_id = args.env[0] if len(args.env) == 1 else A.ENV_ID
    rc = args.road_classes  # "BCD", "mixed" or a comma list, as train.py takes it (rhes_gym.env.parse_road_classes)
    classes = rc.split(",") if "," in rc else rc
    try:
        held_out = A.HELD_OUT_ROADS if args.seeds is None else args.seeds
        selection = A.SELECTION_ROADS if args.selection_seeds is None else args.selection_seeds
        A.check_roads("--seeds", held_out)  # by the flags' names, before anything is played
        A.check_roads("--selection-seeds", selection)
        result = A.run(args.at_ride, args.model or [], env_id, classes, selection, held_out,
                       overrides or None, args.workers, not args.no_progress)
    except (ValueError, TypeError, FileNotFoundError) as exc:
        print(f"evaluate.py: error: {exc}", file=sys.stderr)
        return 2
    print(R.markdown(result))
    command = "python evaluate.py " + " ".join(argv if argv is not None else sys.argv[1:])
    paths = R.write(result, Path(args.out), Path(args.json) if args.json else None, command.strip())
    print("\nwrote " + ", ".join(str(p) for p in paths))
    return 0


if __name__ == "__main__":
    sys.exit(main())
