"""Baseline controllers: SB3's predict protocol, the actions they command, their switching logic."""

import gymnasium as gym
import numpy as np
import pytest

import rhes_gym  # noqa: F401
from agents import FixedSetting, GroundhookRule, PressureRule, SkyhookRule, action_for


@pytest.fixture
def env():
    return gym.make("RHESSemiActive-v0")


def test_predict_protocol_single_and_batched(env):
    for ctrl in (FixedSetting(env, load=20.0, bypass=0.5), SkyhookRule(env), GroundhookRule(env), PressureRule(env)):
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


def test_rules_need_their_sensors():
    car = gym.make("RHESSemiActive-v0", sensors="car")
    with pytest.raises(ValueError, match="needs the observation 'body_velocity'"):
        SkyhookRule(car)
    with pytest.raises(ValueError, match="drives the bypass"):
        PressureRule(gym.make("RHES-v0"))
