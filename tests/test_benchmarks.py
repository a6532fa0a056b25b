"""The speed benchmark's comparison against an earlier revision (benchmarks/env_speed.py): the revision is the
committed tree, and each worker times the tree it was given, not the installed package. The learning curves
(benchmarks/learning_curves.py) keep the committed curves they have no run for."""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))

import env_speed  # noqa: E402
import learning_curves  # noqa: E402


def test_a_revision_is_exported_as_committed(tmp_path):
    try:
        committed = subprocess.run(["git", "show", "HEAD:rhes_gym/env.py"], capture_output=True, check=True,
                                   cwd=ROOT).stdout
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout")
    tree = Path(env_speed.export_revision("HEAD", str(tmp_path)))
    assert (tree / "rhes_gym" / "env.py").read_bytes() == committed
    with pytest.raises(ValueError, match="--baseline = 'no-such-rev' is not a revision of this repository"):
        env_speed.export_revision("no-such-rev", str(tmp_path))


def test_workers_take_turns_and_time_their_own_tree(tmp_path):
    workers = [(str(ROOT), "RHES-v0", {}), (str(ROOT), "RHES-v0", env_speed.RESOLVE),
               (str(ROOT), "RHES-v0", {"num_envs": 4, "num_threads": 1})]  # the batched env counts car-steps
    rates = env_speed.paired_rates(workers, rounds=2, seconds=0.2)
    assert [len(r) for r in rates] == [2, 2, 2] and all(v > 0 for r in rates for v in r)
    # a tree without the package: the worker would time the installed one, so it refuses to start
    with pytest.raises(RuntimeError, match="did not start"):
        env_speed.paired_rates([(str(tmp_path), "RHES-v0", {})], rounds=1, seconds=0.1)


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
    assert learning_curves.setups_of("ppo", ["new", "old", "scratch"]) == ["new", "old"]  # no PPO recipe from scratch


def test_the_ride_noise_benchmark_measures_the_spread_it_reports(tmp_path, capsys):
    """benchmarks/ride_noise.py on a tiny budget: its figures are the arrays' own statistics, and bad input is
    refused by name."""
    import json

    import numpy as np
    import ride_noise

    base, other = np.array([1.0, 1.1, 0.9, 1.2]), np.array([1.05, 1.12, 0.97, 1.22])
    f = ride_noise.dispersion(base, other)
    d = other ** 2 - base ** 2
    assert f["ride2_sd"] == pytest.approx(np.std(base ** 2, ddof=1)) and f["difference_mean"] == pytest.approx(d.mean())
    assert f["episodes_paired"] == pytest.approx(4 * np.var(d, ddof=1) / d.mean() ** 2)
    out = tmp_path / "noise.json"
    assert ride_noise.main(["--classes", "C", "--roads", "3", "--cpus", "1", "--no-progress", "--json", str(out)]) == 0
    c = json.loads(out.read_text())["classes"]["C"]
    assert c["roads"] == 3 and 0.5 < c["ride"] < 2.0 and np.isfinite(c["episodes_unpaired"])
    assert "| C |" in capsys.readouterr().out
    from agents.reports.front import ride_noise_section

    section = ride_noise_section(out)  # docs/FRONT.md's section from it; none without the JSON
    assert section[1] == "## How noisy the ride a policy trains on is"
    assert any(r.startswith("| C | 3 |") for r in section)
    assert ride_noise_section(tmp_path / "none.json") == []
    mixed = ride_noise.measure(["mixed"], 3, 0.1, 1, False)  # on mixed roads also over the segments' normalisers
    assert mixed["mixed per segment"]["roads"] == 3 and 0.5 < mixed["mixed per segment"]["ride"] < 2.0
    assert mixed["mixed per segment"]["ride2_mean"] != pytest.approx(mixed["mixed"]["ride2_mean"])
    for argv, msg in ((["--roads", "2"], "--roads 2 is outside its valid range"),
                      (["--classes", "Q"], "--classes: 'Q' is not one of"),
                      (["--neighbour-hard", "0.25"], "--neighbour-hard 0.25 is outside its valid range")):
        with pytest.raises(SystemExit):
            ride_noise.main(argv)
        assert msg in capsys.readouterr().err


def test_the_ride_by_segment_benchmark_splits_a_mixed_roads_ride_by_class(tmp_path, capsys):
    """benchmarks/ride_by_segment.py on one road: the passive damper over itself rides 1 on every class, the
    shares add up to 1, the JSON renders as FRONT.md's subsection; bad input is refused by name."""
    import json

    import ride_by_segment as rbs

    from agents.controllers import ControllerSpec
    from agents.harness import build
    from agents.reports.front import ride_by_segment_section

    passive = rbs.accel_by_class(lambda env: build(ControllerSpec.passive(), env), 1, passive=True)
    own = rbs.rides(passive, passive)
    assert own["pooled"] == pytest.approx(1.0)
    assert all(v["ride"] == pytest.approx(1.0) for v in own["by_class"].values())
    assert sum(v["share"] for v in own["by_class"].values()) == pytest.approx(1.0)
    out = tmp_path / "seg.json"
    assert rbs.main(["--roads", "1", "--json", str(out)]) == 0
    d = json.loads(out.read_text())
    (name, rule), = d["controllers"].items()
    assert name.startswith("skyhook rule") and 0.5 < rule["pooled"] < 2.0
    section = ride_by_segment_section(out)
    assert section[1] == "### Where on a mixed road the units ride rough" and "none played" in section[-1]
    assert ride_by_segment_section(tmp_path / "none.json") == []
    capsys.readouterr()
    for argv, msg in ((["--roads", "0"], "--roads 0 is outside its valid range"),
                      (["--models", str(tmp_path / "none.zip")], "none.zip' does not exist")):
        with pytest.raises(SystemExit):
            rbs.main(argv)
        assert msg in capsys.readouterr().err
