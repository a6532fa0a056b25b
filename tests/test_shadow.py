"""The shadow cars' control variate (studies.front.shadow): a training car's reward less its shadow's on the same road."""

import gymnasium as gym
import numpy as np
import pytest

import rhes_gym  # noqa: F401
from studies.front.study import ENV_ID, SHADD_BASES, Trial, trial_hooks
from agents.lagrangian import Multiplier, RideConstraint
from studies.front.shadow import ShadowCars, rule_of, vector_env_of
from agents.training import env_wrappers, make_training_env

KW = {"load_jump": "resolve", "opening_exponent": 3.0, "road_classes": "mixed", "episode_length": 20.0}  # 200 steps
BASE = SHADD_BASES["mixed"]


def _constrained(shadow_kwargs=None, n=3, seed=7):
    venv = make_training_env(ENV_ID, n, seed, KW, wrappers=env_wrappers({"env_wrapper": [BASE]}))
    shadow = ShadowCars(vector_env_of(venv), ENV_ID, shadow_kwargs or KW, BASE)
    plain = RideConstraint(make_training_env(ENV_ID, n, seed, KW, wrappers=env_wrappers({"env_wrapper": [BASE]})),
                           Multiplier(0.98, initial=10.0), 1.0)
    return RideConstraint(venv, Multiplier(0.98, initial=10.0), 1.0, None, shadow), plain


def test_a_policy_that_plays_the_base_rule_gets_no_reward_but_rounding():
    """With a zero residual the training cars are the base rule on their roads, and so are the shadows: every
    step's reward cancels to float32 rounding, across episode ends (each car's next road is copied), while the
    same cars without a shadow get rewards of order one."""
    with_shadow, plain = _constrained()
    with_shadow.reset(), plain.reset()
    zero = np.zeros((3, 2), dtype=np.float32)
    ends, rs, plains = 0, [], []
    for _ in range(450):  # two episode ends per car
        _, r, done, _ = with_shadow.step(zero)
        _, r_plain, _, _ = plain.step(zero)
        ends += int(done.sum())
        rs.append(r), plains.append(r_plain)
    rs, plains = np.abs(rs), np.abs(plains)
    assert ends == 6 and plains.mean() > 0.01 and rs.max() < 1e-6, (ends, plains.mean(), rs.max())
    # another action than the rule's: the difference is the policy's doing, and it is not zero
    _, r, _, _ = with_shadow.step(np.full((3, 2), -0.5, dtype=np.float32))
    assert all(np.isfinite(r)) and np.abs(r).max() > 1e-4


def test_a_shadow_that_ends_first_stops_counting_until_both_start_anew():
    """Shadow episodes of 10 m against the training cars' 20 m: the first 100 steps cancel, the next 100 are the
    plain constrained reward (nothing subtracted), and from the training cars' episode end both cancel again."""
    with_shadow, plain = _constrained({**KW, "episode_length": 10.0}, n=2)
    with_shadow.reset(), plain.reset()
    zero = np.zeros((2, 2), dtype=np.float32)
    rows = []
    for _ in range(260):
        _, r, done, _ = with_shadow.step(zero)
        _, r_plain, _, _ = plain.step(zero)
        rows.append((np.abs(r).max(), np.abs(r - r_plain).max(), bool(done.any())))
    end = next(k for k, (_, _, d) in enumerate(rows) if d)  # the training cars' first episode end
    assert 150 < end < 250
    assert max(a for a, _, _ in rows[:90]) < 1e-6  # the shadow on the same road: cancelled
    assert max(b for _, b, _ in rows[110:end]) < 1e-6 and min(a for a, _, _ in rows[110:end]) > 0.0  # not counted
    assert max(a for a, _, _ in rows[end + 1:]) < 1e-6  # restarted on the training car's next road


def test_the_shadow_refuses_what_it_cannot_copy():
    from stable_baselines3.common.vec_env import DummyVecEnv

    with pytest.raises(ValueError, match="holds no RHESVectorEnv"):
        vector_env_of(DummyVecEnv([lambda: gym.make(ENV_ID)]))
    with pytest.raises(ValueError, match="a shadow plays a residual policy's base rule"):
        rule_of({"some.Wrapper": {}}, gym.make(ENV_ID).unwrapped)
    cars = gym.make_vec(ENV_ID, num_envs=1, randomize={"car__m_s": (300.0, 400.0)}).unwrapped
    with pytest.raises(ValueError, match="randomize: a shadow car cannot copy"):
        ShadowCars(cars, ENV_ID, {}, BASE)
    with pytest.raises(RuntimeError, match=r"call reset\(\) before episode\(\)"):
        gym.make_vec(ENV_ID, num_envs=2).unwrapped.episode(0)
    for kw in ({"algo": "sac"}, {"train_class": None}):
        with pytest.raises(ValueError, match="shadow: only a class-specialised residual PPO"):
            Trial(kw.get("algo", "ppo"), 0.98, 0, 1000, residual=True, train_class=kw.get("train_class", "mixed"),
                  shadow=True)


def test_a_shadow_trial_trains_on_its_own_folder_with_the_hooks_shadow():
    t = Trial("ppo", 0.98, 0, 1000, residual=True, train_class="mixed", base="skyhook-ADD", shadow=True)
    assert t.folder.endswith("_shadd_shadow")
    hooks = trial_hooks(t, 1.0)
    assert hooks.shadow == (ENV_ID, t.train_env_kwargs, BASE)
