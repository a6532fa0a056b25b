"""At the edges: measured profiles and their normalisers, short episodes' ledgers, bounded work, a parameter
set that cannot be integrated, and user mistakes that must end in a clear error, not a traceback."""

import os
import re
import subprocess
import sys
import zipfile
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import rhes_gym  # noqa: F401
from rhes_gym import RHESParams, Road, simulate
from rhes_gym.rewards import REWARD_TERM_BOUND

ROOT = Path(__file__).resolve().parent.parent


def drive(env, action=None):
    """Step ``env`` to the end of its episode; the rewards and the last info."""
    rewards, info = [], {}
    while True:
        a = np.zeros(env.action_space.shape, dtype=np.float32) if action is None else action
        _, r, term, trunc, info = env.step(a)
        rewards.append(r)
        if term or trunc:
            return np.array(rewards), info


# ---------------------------------------------------------------------------------- measured profiles
def step_road(height: float, width: float) -> Road:
    """A flat road with one step of ``height`` [m] over ``width`` [m] at 60 m (1 mm samples near it)."""
    x = np.unique(np.concatenate([np.arange(0.0, 150.0, 0.05), np.arange(59.0, 61.0, min(0.001, width / 4))]))
    z = height * np.clip((x - 60.0) / width, 0.0, 1.0)
    return Road.from_profile(x, z)


@pytest.mark.parametrize("height, width", [(0.02, 0.001), (0.09, 1e-6)])
def test_a_profile_flat_but_for_an_event_is_refused_with_what_to_pass_instead(height, width):
    env = gym.make("RHES-v0").unwrapped
    with pytest.raises(ValueError, match=r"flat but for an event.*'normalisers': 'C'.*'road_power_w'"):
        env.reset(seed=0, options={"road": step_road(height, width)})
    with pytest.raises(ValueError, match="a flat road has no reward normaliser"):
        env.reset(seed=0, options={"road": Road.flat(150.0)})
    # scored against class C's normalisers it runs, every step's reward within the documented bound
    env.reset(seed=0, options={"road": step_road(height, width), "normalisers": "C"})
    rewards, _ = drive(env)
    spec = env.reward_spec
    bound = (spec.power_weight + spec.comfort_weight + spec.travel_weight) * REWARD_TERM_BOUND + spec.end_stop_penalty
    assert np.all(np.isfinite(rewards)) and np.max(np.abs(rewards)) <= bound


def test_a_measured_profile_is_normalised_by_a_passive_run_over_it():
    """The normalisers are the passive damper's own mean road power and RMS acceleration on that profile: a
    passive damper then scores exactly -1 per step on average, whatever the profile."""
    x = np.linspace(0, 150, 6001)
    rng = np.random.default_rng(3)
    z = sum(0.004 * rng.uniform() * np.sin(2 * np.pi * x / lam + rng.uniform(0, 6)) for lam in (3.0, 7.0, 15.0, 40.0))
    road = Road.from_profile(x, z)
    env = gym.make("RHES-v0", damper="passive").unwrapped
    env.reset(seed=0, options={"road": road, "speed": 12.0})
    assert env._norm.source == "passive run"
    terms = []
    while True:
        _, _, term, trunc, info = env.step(np.zeros(1, dtype=np.float32))
        terms.append((info["rewards"]["comfort"], info["power_w"], info["road_power_w"]))
        if term or trunc:
            break
    comfort = np.array([t[0] for t in terms])
    assert np.mean(comfort) == pytest.approx(-1.0, rel=1e-6)
    with pytest.raises(ValueError, match=r"options\['normalisers'\] = 7"):
        env.reset(seed=0, options={"road": road, "normalisers": 7})


def test_every_reward_term_is_clipped_to_the_documented_bound():
    env = gym.make("RHES-v0", road_classes="H", speed=40.0).unwrapped
    env.reset(seed=0, options={"normalisers": {"road_power_w": 1e-6, "passive_accel_mps2": 1e-3}})
    _, _, _, _, info = env.step(np.ones(1, dtype=np.float32))
    assert -REWARD_TERM_BOUND <= info["rewards"]["comfort"] < -1000.0
    assert info["rewards"]["comfort"] == -REWARD_TERM_BOUND or info["rewards"]["power"] == REWARD_TERM_BOUND


# ----------------------------------------------------------------------------------- ledgers, episodes
def test_every_episode_closes_its_ledger_and_reports_it():
    """Episodes cut short by impacts on classes E-H close their ledgers to the documented 1e-3 (the energy
    balance of each step through an end stop or a flight of the wheel is itself under error control)."""
    rng = np.random.default_rng(0)
    worst, ends = 0.0, set()
    for road_class in "EFGH":
        for speed in (10.0, 40.0):
            env = gym.make("RHES-v0", action_mode="load+bypass", road_classes=road_class, speed=speed,
                           precharge=3e5, episode_length=30.0)
            for seed in range(3):
                env.reset(seed=int(rng.integers(1 << 30)))
                env.action_space.seed(seed)
                while True:
                    _, _, term, trunc, info = env.step(env.action_space.sample())
                    if term or trunc:
                        break
                assert {"ledger_residual_rel", "ledger_residual_j", "ledger_road_work_j"} <= set(info)
                worst = max(worst, abs(info["ledger_residual_rel"]))
                ends.add(info.get("termination", "truncated")[:10])
    assert worst < 1e-3, worst
    assert "hard end-s" in ends  # impacts were among them


def test_a_truncated_episode_reports_its_ledger_and_stepping_on_is_an_error():
    env = gym.make("RHES-v0", episode_length=20.0).unwrapped
    env.reset(seed=0, options={"road_class": "C"})
    _, info = drive(env)
    assert abs(info["ledger_residual_rel"]) < 1e-4 and info["ledger_road_work_j"] > 0
    with pytest.raises(RuntimeError, match=r"the episode has ended .*call reset\(\)"):
        env.step(np.zeros(1, dtype=np.float32))
    env.reset(seed=1)
    env.step(np.zeros(1, dtype=np.float32))  # a reset starts the next one


# ------------------------------------------------------------------------------------------ bounded work
@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: simulate(speed=1e-9, solver="fast"), r"speed = 1e-09 m/s asks for 1e\+14 samples .* work limit"),
        (lambda: Road.iso8608("C", 1e6), r"length = 1000000.0 m asks for .* table knots .* work limit"),
        (lambda: Road.iso8608("C", 100.0, dx=1e-9), r"dx = 1e-09 m asks for .* work limit"),
        (lambda: Road.mixed("ABCDEFGH" * 50, segment_length=100.0), r"segment_length = 100.0 m asks .* limit"),
        (lambda: gym.make("RHES-v0", episode_length=1e5), r"episode_length = 100000.0 m asks for .* limit"),
    ],
)
def test_work_beyond_the_documented_limit_is_refused_before_allocating(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_a_parameter_set_that_cannot_be_integrated_names_the_likely_parameters():
    params = RHESParams().replace(generator__unusual=True, generator__l_in=1e-15)
    # integrating the armature's transient (L / R ~ 1e-16 s) collapses the step size; the default settles it
    # in closed form and drives this car (tests/test_load_jump.py)
    env = gym.make("RHES-v0", params=params, load_jump="resolve")
    with pytest.raises(ValueError, match=r"cannot be integrated .*generator.l_in = 1e-15 H \(default 0.001\)"):
        env.reset(seed=0)
    with pytest.raises(RuntimeError, match="reset"):  # no half-started episode
        env.unwrapped.step(np.zeros(1, dtype=np.float32))


# --------------------------------------------------------------------------------- clear user errors
@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(rtol="1e-3"), r"rtol = '1e-3' must be a number, not a str"),
        (dict(road_classes=5), r"road_classes = 5 must be a string of ISO classes"),
        (dict(precharge=20.0), r"precharge = 20.0 Pa .*did you mean 2e\+06 \(20 bar\)"),
    ],
)
def test_env_kwargs_name_what_is_wrong(kwargs, match):
    with pytest.raises(ValueError, match=match):
        gym.make("RHES-v0", **kwargs)


def test_reset_options_and_seeds_name_what_is_wrong():
    env = gym.make("RHES-v0").unwrapped
    with pytest.raises(ValueError, match=r"options = 'abc' must be a dict"):
        env.reset(options="abc")
    for seed in (-1, 1.5, "x"):
        with pytest.raises(ValueError, match=r"seed = "):
            Road.iso8608("C", 10.0, seed=seed)


def run(*args, timeout=600):
    env = {**os.environ, "PYTHONPATH": str(ROOT), "OMP_NUM_THREADS": "1", "NUMBA_NUM_THREADS": "1"}  # test_agents.ENV
    return subprocess.run([sys.executable, *args], cwd=ROOT, capture_output=True, text=True, timeout=timeout, env=env)


CLI_MISTAKES = [
    (("-m", "rhes_gym", "simulate", "--duration", "0.1", "--json", "/nonexistent/r.json", "--quiet"),
     r"--json = '/nonexistent/r.json': the folder '/nonexistent' does not exist"),
    (("-m", "rhes_gym", "simulate", "--duration", "0.1", "--plot", "/nonexistent/r.png", "--quiet"),
     "--plot = '/nonexistent/r.png'"),
    (("-m", "rhes_gym", "paper", "--duration", "-1"), r"--duration = -1.0 s is outside its valid range"),
    (("-m", "rhes_gym", "simulate", "--speed", "1e-3", "--quiet"), "work limit"),
    (("-m", "rhes_gym", "simulate", "--length", "1e9", "--quiet"), "work limit"),
    (("train.py", "--env", "RHES-v9"), "env = 'RHES-v9' is not a registered env id"),
    (("train.py", "--hyperparams", "n_steps=-1"), r"n_steps = -1 is outside its valid range"),
    (("train.py", "--hyperparams", "learning_rate=abc"), "learning_rate = 'abc' must be a number"),
    (("train.py", "--seed", "-1"), r"seed = -1 is outside its valid range"),
    (("train.py", "--hyperparams", "critic_warmup=abc"), "critic_warmup = 'abc' must be"),
]


def _cli_args(args, tmp_path):
    return (*args, "--log-dir", str(tmp_path)) if args[0] == "train.py" else args


@pytest.mark.parametrize("args, match", [CLI_MISTAKES[0], CLI_MISTAKES[5]])
def test_command_line_mistakes_end_in_one_clear_line(args, match, tmp_path):
    """As a user meets them: a fresh process of each program, exit code 2, one line, no traceback."""
    proc = run(*_cli_args(args, tmp_path))
    assert proc.returncode == 2 and "Traceback" not in proc.stderr, proc.stderr[-2000:]
    assert re.search(match, proc.stderr), proc.stderr[-2000:]


@pytest.mark.parametrize("args, match", CLI_MISTAKES)
def test_every_command_line_mistake_is_refused_by_name(args, match, tmp_path, capsys):
    """Every mistake through the program's own ``main`` (the one its process calls, as the test above shows):
    exit code 2 and the message, without a process start per case."""
    import train
    from rhes_gym.__main__ import main as rhes_main

    argv = list(_cli_args(args, tmp_path))
    main, argv = (train.main, argv[1:]) if argv[0] == "train.py" else (rhes_main, argv[2:])
    try:
        code = main(argv)
    except SystemExit as exc:  # argparse's own refusals
        code = exc.code
    err = capsys.readouterr().err
    assert code == 2 and "Traceback" not in err, err[-2000:]
    assert re.search(match, err), err[-2000:]


def test_a_number_on_the_command_line_is_read_as_python_writes_it():
    """``--hyperparams learning_rate=1e-3``: PyYAML (YAML 1.1) reads ``1e-3`` as a string, so train.py refused it
    as 'not a number'; ``key_values`` reads it as the number the user wrote, and leaves other strings alone."""
    from agents.training import key_values

    got = key_values(["learning_rate=1e-3", "n=3E5", "a=-2e+1", "b=1.0e-3", "c=5", "d=abc", "e=[1, 2]", "f=1e"],
                     "--hyperparams")
    assert got == {"learning_rate": 1e-3, "n": 3e5, "a": -20.0, "b": 1e-3, "c": 5, "d": "abc", "e": [1, 2], "f": "1e"}
    assert isinstance(got["c"], int)


@pytest.fixture(scope="module")
def broken_models(tmp_path_factory):
    d = tmp_path_factory.mktemp("models")
    src = ROOT / "agents" / "pretrained" / "ppo" / "RHES-v0_1" / "RHES-v0.zip"
    (d / "truncated.zip").write_bytes(src.read_bytes()[:20000])
    with zipfile.ZipFile(src) as z, zipfile.ZipFile(d / "junk.zip", "w") as out:
        for name in z.namelist():
            out.writestr(name, b"junk" if name == "policy.pth" else z.read(name))
    return d


@pytest.mark.parametrize(
    "env_id, model, match",
    [
        ("RHES-v0", "truncated.zip", r"truncated.zip' cannot be loaded by stable-baselines3"),
        ("RHES-v0", "junk.zip", r"junk.zip' cannot be loaded by stable-baselines3"),
        ("RHESSemiActive-v0", None, r"takes observations of shape \(13,\), the env RHESSemiActive-v0 gives \(14,\)"),
    ],
)
def test_evaluate_refuses_a_model_it_cannot_score_before_any_work(env_id, model, match, broken_models, tmp_path,
                                                                  capsys):
    """Through evaluate.py's ``main``, as its process calls it (a fresh process of evaluate.py is tested by
    test_agents' refusal of a missing model)."""
    import evaluate

    path = broken_models / model if model else ROOT / "agents" / "pretrained" / "sac" / "RHES-v0_1" / "RHES-v0.zip"
    code = evaluate.main(["--env", env_id, "--model", str(path), "--seeds", "1", "--out", str(tmp_path),
                          "--no-progress"])
    err = capsys.readouterr().err
    assert code == 2 and "Traceback" not in err, err[-2000:]
    assert re.search(match, err), err[-2000:]
    assert not any(tmp_path.iterdir())  # refused before any work: nothing written


def test_a_sac_model_named_like_a_ppo_one_is_scored_as_sac(tmp_path):
    from agents.models import model_files

    p = tmp_path / "ppo_model.zip"
    p.write_bytes((ROOT / "agents" / "pretrained" / "sac" / "RHES-v0_1" / "RHES-v0.zip").read_bytes())
    assert model_files(p).algo == "sac"
