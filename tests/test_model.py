"""The model kernel: equation of state, analytic Jacobians against finite differences, loss signs."""

import math

import numpy as np
import pytest

from rhes_gym import RHESParams
from rhes_gym import kernels as K
from rhes_gym import model as M


def random_state(rng, p):
    x = np.zeros(M.N_STATE)
    x[M.X_S] = rng.normal(0, 0.03)
    x[M.X_US] = rng.normal(0, 0.02)
    x[M.V_S] = rng.normal(0, 0.3)
    x[M.V_US] = rng.normal(0, 0.8)
    for k in (M.Z_A, M.Z_B, M.Z_M):
        x[k] = M.z_of_pressure(rng.uniform(0.05e5, 40e5), p)
    x[M.V_ACF] = rng.uniform(0, 2e-4)
    x[M.OMEGA] = rng.normal(150, 200)  # back-driven too
    x[M.CURRENT] = rng.normal(1, 3)
    x[M.VALVE] = rng.uniform(0.1, 1)
    x[M.BYPASS] = rng.uniform(0, 1)
    return x


def eval_all(x, u, p):
    f, pw = np.empty(M.N_STATE), np.empty(M.N_QUAD)
    jac, jq = np.empty((M.N_STATE, M.N_STATE)), np.empty((M.N_QUAD, M.N_STATE))
    ft, qt = np.empty(M.N_STATE), np.empty(M.N_QUAD)
    K.evaluate(x, u, p, f, pw, True, jac, jq, ft, qt, M.jacobian_workspace())  # the core's where it is built
    return f, pw, jac, jq, ft, qt


def test_eos_is_boes_with_log10():
    p = M.pack(RHESParams())
    for pressure in (1e3, 1e5, 5e5, 3e6, 1e7, 3e7):
        z = M.z_of_pressure(pressure, p)
        got, beta, _ = M.eos_pressure(z, p)
        assert got == pytest.approx(pressure, rel=1e-13)
        # eq. (11): beta = beta_ref / 2 log10(99 P / P_ref + 1); beta(P_ref) = beta_ref
        assert beta == pytest.approx(0.5 * 12670e5 * math.log10(99 * pressure / 1000e5 + 1), rel=1e-12)
    assert M.eos_pressure(M.z_of_pressure(1000e5, p), p)[1] == pytest.approx(12670e5)


def test_fluid_content_is_the_integral_of_dp_over_beta():
    p = M.pack(RHESParams())
    assert M.fluid_content(M.z_of_pressure(1e5, p), p) == pytest.approx(0.0, abs=1e-15)
    for pressure in (0.2e5, 2e5, 20e5):
        z = M.z_of_pressure(pressure, p)
        dp = pressure * 1e-6
        dg = M.fluid_content(M.z_of_pressure(pressure + dp, p), p) - M.fluid_content(M.z_of_pressure(pressure - dp, p), p)
        beta = M.eos_pressure(z, p)[1]
        assert dg / (2 * dp) == pytest.approx(1.0 / beta, rel=1e-6)
    # a cavitated chamber: pressure near zero, the content keeps counting the void
    g = M.fluid_content(-150.0, p)
    assert M.eos_pressure(-150.0, p)[0] < 1e-50 and g < -0.3


@pytest.mark.parametrize("damper, literal, pipe", [("rhes", False, "churchill"), ("passive", False, "churchill"),
                                                   ("rhes", True, "churchill"), ("rhes", False, "laminar")])
def test_jacobians_match_finite_differences(damper, literal, pipe, rng):
    params = RHESParams().replace(accumulator__p_precharge=3e5, motor__literal_eq24=literal, valves__pipe_law=pipe)
    p = M.pack(params, damper)
    steps = np.array([1e-7, 1e-6, 1e-7, 1e-6, 1e-6, 1e-6, 1e-6, 1e-11, 1e-4, 1e-6, 1e-7, 1e-7])
    for _ in range(12):
        x = random_state(rng, p)
        u = np.array([rng.normal(0, 0.01), rng.normal(0, 0.2), rng.normal(0, 5), 10 ** rng.uniform(0.3, 2.7), 0.5, 0.3])
        f, pw, jac, jq, ft, qt = eval_all(x, u, p)
        for j in range(M.N_STATE):
            xp, xm = x.copy(), x.copy()
            xp[j] += steps[j]
            xm[j] -= steps[j]
            fp, pwp = eval_all(xp, u, p)[:2]
            fm, pwm = eval_all(xm, u, p)[:2]
            for exact, fd in ((jac[:, j], (fp - fm) / (2 * steps[j])), (jq[:, j], (pwp - pwm) / (2 * steps[j]))):
                scale = np.abs(fd) + np.abs(exact) + 1e-9
                assert np.all(np.abs(exact - fd) <= 2e-4 * scale + 1e-7 * np.max(scale)), (j, exact, fd)
        # explicit time derivative through the road: d/dt of (w, w', w'') is (w', w'', 0)
        eps = 1e-6
        up, um = u.copy(), u.copy()
        up[:2] += eps * u[1:3]
        um[:2] -= eps * u[1:3]
        fp, pwp = eval_all(x, up, p)[:2]
        fm, pwm = eval_all(x, um, p)[:2]
        np.testing.assert_allclose(ft, (fp - fm) / (2 * eps), rtol=1e-5, atol=1e-6)
        np.testing.assert_allclose(qt, (pwp - pwm) / (2 * eps), rtol=1e-5, atol=1e-6)


def test_the_jacobians_have_the_structure_the_fast_solver_skips_by(rng):
    """The fast solver adds only the structural non-zeros of J_q (``_JQ_COLUMNS``) and of the eliminated
    columns in the core rows (``CORE_COUPLING``): every other entry must be exactly zero in every regime (both
    dampers, both pipe laws, the literal eq. 24, end stops, an empty accumulator, an open circuit, the tyre
    off the road), and every listed one must occur."""
    from rhes_gym.solvers import fast as F

    allowed_q = np.zeros((M.N_QUAD, M.N_STATE), dtype=bool)
    for r, cols in F._JQ_COLUMNS.items():
        allowed_q[r, list(cols)] = True
    seen_q = np.zeros_like(allowed_q)
    seen = {(c, r): False for c, rows in F.CORE_COUPLING.items() for r in rows}
    regimes = (("rhes", "churchill", False), ("rhes", "laminar", True), ("passive", "churchill", False))
    for damper, pipe, literal in regimes:
        params = RHESParams().replace(accumulator__p_precharge=3e5, valves__pipe_law=pipe, motor__literal_eq24=literal)
        p = M.pack(params, damper)
        for k in range(400):
            x = random_state(rng, p)
            x[M.X_S] += (0.0, 0.2, -0.2)[k % 3]  # in both end stops
            if k % 5 == 0:
                x[M.V_ACF] = -1e-6  # empty
            u = np.array([rng.normal(0, 0.01), rng.normal(0, 0.2), rng.normal(0, 5), 10 ** rng.uniform(0.3, 2.7),
                          0.5, 0.3])
            u[M.U_RL] = np.inf if k % 7 == 0 else u[M.U_RL]  # open circuit
            u[M.U_W] = 1.0 if k % 11 == 0 else u[M.U_W]  # the tyre off the road
            jac, jq = eval_all(x, u, p)[2:4]
            assert np.all(jq[~allowed_q] == 0.0), np.argwhere((jq != 0.0) & ~allowed_q)
            seen_q |= jq != 0.0
            for col in F.CORE_COUPLING:
                for row in F._CORE:
                    if row in F.CORE_COUPLING[col]:
                        seen[(col, row)] |= jac[row, col] != 0.0
                    else:
                        assert jac[row, col] == 0.0, (M.STATE_NAMES[row], M.STATE_NAMES[col])
    assert np.array_equal(seen_q, allowed_q) and all(seen.values()), seen


@pytest.mark.numba  # the numba solver's own parts (the core's twins are held to them by tests/test_native.py)
def test_the_written_out_stage_is_the_loop_over_the_structure_to_the_bit(rng):
    """``_quad_stage`` (J_q's non-zeros written out) against the loop it replaced (over ``_JQ_COLUMNS``,
    each row in column order), bitwise; ``_solve`` (the eliminated rows added where CORE_COUPLING says)
    against a dense solve."""
    from rhes_gym.solvers import fast as F

    p = M.pack(RHESParams().replace(accumulator__p_precharge=3e5))
    for _ in range(20):
        jq = rng.normal(size=(M.N_QUAD, M.N_STATE))  # dense: both read the structure's entries only
        kp, rq, hg = rng.normal(size=M.N_STATE), rng.normal(size=M.N_QUAD), rng.uniform(1e-6, 1e-3)
        loop = rq.copy()
        for q in sorted(F._JQ_COLUMNS):
            for j in sorted(F._JQ_COLUMNS[q]):
                loop[q] += jq[q, j] * kp[j]
        got = np.empty(M.N_QUAD)
        F._quad_stage(jq, kp, rq, hg, got)
        assert np.array_equal(got, hg * loop)
        x = random_state(rng, p)
        u = np.array([0.0, 0.1, 1.0, 20.0, 0.5, 0.3])
        jac = eval_all(x, u, p)[2]
        fac = 1.0 / (rng.uniform(1e-6, 2e-3) * F._GAMMA)
        r, piv, aux, w = np.empty((F.NC, F.NC)), np.empty(F.NC, dtype=np.int64), np.empty(3), np.empty(F.NC)
        assert F._factor(jac, fac, r, piv, aux)
        rhs, k = rng.normal(size=M.N_STATE), np.empty(M.N_STATE)
        F._solve(jac, fac, r, piv, aux, rhs, k, w)
        np.testing.assert_allclose(k, np.linalg.solve(fac * np.eye(M.N_STATE) - jac, rhs), rtol=1e-9, atol=1e-12)


def test_every_loss_is_non_negative(rng):
    """No dissipation term may create energy: valves, port, bypass, motor (back-driven too), shaft, copper."""
    p = M.pack(RHESParams().replace(accumulator__p_precharge=3e5))
    losses = [
        M.E_COPPER, M.E_FRICTION, M.E_MOTOR_MECH, M.E_LEAKAGE, M.E_PIPE, M.E_CHECK_VALVES, M.E_ACC_PORT,
        M.E_BYPASS, M.E_PASSIVE, M.E_BUMP, M.E_REGEN,
    ]
    backdriven = 0
    for _ in range(3000):
        x = random_state(rng, p)
        x[M.X_S] = rng.normal(0, 0.08)
        u = np.array([0.0, 0.0, 0.0, 10 ** rng.uniform(0.3, 2.7), 1.0, 0.5])
        _, pw = eval_all(x, u, p)[:2]
        assert np.all(pw[losses] >= 0.0), dict(zip(M.POWER_NAMES, pw))
        pm = M.eos_pressure(x[M.Z_M], p)[0]
        backdriven += (pm - 1e5) * x[M.OMEGA] < 0
    assert backdriven > 300  # the back-driven motor was exercised


def test_churchill_pipe_law_is_laminar_at_low_reynolds_and_steeper_above():
    """Churchill's friction factor: f = 64/Re in laminar flow (eq. 18), about Blasius' 0.316 Re^-1/4 turbulent."""
    lam = M.pack(RHESParams().replace(valves__pipe_law="laminar"))
    tur = M.pack(RHESParams())
    re_per_q = tur[M.P_RE_Q]
    for re, ratio in ((100.0, 1.0), (1000.0, 1.0), (10_000.0, 0.316 * 10_000**0.75 / 64.0)):
        q = re / re_per_q
        g, dg = M._churchill(q, tur)
        assert g / (lam[M.P_RPL] * q) == pytest.approx(ratio, rel=0.03), re
        h = 1e-6 * q
        assert dg == pytest.approx((M._churchill(q + h, tur)[0] - M._churchill(q - h, tur)[0]) / (2 * h), rel=1e-5)


def test_rhs_wrapper_and_rest_state():
    params = RHESParams()
    p = M.pack(params)
    x0 = M.rest_state(p)
    f = M.rhs(0.0, x0, [0.0, 0.0, 0.0, 20.0, 1.0, 0.0], params)
    assert f.shape == (M.N_STATE,)
    assert np.all(f == 0.0)  # exactly at rest on a flat road
    with pytest.raises(ValueError, match="damper = 'semi'"):
        M.pack(params, "semi")


def test_the_rest_start_stores_no_energy_on_a_raised_road():
    """At rest on the road whatever its height there: no tyre compression, no stored energy, no motion."""
    params = RHESParams()
    p = M.pack(params)
    for w0 in (0.0, 0.0166, -0.08, 0.3):
        x0 = M.rest_state(p, w0)
        stored = np.empty(M.N_STORED)
        M.stored_energy(x0, w0, p, stored)
        assert np.all(np.abs(stored) < 1e-12), dict(zip(M.STORED_NAMES, stored))
        f = M.rhs(0.0, x0, [w0, 0.0, 0.0, 20.0, 1.0, 0.0], params)
        assert np.all(np.abs(f) < 1e-9), f  # at rest: the tyre carries the car exactly
