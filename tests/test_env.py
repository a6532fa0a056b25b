"""The Gymnasium environments: checkers, determinism, fuzzing, options, vector envs, rendering, errors."""

import math
import pickle
import subprocess
import sys
import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env as gym_check_env
from stable_baselines3.common.env_checker import check_env as sb3_check_env

import rhes_gym  # noqa: F401
from rhes_gym import Road
from rhes_gym.env import RHESEnv

MODES = ["load", "valve", "bypass", "load+valve", "load+bypass"]
TERMINATIONS = ("hard end-stop impact", "pressure above 400 bar", "non-finite state", "solver failure")


@pytest.mark.parametrize("env_id", ["RHES-v0", "RHESSemiActive-v0"])
@pytest.mark.parametrize("mode", MODES)
def test_checkers_pass_without_warnings(env_id, mode):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        gym_check_env(gym.make(env_id, action_mode=mode, episode_length=5.0).unwrapped, skip_render_check=True)
        sb3_check_env(gym.make(env_id, action_mode=mode, episode_length=5.0).unwrapped, warn=True)
    messages = [str(w.message) for w in caught if "rhes" in str(w.filename) or "env_checker" in str(w.filename)
                or "gymnasium" in str(w.filename) or "stable_baselines3" in str(w.filename)]
    assert messages == []


def rollout(env, actions, seed):
    obs, _ = env.reset(seed=seed)
    out = [obs]
    rewards = []
    for a in actions:
        obs, r, term, trunc, _ = env.step(a)
        out.append(obs)
        rewards.append(r)
        if term or trunc:
            obs, _ = env.reset()
            out.append(obs)
    return np.array(out), np.array(rewards)


def test_same_seed_bit_identical_other_seed_differs():
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, size=(1000, 2)).astype(np.float32)
    kw = dict(action_mode="load+bypass", road_classes="ABCD", speed=(8.0, 12.0))
    o1, r1 = rollout(gym.make("RHES-v0", **kw), actions, seed=42)
    o2, r2 = rollout(gym.make("RHES-v0", **kw), actions, seed=42)
    np.testing.assert_array_equal(o1, o2)
    np.testing.assert_array_equal(r1, r2)
    o3, _ = rollout(gym.make("RHES-v0", **kw), actions, seed=43)
    assert not np.array_equal(o1[: len(o3)], o3[: len(o1)])
    e1, e2 = gym.make("RHES-v0").unwrapped, gym.make("RHES-v0").unwrapped
    e1.reset(seed=1, options={"road_class": "C"})
    e2.reset(seed=2, options={"road_class": "C"})
    assert not np.array_equal(e1.road.z, e2.road.z)


def fuzz_episode(env, rng, extreme):
    env.reset(seed=int(rng.integers(1 << 30)))
    n = 0
    while True:
        a = env.action_space.sample()
        if extreme:
            a = rng.choice([-1.0, 1.0, -3.0, 5.0], size=a.shape).astype(np.float32)
        obs, r, term, trunc, info = env.step(a)
        assert np.all(np.isfinite(obs)) and env.observation_space.contains(obs), obs
        assert math.isfinite(r) and all(math.isfinite(v) for v in info["rewards"].values())
        n += 1
        if term:
            assert info["termination"].startswith(TERMINATIONS), info["termination"]
            return info["termination"]
        if trunc:
            return None


@pytest.mark.parametrize("classes, speeds", [("ABCD", (5.0, 40.0)), ("EFGH", (5.0, 15.0))])
def test_fuzz_no_nan_and_documented_ends(classes, speeds):
    rng = np.random.default_rng(7)
    ends = []
    for mode in ("load+bypass", "load+valve"):
        env = gym.make("RHES-v0", action_mode=mode, road_classes=classes, speed=speeds, episode_length=20.0,
                       warmup_distance=2.0)
        for k in range(6):
            ends.append(fuzz_episode(env, rng, extreme=k % 2 == 1))
    if classes == "EFGH":
        assert any(e is not None for e in ends)  # rough roads do end early, and say why


def test_nan_action_is_a_clear_error_and_out_of_range_is_clipped():
    env = gym.make("RHES-v0", action_mode="load+bypass").unwrapped
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"contains NaN or inf; valid range is \[-1, 1\]"):
        env.step(np.array([np.nan, 0.0], dtype=np.float32))
    with pytest.raises(ValueError, match="takes 2 in"):
        env.step(np.array([0.0], dtype=np.float32))
    _, _, _, _, info = env.step(np.array([7.0, -9.0], dtype=np.float32))
    assert info["load_ohm"] == pytest.approx(500.0) and info["bypass"] == 0.0
    _, _, _, _, info = env.step(np.array([-1.0, 1.0], dtype=np.float32))
    assert info["load_ohm"] == pytest.approx(2.0) and info["bypass"] == 1.0


def test_load_map_is_log_scale_over_the_range():
    env = gym.make("RHES-v0").unwrapped
    env.reset(seed=0)
    _, _, _, _, info = env.step(np.array([0.0], dtype=np.float32))
    assert info["load_ohm"] == pytest.approx(math.sqrt(2.0 * 500.0))


def test_opening_exponent_curves_the_openings_and_action_of_inverts_it():
    env = gym.make("RHESSemiActive-v0", opening_exponent=3.0).unwrapped
    env.reset(seed=0)
    for a, opening in ((0.0, 0.125), (-0.5, 0.015625), (1.0, 1.0), (-1.0, 0.0)):
        _, _, _, _, info = env.step(np.array([0.0, a], dtype=np.float32))
        assert info["bypass"] == pytest.approx(opening, abs=1e-12)
        assert env.action_of(200.0, 1.0, opening)[1] == pytest.approx(a, abs=1e-9)
    linear = gym.make("RHESSemiActive-v0").unwrapped
    linear.reset(seed=0)
    assert linear.step(np.array([0.0, 0.0], dtype=np.float32))[4]["bypass"] == 0.5


def test_episode_is_the_road_length_at_any_speed():
    for speed in (5.0, 20.0):
        env = gym.make("RHES-v0", speed=speed, episode_length=20.0)
        env.reset(seed=0)
        n, trunc = 0, False
        while not trunc:
            _, _, term, trunc, _ = env.step(env.action_space.sample())
            assert not term
            n += 1
        assert n == round(20.0 / (speed * 0.01))


def test_info_and_reward_terms():
    env = gym.make("RHES-v0", comfort_weight=0.5, power_weight=2.0).unwrapped
    env.reset(seed=0, options={"road_class": "C"})
    _, r, _, _, info = env.step(np.array([0.0], dtype=np.float32))
    terms = info["rewards"]
    assert set(terms) == {"power", "comfort", "travel", "end_stop"}
    assert r == pytest.approx(2.0 * terms["power"] + 0.5 * terms["comfort"])
    assert terms["power"] == pytest.approx(info["power_w"] / info["road_power_w"])
    assert terms["comfort"] == pytest.approx(-((info["body_accel_rms_mps2"] / info["passive_accel_rms_mps2"]) ** 2))
    for key in ("power_w", "body_accel_rms_mps2", "damping_force_n", "load_ohm", "dynamic_tyre_load_n"):
        assert math.isfinite(info[key])
    assert info["road_power_w"] == pytest.approx(45.24, rel=0.01)


def test_constrained_reward():
    env = gym.make("RHES-v0", reward_mode="constrained", comfort_limit=1.5, constraint_penalty=3.0).unwrapped
    env.reset(seed=0, options={"road_class": "C"})
    _, r, _, _, info = env.step(np.array([-1.0], dtype=np.float32))
    excess = max(0.0, (info["body_accel_rms_mps2"] / info["passive_accel_rms_mps2"]) ** 2 - 1.5**2)
    assert r == pytest.approx(info["rewards"]["power"] - 3.0 * excess)


def test_reset_options_and_measured_profile():
    env = gym.make("RHES-v0").unwrapped
    _, info = env.reset(seed=3, options={"road_class": "B", "speed": 15.0})
    assert info["road_class"] == "B" and info["speed_mps"] == 15.0
    x = np.linspace(0, 150, 3001)
    road = Road.from_profile(x, 0.01 * np.sin(2 * np.pi * x / 7.0))
    env.reset(seed=3, options={"road": road, "speed": 10.0})
    _, r, _, _, info = env.step(env.action_space.sample())
    assert math.isfinite(r) and info["road_power_w"] > 0 and info["passive_accel_rms_mps2"] > 0
    _, info = env.reset(seed=3, options={"road_class": "mixed"})
    assert env.road.kind == "mixed"
    with pytest.raises(ValueError, match="unknown reset option"):
        env.reset(options={"class": "C"})
    with pytest.raises(ValueError, match=r"options\['road_class'\] entry 'Z'"):
        env.reset(options={"road_class": "Z"})


def test_sensors_noise_and_passive_damper():
    car = gym.make("RHES-v0", sensors="car", action_mode="load+bypass").unwrapped
    obs, _ = car.reset(seed=0)
    assert obs.shape == (5 + 2 + 1,) and car.observation_names[-1] == "speed"
    noisy = gym.make("RHES-v0", obs_noise=0.05).unwrapped
    clean = gym.make("RHES-v0").unwrapped
    assert not np.array_equal(noisy.reset(seed=0)[0], clean.reset(seed=0)[0])
    passive = gym.make("RHES-v0", damper="passive").unwrapped
    passive.reset(seed=0, options={"road_class": "C"})
    _, _, _, _, info = passive.step(np.array([0.0], dtype=np.float32))
    assert info["power_w"] == 0.0


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(action_mode="throttle"), "action_mode = 'throttle'"),
        (dict(action_mode="load+load"), "each once"),
        (dict(load_range=(500.0, 2.0)), "low <= high"),
        (dict(load=1000.0), r"load = 1000.0 ohm is outside its valid range \[2, 500\]"),
        (dict(valve=2.0), "valve = 2.0"),
        (dict(opening_exponent=0.5), r"opening_exponent = 0.5 is outside its valid range \[1, 5\]"),
        (dict(speed=0.0), r"speed = 0.0 m/s is outside its valid range \[1, 60\]"),
        (dict(speed=(5.0, 100.0)), r"speed\[1\] = 100.0"),
        (dict(road_classes="XY"), "road_classes entry 'X'"),
        (dict(control_interval=0.5), "control_interval = 0.5"),
        (dict(comfort_weight=-1.0), "comfort_weight = -1.0"),
        (dict(reward_mode="sum"), "reward_mode = 'sum'"),
        (dict(sensors="lidar"), "sensors = 'lidar'"),
        (dict(damper="active"), "damper = 'active'"),
        (dict(solver="euler"), "solver = 'euler'"),
        (dict(precharge=0.5e5), r"precharge = 50000.0 Pa is outside its valid range \[105000, 3e\+07\]"),
        (dict(render_mode="ascii"), "render_mode = 'ascii'"),
        (dict(episode_length=math.nan), "episode_length = nan"),
    ],
)
def test_bad_kwargs(kwargs, match):
    with pytest.raises(ValueError, match=match):
        RHESEnv(**kwargs)


def test_step_before_reset_is_an_error():
    with pytest.raises(RuntimeError, match="reset"):
        RHESEnv().step(np.zeros(1, dtype=np.float32))


def test_module_prefix_make_without_prior_import():
    code = "import gymnasium as gym; e = gym.make('rhes_gym:RHES-v0'); e.reset(seed=0); print(e.spec.id)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "RHES-v0"


@pytest.mark.parametrize("mode", ["sync", "async"])
def test_vector_envs(mode):
    envs = gym.make_vec("RHES-v0", num_envs=2 if mode == "async" else 8, vectorization_mode=mode,
                        episode_length=5.0)
    obs, _ = envs.reset(seed=0)
    for _ in range(60):
        obs, r, term, trunc, _ = envs.step(envs.action_space.sample())
    assert np.all(np.isfinite(obs)) and np.all(np.isfinite(r))
    envs.close()


def test_env_pickles_mid_episode():
    env = gym.make("RHES-v0").unwrapped
    env.reset(seed=5)
    for _ in range(10):
        env.step(np.array([0.3], dtype=np.float32))
    clone = pickle.loads(pickle.dumps(env))
    a = np.array([-0.2], dtype=np.float32)
    np.testing.assert_array_equal(env.step(a)[0], clone.step(a)[0])


def test_rgb_array_render():
    env = gym.make("RHES-v0", render_mode="rgb_array")
    env.reset(seed=0)
    for _ in range(5):
        env.step(env.action_space.sample())
    frame = env.render()
    assert frame.ndim == 3 and frame.shape[2] == 3 and frame.dtype == np.uint8 and frame.std() > 0
    env.close()


def test_default_weights_make_a_real_trade_off():
    """Fixed-load sweep (studies/reward_weights/study.py): the best load is inside the range on class C, and
    differs between classes B and D."""
    from studies.reward_weights.study import sweep

    loads = np.geomspace(2.0, 500.0, 13)
    w = gym.make("RHES-v0").unwrapped.reward_spec.comfort_weight
    best = {}
    for cls in "BCD":
        terms = sweep(cls, loads, seeds=[10_000, 10_001])
        reward = terms[:, 0] + w * terms[:, 1]
        best[cls] = int(np.argmax(reward))
    assert 0 < best["C"] < len(loads) - 1
    assert best["B"] != best["D"], best


def test_mixed_roads_are_normalised_by_their_mean_roughness():
    """A passive damper scores about -1 per step on a mixed road too (the transitions do not dominate)."""
    env = gym.make("RHES-v0", damper="passive").unwrapped
    means = []
    for seed in range(3):
        env.reset(seed=seed, options={"road_class": "mixed"})
        pairs, comfort, done = set(), [], False
        while not done:
            _, _, term, trunc, info = env.step(env.action_space.sample())
            pairs.add((info["road_power_w"], info["passive_accel_rms_mps2"]))
            comfort.append(info["rewards"]["comfort"])
            done = term or trunc
        assert len(pairs) == 1  # one normaliser pair for the whole road
        means.append(np.mean(comfort))
    assert -1.6 < np.mean(means) < -0.6, means


@pytest.mark.parametrize("road_class", ["G", "H"])
def test_both_solvers_end_an_impact_episode_within_one_step(road_class):
    """The reference solver finds end-stop impacts inside a control interval, as the fast one does. A short
    warm-up (2 m): the reference integrates the warm-up too, and on class G the default 10 m took 13 of the
    test's 17 s (this road's impact comes 9 steps in)."""
    ends = {}
    for solver in ("fast", "reference"):
        env = gym.make("RHES-v0", solver=solver, road_classes=road_class, speed=15.0, warmup_distance=2.0)
        env.reset(seed=1)
        n, info = 0, {}
        while n < 300:
            _, _, term, trunc, info = env.step(np.zeros(1, dtype=np.float32))
            n += 1
            if term or trunc:
                break
        ends[solver] = (n, info.get("termination"))
    assert ends["fast"][1] == ends["reference"][1] == "hard end-stop impact", ends
    assert abs(ends["fast"][0] - ends["reference"][0]) <= 1, ends
