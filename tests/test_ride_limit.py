"""Harvest at a chosen ride: the PID Lagrangian, the base the recipe starts from, ``train.py --ride-limit`` and
``evaluate.py --at-ride`` on tiny sets (short episodes), and the multi-objective form of the envs."""

import csv
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
import yaml

import rhes_gym  # noqa: F401
from agents import at_ride
from agents.multiplier import PIDLagrangian
from agents.ride_limit import RideLimitHooks, base_grid, choose_base, power_at_limit, recipe_settings, ride_and_error

ROOT = Path(__file__).resolve().parent.parent
# one thread each for torch and numba: pytest runs a test per core, and a two-thread numba loop beside a busy
# core waits at every step for its descheduled thread (evaluate.py on the tiny set: 47 s instead of 24 s)
ENV = {**os.environ, "PYTHONPATH": str(ROOT), "OMP_NUM_THREADS": "1", "NUMBA_NUM_THREADS": "1"}
SHORT = {"episode_length": 10.0, "warmup_distance": 2.0}  # 100 scored steps at 10 m/s


def run(*args, timeout=900):
    return subprocess.run([sys.executable, *args], cwd=ROOT, env=ENV, capture_output=True, text=True, timeout=timeout)


# ------------------------------------------------------------------------------------------ the multiplier
def test_the_pid_lagrangian_is_stookes_update_and_plain_ascent_its_integral_case():
    m = PIDLagrangian(1.0, kp=2.0, ki=1.0, kd=3.0, initial=1.0)
    assert m.value == 1.0 and m.integral == 1.0
    m.correct(1.1)  # e = 0.21, I = 1.21, first update: no rise yet
    assert math.isclose(m.value, 2.0 * 0.21 + 1.21, rel_tol=1e-12)
    m.correct(1.2)  # e = 0.44, I = 1.65, rise 1.44 - 1.21
    assert math.isclose(m.value, 2.0 * 0.44 + 1.65 + 3.0 * (1.44 - 1.21), rel_tol=1e-12)
    m.correct(0.5)  # a fall adds no derivative term; the integral is clipped at 0, lambda too
    assert m.integral == pytest.approx(1.65 - 0.75) and m.value == pytest.approx(max(0.0, 2.0 * -0.75 + 0.9))
    plain = PIDLagrangian(1.0, kp=0.0, ki=0.5, kd=0.0, initial=1.0)
    for ride in (1.1, 0.9, 1.3):
        plain.correct(ride)
    assert plain.value == pytest.approx(1.0 + 0.5 * (0.21 - 0.19 + 0.69))
    assert [h[1] for h in plain.history][-1] == plain.value


@pytest.mark.parametrize("kwargs, text", [({"limit": 0.1}, "ride_limit = 0.1"), ({"kp": -1.0}, "kp = -1.0"),
                                          ({"ki": 0.0, "initial": 1.0}, "needs ki > 0"),
                                          ({"initial": float("nan")}, "initial = nan")])
def test_the_pid_lagrangian_refuses_bad_settings_by_name(kwargs, text):
    args = {"limit": 1.0, "kp": 1.0, "ki": 1.0, "kd": 1.0, "initial": 1.0, **kwargs}
    with pytest.raises(ValueError, match=text.replace("(", r"\(")):
        PIDLagrangian(**args)
    with pytest.raises(ValueError, match="ride = inf"):
        PIDLagrangian(1.0, 1.0, 1.0, 1.0).correct(math.inf)


def test_the_checkpoint_score_is_power_within_the_limit_else_minus_the_excess():
    assert power_at_limit(5.0, 0.99, 1.0) == 5.0
    assert power_at_limit(9.0, 1.02, 1.0) == pytest.approx(-0.02)


def test_the_rides_standard_error_is_the_spread_of_the_ride_over_draws_of_roads():
    """ride_and_error's delta-method error of a ratio of paired means: over many draws of 16 roads from a
    population whose passive and controlled RMS are correlated (rough roads are rough for both), the ride's
    spread across draws is the mean estimated error, within 10 %."""
    rng = np.random.default_rng(0)
    roughness = rng.lognormal(0.0, 0.5, 100_000)  # a road's roughness: mixed roads vary a lot
    passive = roughness * rng.normal(1.0, 0.05, roughness.size)
    accels = roughness * rng.normal(1.02, 0.06, roughness.size)
    rides, errors = [], []
    for _ in range(4000):
        k = rng.integers(0, roughness.size, 16)
        r, se = ride_and_error(accels[k], passive[k])
        rides.append(r)
        errors.append(se)
    assert np.std(rides) == pytest.approx(np.mean(errors), rel=0.1)
    assert ride_and_error([2.0, 4.0], [1.0, 2.0]) == (2.0, 0.0)  # every road the same ratio: no error
    assert ride_and_error([1.1], [1.0])[1] == 0.0
    with pytest.raises(ValueError, match="of one length"):
        ride_and_error([1.0, 2.0], [1.0])


def test_a_margin_holds_the_ride_plus_its_standard_errors_below_the_limit():
    """margin_se: the multiplier is corrected with, and a checkpoint kept on, the ride plus margin_se of its
    standard errors over the evaluation roads; margin 0 is the ride itself."""
    passive = np.array([0.5, 1.0, 1.5, 2.0])
    accels = passive * np.array([0.97, 1.01, 0.95, 1.03])
    ride, se = ride_and_error(accels, passive)
    assert ride < 1.0 < ride + 2.0 * se
    for margin, within in ((0.0, True), (2.0, False)):
        _, mult = recipe_settings(1.0, {"kp": 2.0, "ki": 1.0, "kd": 2.0, "margin_se": margin})
        hooks = RideLimitHooks("ppo", mult, 1.0, passive, margin)
        ev = {"mean_power_w": 5.0, "rms_body_accel_mps2": float(np.mean(accels)),
              "rms_by_road_mps2": tuple(accels)}
        hooks.on_evaluation(ev)
        assert ev["ride_vs_passive_runs"] == pytest.approx(ride) and ev["ride_se"] == pytest.approx(se)
        assert ev["ride_bound"] == pytest.approx(ride + margin * se) and mult.last_ride == ev["ride_bound"]
        assert (hooks.score(ev) == 5.0) is within
    with pytest.raises(ValueError, match=r"margin_se = 6 is outside its valid range \[0, 5\]"):
        recipe_settings(1.0, {"kp": 2.0, "ki": 1.0, "kd": 2.0, "margin_se": 6})


# ------------------------------------------------------------------------------------------- the base
def test_the_base_is_the_most_power_within_the_limit_or_the_softest():
    # RHES-v0 (20 bar pre-charge, the load alone) rides 2.3-4.2 times the passive damper on these short roads
    env_id, kw = "RHES-v0", dict(SHORT)
    spec, table = choose_base(env_id, kw, ["C"], 2.65, 2, ("load",), slack=0.0)
    assert len(table) == len(base_grid(("load",)))
    within = [t for t in table if t["ride"] <= 2.65]
    assert 0 < len(within) < len(table) and spec.name == max(within, key=lambda t: t["power_w"])["rule"]
    assert spec.name != max(table, key=lambda t: t["power_w"])["rule"]  # the most power of all rides rougher
    soft, table = choose_base(env_id, kw, ["C"], 1.0, 2, ("load",), slack=0.0)
    assert all(t["ride"] > 1.0 for t in table) and soft.name == min(table, key=lambda t: t["ride"])["rule"]


def test_the_base_may_ride_base_slack_above_the_limit():
    env_id, kw = "RHES-v0", dict(SHORT)
    _, table = choose_base(env_id, kw, ["C"], 2.65, 2, ("load",), slack=0.0)

    def best(limit):
        return max((t for t in table if t["ride"] <= limit), key=lambda t: t["power_w"])["rule"]

    # a limit just below a candidate's ride, where that candidate (or another within 5 %) is the better base
    softest = min(t["ride"] for t in table)
    limits = [t["ride"] / 1.05 for t in table if t["ride"] / 1.05 >= softest]
    limit = next(lim for lim in limits if best(lim) != best(lim * 1.05))
    strict, _ = choose_base(env_id, kw, ["C"], limit, 2, ("load",), slack=0.0)
    loose, table2 = choose_base(env_id, kw, ["C"], limit, 2, ("load",), slack=0.05)
    assert table2 == table  # the slack changes the choice, not the figures
    assert strict.name == best(limit) and loose.name == best(limit * 1.05) != strict.name
    with pytest.raises(ValueError, match=r"base_slack = 0.5 is outside its valid range \[0, 0.1\]"):
        choose_base(env_id, kw, ["C"], 1.0, 2, ("load",), slack=0.5)


# ------------------------------------------------------------------------- train.py --ride-limit, evaluate
@pytest.fixture(scope="module")
def unit(tmp_path_factory):
    """Two tiny ride-limit runs (seeds 0 and 1) of PPO on class C, short episodes."""
    out = tmp_path_factory.mktemp("ride_limit")
    for seed in (0, 1):
        proc = run("train.py", "--ride-limit", "1.0", "--road-classes", "C", "--timesteps", "1024", "--n-envs", "4",
                   "--seed", str(seed), "--log-dir", str(out), "--run-name", f"C_s{seed}", "--no-progress",
                   "--env-kwarg", f"episode_length={SHORT['episode_length']}",
                   "--env-kwarg", f"warmup_distance={SHORT['warmup_distance']}",
                   "--hyperparams", "n_steps=128", "batch_size=128", "n_epochs=1", "eval_freq=256", "eval_roads=2",
                   "ride_limit={kp: 2.0, ki: 1.0, kd: 2.0, initial: 1.0, base_roads: 2, scale: 1.0}")
        assert proc.returncode == 0, proc.stderr[-3000:]
    return out / "ppo"


def test_a_ride_limit_run_starts_at_its_base_and_keeps_the_best_power_within_the_limit(unit):
    run_dir = unit / "C_s0"
    rec = yaml.safe_load((run_dir / "RHESSemiActive-v0" / "run.yml").read_text())["ride_limit"]
    assert rec["settings"]["base_slack"] == 0.01  # the recipe's: a base may ride 1 % above the limit
    within = [t for t in rec["base_candidates"] if t["ride"] <= 1.01]
    assert rec["limit"] == 1.0 and rec["base"] == max(within, key=lambda t: t["power_w"])["rule"]
    config = yaml.safe_load((run_dir / "RHESSemiActive-v0" / "config.yml").read_text())
    wrapper = config["env_wrapper"][0]["agents.residual.ResidualRule"]
    recipe = yaml.safe_load((ROOT / "agents" / "hyperparams" / "ride_limit" / "ppo.yml").read_text())
    assert config["learning_rate"] == recipe["RHESSemiActive-v0"]["learning_rate"] == 3e-4
    assert config["env_kwargs"]["opening_exponent"] == 3.0
    hp = yaml.safe_load((run_dir / "RHESSemiActive-v0" / "run.yml").read_text())["hyperparams"]
    assert hp["critic_warmup"] == recipe["train_py"]["default"]["critic_warmup"] == 200_000  # the critic first
    spec = at_ride.base_of(at_ride.ControllerSpec.sb3(str(run_dir / "best_model.zip"), "ppo"))
    assert spec.name == rec["base"] and wrapper["scale"] == 1.0
    with open(run_dir / "evaluations.csv") as f:
        evals = list(csv.DictReader(f))
    with open(run_dir / "lagrange.csv") as f:
        lam = list(csv.DictReader(f))
    assert len(lam) == len(evals) >= 4  # one multiplier update per periodic evaluation
    for e, row in zip(evals, lam):  # the multiplier follows the evaluated ride over the passive runs
        assert float(row["ride_bound"]) == float(e["ride_bound"]) == pytest.approx(float(e["ride_vs_passive_runs"]))
        assert float(e["ride_vs_passive_runs"]) == pytest.approx(float(e["rms_body_accel_mps2"])
                                                                 / rec["passive_accel_mps2"])
    scores = [float(e["score"]) for e in evals]
    best = max(range(len(evals)), key=lambda k: scores[k])
    ok = [e for e in evals if float(e["ride_vs_passive_runs"]) <= 1.0]
    if ok:
        assert scores[best] == max(float(e["mean_power_w"]) for e in ok)


def test_a_run_that_never_rides_within_its_limit_says_so(unit, tmp_path):
    """run.yml records the best model's ride and whether it is within the limit; a limit no evaluation meets
    (0.5: nothing rides half as rough as the passive damper) warns by name, and its best model is the least
    excess."""
    rec = yaml.safe_load((unit / "C_s0" / "RHESSemiActive-v0" / "run.yml").read_text())["ride_limit"]
    assert rec["best_within_limit"] == (rec["best_ride"] <= 1.0)
    proc = run("train.py", "--ride-limit", "0.5", "--road-classes", "C", "--timesteps", "512", "--n-envs", "4",
               "--log-dir", str(tmp_path), "--run-name", "tight", "--no-progress",
               "--env-kwarg", f"episode_length={SHORT['episode_length']}",
               "--env-kwarg", f"warmup_distance={SHORT['warmup_distance']}",
               "--hyperparams", "n_steps=128", "batch_size=128", "n_epochs=1", "eval_freq=256", "eval_roads=2",
               "ride_limit={kp: 2.0, ki: 1.0, kd: 2.0, initial: 1.0, base_roads: 2}")
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "no periodic evaluation rode within ride_limit = 0.5" in proc.stderr and "base_slack: 0" in proc.stderr
    rec = yaml.safe_load((tmp_path / "ppo" / "tight" / "RHESSemiActive-v0" / "run.yml").read_text())["ride_limit"]
    assert rec["best_within_limit"] is False and rec["best_ride"] > 0.5


def test_a_best_model_from_the_critics_warm_up_is_named_as_its_base(unit, tmp_path):
    """A best model saved during the critic's warm-up is the base with the untrained residual: run.yml says so
    (``best_in_warmup``, ``best_timesteps``) and train() warns by name; one saved after it does neither."""
    import warnings

    from agents.training import _check_ride_kept

    rec = yaml.safe_load((unit / "C_s0" / "RHESSemiActive-v0" / "run.yml").read_text())["ride_limit"]
    assert rec["best_in_warmup"] is True and rec["best_timesteps"] <= 1024  # 1024 steps, all in the 200 k warm-up
    row = {"timesteps": 200_000, "ride_vs_passive_runs": 0.99, "ride_bound": 0.99}
    record = {"limit": 1.0, "base": "skyhook-ADD 4 Hz bypass 0/1 load 200"}
    with pytest.warns(RuntimeWarning, match=r"checkpoint of the critic's warm-up \(step 200,000 of critic_warmup = "
                                            r"200,000\), its base 'skyhook-ADD 4 Hz bypass 0/1 load 200'"):
        _check_ride_kept(record, row, tmp_path, warmup=200_000)
    assert record["best_in_warmup"] is True and record["best_within_limit"] is True
    record = {"limit": 1.0, "base": "b"}
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        _check_ride_kept(record, {**row, "timesteps": 220_032}, tmp_path, warmup=200_000)
        _check_ride_kept({"limit": 1.0}, row, tmp_path, warmup=0)  # no warm-up: nothing to say
    assert record["best_in_warmup"] is False and record["best_timesteps"] == 220_032


def test_sac_trains_for_a_ride_limit_through_the_relabelling_replay_buffer(tmp_path):
    proc = run("train.py", "--algo", "sac", "--ride-limit", "1.0", "--road-classes", "C", "--timesteps", "400",
               "--log-dir", str(tmp_path), "--no-progress", "--env-kwarg", f"episode_length={SHORT['episode_length']}",
               "--env-kwarg", f"warmup_distance={SHORT['warmup_distance']}",
               "--hyperparams", "learning_starts=100", "batch_size=32", "eval_freq=200", "eval_roads=2",
               "ride_limit={kp: 2.0, ki: 1.0, kd: 2.0, initial: 1.0, base_roads: 2}")
    assert proc.returncode == 0, proc.stderr[-3000:]
    run_dir = tmp_path / "sac" / "RHESSemiActive-v0_1"
    config = yaml.safe_load((run_dir / "RHESSemiActive-v0" / "config.yml").read_text())
    assert config["target_entropy"] == -6.0 and "agents.residual.ResidualRule" in config["env_wrapper"][0]
    with open(run_dir / "lagrange.csv") as f:
        assert len(list(csv.DictReader(f))) == 2


def test_ride_limit_refusals_name_the_setting(tmp_path):
    proc = run("train.py", "--ride-limit", "0.2", "--log-dir", str(tmp_path), "--no-progress")
    assert proc.returncode == 2 and "ride_limit = 0.2" in proc.stderr
    proc = run("train.py", "--ride-limit", "1.0", "--reward-mode", "constrained", "--log-dir", str(tmp_path),
               "--no-progress")
    assert proc.returncode == 2 and "reward_mode = 'constrained'" in proc.stderr
    proc = run("train.py", "--ride-limit", "1.0", "--log-dir", str(tmp_path), "--no-progress", "--hyperparams",
               "ride_limit={kp: 2.0, ki: 1.0, kd: 2.0, base_slack: -0.1}")
    assert proc.returncode == 2 and "base_slack = -0.1 is outside its valid range [0, 0.1]" in proc.stderr
    assert not (tmp_path / "ppo").exists()


@pytest.mark.parametrize("script, args", [("train", ["--ride-limit", "0.2"]), ("train", ["--max-minutes", "0"]),
                                          ("evaluate", ["--at-ride", "0.2"])])
def test_a_bad_setting_is_refused_before_torch_loads(script, args, tmp_path):
    """A mistaken flag ends at once: the checks run before torch and stable-baselines3 are imported."""
    code = (f"import sys, {script}; rc = {script}.main({args + ['--no-progress']!r}); "
            "print(rc, 'torch' in sys.modules, 'stable_baselines3' in sys.modules)")
    proc = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env={**ENV, "PYTHONPATH": str(ROOT)},
                          capture_output=True, text=True, timeout=300)
    assert proc.stdout.split() == ["2", "False", "False"], proc.stdout + proc.stderr[-2000:]
    assert "is outside its valid range" in proc.stderr


def test_at_ride_compares_a_unit_of_seeds_with_each_familys_pick(unit, tmp_path):
    out = tmp_path / "out"
    proc = run("evaluate.py", "--at-ride", "1.0", "--model", str(unit / "C_s0"), str(unit / "C_s1"),
               "--road-classes", "C", "--seeds", "2", "--selection-seeds", "2", "--out", str(out),
               "--json", str(tmp_path / "r.json"), "--workers", "1", "--no-progress",
               "--env-kwarg", f"episode_length={SHORT['episode_length']}",
               "--env-kwarg", f"warmup_distance={SHORT['warmup_distance']}")
    assert proc.returncode == 0, proc.stderr[-3000:]
    res = json.loads((tmp_path / "r.json").read_text())
    assert res["env_kwargs"] == {"opening_exponent": 3.0, **SHORT}  # the units' own, with the caller's over them
    model = next(r for r in res["rows"] if r["kind"] == "model")
    assert model["seeds"] == 2 and model["unit"] == "C (2 runs)"  # what the runs' names share
    assert np.mean([s["power_w"] for s in model["per_seed"]]) == pytest.approx(model["power_w"])
    # 1024 steps, all in the critic's warm-up: each seed is its base, and the report says so
    assert [s["best_in_warmup"] for s in model["per_seed"]] == [True, True]
    assert ("2 of 2 seeds' best models are checkpoints of the critic's warm-up"
            in (out / "at_ride_1.00.md").read_text())
    assert model["ride_lo"] <= model["ride"] <= model["ride_hi"]
    assert {"fixed", "skyhook", "groundhook", "skyhook-ADD", "pressure", "best rule", "its base"} <= set(model["vs"])
    sel = res["points"]["C"]["selection"]
    for fam, d in model["vs"].items():  # each pick: the most power within the limit on the selection roads
        if fam in ("its base", "best rule") or not d["within_limit_on_selection"]:
            continue
        members = [p for p in sel.values() if p["family"] == fam and p["ride"] <= 1.0]
        assert sel[d["against"]]["power_w"] == max(p["power_w"] for p in members)
        assert d["lo"] <= d["mean"] <= d["hi"]
    fronts = res["points"]["C"]["fronts"]  # each family's front on the held-out roads, and the rules' together
    assert {"fixed", "skyhook", "groundhook", "skyhook-ADD", "pressure", "rules"} == set(model["at_own_ride"])
    for fam, d in model["at_own_ride"].items():
        rides = [p["ride"] for p in fronts.get(fam, [])]
        assert rides == sorted(rides)
        if d is None:  # the unit rides softer than every member of the family
            assert fam == "rules" or model["ride"] < rides[0]
            continue
        if fam == "rules":  # the best rule family at the unit's ride
            assert d == {**model["at_own_ride"][d["family"]], "family": d["family"]}
            assert d["front_power_w"] == max(v["front_power_w"] for f, v in model["at_own_ride"].items()
                                             if f in at_ride.RULE_FAMILIES and v is not None)
            continue
        assert set(d["between"]) <= {p["unit"] for p in fronts[fam]} and 0.0 <= d["weight"] <= 1.0
        assert d["lo"] <= d["mean"] <= d["hi"]
        assert d["mean"] == pytest.approx(model["power_w"] - d["front_power_w"])
    assert (out / "at_ride_1.00.png").stat().st_size > 20_000
    md = (out / "at_ride_1.00.md").read_text()
    assert "| C | C (2 runs) | model | 2 |" in md and "At the model's own ride" in md


def test_at_ride_refuses_a_bad_limit_and_a_missing_model(tmp_path):
    proc = run("evaluate.py", "--at-ride", "9", "--out", str(tmp_path), "--no-progress")
    assert proc.returncode == 2 and "ride_limit = 9.0" in proc.stderr
    proc = run("evaluate.py", "--at-ride", "1.0", "--model", str(tmp_path / "nothing"), "--no-progress")
    assert proc.returncode == 2 and "does not exist" in proc.stderr
    proc = run("evaluate.py", "--at-ride", "1.0", "--seeds", "1", "--out", str(tmp_path), "--no-progress")
    assert proc.returncode == 2 and "--seeds = 1 is outside its valid range [2, 500]" in proc.stderr
    assert not list(tmp_path.iterdir())  # refused before anything is written


# -------------------------------------------------------------------------------- the multi-objective form
@pytest.mark.parametrize("env_id", ["RHES-v0", "RHESSemiActive-v0"])
def test_the_vector_reward_at_the_envs_weights_is_its_scalar_reward_also_at_an_impact(env_id):
    kw = {"road_classes": "H", "speed": 28.0, "travel_weight": 0.5}
    mo_env, env = gym.make(f"mo-{env_id}", disable_env_checker=True, **kw), gym.make(env_id, **kw)
    w = mo_env.unwrapped.reward_weights
    assert mo_env.unwrapped.reward_space.shape == w.shape == (3,)
    mo_env.reset(seed=5), env.reset(seed=5)
    rng, hits, done = np.random.default_rng(0), 0, False
    while not done:
        a = rng.uniform(-1, 1, env.action_space.shape).astype(np.float32)
        o1, vec, *_ = mo_env.step(a)
        o2, r, term, trunc, info = env.step(a)
        assert np.array_equal(o1, o2) and abs(float(vec @ w) - r) <= 1e-12
        assert vec[1] == pytest.approx(-info["cost"], rel=1e-12)
        assert mo_env.unwrapped.reward_space.contains(vec)
        hits += info["rewards"]["end_stop"] != 0.0
        done = term or trunc
    assert hits >= 1  # the episode met the end stop: the penalty entry is what keeps the identity there


def test_the_multi_objective_form_refuses_the_constrained_reward():
    with pytest.raises(ValueError, match="reward_mode = 'constrained'"):
        gym.make("mo-RHESSemiActive-v0", disable_env_checker=True, reward_mode="constrained")


@pytest.mark.mo
@pytest.mark.parametrize("env_id", ["RHES-v0", "RHESSemiActive-v0"])
def test_mo_gymnasiums_linear_reward_gives_back_the_scalar_env(env_id):
    mo_gym = pytest.importorskip("mo_gymnasium")
    from mo_gymnasium.wrappers import LinearReward

    mo_env = mo_gym.make(f"mo-{env_id}")
    scalar, env = LinearReward(mo_env, weight=mo_env.unwrapped.reward_weights), gym.make(env_id)
    scalar.reset(seed=11), env.reset(seed=11)
    for k in range(300):
        a = env.action_space.sample()
        _, r1, *_, info = scalar.step(a)
        _, r2, *_ = env.step(a)
        assert abs(r1 - r2) <= 1e-12 and info["vector_reward"].shape == (3,)


def test_evaluation_roads_by_seed_are_each_seeds_own_and_seed_0s_are_the_shared_ones():
    """``eval_roads_by_seed``: seed s plays the evaluation block's roads s n .. s n + n - 1, so seed 0 keeps the
    roads every seed shares without it and no two seeds share one; a seed past the block is refused by name."""
    import gymnasium as gym

    from agents.training import eval_roads

    env = gym.make("RHESSemiActive-v0")
    shared = eval_roads(env, 16, ["B"])
    assert eval_roads(env, 16, ["B"], seed=0) == shared
    one, two = eval_roads(env, 16, ["B"], seed=1), eval_roads(env, 16, ["B"], seed=2)
    assert len({s for _, s in shared + one + two}) == 48 and [c for c, _ in one] == ["B"] * 16
    assert one[0][1] == shared[-1][1] + 1
    with pytest.raises(ValueError, match=r"eval_roads_by_seed: seed = 31 with eval_roads = 16 .* valid seeds \[0, 30\]"):
        eval_roads(env, 16, ["B"], seed=31)
    env.close()


# ------------------------------------------------------------------ one limit-conditioned policy for several
@pytest.fixture(scope="module")
def conditioned(tmp_path_factory):
    """A tiny limit-conditioned run (limits 1.0 and 1.2) of PPO on class C, short episodes."""
    out = tmp_path_factory.mktemp("conditioned")
    proc = run("train.py", "--ride-limit", "1.2", "1.0", "--road-classes", "C", "--timesteps", "1024", "--n-envs", "4",
               "--log-dir", str(out), "--run-name", "C_cond", "--no-progress",
               "--env-kwarg", f"episode_length={SHORT['episode_length']}",
               "--env-kwarg", f"warmup_distance={SHORT['warmup_distance']}",
               "--hyperparams", "n_steps=128", "batch_size=128", "n_epochs=1", "eval_freq=256", "eval_roads=2",
               "ride_limit={kp: 2.0, ki: 1.0, kd: 2.0, initial: 1.0, base_roads: 2, scale: 1.0}")
    assert proc.returncode == 0, proc.stderr[-3000:]
    return out / "ppo" / "C_cond"


def test_a_conditioned_run_keeps_a_base_and_a_multiplier_a_limit(conditioned):
    from agents.conditioned import score

    rec = yaml.safe_load((conditioned / "RHESSemiActive-v0" / "run.yml").read_text())["ride_limit"]
    assert rec["limits"] == [1.0, 1.2] and len(rec["bases"]) == 2  # sorted
    for limit, base in zip(rec["limits"], rec["bases"]):  # each limit's base is the recipe's pick at that limit
        within = [t for t in rec["base_candidates"] if t["ride"] <= limit * 1.01]
        assert base == max(within, key=lambda t: t["power_w"])["rule"]
    wrapper = yaml.safe_load((conditioned / "RHESSemiActive-v0" / "config.yml").read_text())["env_wrapper"][0]
    assert list(wrapper) == ["agents.conditioned.LimitConditioned"]
    with open(conditioned / "evaluations.csv") as f:
        evals = list(csv.DictReader(f))
    with open(conditioned / "lagrange.csv") as f:
        lam = list(csv.DictReader(f))
    assert len(evals) >= 4 and len(lam) == 2 * len(evals)  # one correction a limit and evaluation
    for limit in ("1.00", "1.20"):
        rows = [r for r in lam if f"{float(r['limit']):.2f}" == limit]
        assert [float(r["ride_bound"]) for r in rows] == [float(e[f"ride_bound@{limit}"]) for e in evals]
        # each evaluation records the multiplier its policy trained under: the one the last correction set
        assert [float(e[f"lambda@{limit}"]) for e in evals[1:]] == [float(r["lambda"]) for r in rows[:-1]]
    for e in evals:  # the score: the mean power over the limits if each is held, else minus the total excess
        assert float(e["score"]) == pytest.approx(score({k: float(v) for k, v in e.items()}, [1.0, 1.2]))


def test_a_conditioned_unit_asked_a_limit_acts_on_that_limits_base(conditioned):
    from agents.controllers import ControllerSpec
    from agents.models import SB3Controller, check_model
    from agents.policies import env_wrappers, wrap_env

    env = gym.make("RHESSemiActive-v0", opening_exponent=3.0, **SHORT)
    files = check_model(conditioned / "best_model.zip", env)  # its observation: the env's and the limit
    assert files.conditioned and files.spec(limit=1.1).kwargs()["limit"] == 1.1
    rec = yaml.safe_load((conditioned / "RHESSemiActive-v0" / "run.yml").read_text())["ride_limit"]
    for limit, base in ((1.0, rec["bases"][0]), (1.1, rec["bases"][0]), (1.2, rec["bases"][1])):
        spec = at_ride.base_of(ControllerSpec.sb3(str(files.zip), "ppo", limit=limit))
        assert spec.name == base  # between two trained limits: the base of the one below
        ctrl = SB3Controller(files.zip, limit, env)
        assert ctrl._augment[0](np.zeros((3, 14)))[:, -1] == pytest.approx([limit - 1.0] * 3)
    with pytest.raises(ValueError, match=r"limit = 1.3 is outside the range this policy was trained on, \[1, 1.2\]"):
        SB3Controller(files.zip, 1.3, env)
    wrapped = wrap_env(gym.make("RHESSemiActive-v0", opening_exponent=3.0, **SHORT), env_wrappers(files.hyperparams))
    obs, _ = wrapped.reset(seed=0)  # the zoo's wrapper (rl_zoo3.enjoy) plays its first limit
    assert obs.shape == wrapped.observation_space.shape == (15,) and obs[-1] == 0.0


def test_the_training_cars_hold_the_limits_in_turn_each_with_its_multiplier():
    from agents.conditioned import LimitConditioned, PerCarMultiplier
    from agents.training import make_training_env

    bases = [{"rule": "SkyhookRule"}, {"rule": "FixedSetting", "load": 50.0, "bypass": 1.0}]
    env = gym.make("RHESSemiActive-v0", opening_exponent=3.0, **SHORT).unwrapped
    venv = make_training_env("RHESSemiActive-v0", 4, 0, {"opening_exponent": 3.0, **SHORT}, "batched",
                             [(LimitConditioned, {"limits": [1.0, 1.3], "bases": bases})])
    obs = venv.reset()
    assert obs.shape == (4, 15) and obs[:, -1] == pytest.approx([0.0, 0.3, 0.0, 0.3])
    ms = [PIDLagrangian(v, 1.0, 1.0, 0.0, initial=lam) for v, lam in ((1.0, 2.0), (1.3, 0.5))]
    assert PerCarMultiplier(ms, 4).value.tolist() == [2.0, 0.5, 2.0, 0.5]
    venv.close()


def test_at_ride_asks_a_conditioned_unit_the_limit_and_pairs_it_with_another_unit(unit, conditioned, tmp_path):
    proc = run("evaluate.py", "--at-ride", "1.2", "--model", str(unit / "C_s0"), str(unit / "C_s1"),
               "--model", str(conditioned), "--road-classes", "C", "--seeds", "2", "--selection-seeds", "2",
               "--out", str(tmp_path), "--json", str(tmp_path / "r.json"), "--workers", "1", "--no-progress",
               "--env-kwarg", f"episode_length={SHORT['episode_length']}",
               "--env-kwarg", f"warmup_distance={SHORT['warmup_distance']}")
    assert proc.returncode == 0, proc.stderr[-3000:]
    res = json.loads((tmp_path / "r.json").read_text())
    models = {r["unit"]: r for r in res["rows"] if r["kind"] == "model"}
    cond, one = models["C_cond"], models["C (2 runs)"]
    rec = yaml.safe_load((conditioned / "RHESSemiActive-v0" / "run.yml").read_text())["ride_limit"]
    base = next(r for r in res["rows"] if r["kind"] == "base" and r["family"] == "base of C_cond")
    assert base["unit"] == rec["bases"][1]  # asked 1.2: the base of its limit 1.2
    d, back = cond["vs_units"]["C (2 runs)"], one["vs_units"]["C_cond"]
    assert d["mean"] == pytest.approx(cond["power_w"] - one["power_w"]) and d["lo"] <= d["mean"] <= d["hi"]
    assert back["mean"] == pytest.approx(-d["mean"]) and d["ratio"] == pytest.approx(cond["power_w"] / one["power_w"])
    md = (tmp_path / "at_ride_1.20.md").read_text()
    assert "Unit against unit" in md and f"| C | C_cond | C (2 runs) | {d['mean']:+.2f} W" in md


def test_the_hypervolume_is_the_area_a_front_dominates_up_to_the_reference():
    from agents.stats import hypervolume

    # three points a limit apart: each one's power over the ride up to the next, and the last up to 1.3
    assert hypervolume([(1.2, 14.0), (1.0, 5.0), (1.1, 10.0)], 1.3) == pytest.approx(5 * 0.1 + 10 * 0.1 + 14 * 0.1)
    # a dominated point adds nothing, one beyond the reference nothing, a point at no power nothing
    assert hypervolume([(1.0, 5.0), (1.05, 3.0), (1.2, 14.0), (1.4, 50.0), (0.9, 0.0)], 1.3) == pytest.approx(2.4)
    assert hypervolume([], 1.3) == 0.0


def test_balanced_limits_scale_each_limits_rewards_by_its_own_return_spread():
    from stable_baselines3.common.vec_env import VecEnv

    from agents.conditioned import balanced

    class Fixed(VecEnv):  # two limits in turn: car 0 and 2 rewards of 1, cars 1 and 3 of 100
        def __init__(self):
            super().__init__(4, gym.spaces.Box(-1, 1, (1,)), gym.spaces.Box(-1, 1, (1,)))
            self.rng = np.random.default_rng(0)

        def reset(self):
            return np.zeros((4, 1), dtype=np.float32)

        def step_async(self, actions):
            pass

        def step_wait(self):
            r = np.array([1.0, 100.0, 1.0, 100.0]) * self.rng.uniform(0.5, 1.5, 4)
            return np.zeros((4, 1), dtype=np.float32), r, np.zeros(4, bool), [{} for _ in range(4)]

        def close(self):
            pass

        def get_attr(self, *a, **k):
            return [None] * 4

        def set_attr(self, *a, **k):
            pass

        def env_method(self, *a, **k):
            return []

        def env_is_wrapped(self, *a, **k):
            return [False] * 4

    venv = balanced(Fixed(), 2, 0.9)
    venv.reset()
    out = np.array([venv.step(np.zeros((4, 1)))[1] for _ in range(600)])[300:]  # once the scales have settled
    small, large = out[:, ::2].std(), out[:, 1::2].std()
    assert small == pytest.approx(large, rel=0.2)  # 100 times apart before, the same spread after
    with pytest.raises(ValueError, match="balance_limits"):
        recipe_settings(1.0, {"kp": 1.0, "ki": 1.0, "kd": 0.0, "balance_limits": "yes"})
