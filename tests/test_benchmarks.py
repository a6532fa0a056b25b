"""The speed benchmark's comparison against an earlier revision (benchmarks/env_speed.py): the revision is the
committed tree, and each worker times the tree it was given, not the installed package. The learning curves
(benchmarks/learning_curves.py) keep the committed curves they have no run for. The front study's probe
records still render. The lock-step reading (benchmarks/lockstep.py) counts each car's own attempts."""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))

import env_speed  # noqa: E402
import learning_curves  # noqa: E402
import lockstep  # noqa: E402


def test_a_revision_is_exported_as_committed(tmp_path):
    try:
        committed = subprocess.run(["git", "show", "HEAD:rhes_gym/env.py"], capture_output=True, check=True,
                                   cwd=ROOT).stdout
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout")
    tree = Path(env_speed.export_revision("HEAD", str(tmp_path)))
    assert (tree / "rhes_gym" / "env.py").read_bytes() == committed
    assert list((tree / "rhes_gym" / "native").glob("_core*")), "the exported tree's core was not built"
    with pytest.raises(ValueError, match="--baseline = 'no-such-rev' is not a revision of this repository"):
        env_speed.export_revision("no-such-rev", str(tmp_path))


def test_workers_take_turns_and_time_their_own_tree(tmp_path):
    workers = [(str(ROOT), "RHES-v0", {}, {}), (str(ROOT), "RHES-v0", env_speed.RESOLVE, {}),
               (str(ROOT), "RHES-v0", {"num_envs": 4, "num_threads": 1}, {})]  # the batched env counts car-steps
    rates = env_speed.paired_rates(workers, rounds=2, seconds=0.2)
    assert [len(r) for r in rates] == [2, 2, 2] and all(v > 0 for r in rates for v in r)
    # a tree without the package: the worker would time the installed one, so it refuses to start
    with pytest.raises(RuntimeError, match="did not start"):
        env_speed.paired_rates([(str(tmp_path), "RHES-v0", {}, {})], rounds=1, seconds=0.1)


def test_learning_curves_keep_the_committed_curves_they_have_no_run_for(tmp_path):
    import json

    import yaml

    kept = {"wall_s": [1.0], "timesteps": [10], "mean_reward": [-900.0]}
    (tmp_path / "curves.json").write_text(json.dumps({"curves": {"sac": {"scratch": {"0": kept, "1": kept}}}}))
    run = tmp_path / "runs" / "sac" / "scratch_s1"
    (run / "RHESSemiActive-v0").mkdir(parents=True)
    (run / "RHESSemiActive-v0" / "run.yml").write_text(yaml.safe_dump(
        {"wall_time_s": 5.0, "trained_timesteps": 20, "n_envs": 8, "hyperparams": {"vec_env": "batched"}}))
    (run / "evaluations.csv").write_text("mean_reward,timesteps,wall_s\n-800.0,20,5.0\n")
    curves = learning_curves.gather(tmp_path / "curves.json", tmp_path / "runs", ["ppo", "sac"],
                                    ["new", "old", "scratch"], 2)
    assert curves["sac"]["scratch"]["0"] == kept  # no run folder: the committed curve
    assert curves["sac"]["scratch"]["1"]["mean_reward"] == [-800.0] and not curves["sac"]["scratch"]["1"]["residual"]
    assert learning_curves.setups_of("ppo", ["new", "old", "scratch"]) == ["new", "old", "scratch"]
    assert learning_curves.setups_of("td3", ["new", "old", "scratch"]) == ["new"]  # no recipe files: new alone


def test_the_front_reports_probe_sections_render_from_their_committed_records():
    """The ride-noise and ride-by-segment probes' scripts are gone (their findings are in docs/FRONT.md's method);
    their records stay as data, and the report still renders their sections from them (none without them)."""
    from studies.front.report import ride_by_segment_section, ride_noise_section

    noise = ride_noise_section(ROOT / "docs" / "front" / "ride_noise.json")
    segments = ride_by_segment_section(ROOT / "docs" / "front" / "ride_by_segment.json")
    assert noise and any("|" in line for line in noise)
    assert segments and any("|" in line for line in segments)
    assert ride_noise_section(ROOT / "none.json") == [] and ride_by_segment_section(ROOT / "none.json") == []


def test_lock_step_efficiency_is_the_cars_attempts_over_their_groups_largest():
    import numpy as np

    counts = np.array([[1.0, 2.0, 3.0, 4.0, 9.0], [4.0, 4.0, 4.0, 4.0, 9.0], [8.0, 1.0, np.nan, 1.0, 9.0]])
    # whole groups of the live cars only (the fifth car, then the ended third, leave no whole group of 4):
    # (10 + 16) / (4 * 4 + 4 * 4); in the third interval the 4 live cars (8, 1, 1, 9) make one group
    assert lockstep.efficiency(counts[:2], 4) == 26 / 32
    assert lockstep.efficiency(counts, 4) == (26 + 19) / (32 + 36)
    assert lockstep.efficiency(counts[1:2], 4) == 1.0
    # sorted by the previous interval's count: in the second interval the two large cars share a group
    big = np.array([[1.0, 5.0, 1.0, 5.0], [1.0, 5.0, 1.0, 5.0]])
    assert lockstep.efficiency(big, 2) == 12 / 20
    assert lockstep.efficiency(big, 2, regroup=True) == (12 + 12) / (20 + 2 * 1 + 2 * 5)
    # refilled lanes: a free lane takes the next car; lanes idle only while the interval's last cars finish.
    # First interval on 4 lanes: cars 1-4 fill them, the 9 goes to the lane free at 1: makespan 10
    assert lockstep.refilled(counts[:1], 4) == 19 / (4 * 10)
    assert lockstep.refilled(counts[:2], 4) == (19 + 25) / (4 * 10 + 4 * 13)
    # in shares of 2 cars, each on 2 lanes of its own; a share smaller than the lanes is left out
    assert lockstep.refilled(counts[:2], 2, share=2) == (3 + 7 + 8 + 8) / (2 * 2 + 2 * 4 + 2 * 4 + 2 * 4)


def test_lock_step_counts_are_the_batched_envs_own_attempts():
    import numpy as np

    counts = lockstep.attempt_counts("RHES-v0", 4, 5, "walk")
    assert counts.shape == (5, 4) and np.all(counts >= 1) and np.all(counts == np.round(counts))
    # car 0 of a batch, under the same fixed action, takes the attempts it takes alone (its own counts, not
    # another car's or a share of the batch's)
    batch, alone = (lockstep.attempt_counts("RHES-v0", n, 5, "fixed") for n in (4, 1))
    np.testing.assert_array_equal(batch[:, 0], alone[:, 0])
    assert not np.array_equal(batch[:, 0], batch[:, 1])  # the cars' roads differ, and so do their counts
