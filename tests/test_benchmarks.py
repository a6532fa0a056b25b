"""The speed benchmark's comparison against an earlier revision (benchmarks/env_speed.py): the revision is the
committed tree, and each worker times the tree it was given, not the installed package."""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))

import env_speed  # noqa: E402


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
    workers = [(str(ROOT), "RHES-v0", {}), (str(ROOT), "RHES-v0", {"load_jump": "settle"}),
               (str(ROOT), "RHES-v0", {"num_envs": 4, "num_threads": 1})]  # the batched env counts car-steps
    rates = env_speed.paired_rates(workers, rounds=2, seconds=0.2)
    assert [len(r) for r in rates] == [2, 2, 2] and all(v > 0 for r in rates for v in r)
    # a tree without the package: the worker would time the installed one, so it refuses to start
    with pytest.raises(RuntimeError, match="did not start"):
        env_speed.paired_rates([(str(tmp_path), "RHES-v0", {})], rounds=1, seconds=0.1)
