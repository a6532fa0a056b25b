"""Baseline controllers: SB3's predict protocol, the actions they command, their switching logic."""

import gymnasium as gym
import numpy as np
import pytest

import rhes_gym  # noqa: F401
from agents import FixedSetting, GroundhookRule, PressureRule, SkyhookADDRule, SkyhookRule, action_for
from rhes_gym.env import SENSOR_SCALE


@pytest.fixture
def env():
    return gym.make("RHESSemiActive-v0")


def test_predict_protocol_single_and_batched(env):
    for ctrl in (FixedSetting(env, load=20.0, bypass=0.5), SkyhookRule(env), GroundhookRule(env), PressureRule(env),
                 SkyhookADDRule(env)):
        obs, _ = env.reset(seed=0)
        action, state = ctrl.predict(obs, state=None, episode_start=np.array([True]), deterministic=True)
        assert state is None and env.action_space.contains(action)
        batch, _ = ctrl.predict(np.stack([obs, obs, obs]))
        assert batch.shape == (3,) + env.action_space.shape and batch.dtype == np.float32


def test_fixed_setting_commands_its_load_and_opening(env):
    obs, _ = env.reset(seed=0)
    obs, *_ = env.step(FixedSetting(env, load=37.0, bypass=0.25).predict(obs)[0])
    _, _, _, _, info = env.step(FixedSetting(env, load=37.0, bypass=0.25).predict(obs)[0])
    assert info["load_ohm"] == pytest.approx(37.0, rel=1e-5) and info["bypass"] == pytest.approx(0.25, rel=1e-6)
    with pytest.raises(ValueError, match="load = 1000.0 ohm is outside"):
        action_for(env, load=1000.0)


def test_skyhook_and_groundhook_switch_on_the_sign_rules(env):
    sky = SkyhookRule(env, hard_bypass=0.0, soft_bypass=1.0)
    ground = GroundhookRule(env, hard_bypass=0.0, soft_bypass=1.0)
    names = env.unwrapped.observation_names
    iv, iw, ir = names.index("body_velocity"), names.index("wheel_velocity"), names.index("travel_rate")
    obs = np.zeros((2, len(names)), dtype=np.float32)
    obs[:, iv] = [0.5, 0.5]
    obs[:, ir] = [0.2, -0.2]
    acts = sky.predict(obs)[0]
    bypass = env.unwrapped.action_inputs.index("bypass")
    assert acts[0, bypass] == -1.0 and acts[1, bypass] == 1.0  # same sign: hard (closed); else soft (open)
    obs[:, iw] = [0.5, 0.5]
    acts = ground.predict(obs)[0]
    assert acts[0, bypass] == 1.0 and acts[1, bypass] == -1.0


def test_skyhook_add_is_skyhook_below_its_crossover_and_add_above(env):
    """Savaresi & Spelta's switch on observations in sensor units: a body at 0.2 m/s and 1 m/s^2 moves at
    1 / (2 pi 0.2) = 0.80 Hz (skyhook's sign test below a 1.5 Hz crossover), at 5 m/s^2 at 4.0 Hz (ADD's above)."""
    names = env.unwrapped.observation_names
    iv, ia, ir = (names.index(n) for n in ("body_velocity", "body_accel", "travel_rate"))
    bypass = env.unwrapped.action_inputs.index("bypass")
    obs = np.zeros((4, len(names)), dtype=np.float32)
    obs[:, iv] = 0.2 / SENSOR_SCALE["body_velocity"]
    obs[:, ia] = np.array([1.0, 1.0, -5.0, 5.0]) / SENSOR_SCALE["body_accel"]
    obs[:, ir] = [0.2, -0.2, 0.2, 0.2]
    hard = SkyhookADDRule(env, crossover_hz=1.5, hard_bypass=0.0, soft_bypass=1.0).predict(obs)[0][:, bypass] == -1.0
    assert hard.tolist() == [True, False, False, True]  # v * rate > 0, < 0; then a * rate < 0, > 0
    # crossover 0: ADD alone (hard where a * rate > 0); a crossover far above the body's: skyhook alone
    add = SkyhookADDRule(env, crossover_hz=0.0, hard_bypass=0.0, soft_bypass=1.0).predict(obs)[0][:, bypass] == -1.0
    sky = SkyhookADDRule(env, crossover_hz=50.0, hard_bypass=0.0, soft_bypass=1.0).predict(obs)[0][:, bypass]
    assert add.tolist() == [True, False, False, True]
    np.testing.assert_array_equal(sky, SkyhookRule(env, hard_bypass=0.0, soft_bypass=1.0).predict(obs)[0][:, bypass])
    for bad in (-1.0, 60.0, float("nan")):
        with pytest.raises(ValueError, match=r"crossover_hz = .* Hz is outside its valid range \[0, 50\]"):
            SkyhookADDRule(env, crossover_hz=bad)


def test_rules_need_their_sensors():
    car = gym.make("RHESSemiActive-v0", sensors="car")
    with pytest.raises(ValueError, match="needs the observation 'body_velocity'"):
        SkyhookRule(car)
    with pytest.raises(ValueError, match="needs the observation 'body_velocity'"):
        SkyhookADDRule(car)
    with pytest.raises(ValueError, match="drives the bypass"):
        PressureRule(gym.make("RHES-v0"))
