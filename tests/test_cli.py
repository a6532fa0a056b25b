"""The command line, run as people run it: in a subprocess."""

import json
import subprocess
import sys

import pytest


def run(*args, timeout=600):
    return subprocess.run([sys.executable, "-m", "rhes_gym", *args], capture_output=True, text=True, timeout=timeout)


def test_simulate_prints_summary_and_ledger_and_saves_figure(tmp_path):
    png, js = tmp_path / "run.png", tmp_path / "run.json"
    out = run("simulate", "--road", "C", "--speed", "10", "--load", "20", "--duration", "1", "--plot", str(png),
              "--json", str(js), "--quiet")
    assert out.returncode == 0, out.stderr
    assert "mean_power_w" in out.stdout and "residual" in out.stdout and "road_work" in out.stdout
    assert png.stat().st_size > 20_000
    data = json.loads(js.read_text())
    assert abs(data["summary"]["ledger_residual_rel"]) < 1e-3


def test_simulate_bad_input_is_a_clear_error():
    out = run("simulate", "--road", "Q", "--duration", "0.1", "--quiet")
    assert out.returncode == 2 and "road_class = 'Q'" in out.stderr
    out = run("simulate", "--speed", "-3", "--duration", "0.1", "--quiet")
    assert out.returncode == 2 and "speed = -3.0" in out.stderr


@pytest.mark.slow  # about 60 s of reference-solver cases
def test_sensitivity_and_precharge_subcommands():
    out = run("sensitivity", "--duration", "0.05", "--jobs", "1")
    assert out.returncode == 0, out.stderr
    assert "eq24_literal" in out.stdout and "waviness" in out.stdout and "run time" in out.stdout
    out = run("precharge", "--duration", "0.05", "--jobs", "2")
    assert out.returncode == 0, out.stderr
    assert "a/a_passive" in out.stdout and "run time" in out.stdout
