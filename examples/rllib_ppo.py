"""PPO in RLlib on ``"rhes_gym:RHES-v0"``: several env runners, each stepping a batched env in one compiled call,
and a callback that logs power and ride so that runs and sweeps compare on physical figures.

    pip install torch==2.13.0 && pip install -e ".[rllib]"     # RLlib pins gymnasium 1.2.2: its own venv
    python examples/rllib_ppo.py --iterations 20 --env-runners 2 --envs-per-runner 32

RLlib's env runners call ``gym.make_vec(id, num_envs, vectorization_mode=...)``. With
``gym_env_vectorize_mode="vector_entry_point"`` that returns ``rhes_gym.vector.RHESVectorEnv``, whose
next-step autoreset is what RLlib expects. The id is module-qualified (``"rhes_gym:RHES-v0"``) so that every
Ray worker imports ``rhes_gym`` and finds it registered; the bare ``"RHES-v0"`` exists only in the driver.
See docs/SCALING.md.
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np
from ray.rllib.algorithms.ppo import PPOConfig
from ray.rllib.callbacks.callbacks import RLlibCallback


class PhysicalMetrics(RLlibCallback):
    """Logs each finished episode's mean regenerated power [W] and its RMS body acceleration over the passive
    damper's on the same road (``ride_vs_passive``, 1 = passive): figures that mean the same whatever the
    reward's weights, unlike the episode return."""

    def on_episode_end(self, *, episode, prev_episode_chunks=None, metrics_logger=None, **kwargs):
        infos = [i for chunk in [*(prev_episode_chunks or []), episode] for i in chunk.get_infos()]
        steps = [i for i in infos if "power_w" in i]  # the reset's info has no step figures
        if not steps or metrics_logger is None:
            return
        power = float(np.mean([i["power_w"] for i in steps]))
        accel = math.sqrt(float(np.mean([i["body_accel_rms_mps2"] ** 2 for i in steps])))
        metrics_logger.log_value("power_w", power, reduce="mean")
        metrics_logger.log_value("ride_vs_passive", accel / steps[-1]["passive_accel_rms_mps2"], reduce="mean")


def config(env_id: str = "rhes_gym:RHES-v0", env_runners: int = 2, envs_per_runner: int = 32,
           env_config: dict | None = None, seed: int = 0) -> PPOConfig:
    """The PPO config: ``env_runners`` runners of ``envs_per_runner`` cars each (one compiled call per step,
    one thread per runner so that the runners share the cores)."""
    return (
        PPOConfig()
        .environment(env_id, env_config={"num_threads": 1, **(env_config or {})})
        .env_runners(num_env_runners=env_runners, num_envs_per_env_runner=envs_per_runner,
                     gym_env_vectorize_mode="vector_entry_point", rollout_fragment_length=64)
        .training(train_batch_size_per_learner=env_runners * envs_per_runner * 64,
                  minibatch_size=min(1024, env_runners * envs_per_runner * 64),
                  num_epochs=10, lr=1e-3, gamma=0.99, lambda_=0.95)
        .callbacks(PhysicalMetrics)
        .debugging(seed=seed)
    )


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--env", default="rhes_gym:RHES-v0")
    ap.add_argument("--iterations", type=int, default=20)
    ap.add_argument("--env-runners", type=int, default=2)
    ap.add_argument("--envs-per-runner", type=int, default=32)
    ap.add_argument("--episode-length", type=float, default=100.0, help="env kwarg episode_length [m]")
    args = ap.parse_args(argv)
    import ray

    ray.init(num_cpus=max(2, args.env_runners + 1), include_dashboard=False, log_to_driver=False)
    algo = config(args.env, args.env_runners, args.envs_per_runner,
                  {"episode_length": args.episode_length}).build_algo()
    t0 = time.time()
    print(f"{'iter':>4s} {'env steps':>10s} {'wall s':>7s} {'return':>9s} {'power W':>8s} {'ride/passive':>12s}")
    for k in range(args.iterations):
        res = algo.train()
        runners = res["env_runners"]
        print(f"{k + 1:4d} {runners.get('num_env_steps_sampled_lifetime', 0):10.0f} {time.time() - t0:7.1f} "
              f"{runners.get('episode_return_mean', float('nan')):9.2f} {runners.get('power_w', float('nan')):8.3f} "
              f"{runners.get('ride_vs_passive', float('nan')):12.3f}")
    algo.stop()
    ray.shutdown()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
