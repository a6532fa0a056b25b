"""Where ``python train.py``'s wall time goes: the rollouts (the env's step, the policy's forward pass, the
periodic evaluations) and the updates.

    python benchmarks/train_time.py [--timesteps 1003520] [--markdown PATH] [-- TRAIN_ARGS ...]

Runs ``train.py`` in this process (its defaults: PPO on ``RHESSemiActive-v0``, the shipped recipe; anything
after ``--`` is passed on, e.g. ``-- --algo sac``) with timers around stable-baselines3's phases:
``collect_rollouts`` (with the evaluations the callback runs inside it), ``train`` (the update: PPO's epochs
of minibatch gradient steps, SAC's gradient steps), ``VecNormalize.step_wait`` (the batched env and every
wrapper below it) and the policy's forward pass while collecting. Then the bound that follows: the wall time
with the update taking no time at all, as a ratio to the measured one. Run it alone on the machine: the
figures are wall time. A timer costs about a microsecond a call, small beside the phases it times.
"""

from __future__ import annotations

import argparse
import platform
import runpy
import sys
import time
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def timed_phases():
    """Wrap SB3's phases with timers; the totals [s] and call counts, filled as they run."""
    from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm
    from stable_baselines3.common.on_policy_algorithm import OnPolicyAlgorithm
    from stable_baselines3.common.policies import ActorCriticPolicy
    from stable_baselines3.common.vec_env import VecNormalize
    from stable_baselines3.ppo import PPO
    from stable_baselines3.sac import SAC

    import agents.training as training

    totals, calls = defaultdict(float), defaultdict(int)

    def wrap(owner, name, phase):
        inner = getattr(owner, name)

        def timed(*args, **kwargs):
            t = time.perf_counter()
            try:
                return inner(*args, **kwargs)
            finally:
                totals[phase] += time.perf_counter() - t
                calls[phase] += 1

        setattr(owner, name, timed)

    wrap(PPO, "train", "update")
    wrap(SAC, "train", "update")
    wrap(OnPolicyAlgorithm, "collect_rollouts", "rollouts")
    wrap(OffPolicyAlgorithm, "collect_rollouts", "rollouts")
    wrap(VecNormalize, "step_wait", "env step")
    wrap(ActorCriticPolicy, "forward", "policy forward")
    wrap(training, "evaluate_on_roads", "evaluations")
    return totals, calls


PHASES = (("rollouts", "collecting rollouts (with the evaluations due during them)"),
          ("env step", "- in it, the env's step (VecNormalize and below)"),
          ("policy forward", "- in it, the policy's forward pass (PPO)"),
          ("evaluations", "the periodic evaluations (during the rollouts, and after the last)"),
          ("update", "the updates"))


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    train_args = argv[argv.index("--") + 1:] if "--" in argv else []
    argv = argv[: argv.index("--")] if "--" in argv else argv
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--timesteps", type=int, default=1_003_520, help="env steps (default: 245 PPO rollouts)")
    ap.add_argument("--log-dir", default=None, help="where the run goes (default: a temporary folder)")
    ap.add_argument("--markdown", metavar="PATH", help="write the table as markdown")
    args = ap.parse_args(argv)
    if args.timesteps < 1:
        raise SystemExit(f"--timesteps = {args.timesteps} is outside its valid range [1, inf)")
    import tempfile

    sys.path.insert(0, str(ROOT))
    totals, calls = timed_phases()
    with tempfile.TemporaryDirectory() as tmp:
        sys.argv = ["train.py", "--timesteps", str(args.timesteps), "--no-progress", "--log-dir",
                    args.log_dir or tmp, *train_args]
        t0 = time.perf_counter()
        try:
            runpy.run_path(str(ROOT / "train.py"), run_name="__main__")
        except SystemExit as e:
            if e.code not in (0, None):
                raise
        wall = time.perf_counter() - t0
    lines = ["| phase | wall time [s] | share | calls |", "|---|---:|---:|---:|"]
    lines.append(f"| the whole run (imports, set-up, saving included) | {wall:.1f} | 100 % | 1 |")
    for key, label in PHASES:
        if calls[key]:
            lines.append(f"| {label} | {totals[key]:.1f} | {100 * totals[key] / wall:.1f} % | {calls[key]:,} |")
    rest = wall - totals["update"]
    import rhes_gym

    text = "\n".join(lines) + (
        f"\n\nWith updates that took no time the run would take {rest:.1f} s: {wall / rest:.2f} x faster at most."
        f"\n\n`python benchmarks/train_time.py --timesteps {args.timesteps}"
        + (" -- " + " ".join(train_args) if train_args else "") + f"`, {time.strftime('%Y-%m-%d')}, "
        f"{platform.machine()}, rhes-gym {rhes_gym.__version__}.")
    print(text)
    if args.markdown:
        Path(args.markdown).write_text(text + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
