"""Score RL controllers against fixed settings, heuristics and the passive damper: ``python evaluate.py --help``.

    python evaluate.py                                # the shipped controllers, on both env ids
    python evaluate.py --env RHESSemiActive-v0 --model runs/ppo/RHESSemiActive-v0_1    # a run: its best model
    python evaluate.py --json results.json --out figures/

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
    from agents import evaluation as E
    from agents.reports import evaluation as R

    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--env", nargs="+", default=list(E.ENV_IDS), help="env ids (default: both)")
    ap.add_argument("--model", nargs="+", default=None, metavar="PATH",
                    help="SB3 models (.zip) or run folders of train.py or rl-zoo3 (default: the shipped ones, agents/pretrained/)")
    ap.add_argument("--json", default=None, metavar="PATH", help="write every record here")
    ap.add_argument("--out", default="eval", help="folder for the figures (default eval/)")
    ap.add_argument("--seeds", type=int, default=20, help="held-out roads per class at 10 m/s (default 20)")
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


if __name__ == "__main__":
    sys.exit(main())
