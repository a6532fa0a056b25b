"""Section 4 trends a correct model can be held to, on shortened runs; and the paper command."""

import json
import subprocess
import sys

import pytest

from rhes_gym import paper


@pytest.fixture(scope="module")
def records():
    results = paper.run_cases(paper.section4_cases(), duration=4.0, solver="fast", jobs=1, progress=False)
    return {(r["study"], r["value"]): r for r, _ in results}


def test_power_grows_about_fourfold_per_road_class(records):
    powers = [records[("road", c)]["mean_power_w"] for c in "ABCD"]
    for a, b in zip(powers, powers[1:]):
        assert 3.0 < b / a < 5.0, powers  # Phi(Omega_0) quadruples per class


def test_regeneration_below_the_road_input_in_every_case(records):
    for key, r in records.items():
        assert 0 < r["mean_power_w"] < r["road_power_w"], key


def test_damping_force_falls_with_displacement_and_with_load(records):
    force = [records[("motor", cc)]["mean_abs_damping_force_n"] for cc in (5.0, 8.0, 10.0, 12.0)]
    assert all(b < a for a, b in zip(force, force[1:])), force
    force = [records[("load", r)]["mean_abs_damping_force_n"] for r in (20.0, 35.0, 50.0)]
    assert all(b < a for a, b in zip(force, force[1:])), force


def test_paper_command_writes_table_json_and_figures(tmp_path):
    """One worker process: the pool of --jobs 2 is test_cli's pre-charge command's."""
    out = subprocess.run(
        [sys.executable, "-m", "rhes_gym", "paper", "--duration", "0.05", "--jobs", "1", "--out", str(tmp_path),
         "--json", str(tmp_path / "paper.json")],
        capture_output=True, text=True, timeout=600,
    )
    assert out.returncode == 0, out.stderr
    assert "paper P" in out.stdout
    records = json.loads((tmp_path / "paper.json").read_text())
    assert len(records) == 14
    for r in records:
        for key in ("study", "value", "mean_power_w", "peak_power_w", "mean_abs_damping_force_n", "road_power_w",
                    "paper_mean_power_w"):
            assert key in r
    assert {r["study"] for r in records} == set(paper.STUDIES)
    for study in paper.STUDIES:
        assert (tmp_path / f"section4_{study}.png").stat().st_size > 10_000
