"""The examples run as a user runs them (short budgets), and the pieces they show: Road.from_csv and
``python -m rhes_gym simulate --profile``. The RLlib example runs in tests/test_rllib.py (marker rllib)."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from rhes_gym import Road

ROOT = Path(__file__).resolve().parent.parent
ENV = {**os.environ, "PYTHONPATH": str(ROOT)}
PROFILE = ROOT / "examples" / "data" / "road_profile.csv"


def run(*args):
    proc = subprocess.run([sys.executable, *args], cwd=ROOT, env=ENV, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return proc.stdout


def test_own_car_and_road_example():
    out = run("examples/own_car_and_road.py", "--quick")
    assert "road: 120 m" in out and "simulate: 3.0 s" in out and "env: 200 steps" in out


def test_reward_wrapper_example():
    out = run("examples/reward_wrapper.py", "--quick")
    lines = [ln for ln in out.splitlines() if "harvested" in ln]
    assert len(lines) == 2
    shut = float(lines[1].split("harvested")[1].split("J")[0])
    opened = float(lines[0].split("harvested")[1].split("J")[0])
    assert shut > opened > 0.0  # the shut bypass and the low load harvest more


def test_simulate_cli_on_a_measured_profile():
    out = run("-m", "rhes_gym", "simulate", "--profile", str(PROFILE), "--duration", "1", "--quiet")
    assert f"profile {PROFILE} (120 m)" in out and "fast solver" in out and "mean_power_w" in out


def test_from_csv_reads_units_headers_comments_and_names_bad_rows(tmp_path):
    road = Road.from_csv(PROFILE)
    assert road.length == pytest.approx(120.0) and road.kind == "profile"
    mm = tmp_path / "mm.csv"
    mm.write_text("# heights in mm\nx z\n0 0\n1000 5\n2000 -5\n")
    r = Road.from_csv(mm, unit=1e-3)
    assert r.length == pytest.approx(2.0) and r.z.max() == pytest.approx(0.005)
    bad = tmp_path / "bad.csv"
    bad.write_text("x_m,z_m\n0,0\n1,abc\n")
    with pytest.raises(ValueError, match=r"bad.csv': data row 2 = '1 abc' does not hold numbers"):
        Road.from_csv(bad)
    back = tmp_path / "back.csv"
    back.write_text("0,0\n2,0\n1,0\n")
    with pytest.raises(ValueError, match=r"back.csv': x must be strictly increasing"):
        Road.from_csv(back)
    with pytest.raises(ValueError, match="does not exist"):
        Road.from_csv(tmp_path / "none.csv")
