"""The ride constraint's parts (the reward under the multiplier, SAC's relabelling replay buffer) and the
front study's report, which renders docs/FRONT.md from its committed records alone (the study's trial code is
gone: its finding is the recipe of ``train.py --ride-limit``, tests/test_ride_limit.py); and the sweep of that
recipe (``studies/front/sweep.py``) on a tiny budget."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
# one thread each for torch and numba: pytest runs a test per core, and a two-thread numba loop beside a busy
# core waits at every step for its descheduled thread (evaluate.py on the tiny set: 47 s instead of 24 s)
ENV = {**os.environ, "PYTHONPATH": str(ROOT), "OMP_NUM_THREADS": "1", "NUMBA_NUM_THREADS": "1"}


def test_the_replay_buffer_reweighs_stored_rewards_with_the_current_multiplier():
    import gymnasium as gym

    from agents.lagrangian import RelabelledReplayBuffer
    from agents.multiplier import PIDLagrangian

    m = PIDLagrangian(1.0, kp=0.0, ki=1.0, kd=0.0, initial=2.0)
    space = gym.spaces.Box(-1, 1, (3,))
    buf = RelabelledReplayBuffer(10, space, gym.spaces.Box(-1, 1, (1,)), device="cpu", n_envs=2, multiplier=m)
    base, ride2 = np.array([1.0, 0.5]), np.array([0.25, 1.0])
    infos = [{"ride2": r, "ride_lambda": 2.0} for r in ride2]
    # RideConstraint's reward at lambda 2: (base - 2 ride2) / 3
    buf.add(np.zeros((2, 3)), np.zeros((2, 3)), np.zeros((2, 1)), (base - 2.0 * ride2) / 3.0, np.zeros(2), infos)
    m.value = 0.5
    s = buf._get_samples(np.zeros(64, dtype=int))
    got = np.unique(np.round(s.rewards.numpy().ravel().astype(float), 5))
    assert got == pytest.approx(np.sort((base - 0.5 * ride2) / 1.5), abs=1e-5)  # re-weighted at 0.5, both cars


def test_the_constraint_reward_is_the_lagrangian_over_one_plus_lambda():
    import gymnasium as gym
    from stable_baselines3.common.vec_env import DummyVecEnv

    from agents.lagrangian import RideConstraint
    from agents.multiplier import PIDLagrangian

    m = PIDLagrangian(1.0, kp=0.0, ki=1.0, kd=0.0, initial=1000.0)
    venv = RideConstraint(DummyVecEnv([lambda: gym.make("RHESSemiActive-v0")]), m, 1.0)
    venv.seed(0)
    venv.reset()
    _, reward, _, infos = venv.step(np.zeros((1, 2), dtype=np.float32))
    terms = infos[0]["rewards"]
    # the env's reward is power + comfort + end_stop (its travel_weight is 0 by default)
    expect = (terms["power"] + terms["end_stop"] - 1000.0 * infos[0]["ride2"]) / 1001.0
    assert reward[0] == pytest.approx(expect, rel=1e-5) and abs(reward[0]) < 10.0  # bounded at any multiplier


def _constraint_steps(road_classes, reference, seed=3, steps=30):
    import gymnasium as gym
    from stable_baselines3.common.vec_env import DummyVecEnv

    from agents.lagrangian import RideConstraint
    from agents.multiplier import PIDLagrangian

    m = PIDLagrangian(1.0, kp=0.0, ki=1.0, kd=0.0, initial=0.7)
    env = gym.make("RHESSemiActive-v0", road_classes=road_classes)
    ref = env.unwrapped.mean_normalisers() if reference else None
    venv = RideConstraint(DummyVecEnv([lambda: env]), m, 1.0, ref, 1.0)
    venv.seed(seed)
    venv.reset()
    rng = np.random.default_rng(0)
    out = [venv.step(rng.uniform(-1, 1, (1, 2)).astype(np.float32)) for _ in range(steps)]
    return ref, [(r[0], i[0]) for _, r, _, i in out]


def test_on_one_class_the_reference_pair_is_each_roads_own_and_the_reward_is_the_envs_bit_for_bit():
    ref, with_ref = _constraint_steps("C", True)
    _, without = _constraint_steps("C", False)
    assert ref.road_power == with_ref[0][1]["road_power_w"] and ref.passive_accel == with_ref[0][1]["passive_accel_rms_mps2"]
    assert [r for r, _ in with_ref] == [r for r, _ in without]  # exactly: the recipe's units of one class unchanged
    assert [i["ride2"] for _, i in with_ref] == [i["ride2"] for _, i in without]


def test_on_mixed_roads_every_roads_terms_are_over_the_one_reference_pair():
    from rhes_gym.road import iso_phi0

    ref, steps = _constraint_steps("mixed", True)
    env = __import__("gymnasium").make("RHESSemiActive-v0", road_classes="mixed").unwrapped
    # the mean road: Phi(Omega_0) averaged over the segments' classes A-D, its power linear in it
    phi = sum(iso_phi0(c) for c in "ABCD") / 4
    assert ref.road_power == pytest.approx(0.5 * np.pi * env.params.car.k_t * phi * 10.0, rel=1e-12)
    lam = 0.7
    for reward, info in steps:
        assert info["road_power_w"] != ref.road_power  # this road's own pair is not the reference
        t = info["rewards"]  # the env's own terms over the road's pair
        a, a_road = info["body_accel_rms_mps2"], info["passive_accel_rms_mps2"]
        cost = a**2 / (a_road * ref.passive_accel)  # linear in the road's RMS near ride 1, as the pooled ride is
        expect = (info["power_w"] / ref.road_power + t["end_stop"] - lam * cost) / (1.0 + lam)
        assert reward == pytest.approx(expect, rel=1e-5, abs=1e-7)
        assert info["ride2"] == pytest.approx(cost, rel=1e-12)


def test_picks_are_made_on_selection_roads_and_the_bootstrap_covers_seeds_and_roads():
    from studies.front.report import paired_interval, pick

    sel = {"fixed a": {"family": "fixed", "accel_vs_passive": 0.98, "mean_power_w": 0.5},
           "fixed b": {"family": "fixed", "accel_vs_passive": 1.2, "mean_power_w": 20.0},
           "SAC ride<=1.00": {"family": "SAC", "accel_vs_passive": 1.01, "mean_power_w": 9.0}}
    assert pick(sel, "fixed", 1.0) == "fixed a" and pick(sel, "fixed", 1.3) == "fixed b"
    assert pick(sel, "SAC", 1.0) is None and pick(sel, "SAC", 1.1) == "SAC ride<=1.00"
    rng = np.random.default_rng(0)
    roads = rng.normal(0, 1, 30)
    b = {"seeds": {0: {"power": list(4.0 + roads)}}}
    # three training seeds 2 W apart, each 1 W above b on average: the paired difference is the same on every
    # road, so an interval over roads alone would be about 0 W wide; over seeds and roads it is not
    a = {"seeds": {s: {"power": list(5.0 + off + roads + rng.normal(0, 0.01, 30))} for s, off in enumerate((-2, 0, 2))}}
    m, lo, hi = paired_interval(a, b, np.random.default_rng(1))
    assert m == pytest.approx(1.0, abs=0.01) and lo < m < hi and hi - lo > 1.5
    one = {"seeds": {0: a["seeds"][1]}}
    m1, lo1, hi1 = paired_interval(one, b, np.random.default_rng(1))
    assert m1 == pytest.approx(1.0, abs=0.01) and hi1 - lo1 < 0.05


def test_the_hindsight_figure_takes_each_roads_best_within_the_ride():
    from studies.front.report import hindsight

    def unit(power, accel):
        return {"seeds": {0: {"power": power, "accel": accel, "road_power": [40.0, 50.0]}}}

    units = {"passive damper": unit([0.0, 0.0], [1.0, 2.0]),
             "fixed hard": unit([20.0, 30.0], [1.3, 2.6]),  # too rough on both roads
             "rule": unit([4.0, 1.0], [0.99, 1.9]),
             "PPO ride<=1.00": {"seeds": {0: {"power": [2.0, 6.0], "accel": [0.9, 2.0], "road_power": [40.0, 50.0]},
                                          1: {"power": [9.0, 9.0], "accel": [1.2, 2.2], "road_power": [40.0, 50.0]}}}}
    h = hindsight(units)
    assert h["power_w"] == pytest.approx((4.0 + 6.0) / 2)  # road 1: the rule; road 2: PPO's seed 0 at exactly 1.0
    assert h["share"] == pytest.approx((4.0 / 40.0 + 6.0 / 50.0) / 2) and h["units"] == ["PPO ride<=1.00", "rule"]


def test_the_ride_one_check_compares_only_the_families_that_ride_that_soft():
    from studies.front.report import checks

    def rows(vs_fixed, vs_heuristic):
        return [{"road_class": "B", "level": 1.0, "family": "RL", "unit": "residual PPO ride<=1.00", "power_w": 1.0,
                 "vs_fixed": vs_fixed, "vs_heuristic": vs_heuristic}]

    up, down = {"mean": 0.5, "lo": 0.1, "hi": 0.9}, {"mean": 0.2, "lo": -0.1, "hi": 0.5}
    text = checks(rows(None, up), {}, ["B"])[0]
    assert text.endswith("met (against the heuristic pick; no fixed setting rides this soft).")
    assert checks(rows(None, down), {}, ["B"])[0].endswith("not met.")
    assert checks(rows(up, down), {}, ["B"])[0].endswith("not met.")
    assert checks(rows(None, None), {}, ["B"])[0].endswith("not met.")  # nothing to beat is not a win
    assert checks(rows(up, up), {}, ["B"])[0].endswith(": met.")
    # ... but where no fixed setting or rule rides that soft, the passive damper does, harvesting nothing: the
    # pick is held against it (equal_ride writes vs_passive only then)
    alone = rows(None, None)
    alone[0]["vs_passive"] = up
    text = checks(alone, {}, ["B"])[0]
    assert "+0.50 W [+0.10, +0.90] vs the passive damper, the only baseline riding this soft" in text
    assert text.endswith(": met (no fixed setting or rule rides this soft).")
    alone[0]["vs_passive"] = down
    assert checks(alone, {}, ["B"])[0].endswith("not met.")


def test_the_benchmark_sections_are_rendered_again_from_their_jsons_alone(tmp_path):
    """The report rewrites what docs/FRONT.md appends from the records' JSONs, the study's own part kept: on the
    committed files it changes nothing; without the per-class JSONs their section goes, the rest stays."""
    import shutil

    from studies.front.report import main

    out = tmp_path / "front"
    out.mkdir()
    for p in (ROOT / "docs" / "front").glob("*.json"):
        shutil.copy(p, out / p.name)
    report = tmp_path / "FRONT.md"
    committed = (ROOT / "docs" / "FRONT.md").read_text()
    report.write_text(committed)
    assert main(["--out", str(out), "--report", str(report)]) == 0
    assert report.read_text() == committed
    for p in out.glob("per_class*.json"):
        p.unlink()
    main(["--out", str(out), "--report", str(report)])
    text = report.read_text()
    assert "## The front per road class" not in text and "## A clairvoyant reference" in text
    assert text.split("## A clairvoyant reference")[0] == committed.split("## A clairvoyant reference")[0]
    with pytest.raises(SystemExit):
        main(["--out", str(out), "--report", str(tmp_path / "missing.md")])


def test_the_equal_ride_table_holds_a_pick_against_the_passive_damper_only_where_nothing_else_rides():
    from studies.front.report import equal_ride

    def s(family, power, ride):
        return {"family": family, "mean_power_w": power, "ci95_power_w": 0.1, "accel_vs_passive": ride,
                "n_seeds": 1, "per_seed": {}}

    summ = {"C": {"passive damper": s("passive", 0.0, 1.0), "fixed load=200 bypass=0": s("fixed", 20.0, 1.28),
                  "PPO ride<=1.00": s("PPO", 2.0, 0.97)}}
    units = {"C": {n: {"family": v["family"], "seeds": {0: {"power": [v["mean_power_w"]] * 3}}}
                   for n, v in summ["C"].items()}}
    rows = equal_ride(units, units, summ, summ, ["C"])
    soft = next(r for r in rows if r["level"] == 1.0 and r["family"] == "RL")
    assert soft["unit"] == "PPO ride<=1.00" and soft["vs_passive"]["mean"] == pytest.approx(2.0)
    assert "vs_fixed" not in soft and "vs_heuristic" not in soft
    rough = next(r for r in rows if r["level"] == 1.3 and r["family"] == "RL")
    assert rough["vs_fixed"]["mean"] == pytest.approx(-18.0) and "vs_passive" not in rough


def _sweep(tmp_path, *extra):
    short = ["--env-kwarg", "episode_length=10.0", "--env-kwarg", "warmup_distance=2.0"]
    hp = ["--hyperparams", "n_steps=64", "batch_size=128", "n_epochs=1", "eval_freq=256", "eval_roads=2",
          "ride_limit={kp: 2.0, ki: 1.0, kd: 2.0, initial: 1.0, base_roads: 2, scale: 1.0}"]
    return subprocess.run([sys.executable, "-m", "studies.front.sweep", "--cells", "C:1.0", "--seeds", "1",
                           "--timesteps", "512", "--runs", str(tmp_path / "runs"), "--held-out", "2", "--selection",
                           "2", "--json", str(tmp_path / "cells.json"), "--no-progress", *short, *hp, *extra],
                          cwd=ROOT, env=ENV, capture_output=True, text=True, timeout=900)


@pytest.mark.slow
def test_the_sweep_trains_each_cell_with_the_recipe_scores_it_and_ships_it(tmp_path):
    proc = _sweep(tmp_path, "--ship", str(tmp_path / "ship"))
    assert proc.returncode == 0, proc.stderr[-3000:]
    cell = json.loads((tmp_path / "cells.json").read_text())["cells"][0]
    assert cell["limit"] == 1.0 and cell["classes"] == ["C"] and cell["train_s"][0] > 0
    model = next(r for r in cell["rows"] if r["kind"] == "model")
    assert model["unit"] == "C_1.00" and "its base" in model["vs"]
    shipped = tmp_path / "ship" / "C_1.00" / "ppo" / "RHESSemiActive-v0_1"
    assert (shipped / "RHESSemiActive-v0.zip").is_file() and (shipped / "RHESSemiActive-v0" / "record.yml").is_file()
    for trace in ("evaluations.csv", "lagrange.csv"):  # the unit's training trace ships with it
        run = tmp_path / "runs" / "ppo" / "C_1.00_s0"
        assert (shipped / "RHESSemiActive-v0" / trace).read_text() == (run / trace).read_text()
    stamp = (tmp_path / "runs" / "ppo" / "C_1.00_s0" / "RHESSemiActive-v0.zip").stat().st_mtime_ns
    again = _sweep(tmp_path)  # a finished run is not trained again
    assert again.returncode == 0 and (tmp_path / "runs" / "ppo" / "C_1.00_s0" / "RHESSemiActive-v0.zip").stat().st_mtime_ns == stamp


def test_the_sweep_refuses_a_bad_cell_by_name(capsys):
    from studies.front import sweep

    for cells, match in (("C:9", "ride_limit = 9.0"), ("C1.0", "must be CLASS:LIMIT")):
        try:
            code = sweep.main(["--cells", cells])
        except SystemExit as exc:  # argparse's own refusals
            code = exc.code
        err = capsys.readouterr().err
        assert code == 2 and match in err and "Traceback" not in err, err


@pytest.mark.ray
def test_the_sweep_trains_on_ray_tune_and_ships_the_unit(tmp_path):
    proc = _sweep(tmp_path, "--ray", "--ship", str(tmp_path / "ship"))
    assert proc.returncode == 0, proc.stderr[-3000:]
    model = next(r for r in json.loads((tmp_path / "cells.json").read_text())["cells"][0]["rows"] if r["kind"] == "model")
    assert model["unit"] == "C_1.00" and model["seeds"] == 1
    shipped = tmp_path / "ship" / "C_1.00" / "ppo" / "RHESSemiActive-v0_1"
    assert (shipped / "RHESSemiActive-v0.zip").is_file() and (shipped / "RHESSemiActive-v0" / "record.yml").is_file()
    for trace in ("evaluations.csv", "lagrange.csv"):  # the unit's training trace ships with it
        run = tmp_path / "runs" / "ppo" / "C_1.00_s0"
        assert (shipped / "RHESSemiActive-v0" / trace).read_text() == (run / trace).read_text()


def test_the_constraint_reward_weighs_each_car_with_its_own_multiplier():
    import gymnasium as gym
    from stable_baselines3.common.vec_env import DummyVecEnv

    from agents.conditioned import PerCarMultiplier
    from agents.lagrangian import RideConstraint
    from agents.multiplier import PIDLagrangian

    ms = [PIDLagrangian(1.0, 0.0, 1.0, 0.0, initial=3.0), PIDLagrangian(1.2, 0.0, 1.0, 0.0, initial=0.5)]
    venv = RideConstraint(DummyVecEnv([lambda: gym.make("RHESSemiActive-v0")] * 2), PerCarMultiplier(ms, 2), 1.0)
    venv.seed(0)
    venv.reset()
    _, reward, _, infos = venv.step(np.zeros((2, 2), dtype=np.float32))
    for r, info, lam in zip(reward, infos, (3.0, 0.5)):
        t = info["rewards"]
        assert info["ride_lambda"] == lam
        assert r == pytest.approx((t["power"] + t["end_stop"] - lam * info["ride2"]) / (1.0 + lam), rel=1e-5)
    assert all(m.steps == 2 for m in ms)  # each counts the run's steps


def test_the_road_draw_sets_are_disjoint_and_its_section_reads_the_offsets_from_the_record(tmp_path):
    from studies.front import results, road_draw

    sets = road_draw.road_sets("mixed", 16, 100)
    assert {k: len(v) for k, v in sets.items()} == {"evaluation": 16, "held_out": 200, "fresh_a": 400, "fresh_b": 400}
    seeds = [s for v in sets.values() for _, s in v]
    assert len(seeds) == len(set(seeds))  # no road in two sets
    assert road_draw.road_sets("C", 16, 100)["held_out"][0] == ("C", road_draw.road_sets("mixed", 16, 100)["held_out"][0][1])

    def one(unit, picks):
        return {"unit_ride": unit, "unit_power_w": 1.0, "seed_rides": [unit], "seed_ride_se": [0.002],
                "pick_rides": picks, "pick_power_w": [0.5] * len(picks)}

    cell = {"class": "C", "limit": 1.1, "roads": {"evaluation": 16, "held_out": 100, "fresh_a": 200, "fresh_b": 200},
            "picks": [{"family": "skyhook", "name": "s"}],
            "sets": {"evaluation": one(1.098, [1.10]), "held_out": one(1.101, [1.105]),
                     "fresh_a": one(1.100, [1.102]), "fresh_b": one(1.098, [1.104])}}
    o = results.offsets(cell)
    assert o["unit_fresh"] == pytest.approx(1.099)
    assert o["unit_held_out"] == pytest.approx(0.002) and o["unit_evaluation"] == pytest.approx(-0.001)
    assert o["fresh_a_less_b"] == pytest.approx(0.002) and o["picks_held_out"] == [pytest.approx(0.002)]
    path = tmp_path / "cells.json"
    path.write_text(json.dumps({"command": "python -m studies.front.road_draw", "version": "0", "date": "d",
                                "machine": "m", "cells": [cell]}))
    text = "\n".join(results.draw_section(path))
    assert "| C | 1.1 | 1.0980 (16) | 1.1010 (100) | 1.1000 (200) | 1.0980 (200) | +0.0020 | -0.0010 | +0.0020 |" in text
    assert "differ by 0.0020-0.0020" in text and "1 of the 1 units ride at or below" in text
    assert results.draw_section(tmp_path / "none.json") == []


def test_the_road_draw_refuses_a_cell_without_a_record_by_name(capsys):
    from studies.front import road_draw

    for cells, named in ((["Q:1.0"], "cell Q:1 is not recorded"), (["C:1.7"], "cell C:1.7 is not recorded")):
        with pytest.raises(SystemExit):
            road_draw.main(["--cells", *cells])
        assert named in capsys.readouterr().err
