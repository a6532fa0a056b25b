"""The research features, each off by default: randomised cars (randomize=), a road preview (preview=) and
delayed sensors (obs_delay=); reproducible, exact, checked by the env checkers, the same in the batched env."""

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import rhes_gym  # noqa: F401
from rhes_gym.env import PREVIEW_SCALE

RANGES = {"car__m_s": (300.0, 450.0), "car__k_t": (160e3, 200e3), "generator__k_g": (0.25, 0.35),
          "motor__displacement": (5e-6, 8e-6)}


def test_randomize_draws_each_episode_reproducibly_within_the_ranges():
    env = gym.make("RHESSemiActive-v0", randomize=RANGES)
    draws = []
    for seed in (3, 3, 4):
        _, info = env.reset(seed=seed)
        draws.append(info["randomized"])
        assert set(info["randomized"]) == set(RANGES)
        for k, (lo, hi) in RANGES.items():
            assert lo <= info["randomized"][k] <= hi
        p = env.unwrapped.episode_params  # the car this episode drives
        assert p.car.m_s == info["randomized"]["car__m_s"] and p.motor.displacement == info["randomized"]["motor__displacement"]
    assert draws[0] == draws[1] and draws[0] != draws[2]  # per seed; new draws for another
    _, later = env.reset()
    assert later["randomized"] != draws[2]  # and every episode its own
    # the drawn car is the one simulated: a heavier body rides differently on the same road and actions
    rides = []
    for m in (300.0, 450.0):
        e = gym.make("RHESSemiActive-v0", randomize={"car__m_s": (m, m)})
        e.reset(seed=0)
        rides.append([e.step(np.zeros(2, dtype=np.float32))[4]["body_accel_rms_mps2"] for _ in range(50)])
    assert not np.allclose(rides[0], rides[1])


def test_without_randomize_the_episodes_are_those_of_before():
    a, b = gym.make("RHES-v0"), gym.make("RHES-v0", randomize={})
    oa, ia = a.reset(seed=5)
    ob, ib = b.reset(seed=5)
    np.testing.assert_array_equal(oa, ob)
    assert "randomized" not in ia and ia == ib


@pytest.mark.parametrize("kwargs, match", [
    ({"randomize": {"car__mass": (1, 2)}}, r"unknown parameter 'car__mass'; car has \[.*'m_s'"),
    ({"randomize": {"car__m_s": (1.0, 400.0)}}, r"QuarterCar.m_s = 1.0 kg is outside its valid range \[20, 5000\]"),
    ({"randomize": {"car__m_s": (400.0, 300.0)}}, r"randomize\['car__m_s'\] = \(400, 300\): low is above high"),
    ({"randomize": {"car__m_s": 300.0}}, r"must be a \(low, high\) pair"),
    ({"randomize": [("car__m_s", 1)]}, r"must be a dict"),
    ({"preview": (0.0, 4)}, r"preview distance = 0.0 m is outside its valid range \(0, 20\]"),
    ({"preview": (2.0, 100)}, r"preview points = 100 is outside its valid range \[1, 64\]"),
    ({"preview": 2.0}, r"must be \(distance \[m\], points\)"),
    ({"obs_delay": 101}, r"obs_delay = 101 is outside its valid range \[0, 100\]"),
])
def test_bad_research_kwargs_are_refused_by_name(kwargs, match):
    with pytest.raises(ValueError, match=match):
        gym.make("RHES-v0", **kwargs)


def test_preview_is_the_road_ahead_exactly():
    env = gym.make("RHES-v0", preview=(2.0, 4), road_classes="D")
    u = env.unwrapped
    names = u.observation_names
    assert names[-4:] == ["preview_0.5m", "preview_1m", "preview_1.5m", "preview_2m"]
    obs, _ = env.reset(seed=1)
    for _ in range(30):
        x_wheel = u.road.x_start + u.speed * u.state[1]
        ahead = u.road.table_height(x_wheel + np.array([0.5, 1.0, 1.5, 2.0])) - u.road.table_height(np.array([x_wheel]))
        np.testing.assert_allclose(obs[-4:], (ahead / PREVIEW_SCALE).astype(np.float32), rtol=1e-5, atol=1e-6)
        obs, *_ = env.step(env.action_space.sample())
    # the generated road reaches the preview's end at the episode's last step
    assert u.road.x_start + u.road.length >= u.road.x_start + u.warmup_distance + u.episode_length + 2.0


def test_obs_delay_delays_the_sensors_only():
    d = 3
    plain, late = gym.make("RHESSemiActive-v0"), gym.make("RHESSemiActive-v0", obs_delay=d)
    n = len(plain.unwrapped.sensor_names)
    o0, _ = plain.reset(seed=2)
    l0, _ = late.reset(seed=2)
    np.testing.assert_array_equal(o0, l0)
    rng = np.random.default_rng(0)
    history = [o0]
    for k in range(1, 40):
        a = rng.uniform(-1, 1, 2).astype(np.float32)
        o, *_ = plain.step(a)
        lo, *_ = late.step(a)
        history.append(o)
        np.testing.assert_array_equal(lo[:n], history[max(0, k - d)][:n])  # the reading of d steps before
        np.testing.assert_array_equal(lo[n:], o[n:])  # the last action and the speed are not sensors


@pytest.mark.parametrize("kwargs", [{"randomize": RANGES}, {"preview": (3.0, 6)}, {"obs_delay": 2},
                                    {"randomize": RANGES, "preview": (1.0, 2), "obs_delay": 1, "obs_noise": 0.01}])
def test_the_env_checkers_pass_with_the_features(kwargs):
    env = gym.make("RHESSemiActive-v0", **kwargs)
    check_env(env.unwrapped, skip_render_check=True)
    pytest.importorskip("stable_baselines3")
    from stable_baselines3.common.env_checker import check_env as sb3_check

    sb3_check(gym.make("RHESSemiActive-v0", **kwargs), warn=True)


def test_the_batched_env_is_bitwise_the_single_env_with_every_feature():
    import test_vector as T

    old = T.KW
    T.KW = {**old, "randomize": RANGES, "preview": (1.5, 3), "obs_delay": 2, "obs_noise": 0.05}
    try:
        assert T.drive_both() >= 10
    finally:
        T.KW = old
    envs = gym.make_vec("RHES-v0", num_envs=3, randomize=RANGES)
    _, infos = envs.reset(seed=0)
    single = gym.make("RHES-v0", randomize=RANGES)
    for i in range(3):
        _, info = single.reset(seed=i)
        assert {k: infos["randomized"][k][i] for k in RANGES} == info["randomized"]
