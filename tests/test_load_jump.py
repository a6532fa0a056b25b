"""``load_jump="settle"``: a change of the load's electrical transient taken as a closed-form layer
(``rhes_gym.solvers.fast.settle_current``) instead of integrated. Its accuracy against the stored reference is
held by tests/test_accuracy.py on every case; here: the layer's energy and current, the solver work it saves
(counted, not timed), the default left unchanged, and its errors."""

import gymnasium as gym
import numpy as np
import pytest

import rhes_gym  # noqa: F401
from rhes_gym import layout as E
from rhes_gym import model as M
from rhes_gym.params import RHESParams
from rhes_gym.solvers import fast as F


def _stored(x, p):
    """The inductor's and the shaft's stored energy [J] (``model.stored_energy``): what the layer can change."""
    out = np.zeros(M.N_STORED)
    M.stored_energy(x, 0.0, p, out)
    return out[M.S_INDUCTOR] + out[M.S_SHAFT]


@pytest.mark.parametrize("load", [2.0, 20.0, 500.0])
def test_the_layer_books_the_energy_it_releases_and_lands_on_the_quasi_static_current(load):
    p = M.pack(RHESParams())
    x = np.zeros(M.N_STATE)
    x[M.OMEGA], x[M.CURRENT] = 150.0, 3.0  # [rad/s], [A]: the current of another load
    q = np.zeros(M.N_QUAD)
    before = _stored(x, p)
    F.settle_current(x, q, p, load)
    r = p[M.P_RIN] + load
    assert x[M.CURRENT] == pytest.approx(p[M.P_KG] * x[M.OMEGA] / r, rel=1e-14)  # the quasi-static current
    d = 3.0 - p[M.P_KG] * 150.0 / r
    assert x[M.OMEGA] == pytest.approx(150.0 - p[M.P_KG] * d * p[M.P_LIN] / r / p[M.P_J], rel=1e-14)  # the impulse
    booked = q[M.E_REGEN] + q[M.E_COPPER]
    assert booked == pytest.approx(before - _stored(x, p), rel=1e-12)  # the ledger closes across the jump
    assert q[M.E_REGEN] / booked == pytest.approx(load / r)  # shared by the series loop's resistances
    assert np.count_nonzero(q) == 2


def _episode(load_jump, fixed, **kwargs):
    """300 steps of RHES-v0 on one road: solver attempts per step, and the observations and rewards."""
    env = gym.make("RHES-v0", load_jump=load_jump, **kwargs)
    env.reset(seed=3)
    rng = np.random.default_rng(0)
    out = []
    for _ in range(300):
        a = np.zeros(1, np.float32) if fixed else rng.uniform(-1, 1, 1).astype(np.float32)
        obs, reward, term, trunc, _ = env.step(a)
        out.append(np.append(obs, reward))
        assert not (term or trunc)
    st = env.unwrapped._engine.ST[0]
    return (st[F.ST_STEPS] + st[F.ST_REJECTED]) / 300, np.array(out)


def test_settling_saves_solver_steps_under_random_loads_and_changes_nothing_without_load_changes():
    resolved, run_r = _episode("resolve", fixed=False)
    settled, run_s = _episode("settle", fixed=False)
    assert settled < 0.85 * resolved, (settled, resolved)  # counted: the transient is not integrated
    assert not np.array_equal(run_r, run_s)
    # the load held at the reset's (the load range one point, 20 ohm): no jump, the same episode to the bit
    a, run_a = _episode("resolve", fixed=True, load_range=(20.0, 20.0))
    b, run_b = _episode("settle", fixed=True, load_range=(20.0, 20.0))
    assert a == b
    np.testing.assert_array_equal(run_a, run_b)


def test_the_fast_solver_settles_by_default_the_reference_resolves_and_settle_is_the_fast_solvers_only():
    from rhes_gym.solvers import FastSolver, load_jump_of, make_solver

    assert rhes_gym.RHESEnv().load_jump == "settle"
    assert rhes_gym.RHESEnv(solver="reference").load_jump == "resolve"
    assert gym.make_vec("RHES-v0", num_envs=2).unwrapped.proto.load_jump == "settle"
    assert load_jump_of("fast") == "settle" and load_jump_of("reference") == "resolve"
    road, p = rhes_gym.Road.iso8608("C", 20.0, seed=0), M.pack(RHESParams())
    assert make_solver("fast", p, road, 10.0).settle and FastSolver(p, road, 10.0).settle
    assert not make_solver("fast", p, road, 10.0, load_jump="resolve").settle
    with pytest.raises(ValueError, match="load_jump = 'instant' is not valid; choose one of 'resolve', 'settle'"):
        gym.make("RHES-v0", load_jump="instant")
    with pytest.raises(ValueError, match="load_jump = 'settle' is the fast solver's; solver = 'reference'"):
        gym.make("RHES-v0", solver="reference", load_jump="settle")
    with pytest.raises(ValueError, match="load_jump"):
        rhes_gym.simulate(duration=0.05, load_jump="instant")


def test_the_batched_env_settles_car_for_car_as_the_single_env():
    venv = gym.make_vec("RHES-v0", num_envs=3, load_jump="settle")
    obs_v, _ = venv.reset(seed=5)
    singles = [gym.make("RHES-v0", load_jump="settle") for _ in range(3)]
    obs_s = [e.reset(seed=5 + i)[0] for i, e in enumerate(singles)]
    np.testing.assert_array_equal(obs_v, np.stack(obs_s))
    rng = np.random.default_rng(1)
    for _ in range(50):
        a = rng.uniform(-1, 1, (3, 1)).astype(np.float32)
        obs_v, r_v, *_ = venv.step(a)
        for i, e in enumerate(singles):
            o, r, *_ = e.step(a[i])
            np.testing.assert_array_equal(obs_v[i], o)
            assert r_v[i] == r
    assert E.CF_SETTLE < E.N_CFG


def test_settling_drives_a_car_whose_armature_transient_is_too_fast_to_integrate():
    """generator.l_in = 1e-15 H: resolved, the warm-up's step size collapses (tests/test_edges.py); settled, the
    current is its quasi-static value and the ledger still closes."""
    params = RHESParams().replace(generator__unusual=True, generator__l_in=1e-15)
    env = gym.make("RHES-v0", params=params, warmup_distance=1.0, episode_length=10.0)
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    while True:
        _, reward, term, trunc, info = env.step(rng.uniform(-1, 1, 1).astype(np.float32))
        assert np.isfinite(reward)
        if term or trunc:
            break
    assert trunc and not term, info.get("termination")
    assert abs(info["ledger_residual_rel"]) < 1e-4
