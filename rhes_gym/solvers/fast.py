"""The fast solver: an adaptive, L-stable Rosenbrock method (RODAS4) compiled with numba.

Why this method: the chambers and the motor line relax in tens of microseconds and the check valves switch
inside every wheel cycle, so explicit or fixed-step schemes are either unstable or wrong. A Rosenbrock
method needs no Newton iteration: one LU of ``I/(h gamma) - J`` per step with the model's analytic Jacobian
(``model.evaluate``), six right-hand sides, and an embedded third-order error estimate. Everything runs in
compiled code; the road is a Hermite table evaluated in place, not a harmonic sum.

The energy ledger's power flows are integrated as extra (quadrature) components of the same method, with
their own analytic Jacobian rows, so they keep the method's order. Their error is controlled on each
``advance`` call's own increment (never against a running total, which would let the current transient
after a load change slip through).

Coefficients: Hairer & Wanner, Solving ODEs II, RODAS (METH = 1), in the form of their ``rodas.f``.

Why one long file: the RODAS4 step, its error and ledger control, the LU and the load-jump layer are one
compiled unit whose parts numba inlines into each other; split, they would be read apart from the step
that needs them.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .. import model as M
from .. import native
from .. import validation
from ..road import road_inputs

# RODAS4 coefficients (Hairer & Wanner, rodas.f, METH = 1)
_C2, _C3, _C4 = 0.386, 0.21, 0.63
_GAMMA = 0.25
_D1, _D2, _D3, _D4 = 0.25, -0.1043, 0.1035, -0.3620000000000023e-01
_A21 = 0.1544000000000000e01
_A31, _A32 = 0.9466785280815826e00, 0.2557011698983284e00
_A41, _A42, _A43 = 0.3314825187068521e01, 0.2896124015972201e01, 0.9986419139977817e00
_A51, _A52, _A53, _A54 = 0.1221224509226641e01, 0.6019134481288629e01, 0.1253708332932087e02, -0.6878860361058950e00
_C21 = -0.5668800000000000e01
_C31, _C32 = -0.2430093356833875e01, -0.2063599157091915e00
_C41, _C42, _C43 = -0.1073529058151375e00, -0.9594562251023355e01, -0.2047028614809616e02
_C51, _C52, _C53, _C54 = 0.7496443313967647e01, -0.1024680431464352e02, -0.3399990352819905e02, 0.1170890893206160e02
_C61, _C62, _C63, _C64, _C65 = (
    0.8083246795921522e01, -0.7981132988064893e01, -0.3152159432874371e02, 0.1631930543123136e02,
    -0.6058818238834054e01,
)

NS = M.N_STATE
NQ = M.N_QUAD
# The tableau as arrays: stage points (a), stage couplings (c), stage times (alpha), time derivatives (d).
# The sixth stage sits at the embedded (third-order) solution, Y_6 = Y_5 + k_5, and the fourth-order
# solution is Y_6 + k_6: k_6 is also the error estimate.
_TA = np.zeros((6, 6))
_TA[1, 0] = _A21
_TA[2, :2] = (_A31, _A32)
_TA[3, :3] = (_A41, _A42, _A43)
_TA[4, :4] = (_A51, _A52, _A53, _A54)
_TA[5, :5] = (_A51, _A52, _A53, _A54, 1.0)
_TC = np.zeros((6, 6))
_TC[1, 0] = _C21
_TC[2, :2] = (_C31, _C32)
_TC[3, :3] = (_C41, _C42, _C43)
_TC[4, :4] = (_C51, _C52, _C53, _C54)
_TC[5, :5] = (_C61, _C62, _C63, _C64, _C65)
_TALPHA = np.array([0.0, _C2, _C3, _C4, 1.0, 1.0])
_TD = np.array([_D1, _D2, _D3, _D4, 0.0, 0.0])
# statistics slots
ST_STEPS, ST_REJECTED, ST_FEVALS, ST_JEVALS, ST_HMIN, ST_MAXPEN = range(6)
N_STATS = 6

# Error control: absolute tolerances are rtol times the state's typical magnitudes (``model.STATE_SCALE``).
# The pressure coordinates z are controlled in absolute terms only (STATE_RELATIVE = 0): an error dz is a
# relative pressure error of about dz, whatever z is.
STATE_RELATIVE = np.array([1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0])
# Absolute tolerance of the quadratures (energies in J, the comfort integrals in m^2/s^3 and N^2 s) is rtol
# times this; the relative part is taken on the increment of the current call, not a running total.
QUAD_SCALE = 1e-2
H_JUMP_FACTOR = 1.0  # first step after a load jump, in electrical time constants
MAX_GROWTH = 10.0  # largest step-size increase per accepted step
LEDGER_STEP_TOL = 0.1  # each step's energy balance is held to this times rtol of the energy it moves
LEDGER_FLOOR = 1e-4  # [J] times rtol: the smallest energy imbalance of a step that is worth a smaller step
HMAX = 2e-3  # [s] the largest step (the env's and simulate's)
H_START = 1e-5  # [s] first step after a reset (the step control finds its own size within a few steps)


@njit(cache=True, error_model="numpy")
def _lu(a, piv):
    n = a.shape[0]
    for k in range(n):
        m = k
        big = abs(a[k, k])
        for i in range(k + 1, n):
            if abs(a[i, k]) > big:
                big = abs(a[i, k])
                m = i
        piv[k] = m
        if big == 0.0:
            return False
        if m != k:
            for j in range(n):
                tmp = a[k, j]
                a[k, j] = a[m, j]
                a[m, j] = tmp
        inv = 1.0 / a[k, k]
        for i in range(k + 1, n):
            a[i, k] *= inv
            lik = a[i, k]
            if lik != 0.0:
                for j in range(k + 1, n):
                    a[i, j] -= lik * a[k, j]
    return True


@njit(cache=True, error_model="numpy", inline="always")
def _lu_solve(a, piv, b):
    n = a.shape[0]
    for k in range(n):
        m = piv[k]
        if m != k:
            tmp = b[k]
            b[k] = b[m]
            b[m] = tmp
    for i in range(1, n):
        s = b[i]
        for j in range(i):
            s -= a[i, j] * b[j]
        b[i] = s
    for i in range(n - 1, -1, -1):
        s = b[i]
        for j in range(i + 1, n):
            s -= a[i, j] * b[j]
        b[i] = s / a[i, i]


# The stage matrix I/(h gamma) - J is solved by eliminating the rows that are trivially decoupled (the
# kinematic rows x' = v, the first-order valves, and the current, which couples to omega alone), which
# leaves a dense 7 x 7 block (v_s, v_us, z_A, z_B, z_M, V_acf, omega) factored with partial pivoting.
# Their pivots fac, fac + 1/tau and fac + (R_in + R_L)/L_in are positive for every step size.
_CORE = np.array([M.V_S, M.V_US, M.Z_A, M.Z_B, M.Z_M, M.V_ACF, M.OMEGA])
NC = 7
# Where the eliminated rows enter the core ones (eliminated column: core rows). The positions enter the
# mechanics and the chambers (through the springs, the end stops and the chamber volumes), the valve the motor
# line and the accumulator, the bypass the motor line, the current the shaft. ``_factor`` and ``_solve`` add
# these entries only: a zero entry added nothing but its cost, and the sums are the dense ones to the bit.
# tests/test_model.py holds the model's Jacobian to this pattern and ``_solve`` to a dense solve.
CORE_COUPLING = {
    M.X_S: (M.V_S, M.V_US, M.Z_A, M.Z_B), M.X_US: (M.V_S, M.V_US, M.Z_A, M.Z_B),
    M.VALVE: (M.Z_M, M.V_ACF), M.BYPASS: (M.Z_M,), M.CURRENT: (M.OMEGA,),
}


# The state columns each quadrature's row of the Jacobian can depend on (model.evaluate's partials mapped by
# model._map_row); tests/test_model.py checks that every other entry is exactly zero.
_JQ_COLUMNS = {
    M.E_ROAD: (M.X_US,), M.E_REGEN: (M.CURRENT,), M.E_COPPER: (M.CURRENT,), M.E_FRICTION: (M.OMEGA,),
    M.E_MOTOR_MECH: (M.Z_M, M.OMEGA), M.E_LEAKAGE: (M.Z_M, M.OMEGA), M.E_PIPE: (M.Z_M, M.OMEGA),
    M.E_CHECK_VALVES: (M.Z_A, M.Z_B, M.Z_M), M.E_ACC_PORT: (M.Z_M, M.V_ACF, M.VALVE), M.E_BYPASS: (M.Z_M, M.BYPASS),
    M.E_COMPRESSIBILITY: (M.V_S, M.V_US, M.Z_A, M.Z_B, M.Z_M, M.V_ACF, M.OMEGA, M.VALVE, M.BYPASS),
    M.E_PASSIVE: (M.V_S, M.V_US), M.E_BUMP: (M.X_S, M.V_S, M.X_US, M.V_US),
    M.Q_ACC2: (M.X_S, M.V_S, M.X_US, M.V_US, M.Z_A, M.Z_B), M.Q_TYRE2: (M.X_US,),
}


@njit(cache=True, error_model="numpy")
def _factor(jac, fac, r, piv, aux):
    """Reduced 7 x 7 matrix of I*fac - J, LU-factored in ``r``; ``aux`` keeps the eliminated pivots."""
    dv = fac - jac[M.VALVE, M.VALVE]
    db = fac - jac[M.BYPASS, M.BYPASS]
    di = fac - jac[M.CURRENT, M.CURRENT]
    aux[0], aux[1], aux[2] = dv, db, di
    for a in range(NC):
        ia = _CORE[a]
        for b in range(NC):
            ib = _CORE[b]
            r[a, b] = -jac[ia, ib]
        r[a, a] += fac
    # k_xs = (b_xs + k_vs) / fac, k_xus = (b_xus + k_vus) / fac, k_I = (b_I + J_Iw k_w) / di, entered where
    # the model couples them (CORE_COUPLING)
    for a in range(4):
        ia = _CORE[a]
        r[a, 0] += -jac[ia, M.X_S] / fac
        r[a, 1] += -jac[ia, M.X_US] / fac
    r[6, 6] += -jac[M.OMEGA, M.CURRENT] * jac[M.CURRENT, M.OMEGA] / di
    return _lu(r, piv)


@njit(cache=True, error_model="numpy", inline="always")
def _solve(jac, fac, r, piv, aux, rhs, k, w):
    """Solve (I*fac - J) k = rhs with the factors of ``_factor``; ``w`` is a 7-vector workspace."""
    dv, db, di = aux[0], aux[1], aux[2]
    kv = rhs[M.VALVE] / dv
    kb = rhs[M.BYPASS] / db
    bxs = rhs[M.X_S] / fac
    bxus = rhs[M.X_US] / fac
    bi = rhs[M.CURRENT] / di
    for a in range(4):  # the eliminated rows, where the model couples them (CORE_COUPLING)
        ia = _CORE[a]
        w[a] = rhs[ia] + jac[ia, M.X_S] * bxs + jac[ia, M.X_US] * bxus
    w[4] = rhs[M.Z_M] + jac[M.Z_M, M.VALVE] * kv + jac[M.Z_M, M.BYPASS] * kb
    w[5] = rhs[M.V_ACF] + jac[M.V_ACF, M.VALVE] * kv
    w[6] = rhs[M.OMEGA] + jac[M.OMEGA, M.CURRENT] * bi
    _lu_solve(r, piv, w)
    for a in range(NC):
        k[_CORE[a]] = w[a]
    k[M.VALVE] = kv
    k[M.BYPASS] = kb
    k[M.X_S] = bxs + w[0] / fac
    k[M.X_US] = bxus + w[1] / fac
    k[M.CURRENT] = bi + jac[M.CURRENT, M.OMEGA] * w[6] / di


@njit(cache=True, error_model="numpy", inline="always")
def _quad_stage(jq, kp, rq, hg, kq):
    """The quadrature part of a stage, k_q = h g (rhs_q + J_q k_p), over J_q's structural non-zeros
    (``_JQ_COLUMNS``: 40 of its 180 entries) written out, each row summed in column order; tests/test_model.py
    holds it to a loop over ``_JQ_COLUMNS`` in that order to the bit, and the model to that structure. Written
    out, it takes less than half the loop's time (39 against 87 ns a stage)."""
    kq[M.E_ROAD] = hg * (rq[M.E_ROAD] + jq[M.E_ROAD, M.X_US] * kp[M.X_US])
    kq[M.E_REGEN] = hg * (rq[M.E_REGEN] + jq[M.E_REGEN, M.CURRENT] * kp[M.CURRENT])
    kq[M.E_COPPER] = hg * (rq[M.E_COPPER] + jq[M.E_COPPER, M.CURRENT] * kp[M.CURRENT])
    kq[M.E_FRICTION] = hg * (rq[M.E_FRICTION] + jq[M.E_FRICTION, M.OMEGA] * kp[M.OMEGA])
    kq[M.E_MOTOR_MECH] = hg * (rq[M.E_MOTOR_MECH] + jq[M.E_MOTOR_MECH, M.Z_M] * kp[M.Z_M]
                        + jq[M.E_MOTOR_MECH, M.OMEGA] * kp[M.OMEGA])
    kq[M.E_LEAKAGE] = hg * (rq[M.E_LEAKAGE] + jq[M.E_LEAKAGE, M.Z_M] * kp[M.Z_M]
                        + jq[M.E_LEAKAGE, M.OMEGA] * kp[M.OMEGA])
    kq[M.E_PIPE] = hg * (rq[M.E_PIPE] + jq[M.E_PIPE, M.Z_M] * kp[M.Z_M] + jq[M.E_PIPE, M.OMEGA] * kp[M.OMEGA])
    kq[M.E_CHECK_VALVES] = hg * (rq[M.E_CHECK_VALVES] + jq[M.E_CHECK_VALVES, M.Z_A] * kp[M.Z_A]
                        + jq[M.E_CHECK_VALVES, M.Z_B] * kp[M.Z_B] + jq[M.E_CHECK_VALVES, M.Z_M] * kp[M.Z_M])
    kq[M.E_ACC_PORT] = hg * (rq[M.E_ACC_PORT] + jq[M.E_ACC_PORT, M.Z_M] * kp[M.Z_M]
                        + jq[M.E_ACC_PORT, M.V_ACF] * kp[M.V_ACF] + jq[M.E_ACC_PORT, M.VALVE] * kp[M.VALVE])
    kq[M.E_BYPASS] = hg * (rq[M.E_BYPASS] + jq[M.E_BYPASS, M.Z_M] * kp[M.Z_M]
                        + jq[M.E_BYPASS, M.BYPASS] * kp[M.BYPASS])
    kq[M.E_COMPRESSIBILITY] = hg * (rq[M.E_COMPRESSIBILITY] + jq[M.E_COMPRESSIBILITY, M.V_S] * kp[M.V_S]
                        + jq[M.E_COMPRESSIBILITY, M.V_US] * kp[M.V_US] + jq[M.E_COMPRESSIBILITY, M.Z_A] * kp[M.Z_A]
                        + jq[M.E_COMPRESSIBILITY, M.Z_B] * kp[M.Z_B] + jq[M.E_COMPRESSIBILITY, M.Z_M] * kp[M.Z_M]
                        + jq[M.E_COMPRESSIBILITY, M.V_ACF] * kp[M.V_ACF]
                        + jq[M.E_COMPRESSIBILITY, M.OMEGA] * kp[M.OMEGA]
                        + jq[M.E_COMPRESSIBILITY, M.VALVE] * kp[M.VALVE]
                        + jq[M.E_COMPRESSIBILITY, M.BYPASS] * kp[M.BYPASS])
    kq[M.E_PASSIVE] = hg * (rq[M.E_PASSIVE] + jq[M.E_PASSIVE, M.V_S] * kp[M.V_S]
                        + jq[M.E_PASSIVE, M.V_US] * kp[M.V_US])
    kq[M.E_BUMP] = hg * (rq[M.E_BUMP] + jq[M.E_BUMP, M.X_S] * kp[M.X_S] + jq[M.E_BUMP, M.V_S] * kp[M.V_S]
                        + jq[M.E_BUMP, M.X_US] * kp[M.X_US] + jq[M.E_BUMP, M.V_US] * kp[M.V_US])
    kq[M.Q_ACC2] = hg * (rq[M.Q_ACC2] + jq[M.Q_ACC2, M.X_S] * kp[M.X_S] + jq[M.Q_ACC2, M.V_S] * kp[M.V_S]
                        + jq[M.Q_ACC2, M.X_US] * kp[M.X_US] + jq[M.Q_ACC2, M.V_US] * kp[M.V_US]
                        + jq[M.Q_ACC2, M.Z_A] * kp[M.Z_A] + jq[M.Q_ACC2, M.Z_B] * kp[M.Z_B])
    kq[M.Q_TYRE2] = hg * (rq[M.Q_TYRE2] + jq[M.Q_TYRE2, M.X_US] * kp[M.X_US])


@njit(cache=True, error_model="numpy", inline="always")
def _stage(jac, fac, r, piv, aux, w, jq, hg, rhs_p, rhs_q, kp, kq):
    """One Rosenbrock stage: solve for the state part, then the quadrature part (``_quad_stage``)."""
    _solve(jac, fac, r, piv, aux, rhs_p, kp, w)
    _quad_stage(jq, kp, rhs_q, hg, kq)


@njit(cache=True, error_model="numpy", inline="always")
def _quad_increment(qk, r):
    """Increment of quadrature ``r`` over the step: the sixth stage point plus its increment."""
    acc = qk[5, r]
    for j in range(5):
        acc += _TA[5, j] * qk[j, r]
    return acc


@njit(cache=True, error_model="numpy", inline="always")
def _penetration_seen(x, p, stats):
    """Keep the deepest end-stop penetration at an accepted step (the env's hard-impact check)."""
    pen = M.end_stop_penetration(x[M.X_S] - x[M.X_US], p)
    if pen > stats[ST_MAXPEN]:
        stats[ST_MAXPEN] = pen


@njit(cache=True, error_model="numpy", inline="always")
def _set_road(u, t, knots, z, dz, x_start, speed):
    u[M.U_W], u[M.U_WD], u[M.U_WDD] = road_inputs(t, knots, z, dz, x_start, speed)


@njit(cache=True, error_model="numpy", inline="always")
def _stages(x, t, h, f, pw, ft, qt, jac, jq, fac, lu, kk, qk, tmp, dummy, ch, p, u, road, stats):
    """The six stages of one step: Y_i = x + sum_j a_ij k_j; (I/(h gamma) - J) k_i = f(t + alpha_i h, Y_i)
    + sum_j (c_ij / h) k_j + h d_i f_t (rodas.f's transformed form), for the state and the quadratures."""
    e, piv, aux, wv = lu
    y, dy, dq, rp, rq, kp, kq = tmp
    knots, z, dz, x_start, speed = road
    hg = h * _GAMMA
    # A loop: unrolled over the tableau's rows (numba's literal_unroll) a step took 5-10 % less time, but a
    # fresh process took 110-168 s instead of 64-84 s to compile the envs' kernels
    for i in range(6):
        if i == 0:
            for n in range(NS):
                dy[n] = f[n]
            for r in range(NQ):
                dq[r] = pw[r]
        else:
            for n in range(NS):
                acc = x[n]
                for j in range(i):
                    acc += _TA[i, j] * kk[j, n]
                y[n] = acc
            if _TALPHA[i] != _TALPHA[i - 1]:
                _set_road(u, t + _TALPHA[i] * h, knots, z, dz, x_start, speed)
            M.evaluate(y, u, p, dy, dq, False, dummy, dummy, ft, qt, dummy)
        hd = h * _TD[i]
        for j in range(i):  # the couplings c_ij / h, once per stage (not once per component)
            ch[j] = _TC[i, j] / h
        for n in range(NS):
            acc = dy[n] + hd * ft[n]
            for j in range(i):
                acc += ch[j] * kk[j, n]
            rp[n] = acc
        for r in range(NQ):
            acc = dq[r] + hd * qt[r]
            for j in range(i):
                acc += ch[j] * qk[j, r]
            rq[r] = acc
        _stage(jac, fac, e, piv, aux, wv, jq, hg, rp, rq, kp, kq)
        for n in range(NS):
            kk[i, n] = kp[n]
        for r in range(NQ):
            qk[i, r] = kq[r]
    stats[ST_FEVALS] += 5.0


@njit(cache=True, error_model="numpy", inline="always")
def _error_norm(x, y, k6, qk, qacc, rtol):
    """RMS of the embedded error estimate (the last stage, the difference of the two solutions) over the
    state's and the quadratures' tolerances; 1e10 where the step produced a non-finite value."""
    err = 0.0
    finite = True
    for i in range(NS):
        ynew = y[i] + k6[i]
        if not math.isfinite(ynew):
            finite = False
        a = abs(x[i])
        b = abs(ynew)
        sk = rtol * (M.STATE_SCALE[i] + STATE_RELATIVE[i] * (a if a > b else b))
        err += (k6[i] / sk) ** 2
    for r in range(NQ):
        inc = _quad_increment(qk, r)
        if not math.isfinite(inc):
            finite = False
        a = abs(qacc[r])
        b = abs(qacc[r] + inc)
        skq = rtol * (QUAD_SCALE + (a if a > b else b))
        err += (qk[5, r] / skq) ** 2
    err = math.sqrt(err / (NS + NQ))
    return err if finite else 1e10


@njit(cache=True, error_model="numpy", inline="always")
def _ledger_error(x, y, k6, qk, w0, w1, p, s0, s1, xn, rtol):
    """Through the model's non-smooth events (an end stop engaged, the tyre off the road, at either end of the
    step), the step's energy imbalance over its tolerance: road work - regenerated - losses - change of
    stored energy, against LEDGER_STEP_TOL * rtol of the energy the step moves (0 elsewhere). The exact
    solution balances to zero; there the state's own error estimate can miss what the ledger sees (a short
    episode that ends in an impact closed its ledger only to 2.5e-2 without this), and controlling the
    imbalance holds every episode's ledger to the documented bound. ``w0``, ``w1``: the road height [m] at
    either end of the step (the step's own evaluations of the road)."""
    for i in range(NS):
        xn[i] = y[i] + k6[i]
    pen = M.end_stop_penetration(x[M.X_S] - x[M.X_US], p) + M.end_stop_penetration(xn[M.X_S] - xn[M.X_US], p)
    off = p[M.P_DT0] + w0 - x[M.X_US] <= 0.0 or p[M.P_DT0] + w1 - xn[M.X_US] <= 0.0
    if pen <= 0.0 and not off:
        return 0.0
    M.stored_energy(x, w0, p, s0)
    M.stored_energy(xn, w1, p, s1)
    road_work = _quad_increment(qk, M.E_ROAD)
    imbalance = road_work
    moved = abs(road_work)
    for r in range(1, M.N_POWER):
        inc = _quad_increment(qk, r)
        imbalance -= inc
        moved += abs(inc)
    for j in range(M.N_STORED):
        imbalance -= s1[j] - s0[j]
        moved += abs(s1[j] - s0[j])
    e = abs(imbalance) / (rtol * (LEDGER_STEP_TOL * moved + LEDGER_FLOOR))
    return e if math.isfinite(e) else 1e10


@njit(cache=True, error_model="numpy", inline="always")
def _next_step(h, err, hmax):
    """The step size the error asks for: h (0.9 / err)^(1/4), between h / 5 and MAX_GROWTH h, at most hmax."""
    fac_h = (err**0.25) / 0.9
    if fac_h > 5.0:
        fac_h = 5.0
    if fac_h < 1.0 / MAX_GROWTH:
        fac_h = 1.0 / MAX_GROWTH
    hnew = h / fac_h
    return hmax if hnew > hmax else hnew


# The workspace of ``advance``: one float array carved into its vectors and matrices (``_carve``), so that an
# interval allocates nothing (allocation in a loop over cars on several threads costs more than the work).
_WS_SIZES = (NS, NQ, NS, NQ, NS * NS, NQ * NS, NC * NC, 3, NC, 6 * NS, 6 * NQ, NS, NS, NQ, NS, NQ, NS, NQ,
             (NS + M.N_POWER) * 11, 1, M.N_STORED, M.N_STORED, NS, NQ, 6)
WORKSPACE = int(sum(_WS_SIZES))
_O = tuple(int(v) for v in np.cumsum((0,) + _WS_SIZES))  # offsets: compile-time constants


def workspace(n: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """A workspace for ``advance`` (floats and pivots); ``n`` > 0: one row for each of n cars."""
    shape = (n, WORKSPACE) if n else (WORKSPACE,)
    return np.zeros(shape), np.zeros((n, NC) if n else (NC,), dtype=np.int64)


@njit(cache=True, error_model="numpy", inline="always")
def _carve(ws):
    o = _O
    f, pw, ft, qt = ws[o[0] : o[1]], ws[o[1] : o[2]], ws[o[2] : o[3]], ws[o[3] : o[4]]
    jac, jq = ws[o[4] : o[5]].reshape((NS, NS)), ws[o[5] : o[6]].reshape((NQ, NS))
    e, aux, wv = ws[o[6] : o[7]].reshape((NC, NC)), ws[o[7] : o[8]], ws[o[8] : o[9]]
    kk, qk = ws[o[9] : o[10]].reshape((6, NS)), ws[o[10] : o[11]].reshape((6, NQ))
    tmp = (ws[o[11] : o[12]], ws[o[12] : o[13]], ws[o[13] : o[14]], ws[o[14] : o[15]], ws[o[15] : o[16]],
           ws[o[16] : o[17]], ws[o[17] : o[18]])
    wk, dummy = ws[o[18] : o[19]].reshape((NS + M.N_POWER, 11)), ws[o[19] : o[20]].reshape((1, 1))
    led = (ws[o[20] : o[21]], ws[o[21] : o[22]], ws[o[22] : o[23]])
    return f, pw, ft, qt, jac, jq, e, aux, wv, kk, qk, tmp, wk, dummy, led, ws[o[23] : o[24]], ws[o[24] : o[25]]


@njit(cache=True, error_model="numpy")
def advance(x, q, t0, t1, h, p, u, knots, z, dz, x_start, speed, rtol, stats, hmax, ws, piv):
    """Integrate the model from t0 to t1 in place: ``x`` (state) and ``q`` (energy integrals, added to).

    ``u`` holds the held inputs (load, valve and bypass commands); its road entries are overwritten.
    ``ws``, ``piv``: a ``workspace()``. Returns the step size to try next, or a negative number if the step
    size collapsed (failure).
    """
    f, pw, ft, qt, jac, jq, e, aux, wv, kk, qk, tmp, wk, dummy, led, qacc, ch = _carve(ws)
    s0, s1, xn = led
    lu = (e, piv, aux, wv)
    for r in range(NQ):
        qacc[r] = 0.0  # this call's increments, for error control
    road = (knots, z, dz, x_start, speed)
    t = t0
    if h <= 0.0:
        h = H_START
    last = False
    need_jac = True
    w_t = 0.0  # [m] the road height at t (set with the Jacobian)
    hmin = 1e-14 * max(1.0, abs(t1))
    while True:
        if t + h * 1.0001 >= t1:
            h = t1 - t
            last = True
        if h < hmin:
            return -1.0
        if need_jac:
            _set_road(u, t, knots, z, dz, x_start, speed)
            w_t = u[M.U_W]
            M.evaluate(x, u, p, f, pw, True, jac, jq, ft, qt, wk)
            stats[ST_JEVALS] += 1.0
            stats[ST_FEVALS] += 1.0
            need_jac = False
        fac = 1.0 / (h * _GAMMA)
        if not _factor(jac, fac, lu[0], lu[1], lu[2]):
            h *= 0.25
            last = False
            stats[ST_REJECTED] += 1.0
            continue
        _stages(x, t, h, f, pw, ft, qt, jac, jq, fac, lu, kk, qk, tmp, dummy, ch, p, u, road, stats)
        y = tmp[0]
        err = _error_norm(x, y, kk[5], qk, qacc, rtol)
        # the last stages ran at t + h: u holds the road there
        e_led = _ledger_error(x, y, kk[5], qk, w_t, u[M.U_W], p, s0, s1, xn, rtol)
        if e_led > err:
            err = e_led
        hnew = _next_step(h, err, hmax)
        if err <= 1.0:
            for i in range(NS):
                x[i] = y[i] + kk[5, i]
            for r in range(NQ):
                qacc[r] += _quad_increment(qk, r)
            t += h
            stats[ST_STEPS] += 1.0
            _penetration_seen(x, p, stats)
            if h < stats[ST_HMIN]:
                stats[ST_HMIN] = h
            need_jac = True
            if last:
                for r in range(NQ):
                    q[r] += qacc[r]
                return hnew
            h = hnew
        else:
            stats[ST_REJECTED] += 1.0
            last = False
            h = hnew if hnew < h else 0.5 * h


# How an interval treats a change of the load: "resolve" integrates the armature current's transient, "settle"
# takes it as an initial layer solved in closed form (``settle_current``)
LOAD_JUMPS = ("resolve", "settle")


@njit(cache=True, error_model="numpy", inline="always")
def settle_current(x, q, p, load):
    """A load jump's electrical transient as an initial layer, in closed form (``load_jump="settle"``).

    After the load steps to R_L, the armature current of eqs. (30)-(31), L di/dt = K_g omega - (R_in + R_L) i,
    relaxes to its quasi-static value i_s = K_g omega / (R_in + R_L) with the time constant
    tau = L / (R_in + R_L) (2-300 us over the envs' load range), hundreds of times faster than the shaft and
    the suspension move. Over the layer i = i_s + d exp(-t / tau) with d = i - i_s, so the shaft of eq. (29)
    takes the extra torque impulse -K_g d tau, and the loop (R_in + R_L in series) dissipates, beyond what the
    quasi-static current does, L (2 i_s d + d^2 / 2): exactly the drop of the inductor's and the shaft's
    stored energy across the jump. So: the current jumps to i_s (of the shaft speed after the impulse), the
    shaft speed drops by K_g d tau / J, and that energy drop is booked to the regenerated energy (R_L's part)
    and the copper loss (R_in's part); the ledger closes across the jump to rounding. What is left out is of
    order tau^2: the other torques on the shaft during the layer, and its speed's own drift."""
    r = p[M.P_RIN] + load
    tau = p[M.P_LIN] / r
    i0, om0 = x[M.CURRENT], x[M.OMEGA]
    d = i0 - p[M.P_KG] * om0 / r
    om1 = om0 - p[M.P_KG] * d * tau / p[M.P_J]
    i1 = p[M.P_KG] * om1 / r
    released = 0.5 * p[M.P_LIN] * (i0 * i0 - i1 * i1) + 0.5 * p[M.P_J] * (om0 * om0 - om1 * om1)  # [J]
    x[M.CURRENT] = i1
    x[M.OMEGA] = om1
    q[M.E_REGEN] += released * load / r
    q[M.E_COPPER] += released * p[M.P_RIN] / r


@njit(cache=True, error_model="numpy")
def interval(x, q, u, p, knots, z, dz, x_start, speed, t0, t1, h, load, valve, bypass, rtol, stats, hmax, ws, piv,
             settle):
    """One control interval: hold the load [ohm] and the valve and bypass openings from t0 to t1 [s] and
    integrate (``advance``); ``u`` keeps the inputs between calls. The one place the fast solver's interval
    logic lives, for ``FastSolver`` and the env kernels alike. ``settle``: a load jump's electrical transient
    is taken as a closed-form layer (``settle_current``) between two finite loads of the RHES. Returns the
    next step size, negative if the step size collapsed."""
    if load != u[M.U_RL]:
        if settle and load < 1e300 and u[M.U_RL] < 1e300 and p[M.P_PASSIVE] < 0.5:
            settle_current(x, q, p, load)
        else:
            # A load jump starts an electrical transient of time constant L / (R_in + R_L) (microseconds at
            # high loads): start on its scale instead of being rejected down to it from the last step size.
            tau_e = p[M.P_LIN] / (p[M.P_RIN] + load)
            h = min(h, H_JUMP_FACTOR * tau_e)
    u[M.U_RL] = load
    u[M.U_VALVE] = valve
    u[M.U_BYPASS] = bypass
    return advance(x, q, t0, t1, h, p, u, knots, z, dz, x_start, speed, rtol, stats, hmax, ws, piv)


class FastSolver:
    """Compiled RODAS4 behind the solver interface (``solvers.base.Solver``).

    Args:
        params_vec: packed parameters (``model.pack``).
        road: the ``Road`` to drive; ``speed`` in m/s.
        rtol: relative tolerance; absolute tolerances are ``rtol * model.STATE_SCALE``.
        hmax: largest step [s].
        load_jump: ``"settle"`` (take a load change's electrical transient as a closed-form layer,
            ``settle_current``; the default) or ``"resolve"`` (integrate it).

    Each interval runs on the compiled core (``native.interval``, the same numbers to the bit) where it is built,
    else on ``interval`` here.
    """

    name = "fast"

    def __init__(self, params_vec, road, speed, rtol: float = 1e-3, hmax: float = HMAX, load_jump: str = "settle"):
        self.p = np.ascontiguousarray(params_vec, dtype=float)
        self.knots, self.z, self.dz = road.knots, road.z, road.dz
        self.x_start = road.x_start
        self.speed = float(speed)
        self.rtol = float(rtol)
        self.hmax = float(hmax)
        self.settle = validation.choice("load_jump", load_jump, LOAD_JUMPS) == "settle"
        self._stats = np.zeros(N_STATS)
        self._stats[ST_HMIN] = np.inf
        self._stats[ST_MAXPEN] = 0.0
        self.u = np.zeros(M.N_INPUT)
        self.x = None
        self.q = np.zeros(NQ)
        self.t = 0.0
        self.h = H_START
        self._ws, self._piv = workspace()

    def reset(self, x0, t0: float = 0.0) -> None:
        """Start from state ``x0`` at time ``t0`` [s], with the energy integrals at zero."""
        self.x = np.array(x0, dtype=float)
        self.t = float(t0)
        self.q[:] = 0.0
        self.h = H_START

    def advance_many(self, times, load: float, valve: float, bypass: float) -> np.ndarray:
        """Integrate through increasing ``times`` [s] with the inputs held; the states there, one row each."""
        out = np.empty((len(times), NS))
        for k, t in enumerate(times):
            out[k] = self.advance(t, load, valve, bypass)
        return out

    def stats(self) -> dict:
        """Accepted and rejected steps, right-hand sides, Jacobians, LU factorisations, smallest step [s]."""
        s = self._stats
        steps, rejected = int(s[ST_STEPS]), int(s[ST_REJECTED])
        return {"steps": steps, "rejected": rejected, "nfev": int(s[ST_FEVALS]), "njev": int(s[ST_JEVALS]),
                "nlu": steps + rejected, "hmin": float(s[ST_HMIN])}

    def max_penetration(self) -> float:
        """Deepest end-stop penetration [m] at an accepted step since the last call (0 if none), then reset."""
        pen = float(self._stats[ST_MAXPEN])
        self._stats[ST_MAXPEN] = 0.0
        return pen

    def advance(self, t1: float, load: float, valve: float, bypass: float) -> np.ndarray:
        """Integrate to ``t1`` [s] with the load [ohm] and the valve and bypass openings held."""
        args = (self.x, self.q, self.u, self.p, self.knots, self.z, self.dz, self.x_start, self.speed, self.t,
                float(t1), self.h, float(load), float(valve), float(bypass), self.rtol, self._stats, self.hmax)
        if native.ENGINE == "c":  # the core has its own workspace
            h = native.interval(*args, self.settle)
        else:
            h = interval(*args, self._ws, self._piv, self.settle)
        if h < 0.0:
            raise FloatingPointError(f"fast solver: step size collapsed at t = {self.t:.6f} s")
        self.h = h
        self.t = float(t1)
        return self.x
