"""rl-baselines3-zoo, unchanged, on this project's files: it trains on agents/hyperparams/<algo>.yml for both
ids, plays every shipped model from agents/pretrained, and this project reads the zoo's runs back.

Marked ``zoo``: needs the ``[zoo]`` extra (``pip install -e ".[zoo]"``); ``.ci/run`` runs these with it."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.zoo
pytest.importorskip("rl_zoo3", reason="the [zoo] extra is not installed: pip install -e '.[zoo]'")

ROOT = Path(__file__).resolve().parent.parent
# one thread each for torch and numba: pytest runs a test per core, and a two-thread numba loop beside a busy
# core waits at every step for its descheduled thread (evaluate.py on the tiny set: 47 s instead of 24 s)
ENV = {**os.environ, "PYTHONPATH": str(ROOT), "OMP_NUM_THREADS": "1", "NUMBA_NUM_THREADS": "1"}
TINY = {"ppo": ["n_envs:2", "n_steps:64", "batch_size:64", "n_epochs:1"],
        "sac": ["n_envs:1", "learning_starts:50", "batch_size:32"]}


def zoo(*args, cwd):
    proc = subprocess.run([sys.executable, "-m", *args], cwd=cwd, env=ENV, capture_output=True, text=True,
                          timeout=600)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-3000:]
    return proc.stdout


@pytest.mark.parametrize("algo", ["ppo", "sac"])
@pytest.mark.parametrize("env_id", ["RHES-v0", "RHESSemiActive-v0"])
def test_the_zoo_trains_on_our_hyperparameter_files_and_we_read_its_run(algo, env_id, tmp_path):
    from agents.models import model_files

    zoo("rl_zoo3.train", "--algo", algo, "--env", env_id, "--gym-packages", "rhes_gym", "--conf-file",
        str(ROOT / "agents" / "hyperparams" / f"{algo}.yml"), "-n", "200", "--log-folder", str(tmp_path),
        "--eval-freq", "-1", "-params", *TINY[algo], cwd=tmp_path)
    run = tmp_path / algo / f"{env_id}_1"
    files = model_files(run / f"{env_id}.zip")
    assert (files.algo, files.env_id) == (algo, env_id)
    assert files.normaliser == run / env_id / "vecnormalize.pkl"  # the zoo's normaliser, found by our reader


@pytest.mark.parametrize("algo", ["ppo", "sac"])
@pytest.mark.parametrize("env_id", ["RHES-v0", "RHESSemiActive-v0"])
def test_the_zoo_plays_each_shipped_model(algo, env_id, tmp_path):
    out = zoo("rl_zoo3.enjoy", "--algo", algo, "--env", env_id, "--gym-packages", "rhes_gym", "-f",
              str(ROOT / "agents" / "pretrained"), "--no-render", "-n", "1100", cwd=tmp_path)
    assert f"pretrained/{algo}/{env_id}_1/{env_id}.zip" in out and "Loading running average" in out
    assert "Episode Length 1000" in out and "Mean reward" in out, out[-2000:]  # a whole episode played


# residuals on a rule or a fixed setting, which the zoo composes through the env_wrapper of their config.yml
@pytest.mark.parametrize("cell", ["C_1.00", "mixed_1.00"])
def test_the_zoo_plays_a_shipped_ride_limit_unit_with_its_env_kwargs(cell, tmp_path):
    folder = ROOT / "agents" / "pretrained" / "ride_limit" / cell
    out = zoo("rl_zoo3.enjoy", "--algo", "ppo", "--env", "RHESSemiActive-v0", "--gym-packages", "rhes_gym", "-f",
              str(folder), "--exp-id", "2", "--no-render", "-n", "1100", cwd=tmp_path)
    assert f"{cell}/ppo/RHESSemiActive-v0_2/RHESSemiActive-v0.zip" in out, out[-2000:]
    assert "Episode Length 1000" in out, out[-2000:]  # a whole episode, played with the opening curve of args.yml


def _episode_reward(folder, wrapped: bool) -> float:
    """The first episode's reward of a shipped model as the zoo plays it (reset(seed=0), deterministic), here."""
    import pickle

    import gymnasium as gym
    import numpy as np

    import rhes_gym  # noqa: F401
    from agents.models import model_files
    from agents.residual import ResidualRule
    from agents.training import _Normalised, env_wrappers, wrap_env

    files = model_files(folder / "RHESSemiActive-v0.zip")
    env = gym.make("RHESSemiActive-v0", **files.env_kwargs)
    if wrapped:
        env = wrap_env(env, env_wrappers(files.hyperparams))
        assert isinstance(env, ResidualRule)
    from stable_baselines3 import PPO, SAC

    with open(files.normaliser, "rb") as f:
        ctrl = _Normalised({"ppo": PPO, "sac": SAC}[files.algo].load(str(files.zip), device="cpu"), pickle.load(f))
    obs, _ = env.reset(seed=0)
    total, done = 0.0, False
    while not done:
        action, _ = ctrl.predict(np.asarray(obs, np.float32)[None], deterministic=True)
        obs, r, term, trunc, _ = env.step(action[0])
        total, done = total + r, term or trunc
    return total


def test_the_zoo_plays_a_residual_policy_through_its_wrapper(tmp_path):
    """A residual policy's config.yml names agents.residual.ResidualRule as the zoo's env_wrapper: the zoo's
    episode is the wrapped env's (and far from what the raw policy does on the bare env)."""
    import re

    folder = ROOT / "agents" / "pretrained" / "ride_limit" / "C_1.00" / "ppo" / "RHESSemiActive-v0_1"
    out = zoo("rl_zoo3.enjoy", "--algo", "ppo", "--env", "RHESSemiActive-v0", "--gym-packages", "rhes_gym", "-f",
              str(folder.parents[1]), "--exp-id", "1", "--no-render", "-n", "1001", cwd=tmp_path)
    played = float(re.search(r"Episode Reward: (-?[\d.]+)", out).group(1))
    wrapped, bare = _episode_reward(folder, True), _episode_reward(folder, False)
    assert played == pytest.approx(wrapped, abs=0.05), (played, wrapped)
    assert abs(played - bare) > 1.0, (played, bare)  # the wrapper is what made the difference
