"""The compiled core (rhes_gym.native): built here, current with its sources and the Python layout, and the numba
kernels' twin to the bit: the model, the road, the fast solver, and the single and batched envs over action modes,
road classes, speeds and every way an episode ends. The twin tests compile the numba kernels (about a minute), so
they carry the ``numba`` marker: ``python -m pytest -m numba -n 2`` runs them (``.ci/run`` does, on every change)."""

import os
import subprocess
import sys
import textwrap

import gymnasium as gym
import numpy as np
import pytest

import rhes_gym  # noqa: F401
from rhes_gym import engine as E
from rhes_gym import kernels as K
from rhes_gym import layout as L
from rhes_gym import model as M
from rhes_gym import native as N
from rhes_gym import native_header as constants
from rhes_gym.params import RHESParams
from rhes_gym.road import Road, _hermite_arrays, road_inputs
from rhes_gym.solvers import fast as F

ON_CORE = N.ENGINE == "c"
needs_core = pytest.mark.skipif(not ON_CORE, reason=f"the compiled core is not used here: {N.WHY_NUMBA}")


def test_the_core_is_built_and_used_unless_numba_is_asked_for():
    """An install with a C compiler builds the core and the envs run on it. On CI (``CI`` set) a missing core
    fails, so that CI never passes on the numba kernels unnoticed; elsewhere it is skipped, saying why."""
    if os.environ.get(N.ENV_VAR, "").lower() == "numba":
        assert N.ENGINE == "numba" and N.WHY_NUMBA == f"{N.ENV_VAR}=numba"
        return
    if N.ENGINE != "c" and not os.environ.get("CI"):
        pytest.skip(f"the envs run the numba kernels here: {N.WHY_NUMBA}")
    assert N.ENGINE == "c", N.WHY_NUMBA
    assert N.CORE.DIGEST == N.source_digest()


def test_the_header_is_the_python_layout():
    """constants.h is what ``python -m rhes_gym.native_header`` writes from the Python modules now."""
    assert constants.HEADER.read_text() == constants.render(), "run python -m rhes_gym.native_header"
    assert constants.main(["--check"]) == 0


@needs_core
def test_the_build_has_the_python_layout():
    assert N.layout_sizes() == (M.N_STATE, M.N_QUAD, M.N_PARAM, L.N_SC, L.N_INFO, L.N_CFG, L.N_ICFG, E.N_ES, F.N_STATS,
                                M.N_INPUT, M.N_STORED, __import__("ctypes").sizeof(N.CarsStruct))


def test_a_stale_build_or_an_unknown_engine_falls_back_or_refuses(monkeypatch):
    """A core built from other sources is not used (numba runs, saying to rebuild); an unknown engine is refused."""
    monkeypatch.setattr(N, "source_digest", lambda folder=None: "0" * 64)
    monkeypatch.delenv(N.ENV_VAR, raising=False)
    core, why = N._load()
    if ON_CORE:
        assert core is None and "rebuild it with `pip install -e .`" in why
    monkeypatch.setenv(N.ENV_VAR, "fortran")
    with pytest.raises(ValueError, match="RHES_GYM_ENGINE = 'fortran' is not valid; choose one of c, numba"):
        N._load()
    monkeypatch.setenv(N.ENV_VAR, "numba")
    assert N._load() == (None, "RHES_GYM_ENGINE=numba")


def test_asking_for_the_core_where_it_is_not_used_is_refused(monkeypatch):
    config, p = gym.make("RHES-v0").unwrapped.engine_config(), M.pack(RHESParams())
    with pytest.raises(ValueError, match="engine = 'gpu' is not valid"):
        E.make_cars(config, 1, p, False, engine="gpu")
    monkeypatch.setattr(N, "ENGINE", "numba")
    monkeypatch.setattr(N, "WHY_NUMBA", "no compiler")
    with pytest.raises(ValueError, match="engine = 'c' is not available here: no compiler"):
        E.make_cars(config, 1, p, False, engine="c")


@needs_core
def test_arrays_of_another_type_or_layout_are_refused_before_the_call():
    x = np.zeros(M.N_STATE)
    with pytest.raises(TypeError, match="x must be a C-contiguous float64 array; it is float32"):
        N.outputs(x.astype(np.float32), np.zeros(M.N_INPUT), M.pack(RHESParams()), np.zeros(M.N_OUT))
    with pytest.raises(TypeError, match="out must be a C-contiguous float64 array; it is float64, strided"):
        N.outputs(x, np.zeros(M.N_INPUT), M.pack(RHESParams()), np.zeros(2 * M.N_OUT)[::2])
    with pytest.raises(ValueError, match="xq, out_z and out_dz have 3, 2 and 3 entries"):
        N.hermite_many(np.zeros(3), np.arange(4.0), np.zeros(4), np.zeros(4), np.zeros(2), np.zeros(3))


def _states(n, seed=0):
    """Random states across the model's range: pressures from cavitation to 300 bar, end stops engaged, the
    accumulator empty or charged, valves part-open (and outside [0, 1])."""
    rng = np.random.default_rng(seed)
    p = M.pack(RHESParams())
    out = []
    for _ in range(n):
        x = M.rest_state(p, rng.uniform(-0.05, 0.05))
        x[M.X_S] += rng.uniform(-0.12, 0.12)
        x[M.V_S], x[M.V_US] = rng.normal(0, 0.5), rng.normal(0, 1.0)
        for k in (M.Z_A, M.Z_B, M.Z_M):
            x[k] = M.z_of_pressure(10 ** rng.uniform(2, 7.5), p)
        x[M.V_ACF] = rng.choice([-1e-9, 0.0, rng.uniform(0, 4e-5)])
        x[M.OMEGA], x[M.CURRENT] = rng.normal(0, 100), rng.normal(0, 3)
        x[M.VALVE], x[M.BYPASS] = rng.uniform(-0.1, 1.1), rng.uniform(-0.1, 1.1)
        u = np.array([rng.uniform(-0.05, 0.05), rng.normal(0, 0.3), rng.normal(0, 30), rng.choice([2.0, 40.0, np.inf]),
                      rng.uniform(0, 1), rng.uniform(0, 1)])
        out.append((x, u))
    return out


@pytest.mark.numba
@needs_core
@pytest.mark.parametrize("damper,pipe_law", [("rhes", "laminar"), ("rhes", "churchill"), ("passive", "laminar")])
def test_the_model_is_numbas_to_the_bit(damper, pipe_law):
    """evaluate (derivatives, power flows, both Jacobians, the road's time derivatives), outputs and stored energy."""
    p = M.pack(RHESParams().replace(valves__pipe_law=pipe_law), damper)
    for x, u in _states(200):
        got = [np.zeros(M.N_STATE), np.zeros(M.N_QUAD), np.zeros((M.N_STATE, M.N_STATE)),
               np.zeros((M.N_QUAD, M.N_STATE)), np.zeros(M.N_STATE), np.zeros(M.N_QUAD)]
        want = [a.copy() for a in got]
        acc = N.evaluate(x, u, p, *got[:2], True, *got[2:])
        ref = M.evaluate(x, u, p, *want[:2], True, *want[2:], M.jacobian_workspace())
        assert acc == ref[0] or (np.isnan(acc) and np.isnan(ref[0]))
        for a, b in zip(got, want):
            np.testing.assert_array_equal(a, b)
        o1, o2 = np.zeros(M.N_OUT), np.zeros(M.N_OUT)
        N.outputs(x, u, p, o1)
        M.outputs(x, u, p, o2, np.empty(M.OUTPUTS_SCRATCH))
        np.testing.assert_array_equal(o1, o2)
        s1, s2 = np.zeros(M.N_STORED), np.zeros(M.N_STORED)
        N.stored_energy(x, u[M.U_W], p, s1)
        M.stored_energy(x, u[M.U_W], p, s2)
        np.testing.assert_array_equal(s1, s2)


@pytest.mark.numba
@needs_core
def test_the_road_is_numbas_to_the_bit():
    """road_inputs and the tables' heights and slopes, on a uniform table (ISO, mixed) and a measured one
    (binary search), inside, at and beyond its ends."""
    iso = Road.iso8608("C", 40.0, seed=3)
    knots = np.sort(np.concatenate([[0.0, 40.0], np.random.default_rng(0).uniform(0, 40, 300)]))
    measured = Road.from_profile(knots, iso.height(knots))
    for road in (iso, Road.mixed("ACD", segment_length=12.0, seed=1), measured):
        xq = np.concatenate([np.linspace(-1.0, road.knots[-1] + 1.0, 2001), road.knots[::37]])
        a = [np.empty(xq.size) for _ in range(4)]
        N.hermite_many(xq, road.knots, road.z, road.dz, a[0], a[1])
        _hermite_arrays(xq, road.knots, road.z, road.dz, a[2], a[3])
        np.testing.assert_array_equal(a[0], a[2])
        np.testing.assert_array_equal(a[1], a[3])
        for t in np.linspace(0.0, 3.0, 101):
            assert N.road_inputs(t, road.knots, road.z, road.dz, road.x_start, 13.7) == road_inputs(
                t, road.knots, road.z, road.dz, road.x_start, 13.7)


@pytest.mark.numba
@needs_core
@pytest.mark.parametrize("damper,settle", [("rhes", True), ("rhes", False), ("passive", False)])
def test_the_fast_solvers_intervals_are_numbas_to_the_bit(damper, settle):
    """A chain of intervals with load jumps, an open circuit and valve moves on a class E road: state, integrals,
    statistics and the next step size, interval by interval."""
    p = M.pack(RHESParams(), damper)
    road = Road.iso8608("E", 30.0, seed=2)
    x0 = M.rest_state(p, road_inputs(0.0, road.knots, road.z, road.dz, road.x_start, 20.0)[0])
    runs = []
    for core in (True, False):
        x, q, u = x0.copy(), np.zeros(M.N_QUAD), np.zeros(M.N_INPUT)
        stats = np.zeros(F.N_STATS)
        stats[F.ST_HMIN] = np.inf
        ws, piv = F.workspace()
        h, trace = F.H_START, []
        rng = np.random.default_rng(5)
        for k in range(120):
            load = float(rng.choice([2.0, 20.0, 500.0, np.inf]))
            valve, bypass = float(rng.uniform(0, 1)), float(rng.uniform(0, 1))
            args = (x, q, u, p, road.knots, road.z, road.dz, road.x_start, 20.0, 0.01 * k, 0.01 * (k + 1), h, load,
                    valve, bypass, 1e-3, stats, F.HMAX)
            h = N.interval(*args, settle) if core else F.interval(*args, ws, piv, settle)
            trace.append(np.concatenate([x, q, stats, [h]]))
        runs.append(np.array(trace))
    np.testing.assert_array_equal(runs[0], runs[1])


# kwargs that reach every branch of the step: action modes, sensors, preview, reward modes, parameter draws, the
# passive damper, both load-jump treatments, rough roads at speed; with the endings each case must reach (a
# termination's text begins with these: an impact, the pressure limit, or the road's end)
CASES = [
    ("RHES-v0", dict(episode_length=30.0), {"truncated"}),
    ("RHES-v0", dict(road_classes=["H"], speed=28.0, episode_length=20.0, warmup_distance=2.0), {"hard end"}),
    ("RHES-v0", dict(action_mode="load+valve", road_classes=["H"], speed=20.0, episode_length=20.0,
                     warmup_distance=2.0), {"pressure", "hard end"}),
    ("RHESSemiActive-v0", dict(road_classes=["G", "H"], speed=(20.0, 40.0), episode_length=20.0, warmup_distance=2.0),
     {"hard end"}),
    ("RHESSemiActive-v0", dict(road_classes=["mixed"], preview=(2.0, 4), sensors="car", episode_length=30.0),
     {"truncated"}),
    ("RHES-v0", dict(action_mode="load+valve", reward_mode="constrained", comfort_limit=0.9, load_jump="resolve",
                     episode_length=20.0, precharge=3e5), {"truncated"}),
    ("RHES-v0", dict(damper="passive", episode_length=20.0), {"truncated"}),
    ("RHES-v0", dict(randomize={"car__m_s": (300, 450), "generator__k_g": (0.25, 0.35)}, road_classes=["A", "D", "F"],
                     speed=(5.0, 30.0), episode_length=20.0), {"truncated"}),
]


def _on_numba(env):
    """The env's engine swapped for the numba kernels' (before its first reset)."""
    u = env.unwrapped
    u._engine = E.make_cars(u.engine_config(), 1, u.params_row, False, engine="numba")
    return env


def _actions(rng, space, ep, k):
    """Episode by episode: every input held at -1 (the lowest load, the valves shut), bang-bang between the ends,
    then uniform draws (a fifth of them outside [-1, 1], which the env clips)."""
    if ep % 3 == 0:
        return -np.ones(space.shape)
    if ep % 3 == 1:
        return np.full(space.shape, -1.0 if k % 2 else 1.0)
    return rng.uniform(-1.2, 1.2, space.shape)


@pytest.mark.numba
@needs_core
@pytest.mark.parametrize("env_id,kw,endings", CASES, ids=[f"case{i}" for i in range(len(CASES))])
def test_the_env_on_the_core_is_the_env_on_numba_to_the_bit(env_id, kw, endings):
    """Observation, reward, termination, truncation and every info value (the ledger at each episode's end
    included), step by step over several episodes; the ways they end are counted so the cases stay meaningful."""
    envs = [gym.make(env_id, **kw), _on_numba(gym.make(env_id, **kw))]
    ends = {}
    for ep in range(6):
        outs = [e.reset(seed=ep) for e in envs]
        np.testing.assert_array_equal(outs[0][0], outs[1][0])
        rng = np.random.default_rng(ep)
        for k in range(400):
            a = _actions(rng, envs[0].action_space, ep, k)
            steps = [e.step(a) for e in envs]
            for j in range(4):
                np.testing.assert_array_equal(steps[0][j], steps[1][j])
            i0, i1 = steps[0][4], steps[1][4]
            assert i0.keys() == i1.keys()
            for key in i0:
                if isinstance(i0[key], dict):
                    assert i0[key] == i1[key], key
                else:
                    np.testing.assert_array_equal(i0[key], i1[key], err_msg=key)
            if steps[0][2] or steps[0][3]:
                assert np.isfinite(i0["ledger_residual_rel"])
                end = i0.get("termination", "truncated")
                ends[end] = ends.get(end, 0) + 1
                break
    assert envs[0].unwrapped._engine.engine == "c" and envs[1].unwrapped._engine.engine == "numba"
    assert all(any(e.startswith(want) for e in ends) for want in endings), ends


@pytest.mark.numba
@needs_core
def test_the_batch_on_the_core_is_the_batch_on_numba_to_the_bit():
    """16 cars on two threads, resets included, with every car's ledger at its end."""
    kw = dict(action_mode="load+bypass", road_classes=["A", "C", "F", "H", "mixed"], speed=(8.0, 30.0),
              episode_length=2.0, warmup_distance=2.0)
    envs = [gym.make_vec("RHES-v0", num_envs=16, num_threads=2, **kw) for _ in range(2)]
    envs[1].unwrapped.cars = E.make_cars(envs[1].unwrapped.proto.engine_config(), 16,
                                         envs[1].unwrapped.proto.params_row, True, engine="numba")
    obs = [e.reset(seed=4)[0] for e in envs]
    np.testing.assert_array_equal(obs[0], obs[1])
    rng = np.random.default_rng(3)
    done = 0
    for k in range(260):
        a = rng.uniform(-1.2, 1.2, (16, 2))
        out = [e.step(a) for e in envs]
        for j in range(4):
            np.testing.assert_array_equal(out[0][j], out[1][j])
        for key in out[0][4]:
            if not isinstance(out[0][4][key], dict):
                np.testing.assert_array_equal(out[0][4][key], out[1][4][key], err_msg=key)
        done += int(np.sum(out[0][2] | out[0][3]))
    assert envs[0].unwrapped.cars.engine == "c" and envs[1].unwrapped.cars.engine == "numba"
    assert done >= 16


@pytest.mark.numba
def test_numba_runs_the_envs_when_asked(tmp_path):
    """RHES_GYM_ENGINE=numba: the fallback a machine without a compiler gets, in a fresh process."""
    code = textwrap.dedent("""
        import gymnasium as gym, numpy as np, rhes_gym
        from rhes_gym import native
        env = gym.make("RHES-v0"); env.reset(seed=0); env.step(np.zeros(1, dtype=np.float32))
        assert native.ENGINE == "numba" and env.unwrapped._engine.engine == "numba"
        print("ok")
    """)
    env = {**os.environ, N.ENV_VAR: "numba", "NUMBA_NUM_THREADS": "1"}
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=900, env=env)
    assert proc.returncode == 0 and proc.stdout.strip().endswith("ok"), proc.stderr[-2000:]


@pytest.mark.numba
def test_the_kernels_python_calls_run_where_the_engine_runs():
    """kernels.* gives the same numbers as the numba kernels whichever engine is used."""
    p = M.pack(RHESParams())
    x, u = _states(1, seed=9)[0]
    o1, o2 = np.zeros(M.N_OUT), np.zeros(M.N_OUT)
    K.outputs(x, u, p, o1)
    M.outputs(x, u, p, o2, np.empty(M.OUTPUTS_SCRATCH))
    np.testing.assert_array_equal(o1, o2)


@needs_core
def test_a_fresh_process_with_an_empty_numba_cache_compiles_nothing(tmp_path):
    """The start a new install meets: the single env, the batched env, both solvers and simulate, from an empty
    numba cache, compile no numba kernel at all."""
    code = textwrap.dedent("""
        import gc, gymnasium as gym, numpy as np, rhes_gym
        from numba.core.registry import CPUDispatcher
        from rhes_gym import simulate
        env = gym.make("RHES-v0"); env.reset(seed=0); env.step(np.zeros(1, dtype=np.float32))
        envs = gym.make_vec("RHES-v0", num_envs=2); envs.reset(seed=0); envs.step(np.zeros((2, 1), np.float32))
        ref = gym.make("RHES-v0", solver="reference", episode_length=1.0, warmup_distance=0.5)
        ref.reset(seed=0); ref.step(np.zeros(1))
        simulate(duration=0.05)
        compiled = [d.py_func.__qualname__ for d in gc.get_objects() if isinstance(d, CPUDispatcher) and d.signatures]
        assert not compiled, compiled
        print("ok")
    """)
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "cache"), "NUMBA_NUM_THREADS": "1"}
    env.pop(N.ENV_VAR, None)
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600, env=env)
    assert proc.returncode == 0 and proc.stdout.strip().endswith("ok"), proc.stderr[-2000:]


@pytest.mark.parametrize("setting, preload, want_env, want_policy", [
    (None, False, "PASSIVE", "PASSIVE (rhes_gym's default)"),
    ("ACTIVE", False, "ACTIVE", "ACTIVE (the environment's)"),
    (None, True, None, "the OpenMP runtime's default"),
])
def test_the_batch_threads_wait_passively_unless_the_process_says_otherwise(setting, preload, want_env, want_policy):
    """OMP_WAIT_POLICY is set to PASSIVE before OpenMP's runtime loads (spinning threads took the cores from
    every other process between batch steps: benchmarks/wait_policy.py), a user's own setting is kept, and a
    runtime loaded before rhes_gym (torch imported first) is left alone and said to be."""
    import ctypes.util

    if preload and ctypes.util.find_library("gomp") is None:
        pytest.skip("no libgomp on this machine to load first")
    code = textwrap.dedent(f"""
        import ctypes, os
        if {preload}:
            ctypes.CDLL("libgomp.so.1")
        import rhes_gym
        from rhes_gym import native
        print(repr(os.environ.get("OMP_WAIT_POLICY")), "|", native.WAIT_POLICY)
    """)
    env = {k: v for k, v in os.environ.items() if k != "OMP_WAIT_POLICY"}
    if setting is not None:
        env["OMP_WAIT_POLICY"] = setting
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300, env=env)
    assert proc.returncode == 0, proc.stderr[-2000:]
    got_env, got_policy = (s.strip() for s in proc.stdout.split("|"))
    assert got_env == repr(want_env) and got_policy.startswith(want_policy), proc.stdout
