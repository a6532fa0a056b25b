"""The batched env: Gymnasium's conventions, car i bitwise the single env of seed s + i, bad input refused
before any car moves, threads, same-step autoreset, SB3's VecEnv, and a cold numba cache under two processes."""

import os
import subprocess
import sys
import textwrap

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode

import rhes_gym  # noqa: F401
from rhes_gym.vector import RHESVectorEnv

KW = dict(action_mode="load+bypass", road_classes=["A", "C", "F", "H", "mixed"], speed=(8.0, 30.0),
          episode_length=4.0, warmup_distance=2.0, precharge=3e5)
SKIP = ("road_length_m",)


def test_make_vec_returns_the_batched_env_and_the_other_modes_still_work():
    envs = gym.make_vec("RHES-v0", num_envs=4)
    assert isinstance(envs.unwrapped, RHESVectorEnv) and envs.num_envs == 4
    assert envs.metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP
    assert envs.single_observation_space == gym.make("RHES-v0").observation_space
    assert envs.observation_space.shape == (4,) + envs.single_observation_space.shape
    assert envs.action_space.shape == (4,) + envs.single_action_space.shape
    obs, infos = envs.reset(seed=0)
    assert obs.shape == envs.observation_space.shape and obs.dtype == np.float32
    obs, r, term, trunc, infos = envs.step(envs.action_space.sample())
    assert r.shape == term.shape == trunc.shape == (4,)
    assert infos["power_w"].shape == (4,) and infos["_power_w"].all() and infos["rewards"]["_power"].all()
    for mode in ("sync", "async"):
        e = gym.make_vec("RHES-v0", num_envs=2, vectorization_mode=mode, episode_length=5.0)
        e.reset(seed=0)
        e.step(e.action_space.sample())
        e.close()


def drive_both(n=5, seed=7, steps=260, autoreset=AutoresetMode.NEXT_STEP):
    """The batch and n single envs seeded seed + i on the same actions; every car's step, resets included."""
    envs = RHESVectorEnv(num_envs=n, autoreset_mode=autoreset, **KW)
    singles = [gym.make("RHES-v0", **KW) for _ in range(n)]
    obs, infos = envs.reset(seed=seed)
    for i, env in enumerate(singles):
        o, info = env.reset(seed=seed + i)
        np.testing.assert_array_equal(obs[i], o)
        assert infos["road_class"][i] == info["road_class"] and infos["speed_mps"][i] == info["speed_mps"]
    rng = np.random.default_rng(1)
    pending = np.zeros(n, dtype=bool)
    ends = 0
    for _ in range(steps):
        actions = rng.uniform(-1.2, 1.2, size=(n, 2)).astype(np.float32)
        obs, rew, term, trunc, infos = envs.step(actions)
        for i, env in enumerate(singles):
            if pending[i]:  # the batch resets this car now and ignores its action
                o, info = env.reset()
                assert rew[i] == 0.0 and not term[i] and not trunc[i]
                assert infos["_road_class"][i] and infos["road_class"][i] == info["road_class"]
            else:
                o, r, te, tr, info = env.step(actions[i])
                assert (rew[i], term[i], trunc[i]) == (r, te, tr)
                for key, value in info.items():
                    if key == "rewards":
                        assert all(infos["rewards"][k][i] == v for k, v in value.items()), (key, i)
                    elif key not in SKIP:
                        assert infos[key][i] == value and infos["_" + key][i], (key, i, infos[key][i], value)
                ends += te or tr
            np.testing.assert_array_equal(obs[i], o)
        pending = term | trunc
    return ends


def test_each_car_is_bitwise_the_single_env_of_its_seed_through_resets():
    assert drive_both() >= 10  # many episodes ended (impacts on F and H, truncation) and restarted


def test_a_list_of_seeds_seeds_each_car_as_the_single_env_of_that_seed():
    """reset(seed=[s_0, s_1, ...]) as Gymnasium's SyncVectorEnv takes it: car i is the single env of s_i."""
    seeds = [11, 4, 900]
    envs = RHESVectorEnv(num_envs=3, **KW)
    obs, infos = envs.reset(seed=seeds, options={"road_class": "C", "speed": 12.0})
    # 30 steps: the 4 m episode at 12 m/s lasts 33
    actions = np.random.default_rng(2).uniform(-1, 1, size=(30, 3, 2)).astype(np.float32)
    for i, s in enumerate(seeds):
        env = gym.make("RHES-v0", **KW)
        o, info = env.reset(seed=s, options={"road_class": "C", "speed": 12.0})
        np.testing.assert_array_equal(obs[i], o)
        assert infos["road_class"][i] == "C" and infos["speed_mps"][i] == info["speed_mps"] == 12.0
    batch = [envs.step(a)[0] for a in actions]
    for i, s in enumerate(seeds):
        env = gym.make("RHES-v0", **KW)
        env.reset(seed=s, options={"road_class": "C", "speed": 12.0})
        for k, a in enumerate(actions):
            np.testing.assert_array_equal(batch[k][i], env.step(a[i])[0])
    with pytest.raises(ValueError, match=r"seed has 2 entries; give one per car \(3\) or one int"):
        envs.reset(seed=[1, 2])
    with pytest.raises(ValueError, match=r"seed\[1\] = -5 is outside its valid range"):
        envs.reset(seed=[1, -5, 3])


def test_a_partial_reset_restarts_only_the_marked_cars():
    """options["reset_mask"] (Gymnasium's partial reset): the marked cars are the single env reset with their
    seeds and options; the others carry on as if nothing happened, their observations unchanged."""
    envs = RHESVectorEnv(num_envs=3, **KW)
    singles = [gym.make("RHES-v0", **KW) for _ in range(3)]
    envs.reset(seed=[5, 6, 7], options={"road_class": "C", "speed": 10.0})
    for i, env in enumerate(singles):
        env.reset(seed=5 + i, options={"road_class": "C", "speed": 10.0})
    rng = np.random.default_rng(3)
    for _ in range(5):
        a = rng.uniform(-1, 1, size=(3, 2)).astype(np.float32)
        last = envs.step(a)[0]
        for i, env in enumerate(singles):
            env.step(a[i])
    mask = np.array([False, True, False])
    obs, infos = envs.reset(seed=[0, 40, 0], options={"reset_mask": mask, "road_class": "mixed", "speed": 14.0})
    o1, info1 = singles[1].reset(seed=40, options={"road_class": "mixed", "speed": 14.0})
    np.testing.assert_array_equal(obs[1], o1)
    np.testing.assert_array_equal(obs[[0, 2]], last[[0, 2]])
    assert infos["_speed_mps"].tolist() == [False, True, False] and infos["speed_mps"][1] == 14.0
    for _ in range(20):
        a = rng.uniform(-1, 1, size=(3, 2)).astype(np.float32)
        obs = envs.step(a)[0]
        for i, env in enumerate(singles):
            np.testing.assert_array_equal(obs[i], env.step(a[i])[0])
    with pytest.raises(ValueError, match=r"reset_mask'\] must be a bool array of shape \(3,\)"):
        envs.reset(options={"reset_mask": np.array([1, 0, 1])})
    with pytest.raises(ValueError, match="marks no car"):
        envs.reset(options={"reset_mask": np.zeros(3, dtype=bool)})
    with pytest.raises(ValueError, match="the first reset must reset every car"):
        RHESVectorEnv(num_envs=3, **KW).reset(options={"reset_mask": mask})


def test_bad_input_is_refused_before_any_car_moves():
    with pytest.raises(ValueError, match=r"num_envs = 0 is outside its valid range"):
        RHESVectorEnv(num_envs=0)
    with pytest.raises(ValueError, match=r"num_envs = 10000000 asks for about 7362.4 GiB .*MiB a car\), beyond the work limit of 8 GiB"):
        RHESVectorEnv(num_envs=10_000_000)
    with pytest.raises(ValueError, match="solver = 'reference' is not valid for the batched env"):
        RHESVectorEnv(num_envs=2, solver="reference")
    with pytest.raises(ValueError, match=r"comfort_weight = -1"):
        gym.make_vec("RHES-v0", num_envs=2, comfort_weight=-1)
    envs = RHESVectorEnv(num_envs=3, action_mode="load+bypass")
    envs.reset(seed=0)
    x0 = envs.cars.X.copy()
    actions = np.zeros((3, 2), dtype=np.float32)
    actions[2, 1] = np.nan
    with pytest.raises(ValueError, match=r"car 2's action = \[0, nan\] contains NaN or inf; valid range is \[-1, 1\]"):
        envs.step(actions)
    with pytest.raises(ValueError, match=r"action has 4 entries; .* takes 2 in \[-1, 1\] per car, 6 for 3 cars"):
        envs.step(np.zeros((2, 2), dtype=np.float32))
    # the engine itself: a row per car of the batch, whichever cars step (the kernel reads row i unchecked)
    with pytest.raises(ValueError, match="actions has 2 rows; the batch has 3 cars, one row each"):
        envs.cars.step(np.array([0, 2]), np.zeros((2, 2)))
    np.testing.assert_array_equal(envs.cars.X, x0)  # no car moved


def test_the_single_env_refuses_a_bad_action_whole():
    env = gym.make("RHES-v0", action_mode="load+bypass").unwrapped
    env.reset(seed=0)
    before = env._engine.CMD.copy(), env._engine.X.copy()
    with pytest.raises(ValueError, match=r"action = \[0.9, nan\] contains NaN or inf"):
        env.step(np.array([0.9, np.nan], dtype=np.float32))
    np.testing.assert_array_equal(env._engine.CMD, before[0])  # the load entry was not applied either
    np.testing.assert_array_equal(env._engine.X, before[1])
    # a complex action is refused as a NaN is (numpy alone would take its real part with a warning)
    with pytest.raises(ValueError, match=r"action = \[0\.5\+1j, 0\+0j\] is complex; valid range is \[-1, 1\]"):
        env.step(np.array([0.5 + 1j, 0.0]))
    np.testing.assert_array_equal(env._engine.CMD, before[0])
    np.testing.assert_array_equal(env._engine.X, before[1])
    envs = RHESVectorEnv(num_envs=3, action_mode="load+bypass")
    envs.reset(seed=0)
    x0, bad = envs.cars.X.copy(), np.zeros((3, 2), dtype=complex)
    bad[1, 0] = 0.2 - 0.3j
    with pytest.raises(ValueError, match=r"car 1's action = \[0\.2-0\.3j, 0\+0j\] is complex"):
        envs.step(bad)
    np.testing.assert_array_equal(envs.cars.X, x0)


def test_one_thread_and_two_give_the_same_numbers():
    out = []
    for threads in (1, 2):
        envs = RHESVectorEnv(num_envs=6, num_threads=threads, **KW)
        obs, _ = envs.reset(seed=3)
        rng = np.random.default_rng(0)
        for _ in range(40):
            obs, r, *_ = envs.step(rng.uniform(-1, 1, size=(6, 2)).astype(np.float32))
        out.append((obs, r))
    np.testing.assert_array_equal(out[0][0], out[1][0])
    np.testing.assert_array_equal(out[0][1], out[1][1])
    with pytest.raises(ValueError, match="num_threads = 99 is outside its valid range"):
        RHESVectorEnv(num_envs=2, num_threads=99)


def test_same_step_autoreset_reports_the_final_observation():
    envs = RHESVectorEnv(num_envs=3, autoreset_mode=AutoresetMode.SAME_STEP, episode_length=1.0)
    envs.reset(seed=0)
    for _ in range(200):
        obs, r, term, trunc, infos = envs.step(envs.action_space.sample())
        if (term | trunc).any():
            assert (term | trunc).all()  # equal speeds and lengths: every car ends at this step
            for i in range(3):  # each a float observation, even when all cars end together
                final = infos["final_obs"][i]
                assert infos["_final_obs"][i] and final.shape == envs.single_observation_space.shape
                assert final.dtype == np.float32
            i = 0
            assert "ledger_residual_rel" in infos["final_info"]
            assert not np.array_equal(obs[i], infos["final_obs"][i])  # already the next episode's first
            return
    raise AssertionError("no episode ended")


def test_render_of_one_car():
    envs = RHESVectorEnv(num_envs=2, render_mode="rgb_array", render_car=1)
    envs.reset(seed=0)
    envs.step(envs.action_space.sample())
    frame = envs.render()
    assert frame.ndim == 3 and frame.shape[2] == 3 and frame.std() > 0
    envs.close()


@pytest.mark.numba  # compiles the numba kernels in a fresh process: about a minute
def test_on_numba_a_single_env_does_not_load_the_batch_loop_and_a_batch_does():
    """On the numba kernels (no compiled core), the parallel batch loop (a sixth of a cold compile) is compiled or
    loaded when a batch is first made, not by a single env: a fresh process, so no other test's batch has loaded
    it."""
    code = textwrap.dedent("""
        import gymnasium as gym, numpy as np, rhes_gym
        from rhes_gym import engine as E
        env = gym.make("RHES-v0"); env.reset(seed=0); env.step(np.zeros(1, dtype=np.float32))
        assert not E.run_cars.signatures and E.run_cars_serial.signatures
        envs = gym.make_vec("RHES-v0", num_envs=2); envs.reset(seed=0); envs.step(np.zeros((2, 1), np.float32))
        assert len(E.run_cars.signatures) == 1 and len(E.run_cars_serial.signatures) == 1
        print("ok")
    """)
    env = {**os.environ, "RHES_GYM_ENGINE": "numba", "NUMBA_NUM_THREADS": "1"}
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600, env=env)
    assert proc.returncode == 0 and proc.stdout.strip().endswith("ok"), proc.stderr[-2000:]


@pytest.mark.slow  # two cold compiles of every kernel at once: about 110 s
def test_two_processes_compile_a_cold_cache_together(tmp_path):
    """numba's cache (the kernels without the compiled core) compiled by two processes starting at once (Ray
    workers, SubprocVecEnv): no crash, and both then step the batched env."""
    code = textwrap.dedent("""
        import gymnasium as gym, numpy as np, rhes_gym
        envs = gym.make_vec("RHES-v0", num_envs=2)
        envs.reset(seed=0)
        obs, *_ = envs.step(np.zeros((2, 1), dtype=np.float32))
        print(float(obs.sum()))
    """)
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "cache"), "RHES_GYM_ENGINE": "numba"}
    procs = [subprocess.Popen([sys.executable, "-c", code], env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True) for _ in range(2)]
    outs = [p.communicate(timeout=900) for p in procs]
    for p, (out, err) in zip(procs, outs):
        assert p.returncode == 0, err[-3000:]
    assert outs[0][0] == outs[1][0]


def test_as_sb3_steps_like_sb3s_dummy_vec_env_over_single_envs():
    """SB3's VecEnv contract: same-step reset, terminal_observation, TimeLimit.truncated; car i equal to a
    DummyVecEnv's env i (SB3 seeds env i with seed + i too)."""
    pytest.importorskip("stable_baselines3")
    from stable_baselines3.common.vec_env import DummyVecEnv, VecEnv

    from rhes_gym.vector import SB3_INFO_KEYS, as_sb3

    kw = {**KW, "episode_length": 1.0}
    n = 3
    ours = as_sb3(gym.make_vec("RHES-v0", num_envs=n, **kw))
    assert isinstance(ours, VecEnv) and ours.num_envs == n
    ref = DummyVecEnv([lambda: gym.make("RHES-v0", **kw) for _ in range(n)])
    ours.seed(5)
    ref.seed(5)
    np.testing.assert_array_equal(ours.reset(), ref.reset())
    rng = np.random.default_rng(2)
    ends = 0
    for _ in range(230):
        actions = rng.uniform(-1, 1, size=(n, 2)).astype(np.float32)
        o1, r1, d1, i1 = ours.step(actions)
        o2, r2, d2, i2 = ref.step(actions)
        np.testing.assert_array_equal(o1, o2)
        np.testing.assert_array_equal(r1, r2)
        np.testing.assert_array_equal(d1, d2)
        assert len(i1) == n
        for a, b in zip(i1, i2):
            assert all(a[k] == b[k] for k in SB3_INFO_KEYS)  # each car's own values under each key
            if "terminal_observation" in b:
                np.testing.assert_array_equal(a["terminal_observation"], b["terminal_observation"])
                assert a["TimeLimit.truncated"] == b["TimeLimit.truncated"]
                assert a.get("termination") == b.get("termination")
                assert a["ledger_residual_rel"] == b["ledger_residual_rel"]
                ends += 1
            else:
                assert "terminal_observation" not in a
    assert ends >= 6  # every car ended at least twice (1 s episodes over 2.3 s), impacts on F and H included
    assert ours.get_attr("action_mode") == ["load+bypass"] * n
    # no step info asked for: an empty dict a car, as SB3 needs one each, and at an episode's end only its end
    # keys. Seeded: on these classes and speeds about one car in 35 ends by a hard impact on its first step
    # (20 of the car seeds 0-699; seed 5: no car does; seed 13: the third car does)
    end_keys = {"terminal_observation", "TimeLimit.truncated", "termination", "ledger_residual_rel",
                "ledger_road_work_j", "ledger_regenerated_j"}
    for seed, ended in ((5, [False] * n), (13, [False, False, True])):
        bare = as_sb3(gym.make_vec("RHES-v0", num_envs=n, **kw), info_keys=())
        bare.seed(seed)
        bare.reset()
        _, _, done, infos = bare.step(np.zeros((n, 2), dtype=np.float32))
        assert list(done) == ended
        for info, end in zip(infos, ended):
            assert set(info) == (end_keys if end else set()), info.keys()


def test_as_sb3_refuses_other_envs():
    pytest.importorskip("stable_baselines3")
    from rhes_gym.vector import as_sb3

    with pytest.raises(TypeError, match="must be an RHESVectorEnv"):
        as_sb3(gym.make_vec("CartPole-v1", num_envs=2))
