"""The residual policy (``agents.residual``): a zero correction is the rule itself, in the single env's wrapper,
on the batched env's SB3 wrapper and as an evaluation controller; train.py trains inside the wrapper from the
hyperparameters' ``env_wrapper`` and the harness plays the model as the zoo's wrapper does."""

import gymnasium as gym
import numpy as np
import pytest

import rhes_gym  # noqa: F401

ENV_ID = "RHESSemiActive-v0"
KW = {"opening_exponent": 3.0, "road_classes": ["C"]}


def test_a_zero_correction_is_the_skyhook_rule_over_a_whole_episode():
    from rhes_gym.baselines import SkyhookRule
    from agents.harness import play
    from agents.residual import ResidualRule

    env = gym.make(ENV_ID, **KW)
    rule, _ = play(env, SkyhookRule(env.unwrapped), "C", 10.0, 7)

    class Zero:
        def predict(self, obs, **kw):
            return np.zeros(2, np.float32), None

    wrapped = ResidualRule(gym.make(ENV_ID, **KW))
    res, _ = play(wrapped, Zero(), "C", 10.0, 7)
    assert res.steps == rule.steps > 100
    assert (res.reward, res.mean_power_w, res.rms_body_accel_mps2) == (rule.reward, rule.mean_power_w,
                                                                       rule.rms_body_accel_mps2)
    assert res.mean_power_w > 0.5  # the rule harvests: the comparison is not between two idle cars


def test_the_composition_adds_clips_and_refuses_bad_input_by_name():
    from agents.residual import Residual

    env = gym.make(ENV_ID, **KW).unwrapped
    r = Residual(env, scale=1.0)
    obs, _ = env.reset(seed=1)
    base, _ = r.rule.predict(obs)
    np.testing.assert_array_equal(r.compose(obs, [0.0, 0.0]), base)
    np.testing.assert_allclose(r.compose(obs, [-0.5, 0.5]), np.clip(base + [-0.5, 0.5], -1, 1))
    assert np.all(r.compose(obs, [5.0, 5.0]) == 1.0)  # a residual beyond [-1, 1] is clipped, the sum too
    batch = np.stack([obs, obs])
    assert r.compose(batch, np.zeros((2, 2))).shape == (2, 2)
    with pytest.raises(ValueError, match=r"scale = 3.0 is outside its valid range \(0, 2\]"):
        Residual(env, scale=3.0)
    with pytest.raises(ValueError, match="rule = 'Bangbang' is not valid"):
        Residual(env, rule="Bangbang")
    with pytest.raises(ValueError, match="not finite"):
        r.compose(obs, [np.nan, 0.0])
    with pytest.raises(ValueError, match="does not match"):
        r.compose(obs, [0.0, 0.0, 0.0])
    with pytest.raises(RuntimeError, match="needs a policy"):
        r.predict(obs)
    from rhes_gym.baselines import action_for

    fixed = Residual(env, rule="FixedSetting", load=200.0, bypass=0.0)  # the base of the limits 1.2 and 1.3
    np.testing.assert_array_equal(fixed.compose(obs, [0.0, 0.0]), action_for(env, 200.0, None, 0.0))
    assert fixed.compose(obs, [0.0, 1.0])[1] == pytest.approx(0.0)  # closed (-1) plus a full correction


def test_the_batched_wrapper_steps_each_car_as_the_single_wrapper_through_a_reset():
    from agents.residual import ResidualRule
    from rhes_gym.vector import as_sb3

    n, seed = 3, 40
    venv = ResidualRule.vec_env_wrapper(as_sb3(gym.make_vec(ENV_ID, num_envs=n, **KW)), gym.make(ENV_ID, **KW).unwrapped)
    venv.seed(seed)
    obs = venv.reset()
    singles = [ResidualRule(gym.make(ENV_ID, **KW)) for _ in range(n)]
    single_obs = [e.reset(seed=seed + i)[0] for i, e in enumerate(singles)]
    np.testing.assert_array_equal(obs, np.stack(single_obs))
    rng = np.random.default_rng(0)
    done_seen = False
    for _ in range(1100):  # past the end of the first episodes (1,000 intervals): the same-step reset's first obs
        a = rng.uniform(-1, 1, (n, 2)).astype(np.float32)
        obs, rew, dones, infos = venv.step(a)
        for i, e in enumerate(singles):
            o, r, term, trunc, _ = e.step(a[i])
            if term or trunc:
                np.testing.assert_array_equal(infos[i]["terminal_observation"], o)
                o, _ = e.reset()
                done_seen = True
            np.testing.assert_array_equal(obs[i], o)
            assert rew[i] == np.float32(r)
    assert done_seen


def test_train_trains_inside_the_wrapper_and_the_harness_plays_it_as_the_zoo_does(tmp_path):
    from agents.controllers import ControllerSpec
    from agents.harness import Episode, env_kwargs, play, run_episodes
    from agents.models import SB3Controller, model_files
    from agents.residual import ResidualRule
    from agents.training import _Normalised, train

    wrapper = [{"agents.residual.ResidualRule": {"rule": "SkyhookRule", "scale": 1.0}}]
    run = train(ENV_ID, "sac", 300, 3, 2, tmp_path, {"opening_exponent": 3.0, "road_classes": ["C"]},
                {"env_wrapper": wrapper, "learning_starts": 100, "batch_size": 32, "eval_freq": 200,
                 "eval_roads": 1}, progress=False)
    files = model_files(run / "best_model.zip")
    assert files.hyperparams["env_wrapper"] == wrapper  # config.yml: what rl_zoo3.enjoy applies
    with pytest.raises(ValueError, match="acts through ResidualRule: SB3Controller needs env="):
        SB3Controller(files.zip)
    # the zoo's way: the raw policy inside the wrapper; the harness's way: the composing controller, batched
    env = ResidualRule(gym.make(ENV_ID, opening_exponent=3.0))
    ctrl = SB3Controller(files.zip, env=gym.make(ENV_ID, opening_exponent=3.0))
    raw = _Normalised(ctrl.model, ctrl._norm)
    zoo, _ = play(env, raw, "C", 10.0, 11)
    spec = ControllerSpec.sb3(str(files.zip), "sac")
    eps = [Episode(ENV_ID, spec, "C", 10.0, s, env_kwargs(opening_exponent=3.0)) for s in (11, 12)]
    batched = run_episodes(eps, 1, progress=False)
    assert batched[0].mean_power_w == pytest.approx(zoo.mean_power_w, rel=1e-5)
    assert batched[0].rms_body_accel_mps2 == pytest.approx(zoo.rms_body_accel_mps2, rel=1e-5)
    with pytest.raises(ValueError, match="env_wrapper = 'no.such.Wrapper'"):
        train(ENV_ID, "sac", 300, 3, 2, tmp_path / "bad", {}, {"env_wrapper": "no.such.Wrapper"}, progress=False)
    assert not (tmp_path / "bad").exists()  # refused before anything was written


@pytest.mark.parametrize("residual", [False, True])
def test_the_periodic_evaluation_plays_its_roads_together_as_one_by_one(residual):
    """train()'s periodic evaluation plays its roads as cars of one batched env (the action wrappers composed
    into the controller): the figures of the one-by-one play on the wrapped single env, to the batched
    forward pass's last bits, over roads of several classes (a partial reset)."""
    from stable_baselines3 import SAC

    from agents.residual import ResidualRule
    from agents.training import batched_eval_env, eval_roads, evaluate_on_roads, wrap_env

    wrappers = [(ResidualRule, {"rule": "SkyhookRule", "scale": 1.0})] if residual else []
    # load_jump="resolve" starts the step size afresh at every load change, so the forward pass's last bits move
    # the figures by no more than 1e-5; settled (the default), the step size carries over and such a difference
    # can change which steps are accepted: the two plays then differ within the solver's error (1.3e-3 here)
    kw = {"opening_exponent": 3.0, "episode_length": 40.0, "load_jump": "resolve"}
    env = wrap_env(gym.make(ENV_ID, **kw), wrappers)
    model = SAC("MlpPolicy", env, seed=4, device="cpu", policy_kwargs={"net_arch": [16]})  # untrained: any policy
    roads = eval_roads(env, 3, ["C", "mixed"])
    batched = batched_eval_env(ENV_ID, kw, wrappers, len(roads))
    one = evaluate_on_roads(model, None, env, roads)
    together = evaluate_on_roads(model, None, env, roads, batched=batched)
    assert together == pytest.approx(one, rel=1e-5)
    assert one["mean_power_w"] > 0.0 and np.isfinite(one["mean_reward"])
    assert batched_eval_env(ENV_ID, {**kw, "solver": "reference"}, wrappers, 3) is None  # one by one there


def test_a_critic_warm_up_trains_the_value_function_alone_and_then_the_policy(tmp_path):
    """train()'s critic_warmup: the policy (actor, action head, log std) takes no update while the value function
    does; past the warm-up both learn. SAC refuses it, by name."""
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.env_util import make_vec_env

    from agents.training import critic_warmup_callback, load_hyperparams, train

    # two rollouts of 2 cars x 32 steps, so two updates
    tiny = {"n_envs": 2, "n_steps": 32, "batch_size": 32, "n_epochs": 2, "eval_freq": 10_000, "eval_roads": 1,
            "env_wrapper": [{"agents.residual.ResidualRule": {"rule": "SkyhookRule", "scale": 1.0}}]}

    def learnt(warmup):
        run = train(ENV_ID, "ppo", 128, 3, None, tmp_path, KW, {**tiny, "critic_warmup": warmup}, progress=False,
                    run_name=f"warm{warmup}")
        return PPO.load(str(run / f"{ENV_ID}.zip"), device="cpu").policy

    def flat(params):
        return torch.cat([q.detach().flatten() for q in params])

    def actor(p):
        return flat([*p.mlp_extractor.policy_net.parameters(), *p.action_net.parameters(), p.log_std])

    def critic(p):
        return flat([*p.mlp_extractor.value_net.parameters(), *p.value_net.parameters()])

    frozen, once, free = learnt(10**6), learnt(65), learnt(0)  # both updates frozen, the first only, none
    # the policy as train() builds it at seed 3, before any update (after train(): its one torch thread, which
    # the orthogonal initialisation's last bits depend on)
    start = PPO("MlpPolicy", make_vec_env(ENV_ID, 1, env_kwargs=KW), seed=3, device="cpu",
                policy_kwargs=load_hyperparams("ppo", ENV_ID)["policy_kwargs"]).policy
    assert torch.equal(actor(frozen), actor(start)) and torch.all(frozen.log_std == -1.0)
    assert not torch.equal(critic(frozen), critic(start))  # the value function learnt meanwhile
    assert not torch.equal(actor(once), actor(start)) and not torch.equal(actor(once), actor(free))
    with pytest.raises(ValueError, match="critic_warmup = 100: only PPO takes it"):
        train(ENV_ID, "sac", 300, 3, 2, tmp_path / "sac", KW, {"critic_warmup": 100}, progress=False)
    assert not (tmp_path / "sac").exists()
    with pytest.raises(ValueError, match=r"critic_warmup = -5 is outside its valid range \[0, inf\)"):
        critic_warmup_callback(-5)
