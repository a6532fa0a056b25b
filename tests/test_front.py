"""The learned-front study (``python -m studies.front.study``) on its tiny budget through Ray Tune, the same files a
full run writes, resuming without retraining; and its pieces: the ride constraint's multiplier, the
relabelling replay buffer, the power-at-equal-ride picks and the two-level bootstrap.

The tiny run is marked ``ray`` (needs the ``[ray]`` extra, which ``.ci/run`` installs); the pieces are not."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

ROOT = Path(__file__).resolve().parent.parent
ENV = {**os.environ, "PYTHONPATH": str(ROOT), "OMP_NUM_THREADS": "1"}


@pytest.mark.ray
def test_the_tiny_front_run_writes_the_full_runs_files_and_resumes(tmp_path):
    pytest.importorskip("ray.tune", reason="the [ray] extra is not installed: pip install -e '.[ray]'")
    out = tmp_path / "front"
    cmd = [sys.executable, "-m", "studies.front.study", "--points", "2", "--seeds", "1", "--timesteps", "2000",
           "--episodes", "2", "--out", str(out), "--no-progress"]
    proc = subprocess.run(cmd, cwd=ROOT, env=ENV, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-5000:]
    for name in ("FRONT.md", "front_power_ride.png", "records.json", "trials.json"):
        assert (out / name).is_file(), name
    trials = json.loads((out / "trials.json").read_text())["trials"]
    points = {(t["trial"]["algo"], t["point"], t["trial"]["residual"]) for t in trials}
    assert points == {("sac", "ride_1.00", False), ("sac", "ride_1.30", False), ("ppo", "ride_1.00", False),
                      ("ppo", "ride_1.30", False), ("sac", "conditioned", False),
                      ("sac", "ride_1.00", True), ("ppo", "ride_1.00", True),  # residual: on the skyhook rule
                      ("sac", "ride_1.30", True)}  # ... on the fixed front's setting (PPO: its first residual points)
    for t in trials:  # each trial is a train.py run folder
        run = out / "runs" / t["trial"]["algo"] / f"{'residual_' if t['trial']['residual'] else ''}{t['point']}_s0"
        assert (run / "best_model.zip").is_file() and (run / "RHESSemiActive-v0" / "args.yml").is_file()
        if t["point"] != "conditioned":
            assert (run / "lagrange.csv").is_file()
        wrapper = yaml.safe_load((run / "RHESSemiActive-v0" / "config.yml").read_text()).get("env_wrapper")
        assert (wrapper is not None) == t["trial"]["residual"]  # what rl_zoo3.enjoy applies to the env
    recs = json.loads((out / "records.json").read_text())
    keys = {"env_id", "env_kwargs", "controller", "family", "algo", "training_seed", "trade_off_point", "road_class",
            "speed", "episodes", "mean_power_w", "ci95_power_w", "rms_body_accel_mps2", "accel_vs_passive", "road_seeds"}
    assert recs and keys <= set(recs[0])
    held = [r for r in recs if r["set"] == "held_out"]
    assert {r["road_class"] for r in held} == {"A", "B", "C", "D", "mixed"}
    assert {r["episodes"] for r in held if r["road_class"] == "mixed"} == {4}  # mixed: twice the roads
    rl_families = {"SAC", "PPO", "residual SAC", "residual PPO", "conditioned SAC"}
    assert {"fixed", "heuristic", "passive"} | rl_families <= {r["family"] for r in held}
    for r in held:  # the RL policies act through the study's bypass curve, the baselines through the env's own
        rl = r["family"] in rl_families
        assert r["env_kwargs"].get("opening_exponent") == (3.0 if rl else None), r
    text = (out / "FRONT.md").read_text()
    assert "Power at equal ride" in text and "class C, ride 1.0" in text and "## Per controller" in text
    assert "](front_power_ride.png)" in text
    # resumable: every trial's run folder is complete, so a second run trains nothing (no Ray is started)
    from studies.front.study import choose_limits, run_trials, trial_done, trials_of

    trials = trials_of(["sac", "ppo"], choose_limits(2), 1, 2000, 2, True, residual_points=4)
    assert len(trials) == 8 and all(trial_done(t, out / "runs") for t in trials)
    stamps = {t: (t.run_dir(out / "runs") / "RHESSemiActive-v0" / "run.yml").stat().st_mtime_ns for t in trials}
    again = run_trials(trials, out / "runs", 2, None, False)
    assert len(again) == 8
    assert stamps == {t: (t.run_dir(out / "runs") / "RHESSemiActive-v0" / "run.yml").stat().st_mtime_ns
                      for t in trials}  # no trial written again
    assert {r["point"] for r in again} == {"ride_1.00", "ride_1.30", "conditioned"}
    assert (out / "runs" / "episodes.json").is_file()  # --report-only rewrites the report from it


def test_front_without_ray_says_which_extra(tmp_path):
    code = ("import sys; sys.modules['ray'] = None\n"
            "from studies.front.study import run_trials, Trial\n"
            "from pathlib import Path\n"
            "run_trials([Trial('sac', 1.0, 0, 10)], Path(sys.argv[1]), 1, None, False)\n")
    proc = subprocess.run([sys.executable, "-c", code, str(tmp_path)], cwd=ROOT, env=ENV, capture_output=True,
                          text=True, timeout=300)
    assert proc.returncode != 0 and "pip install -e '.[ray]'" in proc.stderr
    assert len([line for line in proc.stderr.strip().splitlines() if line]) == 1  # one line, no traceback


def test_front_refuses_bad_flags_by_name():
    for args, text in ((["--points", "7"], "points = 7 is outside its valid range [1, 5]"),
                       (["--algo", "a2c"], "--algo 'a2c' is not valid"),
                       (["--classes", "A,Z"], "'Z' is not one of"),
                       (["--seeds", "0"], "--seeds 0 is outside its valid range"),
                       (["--opening-exponent", "9"], "--opening-exponent 9.0 is outside its valid range [1, 5]")):
        proc = subprocess.run([sys.executable, "-m", "studies.front.study", *args], cwd=ROOT, env=ENV, capture_output=True,
                              text=True, timeout=120)
        assert proc.returncode == 2 and text in proc.stderr, (args, proc.stderr[-500:])


def test_the_multiplier_rises_above_the_limit_and_falls_below_it():
    from agents.lagrangian import Multiplier

    m = Multiplier(1.0, initial=1.0, rate=0.1, window=100)
    for _ in range(10):
        m.observe(np.full(100, 1.5**2))  # riding at 1.5 times passive: too rough
    assert m.value > 1.0 and m.last_ride == pytest.approx(1.5)
    high = m.value
    for _ in range(10):
        m.observe(np.full(100, 0.5**2))
    assert m.value < high and len(m.history) == 20
    with pytest.raises(ValueError, match="ride limit = 50"):
        Multiplier(50.0)


def test_the_replay_buffer_reweighs_stored_rewards_with_the_current_multiplier():
    import gymnasium as gym

    from agents.lagrangian import Multiplier, RelabelledReplayBuffer

    m = Multiplier(1.0, initial=2.0)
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

    from agents.lagrangian import Multiplier, RideConstraint

    m = Multiplier(1.0, initial=1000.0)
    venv = RideConstraint(DummyVecEnv([lambda: gym.make("RHESSemiActive-v0")]), m, 1.0)
    venv.seed(0)
    venv.reset()
    _, reward, _, infos = venv.step(np.zeros((1, 2), dtype=np.float32))
    terms = infos[0]["rewards"]
    # the env's reward is power + comfort + end_stop (its travel_weight is 0 by default)
    expect = (terms["power"] + terms["end_stop"] - 1000.0 * infos[0]["ride2"]) / 1001.0
    assert reward[0] == pytest.approx(expect, rel=1e-5) and abs(reward[0]) < 10.0  # bounded at any multiplier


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


def test_the_evaluation_reuses_only_what_is_still_valid(tmp_path):
    """An earlier evaluation's episodes are reused only if this version wrote them, a policy's only if its
    model file is older than them."""
    from studies.front.study import reusable
    from rhes_gym import __version__

    model = tmp_path / "ppo" / "ride_1.00_s0" / "best_model.zip"
    model.parent.mkdir(parents=True)
    model.write_bytes(b"zip")
    base = {"controller": "fixed load=200 bypass=0", "road_class": "C", "seed": 3, "env_kwargs": {}}
    rl = {"controller": "PPO ride<=1.00 s0", "road_class": "C", "seed": 3, "env_kwargs": {"opening_exponent": 3.0},
          "algo": "ppo", "point": "ride_1.00", "train_seed": 0, "wk_rms_body_accel_mps2": 0.8}
    cache = tmp_path / "episodes.json"
    cache.write_text(json.dumps({"records": {"held_out": [base, rl]}, "version": __version__}))
    assert {k[1] for k in reusable(tmp_path)} == {base["controller"], rl["controller"]}
    os.utime(model, ns=(cache.stat().st_mtime_ns + 10**9,) * 2)  # the policy was retrained since
    assert {k[1] for k in reusable(tmp_path)} == {base["controller"]}
    cache.write_text(json.dumps({"records": {"held_out": [base]}, "version": "0.0.1"}))
    assert reusable(tmp_path) == {}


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


def test_class_multipliers_hold_the_limit_on_each_class_not_on_their_pool():
    from agents.lagrangian import ClassMultipliers

    m = ClassMultipliers(1.3, "ABCD", initial=1.0, rate=0.1, window=100)
    codes = m.code(["A", "C"] * 50)
    for _ in range(10):  # A rides 1.8 times passive (too rough), C 1.2 (within): a pool of the two is at 1.53
        m.observe(np.where(codes == 0, 1.8**2, 1.2**2), codes)
    assert m.by_class["A"].value > 1.0 > m.by_class["C"].value  # one rises, the other falls
    assert m.by_class["B"].value == 1.0 and not m.by_class["B"].history  # no steps of B: untouched
    assert m.by_class["A"].last_ride == pytest.approx(1.8) and m.last_ride == pytest.approx(1.8)
    assert list(m.values(m.code(["C", "A"]))) == [m.by_class["C"].value, m.by_class["A"].value]
    with pytest.raises(ValueError, match="not one of this constraint's classes"):
        m.code(["A", "mixed"])
    with pytest.raises(ValueError, match="each road class once"):
        ClassMultipliers(1.3, "AAB")


def test_the_per_class_constraint_weighs_each_car_with_its_class_multiplier():
    import gymnasium as gym

    from agents.lagrangian import ClassMultipliers, Multiplier, RelabelledReplayBuffer, RideConstraint
    from rhes_gym.vector import as_sb3

    m = ClassMultipliers(1.0, "ABCD", initial=1.0)
    m.by_class["A"].value, m.by_class["D"].value = 3.0, 0.5
    venv = RideConstraint(as_sb3(gym.make_vec("RHESSemiActive-v0", num_envs=2, road_classes="AD")), m, 1.0)
    venv.seed(1)
    venv.reset()
    _, reward, _, infos = venv.step(np.zeros((2, 2), dtype=np.float32))
    assert {i["road_class"] for i in infos} <= set("AD")
    for k, i in enumerate(infos):
        lam = m.by_class[i["road_class"]].value
        assert i["ride_lambda"] == lam and i["ride_class"] == "ABCD".index(i["road_class"])
        # the same step under one pooled multiplier at this car's class's value gives this car's reward
        pooled = RideConstraint(as_sb3(gym.make_vec("RHESSemiActive-v0", num_envs=2, road_classes="AD")),
                                Multiplier(1.0, initial=lam), 1.0)
        pooled.seed(1)
        pooled.reset()
        assert pooled.step(np.zeros((2, 2), dtype=np.float32))[1][k] == reward[k]
    assert len({i["ride_lambda"] for i in infos}) == 2, "the seed should draw one road of each class"
    # the replay buffer re-weighs each stored transition with its own class's multiplier at sampling time
    space = gym.spaces.Box(-1, 1, (3,))
    buf = RelabelledReplayBuffer(10, space, gym.spaces.Box(-1, 1, (1,)), device="cpu", n_envs=2, multiplier=m)
    base, ride2 = np.array([1.0, 0.5]), np.array([0.25, 1.0])
    infos = [{"ride2": ride2[0], "ride_lambda": 3.0, "ride_class": 0}, {"ride2": ride2[1], "ride_lambda": 0.5,
                                                                       "ride_class": 3}]
    buf.add(np.zeros((2, 3)), np.zeros((2, 3)), np.zeros((2, 1)),
            (base - np.array([3.0, 0.5]) * ride2) / np.array([4.0, 1.5]), np.zeros(2), infos)
    m.by_class["A"].value, m.by_class["D"].value = 1.0, 2.0
    s = buf._get_samples(np.zeros(64, dtype=int))
    got = np.unique(np.round(s.rewards.numpy().ravel().astype(float), 5))
    assert got == pytest.approx(np.sort((base - np.array([1.0, 2.0]) * ride2) / np.array([2.0, 3.0])), abs=1e-5)


def test_the_per_class_hooks_rank_by_the_roughest_class():
    from studies.front.study import ClassConstraintHooks, Trial

    hooks = ClassConstraintHooks("ppo", 1.3, 1.0)
    assert hooks.multiplier.by_class["A"].window == 32_768 // 4
    assert hooks.score({"mean_power_w": 20.0, "ride_vs_passive": 1.2, "ride_worst_class": 1.25}) == 20.0
    assert hooks.score({"mean_power_w": 20.0, "ride_vs_passive": 1.2, "ride_worst_class": 1.5}) == pytest.approx(-0.2)
    t = Trial("ppo", 1.3, 1, 1000, residual=True, per_class=True)
    assert t.folder == "residual_ride_1.30_per_class" and t.run_dir(Path("r")).name == "residual_ride_1.30_per_class_s1"


def test_the_studys_plain_sac_learns_from_scratch_whatever_the_shipped_recipe():
    """sac.yml's RHESSemiActive-v0 entry makes SAC a residual on the skyhook rule; the study's plain SAC trials
    take the env's own action with SB3's entropy target, its residual trials their own base."""
    from studies.front.study import Trial
    from agents.training import check_hyperparams, env_wrappers, load_hyperparams

    base = load_hyperparams("sac", "RHESSemiActive-v0")
    assert [c.__name__ for c, _ in env_wrappers(base)] == ["ResidualRule"]
    plain = {**base, **Trial("sac", 1.0, 0, 1000).hyperparams}
    check_hyperparams(plain)
    assert env_wrappers(plain) == [] and plain["target_entropy"] == "auto"
    residual = {**base, **Trial("sac", 1.0, 0, 1000, residual=True).hyperparams}
    assert [c.__name__ for c, _ in env_wrappers(residual)] == ["ResidualRule"]
    assert residual["target_entropy"] == -6.0


def test_the_benchmark_sections_are_rendered_again_from_their_jsons_alone(tmp_path):
    """--sections-only rewrites what docs/FRONT.md appends from the benchmarks' JSONs, the study's own part kept:
    on the committed files it changes nothing; without the per-class JSONs their section goes, the rest stays."""
    import shutil

    from studies.front.study import main

    out = tmp_path / "front"
    out.mkdir()
    for p in (ROOT / "docs" / "front").glob("*.json"):
        shutil.copy(p, out / p.name)
    report = tmp_path / "FRONT.md"
    committed = (ROOT / "docs" / "FRONT.md").read_text()
    report.write_text(committed)
    assert main(["--sections-only", "--out", str(out), "--report", str(report)]) == 0
    assert report.read_text() == committed
    for p in out.glob("per_class*.json"):
        p.unlink()
    main(["--sections-only", "--out", str(out), "--report", str(report)])
    text = report.read_text()
    assert "## The front per road class" not in text and "## A clairvoyant reference" in text
    assert text.split("## A clairvoyant reference")[0] == committed.split("## A clairvoyant reference")[0]
    with pytest.raises(SystemExit):
        main(["--sections-only", "--out", str(out), "--report", str(tmp_path / "missing.md")])


def test_the_multiplier_can_follow_the_evaluated_ride_instead_of_the_training_steps(tmp_path):
    """dual = "evaluation": no dual step from the training steps; one from each periodic evaluation's ride (the
    deterministic policy's, which is what is scored), up above the limit and down below it; train() calls
    the hooks with every evaluation before scoring it."""
    from studies.front.study import ENV_ID, ConstraintHooks, Trial, trial_hooks
    from agents.lagrangian import Multiplier
    from agents.training import train

    m = Multiplier(1.0, initial=1.0, rate=1.0, window=None)
    m.observe(np.full(100_000, 4.0))  # rough training steps: no step
    assert m.value == 1.0 and m.history == []
    m.correct(1.1)
    assert m.value == pytest.approx(np.exp(0.21)) and m.last_ride == pytest.approx(1.1)
    m.correct(0.9)
    assert m.value == pytest.approx(np.exp(0.21 - 0.19)) and len(m.history) == 2
    with pytest.raises(ValueError, match="ride = nan must be finite"):
        m.correct(float("nan"))
    hooks = ConstraintHooks("sac", 1.0, 1.0, initial=1.0, dual="evaluation")
    assert hooks.multiplier.window is None
    hooks.on_evaluation({"ride_vs_passive": 1.2})
    assert hooks.multiplier.value > 1.0
    plain = ConstraintHooks("sac", 1.0, 1.0, initial=1.0)
    plain.on_evaluation({"ride_vs_passive": 1.2})
    assert plain.multiplier.value == 1.0 and plain.multiplier.window == 5_000
    t = Trial("ppo", 1.0, 0, 1000, residual=True, train_class="C", dual="evaluation")
    assert t.run_dir(tmp_path).name == "residual_ride_1.00_on_C_evaldual_s0"
    assert trial_hooks(t, 1.0).dual == "evaluation"
    for bad, msg in ((dict(dual="eval"), "dual = 'eval' is not valid"),
                     (dict(dual="evaluation", per_class=True, train_class=None), "not per_class")):
        with pytest.raises(ValueError, match=msg):
            Trial("ppo", 1.0, 0, 1000, residual=True, **{"train_class": "C", **bad})

    class Recording(ConstraintHooks):
        seen = []

        def on_evaluation(self, evaluation):
            self.seen.append(evaluation["ride_vs_passive"])
            super().on_evaluation(evaluation)

    rec = Recording("sac", 1.0, 1.0, initial=1.0, dual="evaluation")
    train(ENV_ID, "sac", 300, 3, 2, tmp_path, {"road_classes": ["C"]},
          {"learning_starts": 100, "batch_size": 32, "eval_freq": 100, "eval_roads": 1}, progress=False, hooks=rec)
    assert len(rec.seen) >= 2 and len(rec.multiplier.history) == len(rec.seen)
    assert rec.multiplier.last_ride == pytest.approx(rec.seen[-1])


def test_a_class_specialised_trial_can_be_held_to_the_ride_over_the_passive_runs(tmp_path):
    """ride = "passive": each periodic evaluation's ride is its mean RMS acceleration over the passive damper's
    own runs on its checkpoint roads (the study's measure), not the env normaliser's; the multiplier follows it
    and the best checkpoint is scored by it. The passive runs are the evaluation's roads, reset as it resets them."""
    from studies.front.study import ConstraintHooks, Trial, checkpoint_roads, passive_accel_on, trial_hooks
    from agents.harness import TRAIN_SEED

    t = Trial("ppo", 0.98, 0, 1000, residual=True, train_class="mixed", dual="evaluation", ride="passive")
    assert t.run_dir(tmp_path).name == "residual_ride_0.98_on_mixed_evaldual_passiveride_s0"
    roads = checkpoint_roads(t)
    assert roads == [("mixed", TRAIN_SEED + 500 + k) for k in range(8)]
    one = passive_accel_on(roads[:1], t.train_env_kwargs)
    assert 0.05 < one < 5.0
    hooks = ConstraintHooks("ppo", 0.98, 1.0, initial=1.0, dual="evaluation")
    hooks.passive_accel = 0.5
    ev = {"ride_vs_passive": 1.05, "rms_body_accel_mps2": 0.48, "mean_power_w": 3.0}
    hooks.on_evaluation(ev)
    assert ev["ride_vs_passive_runs"] == pytest.approx(0.96)  # 0.48 / 0.5: within 0.98, the env's 1.05 is not
    assert hooks.multiplier.value < 1.0 and hooks.score(ev) == 3.0
    env_held = ConstraintHooks("ppo", 0.98, 1.0, initial=1.0, dual="evaluation")
    plain = {"ride_vs_passive": 1.05, "rms_body_accel_mps2": 0.48, "mean_power_w": 3.0}
    env_held.on_evaluation(plain)
    assert "ride_vs_passive_runs" not in plain and env_held.multiplier.value > 1.0 and env_held.score(plain) < 0
    for bad, msg in ((dict(ride="own"), "ride = 'own' is not valid"),
                     (dict(ride="passive", train_class=None), "only a class-specialised trial")):
        with pytest.raises(ValueError, match=msg):
            Trial("ppo", 0.98, 0, 1000, residual=True, **{"train_class": "mixed", **bad})
    assert trial_hooks(Trial("ppo", 0.98, 0, 1000, residual=True, train_class="mixed"), 1.0).passive_accel is None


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


def test_the_constraint_can_hold_every_road_to_one_reference_acceleration():
    """reference_accel: the constrained ride is (a_rms / reference)^2 for every road, not over the env's own
    normaliser of that road; the env's comfort term comes out of the reward as before. Trial.ride "pooled" gives
    it the passive damper's mean on the checkpoint roads."""
    import gymnasium as gym
    from stable_baselines3.common.vec_env import DummyVecEnv

    from studies.front.study import Trial, trial_hooks
    from agents.lagrangian import Multiplier, RideConstraint

    m = Multiplier(1.0, initial=2.0)
    venv = RideConstraint(DummyVecEnv([lambda: gym.make("RHESSemiActive-v0", road_classes="mixed")]), m, 1.0,
                          reference_accel=0.5)
    venv.seed(0)
    venv.reset()
    _, reward, _, infos = venv.step(np.zeros((1, 2), dtype=np.float32))
    i = infos[0]
    assert i["ride2"] == pytest.approx((i["body_accel_rms_mps2"] / 0.5) ** 2)
    assert i["passive_accel_rms_mps2"] != pytest.approx(0.5)  # the env's own normaliser is another
    terms = i["rewards"]
    # the env's reward is power + comfort + end_stop (travel_weight 0 by default); its comfort term is replaced
    assert reward[0] == pytest.approx((terms["power"] + terms["end_stop"] - 2.0 * i["ride2"]) / 3.0, rel=1e-5)
    for bad in (0.0, float("nan")):
        with pytest.raises(ValueError, match="reference_accel"):
            RideConstraint(venv.venv, m, 1.0, reference_accel=bad)
    t = Trial("ppo", 0.96, 0, 1000, residual=True, train_class="mixed", dual="evaluation", ride="pooled")
    assert t.folder.endswith("_evaldual_pooledride")
    hooks = trial_hooks(t, 1.0)
    assert hooks.reference_accel == hooks.passive_accel and 0.05 < hooks.passive_accel < 5.0


def test_the_constraint_can_hold_each_step_to_its_segments_class():
    """reference_accel as a {class: m/s^2} mapping: each step's ride over its own segment class's normaliser
    (the env's, segment_normalisers), so on a mixed road the steps of different segments have different
    references; a class without one is refused by name. Trial.ride "segment" gives the env's normalisers."""
    import gymnasium as gym
    from stable_baselines3.common.vec_env import DummyVecEnv

    from studies.front.study import FRONT_ENV_KWARGS, Trial, segment_normalisers, trial_hooks
    from agents.lagrangian import Multiplier, RideConstraint

    refs = segment_normalisers(FRONT_ENV_KWARGS)
    assert list(refs) == list("ABCD")
    for lo, hi in zip("ABC", "BCD"):  # ISO 8608: each class twice the amplitude of the one below
        assert refs[hi] == pytest.approx(2.0 * refs[lo], rel=1e-9)
    env = gym.make("RHESSemiActive-v0", road_classes="C", **FRONT_ENV_KWARGS)
    env.reset(seed=5)
    assert env.step(np.zeros(2, dtype=np.float32))[-1]["passive_accel_rms_mps2"] == pytest.approx(refs["C"])
    m = Multiplier(1.0, initial=2.0)
    venv = RideConstraint(DummyVecEnv([lambda: gym.make("RHESSemiActive-v0", road_classes="mixed",
                                                        **FRONT_ENV_KWARGS)]), m, 1.0, reference_accel=refs)
    venv.seed(3)
    venv.reset()
    seen = set()
    for _ in range(400):  # 40 m: at least two 25 m segments
        _, _, _, infos = venv.step(np.zeros((1, 2), dtype=np.float32))
        i = infos[0]
        assert i["ride2"] == pytest.approx((i["body_accel_rms_mps2"] / refs[i["road_class"]]) ** 2)
        seen.add(i["road_class"])
    assert len(seen) >= 2, seen
    with pytest.raises(ValueError, match=r"reference_accel\['B'\] = 0.0 m/s\^2 must be finite and above 0"):
        RideConstraint(venv.venv, m, 1.0, reference_accel={**refs, "B": 0.0})
    short = RideConstraint(venv.venv, m, 1.0, reference_accel={"Z": 1.0})
    with pytest.raises(ValueError, match=r"road_class '[ABCD]' has no reference_accel \(it has Z\)"):
        short.step(np.zeros((1, 2), dtype=np.float32))
    t = Trial("ppo", 0.96, 0, 1000, residual=True, train_class="mixed", dual="evaluation", ride="segment")
    assert t.folder.endswith("_evaldual_segmentride")
    hooks = trial_hooks(t, 1.0)
    assert hooks.reference_accel == refs and 0.05 < hooks.passive_accel < 5.0  # checkpoints over the passive runs


def test_a_run_folder_of_another_length_is_refused_not_taken_as_done(tmp_path):
    from studies.front.study import ENV_ID, Trial, trial_done

    t = Trial("ppo", 0.96, 0, 3_000_000, residual=True, train_class="D", multiplier_start=10.0)
    cfg = t.run_dir(tmp_path) / ENV_ID / "run.yml"
    assert not trial_done(t, tmp_path)  # no folder
    cfg.parent.mkdir(parents=True)
    cfg.write_text(yaml.safe_dump({"timesteps": 3_000_000}))
    assert not trial_done(t, tmp_path)  # begun, not complete
    cfg.write_text(yaml.safe_dump({"timesteps": 3_000_000, "wall_time_s": 1.0}))
    assert trial_done(t, tmp_path)
    cfg.write_text(yaml.safe_dump({"timesteps": 1_000_000, "wall_time_s": 1.0}))  # the same point, 1 M steps
    with pytest.raises(ValueError, match=r"holds a run of 1,000,000 steps, not this trial's 3,000,000"):
        trial_done(t, tmp_path)
