"""RLlib on the module-qualified id with the batched env as each env runner's vector env (examples/rllib_ppo.py
on a tiny budget), and the physical metrics its callback logs.

Marked ``rllib``: needs the ``[rllib]`` extra, whose gymnasium pin (1.2.2) differs from the main environment's;
``.ci/run`` runs these in a second virtual environment."""

import math
import os
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.rllib
pytest.importorskip("ray.rllib", reason="the [rllib] extra is not installed: pip install -e '.[rllib]'")

ROOT = Path(__file__).resolve().parent.parent


def test_the_rllib_example_trains_ppo_on_batched_env_runners():
    env = {**os.environ, "PYTHONPATH": str(ROOT), "RAY_DEDUP_LOGS": "0"}
    proc = subprocess.run([sys.executable, str(ROOT / "examples" / "rllib_ppo.py"), "--iterations", "8",
                           "--env-runners", "2", "--envs-per-runner", "4", "--episode-length", "20"],
                          cwd=ROOT, env=env, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-4000:]
    rows = [line.split() for line in proc.stdout.splitlines() if line.strip() and line.split()[0].isdigit()]
    assert len(rows) == 8 and int(float(rows[-1][1])) == 8 * 2 * 4 * 64  # every env runner's cars stepped
    logged = [r for r in rows if r[4] != "nan"]
    assert logged, proc.stdout  # 200-step episodes ended and the callback logged them
    power, ride = float(logged[-1][4]), float(logged[-1][5])
    assert 0.0 < power < 200.0 and 1.0 < ride < 10.0  # RHES-v0 on A-D at 10 m/s: watts, and a stiff ride


def test_the_batched_env_is_what_the_env_runners_get():
    import gymnasium as gym

    from rhes_gym.vector import RHESVectorEnv

    envs = gym.make_vec("rhes_gym:RHES-v0", num_envs=3, vectorization_mode="vector_entry_point", num_threads=1)
    assert isinstance(envs.unwrapped, RHESVectorEnv)
    assert envs.metadata["autoreset_mode"] == gym.vector.AutoresetMode.NEXT_STEP  # RLlib's expectation
    obs, _ = envs.reset(seed=0)
    assert obs.shape == (3, 13) and math.isfinite(float(obs.sum()))


def test_a_tune_sweep_over_the_comfort_weight_is_ranked_by_physics():
    """examples/rllib_tune.py: two comfort weights through Ray Tune, two iterations each, ranked by power within
    the ride limit (not by episode return, whose scale follows the weight)."""
    env = {**os.environ, "PYTHONPATH": str(ROOT), "RAY_DEDUP_LOGS": "0"}
    proc = subprocess.run([sys.executable, str(ROOT / "examples" / "rllib_tune.py"), "--weights", "0.02", "1.0",
                           "--iterations", "2", "--envs-per-runner", "4", "--episode-length", "5",
                           "--ride-limit", "100"], cwd=ROOT, env=env, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-4000:]
    rows = [line.split() for line in proc.stdout.splitlines() if line.strip() and line.split()[0].isdigit()]
    assert sorted(float(r[1]) for r in rows) == [0.02, 1.0]
    powers = [float(r[3]) for r in rows]
    assert all(r[5] == "yes" for r in rows) and powers == sorted(powers, reverse=True)  # all feasible: by power
    assert "by physics" in proc.stdout


def test_rank_by_physics_puts_the_feasible_first_by_power():
    sys.path.insert(0, str(ROOT / "examples"))
    from rllib_tune import rank_by_physics

    trials = [{"comfort_weight": 0.02, "power_w": 30.0, "ride_vs_passive": 3.0},
              {"comfort_weight": 1.0, "power_w": 0.5, "ride_vs_passive": 0.95},
              {"comfort_weight": 0.2, "power_w": 2.0, "ride_vs_passive": 1.0},
              {"comfort_weight": 0.1, "power_w": 9.0, "ride_vs_passive": float("nan")}]
    ranked = rank_by_physics(trials, 1.0)
    assert [t["comfort_weight"] for t in ranked] == [0.2, 1.0, 0.02, 0.1]
    assert [t["feasible"] for t in ranked] == [True, True, False, False]
