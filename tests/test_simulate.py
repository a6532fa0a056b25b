"""simulate(): energy ledger, known limits, the road-input bound, rough roads, bad input."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from rhes_gym import simulate
from rhes_gym import model as M
from rhes_gym.road import Road, hermite


@pytest.mark.parametrize("damper", ["rhes", "passive"])
@pytest.mark.parametrize("road_class", list("ABCD"))
def test_ledger_closes_on_10_s_runs_fast_solver(params, road_class, damper):
    road = Road.iso8608(road_class, 100.0, seed=1)
    tr = simulate(params, road, 10.0, 20.0, duration=10.0, damper=damper, solver="fast", rtol=1e-4)
    s = tr.summary()
    assert s["road_work_j"] > 0
    assert abs(s["ledger_residual_rel"]) < 1e-5, tr.energy
    # at the env's default tolerance the ledger still closes well inside the accuracy budget's 1e-3
    loose = simulate(params, road, 10.0, 20.0, duration=10.0, damper=damper, solver="fast")
    assert abs(loose.summary()["ledger_residual_rel"]) < 1e-4, loose.energy
    if damper == "passive":
        assert tr.energy["regenerated"] == 0.0 and tr.energy["passive_damper"] > 0
    else:
        assert tr.energy["passive_damper"] == 0.0 and s["mean_power_w"] > 0


@pytest.mark.parametrize("damper", ["rhes", "passive"])
def test_ledger_closes_reference_solver(params, damper):
    road = Road.iso8608("D", 100.0, seed=2)
    tr = simulate(params, road, 10.0, 20.0, duration=0.5, damper=damper, solver="reference")  # 10 s: the slow twin below
    assert abs(tr.summary()["ledger_residual_rel"]) < 1e-6, tr.energy


@pytest.mark.slow
@pytest.mark.parametrize("damper", ["rhes", "passive"])
@pytest.mark.parametrize("road_class", list("ABCD"))
def test_ledger_closes_on_10_s_runs_reference_solver(params, road_class, damper):
    road = Road.iso8608(road_class, 100.0, seed=1)
    tr = simulate(params, road, 10.0, 20.0, duration=10.0, damper=damper, solver="reference")
    assert abs(tr.summary()["ledger_residual_rel"]) < 1e-6, tr.energy


def test_ledger_terms_are_each_their_own_integral(params, road_c):
    """Dropping any one term breaks the closure: nothing is computed as a remainder."""
    tr = simulate(params, road_c, 10.0, 20.0, duration=2.0, solver="fast")
    e = dict(tr.energy)
    road = e.pop("road_work")
    e.pop("residual")
    total = sum(e.values())
    assert abs(road - total) < 1e-5 * road
    for name, value in e.items():
        if abs(value) > 1e-3 * road:
            assert abs(road - (total - value)) > 1e-4 * road, name


def linear_quarter_car(params, road, speed, times):
    """Eq. (3) as a linear state-space model, integrated independently (DOP853, tight)."""
    c = params.car
    a = np.array(
        [
            [0, 1, 0, 0],
            [-c.k_s / c.m_s, -c.c / c.m_s, c.k_s / c.m_s, c.c / c.m_s],
            [0, 0, 0, 1],
            [c.k_s / c.m_us, c.c / c.m_us, -(c.k_s + c.k_t) / c.m_us, -c.c / c.m_us],
        ]
    )
    b = np.array([0, 0, 0, c.k_t / c.m_us])

    def fun(t, x):
        w = hermite(road.x_start + speed * t, road.knots, road.z, road.dz)[0]
        return a @ x + b * w

    w0 = hermite(road.x_start, road.knots, road.z, road.dz)[0]  # at rest on the road
    sol = solve_ivp(fun, (times[0], times[-1]), np.array([w0, 0.0, w0, 0.0]), method="DOP853", t_eval=times,
                    rtol=1e-12, atol=1e-15, max_step=1e-3)
    return sol.y


@pytest.mark.slow  # 1.5 s of reference solver at rtol 1e-10: about 35 s
def test_passive_mode_is_the_linear_quarter_car(params):
    road = Road.iso8608("B", 100.0, seed=4)
    tr = simulate(params, road, 10.0, 20.0, duration=1.5, damper="passive", solver="reference", rtol=1e-10)
    assert tr.tyre_load.min() > -3900 and tr.penetration.max() == 0.0  # linear regime: contact, no end stop
    lin = linear_quarter_car(params, road, 10.0, tr.t)
    rms = lambda a: math.sqrt(np.mean(a**2))  # noqa: E731
    assert rms(tr.x_s) == pytest.approx(rms(lin[0]), rel=1e-6)
    assert rms(tr.x_us) == pytest.approx(rms(lin[2]), rel=1e-6)
    assert np.max(np.abs(tr.x_s - lin[0])) < 1e-6 * rms(lin[0]) * 10


def test_open_circuit_regenerates_exactly_zero(params, road_c):
    tr = simulate(params, road_c, 10.0, math.inf, duration=2.0, solver="fast")
    assert tr.energy["regenerated"] == 0.0 and np.all(tr.power == 0.0) and np.all(tr.current == 0.0)
    assert tr.energy["road_work"] > 0 and abs(tr.summary()["ledger_residual_rel"]) < 1e-5


@pytest.mark.parametrize("solver", ["fast", "reference"])
def test_flat_road_moves_nothing(params, solver):
    tr = simulate(params, Road.flat(10.0), 10.0, 20.0, duration=0.5, solver=solver)
    for name in ("x_s", "x_us", "v_s", "a_s", "omega", "current", "power", "damping_force"):
        assert np.all(getattr(tr, name) == 0.0), name
    assert np.all(tr.p_m == tr.p_m[0])


def test_power_below_the_road_input_bound(params):
    """30 s of class C at 10 m/s: road input within 15 % of pi^2 k_t n0^2 G_d(n0) v, regeneration below it."""
    road = Road.iso8608("C", 300.0, seed=11)
    tr = simulate(params, road, 10.0, 20.0, duration=30.0, solver="fast")
    s = tr.summary()
    bound = s["road_power_bound_w"]
    assert bound == pytest.approx(45.2, rel=0.01)
    assert abs(s["road_power_w"] / bound - 1.0) < 0.15
    assert 0 < s["mean_power_w"] < bound


def test_rough_road_class_e_at_20_mps(params):
    """Class E at 20 m/s cavitates the chambers: the fluid's mass is kept, so the piston does not drift."""
    drifts = []
    for seed in range(5):
        road = Road.iso8608("E", 200.0, seed=seed)
        tr = simulate(params, road, 20.0, 20.0, duration=10.0, solver="fast")
        s = tr.summary()
        assert all(np.all(np.isfinite(v)) for v in tr.data.values())
        assert abs(s["ledger_residual_rel"]) < 1e-4
        assert tr.p_a.min() < 100.0 or tr.p_b.min() < 100.0  # cavitation happened
        n = tr.travel.size
        drifts.append(tr.travel[2 * n // 3 :].mean() - tr.travel[n // 3 : 2 * n // 3].mean())
    # Fluid lost to cavitation would drift the piston the same way on every road; what remains is the
    # random road's own low-frequency content (a few mm either way, checked per road at twice the bound).
    assert abs(np.mean(drifts)) < 5e-3, drifts
    assert np.max(np.abs(drifts)) < 10e-3, drifts


def test_void_is_tracked_in_a_cavitating_chamber(params):
    road = Road.iso8608("E", 200.0, seed=0)
    tr = simulate(params, road, 20.0, 20.0, duration=3.0, solver="fast")
    p = M.pack(params)
    # recover the fluid content at the samples where chamber A was cavitating
    cav = tr.p_a < 10.0
    assert cav.sum() > 10
    z = np.log(np.log1p(99.0 * np.maximum(tr.p_a[cav], 1e-300) / params.cylinder.p_ref))
    g = np.array([M.fluid_content(zz, p) for zz in z])
    assert np.all(g < 0) and g.min() < -0.01  # a void of more than 1 % was counted, not clipped


def test_load_schedule_callable_is_held_per_control_interval(params, road_c):
    loads = []

    def schedule(t):
        loads.append(t)
        return 5.0 if int(t / 0.01) % 2 else 100.0

    tr = simulate(params, road_c, 10.0, schedule, duration=0.1, solver="fast")
    assert len(loads) == 10 and np.allclose(loads, np.arange(10) * 0.01)
    assert set(np.unique(tr.load[1:])) == {5.0, 100.0}


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(speed=0.0), r"speed = 0.0 m/s is outside its valid range \(0, 60\]"),
        (dict(speed=math.nan), "speed = nan"),
        (dict(speed="fast"), "speed = 'fast'"),
        (dict(load=0.0), r"load = 0.0 ohm is outside its valid range \(0, 1e\+06\]; or inf .* open circuit"),
        (dict(load=-5.0), "load = -5.0"),
        (dict(load=math.nan), "load = nan"),
        (dict(load="x"), "load = 'x'"),
        (dict(load=lambda t: -1.0), r"load\(0.0000\) = -1.0"),
        (dict(load=lambda t: math.inf), r"load\(0.0000\) = inf ohm is outside .*inf \(a constant\) for an open circuit"),
        (dict(valve=1.5), r"valve = 1.5 is outside its valid range \[0, 1\]"),
        (dict(bypass=-0.1), "bypass = -0.1"),
        (dict(duration=0.0), r"duration = 0.0 s is outside its valid range \(0, 10\]"),
        (dict(duration=11.0), "duration = 11.0 s"),
        (dict(duration=math.inf), "duration = inf"),
        (dict(damper="semi"), "damper = 'semi'"),
        (dict(solver="rk4"), "solver = 'rk4'"),
        (dict(rtol=1.0), "rtol = 1.0"),
        (dict(control_interval=0.0105), "whole multiple"),
        (dict(sample_interval=0.0), "sample_interval = 0.0"),
        (dict(road="C"), "road = 'C' must be a Road"),
        (dict(params={"m_s": 1}), "must be an RHESParams"),
    ],
)
def test_bad_input(params, road_c, kwargs, match):
    args = dict(params=params, road=road_c, speed=10.0, load=20.0, duration=0.05, solver="fast")
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        simulate(**args)


def test_summary_keys(params, road_c):
    s = simulate(params, road_c, 10.0, 20.0, duration=0.5, solver="fast").summary()
    for key in ("mean_power_w", "peak_power_w", "rms_body_accel_mps2", "mean_abs_damping_force_n", "rms_travel_m",
                "road_work_j", "regenerated_j", "ledger_residual_rel"):
        assert key in s and math.isfinite(s[key])


def test_the_rest_start_is_at_rest_on_the_road(params):
    """A road raised by 5 cm everywhere (w(0) far from 0) gives the same run: the car starts at rest on the
    road, the tyre at its static load, no energy stored at t = 0."""
    road = Road.iso8608("C", 40.0, seed=0)
    x = np.linspace(0.0, 40.0, 8001)
    base = Road.from_profile(x, road.height(x))
    raised = Road.from_profile(x, road.height(x) + 0.05)
    a = simulate(params, base, 10.0, 20.0, duration=2.0, solver="fast")
    b = simulate(params, raised, 10.0, 20.0, duration=2.0, solver="fast")
    assert b.tyre_load[0] == pytest.approx(0.0, abs=1e-6) and b.a_s[0] == pytest.approx(0.0, abs=1e-9)
    assert b.x_us[0] == pytest.approx(raised.height([0.0])[0], abs=1e-12)
    for key in ("mean_power_w", "rms_body_accel_mps2", "road_work_j", "ledger_residual_rel"):
        assert b.summary()[key] == pytest.approx(a.summary()[key], rel=1e-6, abs=1e-9), key
