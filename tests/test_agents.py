"""train.py, evaluate.py and the authority study as users run them (subprocesses, tiny sets), and the
shipped controllers reproducing their recorded episode rewards."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

ROOT = Path(__file__).resolve().parent.parent
# one thread each for torch and numba: pytest runs a test per core, and a two-thread numba loop beside a busy
# core waits at every step for its descheduled thread (evaluate.py on the tiny set: 47 s instead of 24 s)
ENV = {**os.environ, "PYTHONPATH": str(ROOT), "OMP_NUM_THREADS": "1", "NUMBA_NUM_THREADS": "1"}
REQUIRED_KEYS = ("env_id", "controller", "kind", "road_class", "speed", "episodes", "mean_reward", "ci95_reward",
                 "mean_power_w", "rms_body_accel_mps2")


def run(*args, cwd=ROOT, timeout=600):
    proc = subprocess.run([sys.executable, *args], cwd=cwd, env=ENV, capture_output=True, text=True, timeout=timeout)
    return proc


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    """A few hundred steps of each algorithm through train.py; returns {algo: run dir}."""
    out = tmp_path_factory.mktemp("runs")
    dirs = {}
    for algo, hp in (("ppo", ["n_steps=64", "batch_size=32", "n_epochs=1", "eval_freq=256", "eval_roads=1"]),
                     ("sac", ["learning_starts=100", "batch_size=32", "eval_freq=200", "eval_roads=1"])):
        proc = run("train.py", "--algo", algo, "--timesteps", "300", "--n-envs", "2", "--seed", "3", "--log-dir",
                   str(out), "--no-progress", "--road-classes", "C", "--hyperparams", *hp)
        assert proc.returncode == 0, proc.stderr[-3000:]
        dirs[algo] = out / algo / "RHESSemiActive-v0_1"  # the zoo's layout, numbered from 1
    return dirs


@pytest.mark.parametrize("algo", ["ppo", "sac"])
def test_train_writes_a_run_in_the_zoo_layout_with_the_resolved_config(trained, algo):
    from agents.models import model_files
    from agents.training import load_hyperparams

    d = trained[algo]
    for name in ("best_model.zip", "best_model.vecnormalize.pkl", "RHESSemiActive-v0.zip", "evaluations.csv",
                 "RHESSemiActive-v0/vecnormalize.pkl", "RHESSemiActive-v0/args.yml",
                 "RHESSemiActive-v0/config.yml", "RHESSemiActive-v0/run.yml"):
        assert (d / name).is_file(), name
    assert any((d / "tb").rglob("events.out.tfevents*"))
    cfg = yaml.safe_load((d / "RHESSemiActive-v0" / "run.yml").read_text())
    assert cfg["algo"] == algo and cfg["env_id"] == "RHESSemiActive-v0" and cfg["seed"] == 3
    assert cfg["env_kwargs"] == {"road_classes": "C"} and cfg["n_envs"] == 2
    gamma = load_hyperparams(algo, "RHESSemiActive-v0")["gamma"]
    assert cfg["hyperparams"]["eval_roads"] == 1 and cfg["hyperparams"]["gamma"] == gamma  # from the yml
    args = yaml.safe_load((d / "RHESSemiActive-v0" / "args.yml").read_text())
    assert (args["algo"], args["env"], args["env_kwargs"], args["seed"]) == (algo, "RHESSemiActive-v0", {"road_classes": "C"}, 3)
    zoo = yaml.safe_load((d / "RHESSemiActive-v0" / "config.yml").read_text())
    assert "eval_roads" not in zoo and "vec_env" not in zoo and zoo["n_envs"] == 2  # only the zoo's keys
    for path, norm in ((d / "best_model.zip", "best_model.vecnormalize.pkl"), (d, "best_model.vecnormalize.pkl"),
                       (d / "RHESSemiActive-v0.zip", "RHESSemiActive-v0/vecnormalize.pkl")):
        files = model_files(path)
        assert files.normaliser == d / norm and files.env_id == "RHESSemiActive-v0" and files.algo == algo
    rows = (d / "evaluations.csv").read_text().splitlines()
    assert len(rows) >= 2 and rows[0].startswith("mean_reward")


def test_train_rejects_bad_input_clearly(tmp_path):
    proc = run("train.py", "--timesteps", "0", "--log-dir", str(tmp_path))
    assert proc.returncode == 2 and "timesteps = 0 is outside its valid range" in proc.stderr
    proc = run("train.py", "--env-kwarg", "comfort_weight=-1", "--log-dir", str(tmp_path))
    assert proc.returncode == 2 and "comfort_weight = -1 is outside its valid range" in proc.stderr
    assert not any(tmp_path.iterdir())  # nothing written


def test_train_takes_env_kwargs_from_the_file_and_stops_at_its_wall_time_limit(tmp_path):
    conf = tmp_path / "ppo.yml"
    conf.write_text("default:\n  policy: MlpPolicy\n  n_envs: 2\n  n_steps: 64\n  batch_size: 64\n  n_epochs: 1\n"
                    "  env_kwargs: {road_classes: [C], episode_length: 20.0}\n"
                    "train_py:\n  default: {eval_freq: 1000000, eval_roads: 1}\n")
    proc = run("train.py", "--timesteps", "100000000", "--conf-file", str(conf), "--max-minutes", "0.05",
               "--log-dir", str(tmp_path / "runs"), "--no-progress", "--env-kwarg", "comfort_weight=0.5")
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "the wall-time limit of 0.05 min" in proc.stdout + proc.stderr
    d = tmp_path / "runs" / "ppo" / "RHESSemiActive-v0_1"
    cfg = yaml.safe_load((d / "RHESSemiActive-v0" / "run.yml").read_text())
    assert cfg["env_kwargs"] == {"road_classes": ["C"], "episode_length": 20.0, "comfort_weight": 0.5}  # file + CLI
    assert 0 < cfg["trained_timesteps"] < 100000000 and (d / "RHESSemiActive-v0.zip").is_file()
    proc = run("train.py", "--max-minutes", "0", "--log-dir", str(tmp_path / "none"))
    assert proc.returncode == 2 and "max_minutes = 0.0 is outside its valid range" in proc.stderr


def test_hyperparams_are_the_zoos_entries_with_train_pys_own_beside_them():
    from agents.training import PROJECT_KEYS, PROJECT_SECTION, load_hyperparams

    for algo, folder in (("ppo", ""), ("sac", ""), ("ppo", "ride_limit/"), ("sac", "ride_limit/")):
        path = ROOT / "agents" / "hyperparams" / f"{folder}{algo}.yml"
        table = yaml.safe_load(path.read_text())
        assert "default" in table and "RHES-v0" in table and "RHESSemiActive-v0" in table
        for env_id in ("RHES-v0", "RHESSemiActive-v0"):  # what the zoo reads: the entry itself, merged
            assert table[env_id]["policy"] == "MlpPolicy" and "n_timesteps" in table[env_id]
            assert not set(table[env_id]) & set(PROJECT_KEYS)
        hp = load_hyperparams(algo, "RHESSemiActive-v0", path)
        assert hp["policy"] == "MlpPolicy" and hp["normalize"]["norm_obs"] is True
        # train.py's own keys: every one in the recipe's files, all but its ride_limit entry in the others
        assert set(PROJECT_KEYS) - ({"ride_limit"} if not folder else set()) <= set(hp)
        assert ("ride_limit" in hp) == bool(folder)
        project = table[PROJECT_SECTION]["default"]
        assert load_hyperparams(algo, "SomeOther-v0", path) == {**table["default"], **project}
    with pytest.raises(ValueError, match="algo = 'a2c' is not valid"):
        load_hyperparams("a2c", "RHES-v0")


def test_a_trained_model_is_scored_like_a_baseline(trained):
    """SB3Controller follows the same predict protocol and applies the saved observation normaliser (PPO's
    recipe acts through the skyhook-ADD rule, so the controller is given the env it drives)."""
    import gymnasium as gym

    import rhes_gym  # noqa: F401
    from agents.models import SB3Controller

    env = gym.make("RHESSemiActive-v0")
    ctrl = SB3Controller(str(trained["ppo"] / "RHESSemiActive-v0.zip"), env=env)
    obs, _ = env.reset(seed=0)
    action, state = ctrl.predict(obs, episode_start=np.array([True]), deterministic=True)
    assert env.action_space.shape == action.shape and state is None
    batch, _ = ctrl.predict(np.stack([obs, obs]))
    assert batch.shape == (2,) + env.action_space.shape
    assert ctrl._norm is not None  # the VecNormalize statistics were found next to the model


def test_the_w_k_replay_of_a_batch_of_two_speeds_is_each_roads_own():
    """A batch's W_k replay runs its cars in groups of one warm-up schedule (one speed); each car reads its own
    action row. Handing the kernel a group's rows compacted gave every car but a group's first another car's
    actions, or memory past the array's end (evaluate.py's 10 and 20 m/s roads: W_k off by up to 65 %)."""
    from agents.controllers import ControllerSpec
    from agents.harness import Episode, env_kwargs, run_batch, run_episode

    spec, kw = ControllerSpec.fixed(load=5.0, bypass=0.0), env_kwargs(episode_length=30.0)
    eps = [Episode("RHESSemiActive-v0", spec, c, v, s, kw, wk=True)
           for c, v, s in (("B", 10.0, 3), ("B", 20.0, 3), ("C", 10.0, 4), ("B", 20.0, 4))]
    one = [run_episode(e) for e in eps]
    for a, b in zip(one, run_batch(eps)):
        assert b.wk_rms_body_accel_mps2 == pytest.approx(a.wk_rms_body_accel_mps2, rel=1e-6)
        assert b.replay_rms_body_accel_mps2 == pytest.approx(a.replay_rms_body_accel_mps2, rel=1e-6)


def test_a_batch_of_roads_gives_the_one_by_one_records(trained):
    """run_episodes plays a controller's roads (of every class) together on the batched env: a baseline's
    records are the one-by-one records bitwise; the W_k replay on the engine agrees with simulate's to 1e-6
    (the same 1 ms step cuts; the times are summed differently: 3.8e-7 measured on an AMD EPYC, AVX2, under
    1e-7 on the host the test was written on); an SB3 policy's batched forward pass moves
    its figures by under 1e-4 (a switching policy's trajectory follows its last bits); the records come back in
    the given order."""
    from agents.controllers import ControllerSpec
    from agents.harness import Episode, batches, env_kwargs, run_batch, run_episode, run_episodes

    kw = env_kwargs(episode_length=20.0)
    specs = [ControllerSpec.fixed(load=200.0, bypass=0.1), ControllerSpec.passive(),
             ControllerSpec.rule("SkyhookRule", hard_load=200.0, soft_load=500.0, hard_bypass=0.1, soft_bypass=1.0),
             ControllerSpec.sb3(str(trained["sac"] / "best_model.zip"), "sac", label="sac")]
    for spec in specs:
        eps = [Episode("RHESSemiActive-v0", spec, c, 10.0, 7 + k, kw, wk=True) for c in ("C", "mixed") for k in (0, 1)]
        one = [run_episode(e).to_dict() for e in eps]
        batch = [r.to_dict() for r in run_batch(eps)]  # two classes in one batch: a partial reset
        # a policy's batched forward pass moves its actions in the last bits; the session's SAC corrects the
        # on/off skyhook rule, and a last-bit change at a switching instant moves the rest of the episode: on one
        # of these roads (mixed, seed 8) mean power by 5.5e-5, reward by 4.5e-5 and W_k by 1.2e-6 relative
        # (2026-12-20), the others by 1e-8 to 3e-6. A baseline's replays stay within 1e-6 (7e-11 here).
        tol = 1e-4 if spec.family == "rl" else 1e-6
        for a, b in zip(one, batch):
            wk_a, wk_b = a.pop("wk_rms_body_accel_mps2"), b.pop("wk_rms_body_accel_mps2")
            assert wk_b == pytest.approx(wk_a, rel=tol)
            assert b.pop("replay_rms_body_accel_mps2") == pytest.approx(a.pop("replay_rms_body_accel_mps2"), rel=tol)
            if spec.family == "rl":
                assert b["mean_power_w"] == pytest.approx(a["mean_power_w"], rel=tol)
                assert b["reward"] == pytest.approx(a["reward"], rel=tol)
            else:
                assert a == b
    traced = Episode("RHESSemiActive-v0", specs[0], "C", 10.0, 8, kw, trace=True)
    mixed = [Episode("RHESSemiActive-v0", specs[0], "C", 10.0, 7 + k, kw) for k in range(3)] + [traced]
    assert batches(mixed[::-1]) == [[0], [1, 2, 3]]  # the traced episode alone, the others together
    recs = run_episodes(mixed[::-1], n_workers=2, progress=False)
    assert [r.seed for r in recs] == [8, 9, 8, 7] and recs[0].trace is not None and recs[1].trace is None
    plain = ("trace", "wk_rms_body_accel_mps2", "replay_rms_body_accel_mps2")
    assert recs[2].to_dict() == {k: v for k, v in recs[0].to_dict().items() if k not in plain}  # one road, both ways


def test_evaluate_on_a_tiny_set_writes_records_and_figures(trained, tmp_path):
    model = trained["ppo"] / "best_model.zip"
    proc = run("evaluate.py", "--env", "RHESSemiActive-v0", "--model", str(model), "--seeds", "2", "--fast-seeds",
               "1", "--mixed-seeds", "1", "--train-seeds", "1", "--classes", "C", "--out", str(tmp_path),
               "--json", str(tmp_path / "r.json"), "--no-progress", "--env-kwarg", "episode_length=10",
               "--env-kwarg", "warmup_distance=2", "--workers", "1")
    assert proc.returncode == 0, proc.stderr[-3000:]
    rows = json.loads((tmp_path / "r.json").read_text())
    for r in rows:
        assert all(k in r for k in REQUIRED_KEYS), r
        assert np.isfinite(r["mean_reward"]) and np.isfinite(r["wk_rms_body_accel_mps2"])
    kinds = {r["kind"] for r in rows}
    assert kinds == {"rl", "fixed", "oracle", "heuristic", "passive"}
    c10 = [r for r in rows if r["road_class"] == "C" and r["speed"] == 10.0]
    assert len([r for r in c10 if r["kind"] == "fixed" and not r.get("best_fixed")]) == 25  # the whole sweep
    assert all(r["episodes"] == 2 for r in c10)
    assert {r["road_class"] for r in rows} == {"C", "mixed"} and {r["speed"] for r in rows} == {10.0, 20.0}
    passive = next(r for r in c10 if r["kind"] == "passive")
    assert passive["mean_power_w"] == 0.0 and passive["accel_vs_passive"] == 1.0
    for name in ("eval_RHESSemiActive-v0_power_comfort.png", "eval_RHESSemiActive-v0_traces.png"):
        assert (tmp_path / name).stat().st_size > 10_000
    assert "reward (±95%)" in proc.stdout and "skyhook" in proc.stdout


def test_models_shown_alike_keep_their_own_rows():
    """Two runs of one folder name (``runs/a/sac/X_1``, ``runs/b/sac/X_1``) are told apart by their paths, not
    pooled into one row; the same model twice is refused."""
    from agents.controllers import ControllerSpec
    from agents.evaluation import distinct_labels

    def spec(path):
        return ControllerSpec.sb3(path, "sac", f"SAC ({'/'.join(path.split('/')[-2:])})")

    a, b, c = (spec(f"/r/{d}/sac/X_1/best_model.zip") for d in ("a", "b", "c"))
    other = spec("/r/a/sac/X_2/best_model.zip")
    names = [s.name for s, _ in distinct_labels([(a, {}), (b, {}), (other, {}), (c, {})])]
    assert names == ["SAC (a/sac/X_1/best_model.zip)", "SAC (b/sac/X_1/best_model.zip)",
                     "SAC (X_2/best_model.zip)", "SAC (c/sac/X_1/best_model.zip)"]
    with pytest.raises(ValueError, match="given twice"):
        distinct_labels([(a, {}), (spec(a.kwargs()["path"]), {})])


def test_evaluate_scores_with_the_models_training_reward_unless_overridden(trained, tmp_path):
    import shutil

    from agents.evaluation import scoring_kwargs

    heavy = tmp_path / "heavy"
    shutil.copytree(trained["ppo"], heavy)
    for name in ("args.yml", "run.yml"):  # as train.py would have written them at --comfort-weight 2
        path = heavy / "RHESSemiActive-v0" / name
        cfg = yaml.safe_load(path.read_text())
        cfg["env_kwargs"]["comfort_weight"] = 2.0
        path.write_text(yaml.safe_dump(cfg))
    said = []
    assert scoring_kwargs("RHESSemiActive-v0", [heavy], warn=said.append) == {"comfort_weight": 2.0}
    assert "scoring every RHESSemiActive-v0 controller with {'comfort_weight': 2.0}" in said[-1]
    assert scoring_kwargs("RHESSemiActive-v0", [trained["ppo"]], warn=said.append) == {}  # the defaults: no word
    with pytest.raises(ValueError, match="trained with different reward settings"):
        scoring_kwargs("RHESSemiActive-v0", [trained["ppo"], heavy])
    said.clear()
    assert scoring_kwargs("RHESSemiActive-v0", [heavy], {"comfort_weight": 1.5}, said.append) == {"comfort_weight": 1.5}
    assert "overrides the comfort_weight=2.0 the RHESSemiActive-v0 model was trained with" in said[0]
    with pytest.raises(ValueError, match="comfort_weight = -1"):
        scoring_kwargs("RHESSemiActive-v0", [heavy], {"comfort_weight": -1}, said.append)


def test_evaluate_names_a_missing_model(tmp_path):
    proc = run("evaluate.py", "--env", "RHES-v0", "--model", str(tmp_path / "nope.zip"), "--seeds", "1")
    assert proc.returncode == 2 and "nope.zip" in proc.stderr and "does not exist" in proc.stderr


def test_the_authority_study_on_a_tiny_set(tmp_path):
    proc = run("-m", "studies.authority.study", "--train-seeds", "1", "--test-seeds", "2", "--modes", "load",
               "load+bypass", "--precharges", "3", "--classes", "C", "--weights", "0.02", "1", "--confirm-seeds",
               "2", "--out", str(tmp_path), "--no-progress", "--workers", "1",  # beside pytest's workers, no pool
               "--episode-length", "20")  # 20 m episodes: on these roads one candidate passes the screen
    assert proc.returncode == 0, proc.stderr[-3000:]
    study = json.loads((tmp_path / "control_study.json").read_text())
    assert [c["action_mode"] for c in study["configurations"]] == ["load", "load+bypass"]
    res = study["configurations"][1]["classes"]["C"]
    assert len([p for p in res["points"].values() if p["kind"] == "fixed"]) == 25 and res["front"]
    assert set(res["margins"]) == {"0.02", "1"}
    assert study["confirmation"] and study["confirmation_episodes"] == 4  # one candidate's two rows, 2 roads each
    assert all(c["seeds"] == 2 and set(c["classes"]) == {"C"} for c in study["confirmation"])
    assert study["env_kwargs"] == {"episode_length": 20.0}
    md = (tmp_path / "CONTROL.md").read_text()
    assert "3 bar, load+bypass" in md and "control_front_3bar.png" in md
    assert (tmp_path / "figures" / "control_front_3bar.png").stat().st_size > 10_000


def test_pareto_front_and_front_interpolation():
    from agents.stats import front_accel_at, pareto_front

    pts = {"a": {"power_w": 0.0, "accel_mps2": 1.0}, "b": {"power_w": 2.0, "accel_mps2": 1.2},
           "c": {"power_w": 1.0, "accel_mps2": 1.5}, "d": {"power_w": 4.0, "accel_mps2": 2.0}}
    front = pareto_front(pts)
    assert front == ["a", "b", "d"]  # c is dominated by b
    assert front_accel_at(pts, front, 3.0) == pytest.approx(1.6)
    assert np.isnan(front_accel_at(pts, front, 5.0))


def test_a_familys_front_at_a_units_ride_is_read_between_its_two_front_members_around_it():
    from agents.stats import front_difference, front_indices

    pts = [(0.9, 1.0), (0.95, 3.0), (1.0, 3.5), (1.05, 6.0), (1.02, 2.0), (1.1, 6.5), (1.2, 6.4)]
    assert front_indices(pts) == [0, 1, 2, 3, 5]  # (1.02, 2.0) and (1.2, 6.4) harvest less than a softer one
    rng = np.random.default_rng(0)
    passive = 1.0 + 0.1 * rng.random(40)
    members = [(f"m{r}", passive * r, np.full(40, p)) for r, p in pts]  # every road at the member's ride
    unit_acc = np.stack([passive * 1.025] * 3)
    between = front_difference(np.full((3, 40), 4.75), unit_acc, passive, members, rng)
    assert between["between"] == ["m1.0", "m1.05"] and between["weight"] == pytest.approx(0.5)
    assert between["front_power_w"] == pytest.approx(4.75) and between["mean"] == pytest.approx(0.0, abs=1e-12)
    above = front_difference(np.full((3, 40), 5.75) + rng.normal(0, 0.3, (3, 40)), unit_acc, passive, members, rng)
    assert above["lo"] <= above["mean"] <= above["hi"] and above["lo"] > 0.5
    assert front_difference(np.ones((3, 40)), np.stack([passive * 0.8] * 3), passive, members, rng) is None
    beyond = front_difference(np.full((3, 40), 7.0), np.stack([passive * 1.3] * 3), passive, members, rng)
    assert beyond["between"] == ["m1.1", "m1.1"] and beyond["mean"] == pytest.approx(0.5) and beyond["staircase"]
    gap = front_difference(np.full((3, 40), 4.75), unit_acc, passive, members, rng, max_gap=0.04)
    assert gap["staircase"] and gap["between"] == ["m1.0", "m1.0"] and gap["front_power_w"] == pytest.approx(3.5)
    assert not between["staircase"]
    with pytest.raises(ValueError, match="must share their roads"):
        front_difference(np.ones((3, 39)), unit_acc[:, :39], passive, members, rng)


@pytest.mark.parametrize("env_id", ["RHESSemiActive-v0", "RHES-v0"])
def test_shipped_controllers_reproduce_their_recorded_rewards(env_id):
    from agents.models import shipped_models

    models = shipped_models(env_id)
    assert {m.algo for m in models} == {"ppo", "sac"}
    if env_id == "RHESSemiActive-v0":  # and the SAC trained on randomised cars (studies.robustness.study)
        from studies.robustness.study import ROBUST_DIR

        models += shipped_models(env_id, ROBUST_DIR)
        assert len(models) == 3
    assert_records_reproduced(models)


def assert_records_reproduced(models):
    """To 1e-6 on a host the record was played on; elsewhere within CROSS_HOST_REL (torch's kernels differ)."""
    from agents.models import CROSS_HOST_REL, policy_host, recorded_rewards
    from agents.ship import replay_record

    host = policy_host()
    for files in models:
        rec, reward = replay_record(files.zip)
        known = recorded_rewards(rec)
        if host in known:
            assert reward == pytest.approx(known[host], rel=1e-6, abs=1e-6), (files.zip, host)
        else:  # a host no record names: python -m agents.ship --re-record adds it
            assert reward == pytest.approx(rec["episode_reward"], rel=CROSS_HOST_REL), (files.zip, host)


def test_a_record_plays_its_road_on_the_nominal_car():
    """A record's env kwargs are the model's but the training distribution's (road classes, randomised cars):
    the robust SAC's ``randomize`` dict would also make its episode unhashable for the harness's caches."""
    from agents.ship import record_kwargs

    args = {"env_kwargs": {"road_classes": ["A", "C"], "randomize": {"car__m_s": [300.0, 450.0]},
                           "opening_exponent": 3.0}}
    assert record_kwargs(args) == {"opening_exponent": 3.0}


def test_a_record_replays_tightly_on_its_own_host_and_loosely_elsewhere(tmp_path):
    """re_record adds this host's reward to a record, refuses one that this host no longer reproduces, and the
    test's reading of a record picks this host's reward when the record names the host."""
    import shutil

    from agents.models import policy_host, recorded_rewards
    from agents.ship import re_record

    src = Path(__file__).resolve().parents[1] / "agents" / "pretrained" / "sac" / "RHESSemiActive-v0_1"
    shutil.copytree(src, tmp_path / "sac" / "RHESSemiActive-v0_1")
    rec_path = tmp_path / "sac" / "RHESSemiActive-v0_1" / "RHESSemiActive-v0" / "record.yml"
    rec = yaml.safe_load(rec_path.read_text())
    rec.pop("replays", None)
    rec["host"] = "another host"
    rec_path.write_text(yaml.safe_dump(rec))
    [(_, rel)] = re_record(tmp_path)
    again = yaml.safe_load(rec_path.read_text())
    assert set(recorded_rewards(again)) == {"another host", policy_host()}
    mine = again["replays"][policy_host()]
    assert rel == pytest.approx(abs(mine - rec["episode_reward"]) / abs(rec["episode_reward"]))
    again["replays"][policy_host()] += 1.0  # a record this host no longer reproduces: said, not overwritten
    rec_path.write_text(yaml.safe_dump(again))
    with pytest.raises(ValueError, match="the model or the simulator changed"):
        re_record(tmp_path)
    assert yaml.safe_load(rec_path.read_text()) == again


def test_remake_writes_a_record_anew_from_this_simulator(tmp_path):
    """After a change of the simulator, --remake replays a record with its env kwargs and writes it anew (the
    earlier hosts' replays dropped), saying how far it moved; the record then replays to the bit."""
    import shutil

    from agents.models import policy_host
    from agents.ship import main, remake, replay_record

    src = Path(__file__).resolve().parents[1] / "agents" / "pretrained" / "sac" / "RHESSemiActive-v0_1"
    shutil.copytree(src, tmp_path / "sac" / "RHESSemiActive-v0_1")
    rec_path = tmp_path / "sac" / "RHESSemiActive-v0_1" / "RHESSemiActive-v0" / "record.yml"
    old = yaml.safe_load(rec_path.read_text())
    moved = {**old, "episode_reward": old["episode_reward"] * 1.01, "replays": {"another host": -1.0}}
    rec_path.write_text(yaml.safe_dump(moved))
    [(_, rel)] = remake(tmp_path)
    new = yaml.safe_load(rec_path.read_text())
    assert rel == pytest.approx(0.01 / 1.01, rel=1e-3)
    assert "replays" not in new and new["host"] == policy_host()
    assert {k: new[k] for k in ("road_class", "speed", "seed")} == {k: old[k] for k in ("road_class", "speed", "seed")}
    assert replay_record(tmp_path / "sac" / "RHESSemiActive-v0_1" / "RHESSemiActive-v0.zip")[1] == new["episode_reward"]
    with pytest.raises(SystemExit):
        main(["--remake", str(tmp_path / "no-such-folder")])
    with pytest.raises(SystemExit):  # one or the other
        main(["--remake", str(tmp_path), "--re-record", str(tmp_path)])


RIDE_LIMIT_UNITS = Path(__file__).resolve().parents[1] / "agents" / "pretrained" / "ride_limit"
CELLS = sorted(p.name for p in RIDE_LIMIT_UNITS.iterdir() if p.is_dir()) if RIDE_LIMIT_UNITS.is_dir() else []


def test_the_shipped_ride_limit_units_cover_the_issues_cells():
    assert {"B_1.00", "C_1.00", "C_1.10", "C_1.20", "mixed_1.00", "mixed_1.10", "mixed_1.20"} <= set(CELLS), CELLS


@pytest.mark.parametrize("cell", CELLS)  # one test a cell: the pool of workers shares them
def test_the_shipped_ride_limit_units_reproduce_their_records(cell):
    from agents.models import shipped_models

    models = shipped_models("RHESSemiActive-v0", RIDE_LIMIT_UNITS / cell)
    assert len(models) >= 3, cell  # every training seed of the cell
    road_class, limit = cell.rsplit("_", 1)
    conditioned = road_class.endswith("_conditioned")  # <class>_conditioned_<lo>-<hi>: one policy for the limits
    for m in models:  # trained by train.py --ride-limit on the cell's class, with the recipe's bypass curve
        run = m.config
        if conditioned:
            lo, hi = (float(v) for v in limit.split("-"))
            road_class = road_class.removesuffix("_conditioned")
            assert m.conditioned and min(run["ride_limit"]["limits"]) == lo and max(run["ride_limit"]["limits"]) == hi
        else:
            assert run["ride_limit"]["limit"] == float(limit)
        assert run["env_kwargs"]["road_classes"] == road_class
        assert m.env_kwargs["opening_exponent"] == 3.0
        wrapper = "agents.conditioned.LimitConditioned" if conditioned else "agents.residual.ResidualRule"
        assert next(iter(m.hyperparams["env_wrapper"][0])) == wrapper
    assert_records_reproduced(models)


def test_the_acceptance_checks_read_the_records():
    from agents.reports.evaluation import beyond_front, checks

    def row(name, kind, power, accel, reward, ci, **kw):
        return {"env_id": "E", "controller": name, "kind": kind, "road_class": "C", "speed": 10.0, "mean_power_w": power,
                "rms_body_accel_mps2": accel, "mean_reward": reward, "ci95_reward": ci, "accel_vs_passive": accel, **kw}

    rows = [row("fixed a", "fixed", 0.0, 1.0, -1000, 20), row("fixed b", "fixed", 5.0, 1.2, -1100, 20),
            row("best fixed (a)", "fixed", 0.0, 1.0, -1000, 20, best_fixed=True),
            row("rl", "rl", 1.0, 0.9, -900, 30)]
    assert beyond_front(rows, "E", rows[-1])
    assert not beyond_front(rows, "E", row("x", "rl", 1.0, 1.3, 0, 0))  # fixed b: more power, less accel
    text = "\n".join(checks(rows))
    assert "+100.0 against 50.0 together, beats it" in text and "beyond the fixed front" in text
    rows[-1]["mean_reward"] = -960
    assert "within the half-widths" in "\n".join(checks(rows))
