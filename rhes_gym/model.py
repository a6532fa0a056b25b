"""The RHES model: state layout, the right-hand side ``rhs(t, x, u, params)``, power flows and stored energy.

Pure physics, no Gymnasium and no road: the road enters as the input vector ``u`` (height, its rate and its
second rate), with the electrical load and the valve commands. Every line that implements an equation of
Zheng & Gao 2019 carries its number; readings and corrections follow ``docs/MODEL.md``.

Fluid nodes are integrated in a log-pressure coordinate ``z = ln y``, ``y = ln(1 + 99 P / P_ref)``, in which
Boes' modulus (eq. 11) is explicit: ``P = P_ref/99 (e^y - 1)``, ``beta = beta_ref y / (2 ln 10)``. The fluid
content ``g = ln(rho / rho_r)`` (density relative to that at the return pressure) is an explicit function of
``z`` too, ``g = K [z + S(e^z)] - g_0`` (the exponential integral of the Boes law), and the node equation
``dz/dt = (net inflow - dV/dt) / (V K e^y)`` is eq. (10)/(26) exactly (``dP/dt = beta dg/dt``). Why: with
Boes' law a cavitating chamber's pressure sinks like P ~ rho^272 towards zero; as a state, P underflows and
the solver loses the fluid's mass, while ``z`` stays of order ln P and keeps counting the void, so the fluid
mass is conserved (docs/MODEL.md, "Cavitation").

The compiled kernel ``evaluate`` returns the derivatives, the power flows of the energy ledger and, on
request, their analytic Jacobians, which both solvers use.

Why one long file: the whole of Section 3's model (state, right-hand side, analytic Jacobian, outputs, energy
terms) is read against the paper line by line, and the Jacobian must change with the equation beside it.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from . import native, validation
from .params import RHESParams

# ---------------------------------------------------------------------------------------------------------
# State layout
X_S, V_S, X_US, V_US, Z_A, Z_B, Z_M, V_ACF, OMEGA, CURRENT, VALVE, BYPASS = range(12)
N_STATE = 12
# Typical magnitudes of the state (x in m, v in m/s, z in -, V_acf in m^3, omega in rad/s, I in A, valves in
# -): the solvers' absolute tolerances are their rtol times these.
STATE_SCALE = np.array([1e-2, 1e-1, 1e-2, 1e-1, 1.0, 1.0, 1.0, 1e-5, 1e2, 1.0, 1.0, 1.0])
STATE_NAMES = (
    "x_s [m]", "v_s [m/s]", "x_us [m]", "v_us [m/s]", "z_A [-]", "z_B [-]", "z_m [-]",
    "V_acf [m^3]", "omega [rad/s]", "I [A]", "valve [-]", "bypass [-]",
)

# The suspension between body and wheel: the RHES, or the passive damper of Table 2 on the same car
DAMPERS = ("rhes", "passive")

# Inputs u
U_W, U_WD, U_WDD, U_RL, U_VALVE, U_BYPASS = range(6)
N_INPUT = 6

# Power flows of the ledger [W]: road input, regenerated, and every loss
(E_ROAD, E_REGEN, E_COPPER, E_FRICTION, E_MOTOR_MECH, E_LEAKAGE, E_PIPE, E_CHECK_VALVES, E_ACC_PORT,
 E_BYPASS, E_COMPRESSIBILITY, E_PASSIVE, E_BUMP) = range(13)
N_POWER = 13
# Two more quadratures the solvers integrate beside the ledger: ride comfort and road holding
Q_ACC2, Q_TYRE2 = 13, 14  # integrands a_s^2 [m^2/s^4] and (F_t - (m_s + m_us) g)^2 [N^2]
N_QUAD = 15
POWER_NAMES = (
    "road_work", "regenerated", "copper", "shaft_friction", "motor_mechanical", "motor_leakage", "pipe",
    "check_valves", "accumulator_port", "bypass", "compressibility", "passive_damper", "bump_stop_damping",
)

# Stored energies [J]
(S_KE_BODY, S_KE_WHEEL, S_SPRING, S_TYRE, S_BUMP, S_GAS, S_SHAFT, S_INDUCTOR) = range(8)
N_STORED = 8
STORED_NAMES = ("body_kinetic", "wheel_kinetic", "spring", "tyre", "bump_stop", "gas", "shaft", "inductor")

RE_LAMINAR = 1500.0  # below this Reynolds number Churchill's law is eq. (18)'s to 1e-8: the closed form is used

# Packed parameter vector (compiled code takes one float array); ``pack`` fills it
(P_MS, P_MUS, P_KS, P_KT, P_C, P_KBUMP, P_KEND, P_CBUMP, P_LBUMP, P_XEXT, P_XCOMP, P_DT0, P_MG, P_AA, P_AB,
 P_X0, P_XB0, P_VDEAD, P_BREF, P_PREF, P_EOSK, P_EOSC0, P_KCV, P_PLAM, P_PSW, P_PR, P_RPL, P_VPL, P_KBP,
 P_TAUV, P_V0, P_PPC, P_KAPPA, P_KAC, P_VEMPTY, P_DR, P_ETAM, P_KLK, P_J, P_CVISC, P_PMB, P_KVOL, P_KG, P_RIN,
 P_LIN, P_PASSIVE, P_FH0, P_PIPELAW, P_RE_Q, P_HARD) = range(50)
N_PARAM = 50

_EULER_GAMMA = 0.5772156649015329
_LN10 = math.log(10.0)


def _series_s(y: float) -> float:
    """S(y) = sum_k y^k / (k k!), so that Ei(y) = gamma + ln y + S(y) (pure Python twin of ``_eos_s``)."""
    term, total, k = y, y, 1
    while abs(term) > 1e-18 * max(abs(total), 1e-300):
        k += 1
        term *= y / k
        total += term / k
    return total


def pack(params: RHESParams, damper: str = "rhes") -> np.ndarray:
    """Flatten a parameter set into the float vector the compiled kernel reads (SI units throughout)."""
    validation.choice("damper", damper, DAMPERS)
    car, cyl, val, acc, mot, gen = (
        params.car, params.cylinder, params.valves, params.accumulator, params.motor, params.generator,
    )
    p = np.zeros(N_PARAM)
    sqrt_2_rho = math.sqrt(2.0 / cyl.rho)
    p[P_MS], p[P_MUS], p[P_KS], p[P_KT], p[P_C] = car.m_s, car.m_us, car.k_s, car.k_t, car.c
    p[P_KBUMP], p[P_KEND], p[P_CBUMP], p[P_LBUMP] = car.k_bump, car.k_end, car.c_bump, car.bump_length
    p[P_XEXT] = cyl.x0 - car.bump_length  # bump stop engages in extension beyond this deflection [m]
    p[P_XCOMP] = -(cyl.stroke - cyl.x0) + car.bump_length  # ... and in compression below this one [m]
    p[P_DT0] = params.static_tyre_deflection
    p[P_HARD] = car.hard_penetration  # a penetration beyond this is a hard impact (the env terminates)
    p[P_MG] = p[P_KT] * p[P_DT0]  # = (m_s + m_us) g, written so that the rest state balances exactly
    p[P_AA], p[P_AB] = cyl.area_a, cyl.area_b
    p[P_X0], p[P_XB0], p[P_VDEAD] = cyl.x0, cyl.stroke - cyl.x0, cyl.dead_volume
    p[P_BREF], p[P_PREF] = cyl.beta_ref, cyl.p_ref
    # Boes EOS: ln(rho/rho_r) = K [Ei(y) - Ei(y_r)], y = ln(1 + 99 P / P_ref), K = 2 ln10 P_ref / (99 beta_ref)
    p[P_EOSK] = 2.0 * _LN10 * cyl.p_ref / (99.0 * cyl.beta_ref)
    y_r = math.log1p(99.0 * val.p_return / cyl.p_ref)
    p[P_EOSC0] = p[P_EOSK] * (math.log(y_r) + _series_s(y_r))  # g_0: g = 0 at the return pressure
    p[P_KCV] = val.c_cv * val.area_cv * sqrt_2_rho
    p[P_PLAM], p[P_PSW], p[P_PR] = val.p_lam, val.p_sw, val.p_return
    p[P_RPL] = val.pipe_resistance(cyl.rho, cyl.nu)
    p[P_PIPELAW] = 1.0 if val.pipe_law == "churchill" else 0.0
    p[P_RE_Q] = val.reynolds_per_flow(cyl.nu)
    p[P_VPL] = val.pipe_volume
    p[P_KBP] = val.c_cv * val.area_bypass * sqrt_2_rho
    p[P_TAUV] = val.tau_valve
    p[P_V0], p[P_PPC], p[P_KAPPA] = acc.v0, acc.p_precharge, acc.kappa
    p[P_KAC] = acc.c_ac * acc.area_port * sqrt_2_rho
    p[P_VEMPTY] = acc.v_empty
    p[P_DR], p[P_ETAM] = mot.d_rad, mot.eta_m
    p[P_KLK] = mot.leakage_coefficient(cyl.nu)
    p[P_J], p[P_CVISC], p[P_PMB] = mot.inertia, mot.c_visc, mot.p_mech_blend
    p[P_KVOL] = 1.0 / mot.eta_v if mot.literal_eq24 else 1.0  # displacement flow factor of eq. (24)
    p[P_KG], p[P_RIN], p[P_LIN] = gen.k_g, gen.r_in, gen.l_in
    p[P_PASSIVE] = 1.0 if damper == "passive" else 0.0
    # The return pressure as the EOS returns it from its own coordinate (equal to 1 bar within 1e-15), and
    # F_h at the initial pressures (carried by the spring preload), so that the rest state is exactly at rest.
    p[P_PR] = eos_pressure.py_func(z_of_pressure(val.p_return, p), p)[0]  # the kernel's own code, uncompiled
    p[P_FH0] = p[P_PR] * cyl.area_a - p[P_PR] * cyl.area_b
    return p


# ---------------------------------------------------------------------------------------------------------
# Fluid equation of state (eq. 11, log10 reading)


@njit(cache=True, error_model="numpy")
def _eos_s(y):
    term = y
    total = y
    k = 1.0
    while abs(term) > 1e-17 * abs(total):
        k += 1.0
        term *= y / k
        total += term / k
        if k > 200.0:
            break
    return total


@njit(cache=True, error_model="numpy", inline="always")
def eos_pressure(z, p):
    """Pressure [Pa], Boes bulk modulus [Pa] (eq. 11) and y = e^z at the log-pressure coordinate ``z``.

    eq. (11) with log10: beta = beta_ref/2 log10(99 P / P_ref + 1) = beta_ref y / (2 ln 10).
    """
    y = math.exp(z)
    return p[P_PREF] / 99.0 * math.expm1(y), p[P_BREF] * y / (2.0 * _LN10), y


@njit(cache=True, error_model="numpy", inline="always")
def _node_pressure(z, p):
    """``eos_pressure`` and 1 / (dg/dz) = 1 / (K e^y) of a node (the factor of its equation), with e^y taken
    from the expm1 the pressure needs: one exponential less per node."""
    y = math.exp(z)
    em1 = math.expm1(y)
    return p[P_PREF] / 99.0 * em1, p[P_BREF] * y / (2.0 * _LN10), y, 1.0 / (p[P_EOSK] * (em1 + 1.0))


@njit(cache=True, error_model="numpy")
def fluid_content(z, p):
    """g = ln(rho / rho_r) [-] of fluid at coordinate ``z``: integral of dP / beta from P_r (eq. 11)."""
    return p[P_EOSK] * (z + _eos_s(math.exp(z))) - p[P_EOSC0]


def z_of_pressure(pressure: float, params_vec: np.ndarray) -> float:
    """Coordinate z of fluid at an absolute pressure [Pa] > 0."""
    if not pressure > 0.0:
        raise ValueError(f"pressure = {pressure!r} Pa is outside its valid range (0, inf)")
    return math.log(math.log1p(99.0 * pressure / params_vec[P_PREF]))


# ---------------------------------------------------------------------------------------------------------
# Component laws: orifices and check valves (eqs. 8, 9, 15, regularised near zero pressure drop as in
# docs/MODEL.md), end stops, the accumulator's gas (eqs. 12-14)


@njit(cache=True, error_model="numpy", inline="always")
def _orifice(dp, k, plam):
    """Two-way orifice Q = k dp / (dp^2 + plam^2)^(1/4) [m^3/s] and dQ/d(dp)."""
    r = dp * dp + plam * plam
    r14 = 1.0 / math.sqrt(math.sqrt(r))
    return k * dp * r14, k * r14 * (1.0 - dp * dp / (2.0 * r))


@njit(cache=True, error_model="numpy", inline="always")
def _stop_spring(pen, k_bump, k_end, length):
    """End-stop force [N] and stiffness [N/m] at penetration ``pen``: bump stop, then the metal end."""
    if pen <= 0.0:
        return 0.0, 0.0
    if pen <= length:
        return k_bump * pen, k_bump
    return k_bump * pen + k_end * (pen - length), k_bump + k_end


@njit(cache=True, error_model="numpy", inline="always")
def _accumulator(vacf, p):
    """Gas volume [m^3] and pressure [Pa] of the accumulator holding ``vacf`` of fluid: eq. (14), and
    eq. (12) inverted with the adiabatic law of eq. (13), V_acf = V0 [1 - (P_pc/P_ac)^(1/k)]."""
    vacf_p = vacf if vacf > 0.0 else 0.0
    vgas = p[P_V0] - vacf_p
    pac = p[P_PPC] * (p[P_V0] / vgas) ** p[P_KAPPA] if vacf_p > 0.0 else p[P_PPC]
    return vgas, pac


@njit(cache=True, error_model="numpy", inline="always")
def _tanh(a):
    """tanh, with the saturated tails (|a| > 20, where tanh is 1 to double precision) short-cut."""
    if a > 20.0:
        return 1.0
    if a < -20.0:
        return -1.0
    return math.tanh(a)


@njit(cache=True, error_model="numpy", inline="always")
def _check_valve(dp, k, plam, psw):
    """Check valve: the orifice law times the opening factor (1 + tanh(dp / p_sw)) / 2, and its slope."""
    a = dp / psw
    if a < -20.0:  # closed to double precision: no flow, no slope
        return 0.0, 0.0
    q, dq = _orifice(dp, k, plam)
    th = _tanh(a)
    s = 0.5 * (1.0 + th)
    ds = 0.5 * (1.0 - th * th) / psw
    return q * s, dq * s + q * ds


@njit(cache=True, error_model="numpy", inline="always")
def _clip01(a):
    return 0.0 if a < 0.0 else (1.0 if a > 1.0 else a)


@njit(cache=True, error_model="numpy", inline="always")
def end_stop_penetrations(defl, p):
    """Penetrations [m] (>= 0) into the extension and the compression end stop at deflection ``defl`` [m]."""
    de = defl - p[P_XEXT]
    de = de if de > 0.0 else 0.0
    dc = p[P_XCOMP] - defl
    dc = dc if dc > 0.0 else 0.0
    return de, dc


@njit(cache=True, error_model="numpy", inline="always")
def end_stop_penetration(defl, p):
    """Deepest end-stop penetration [m] (>= 0) at deflection ``defl`` [m]: what a hard impact is judged by."""
    de, dc = end_stop_penetrations(defl, p)
    return de if de > dc else dc


# ---------------------------------------------------------------------------------------------------------
# Subsystems of the right-hand side. Each returns its flows or forces with their partial derivatives, which
# ``evaluate`` assembles; the partials are taken with respect to this basis of physical variables and then
# mapped onto the state (X = x_s - x_us, P_i = P(z_i)).
_B_X, _B_XD, _B_XUS, _B_PA, _B_PB, _B_PM, _B_VACF, _B_OM, _B_I, _B_AV, _B_BP = range(11)
_NB = 11


@njit(cache=True, error_model="numpy", inline="always")
def _end_stops(defl, rate, p):
    """Elastomer bump stops at both ends of the stroke, then the metal end: force [N] resisting extension,
    its partials in deflection and rate, the two penetrations [m] and the damping per penetration."""
    de, dc = end_stop_penetrations(defl, p)
    lb = p[P_LBUMP]
    cb = p[P_CBUMP] / lb
    f_el_e, k_el_e = _stop_spring(de, p[P_KBUMP], p[P_KEND], lb)
    f_el_c, k_el_c = _stop_spring(dc, p[P_KBUMP], p[P_KEND], lb)
    f_es = f_el_e - f_el_c + cb * (de + dc) * rate
    dfes_dx = k_el_e + k_el_c + cb * rate * ((1.0 if de > 0.0 else 0.0) - (1.0 if dc > 0.0 else 0.0))
    dfes_dxd = cb * (de + dc)
    return f_es, dfes_dx, dfes_dxd, de, dc, cb


@njit(cache=True, error_model="numpy", inline="always")
def _chamber_volumes(defl, p):
    """Chamber volumes [m^3] of eq. (5) plus the dead volume, and their slopes in deflection."""
    aa, ab = p[P_AA], p[P_AB]
    va = aa * (p[P_X0] - defl) + p[P_VDEAD]  # eq. (5) plus dead volume
    vb = ab * (p[P_XB0] + defl) + p[P_VDEAD]  # eq. (5) plus dead volume
    floor = 0.1 * p[P_VDEAD]  # only reached far outside the documented validity (end stops crushed)
    dva = -aa
    dvb = ab
    if va < floor:
        va, dva = floor, 0.0
    if vb < floor:
        vb, dvb = floor, 0.0
    return va, dva, vb, dvb


@njit(cache=True, error_model="numpy", inline="always")
def _valve_flows(pa, pb, pm, p):
    """The four check valves [m^3/s] and their slopes in their own pressure drop."""
    kcv, plam, psw, pr = p[P_KCV], p[P_PLAM], p[P_PSW], p[P_PR]
    qa_in, dqa_in = _check_valve(pr - pa, kcv, plam, psw)  # eq. (9)
    qa_out, dqa_out = _check_valve(pa - pm, kcv, plam, psw)  # eq. (8)
    qb_in, dqb_in = _check_valve(pr - pb, kcv, plam, psw)  # eq. (9)
    qb_out, dqb_out = _check_valve(pb - pm, kcv, plam, psw)  # eq. (8)
    return qa_in, dqa_in, qa_out, dqa_out, qb_in, dqb_in, qb_out, dqb_out


@njit(cache=True, error_model="numpy", inline="always")
def _accumulator_port(pm, vacf, av, p):
    """Flow into the accumulator [m^3/s] through its valve of opening ``av`` (eq. 15, regularised), its
    partials in P_m, V_acf and the opening; the port's pressure drop [Pa] and dP_ac/dV_acf (eq. 13)."""
    psw = p[P_PSW]
    vacf_p = vacf if vacf > 0.0 else 0.0
    vgas, pac = _accumulator(vacf, p)
    dpac = p[P_KAPPA] * pac / vgas  # dP_ac/dV_acf, eq. (13)
    dp_ac = pm - pac
    h_ac, dh_ac = _orifice(dp_ac, p[P_KAC], p[P_PLAM])  # eq. (15), regularised
    th = _tanh(dp_ac / psw)
    s_ac = 0.5 * (1.0 + th)
    ds_ac = 0.5 * (1.0 - th * th) / psw
    ve = p[P_VEMPTY]
    phi = vacf_p / (vacf_p + ve)  # an empty accumulator cannot discharge
    dphi = ve / ((vacf_p + ve) * (vacf_p + ve)) if vacf > 0.0 else 0.0
    gate = s_ac + (1.0 - s_ac) * phi
    q_ac = av * h_ac * gate
    dqac_dpm = av * (dh_ac * gate + h_ac * ds_ac * (1.0 - phi))
    dqac_dv = -dqac_dpm * dpac + av * h_ac * (1.0 - s_ac) * dphi
    dqac_dav = h_ac * gate
    return q_ac, dqac_dpm, dqac_dv, dqac_dav, dp_ac, dpac


@njit(cache=True, error_model="numpy", inline="always")
def _churchill(q, p):
    """Pipe pressure drop [Pa] at flow ``q`` [m^3/s] with Churchill's (1977) smooth-pipe friction factor (eq. 16
    with the friction factor valid from laminar to turbulent flow in place of eq. 17's 64/Re),
    f = 8 [(8/Re)^12 + (A + B)^-1.5]^(1/12), A = (2.457 ln((Re/7)^0.9))^16, B = (37530/Re)^16: the
    laminar law of eq. (18) below Re ~ 2000, Blasius-like above, smooth through the transition. Written as
    the laminar drop times phi = f Re / 64; returns the drop and its slope d(dP)/dQ."""
    re = p[P_RE_Q] * abs(q)
    t1 = (8.0 / re) ** 12
    lg = 2.457 * 0.9 * math.log(re / 7.0)
    a = lg**16 if re > 7.0 else 0.0
    b = (37530.0 / re) ** 16
    ab = a + b
    t2 = ab**-1.5
    s = t1 + t2
    f = 8.0 * s ** (1.0 / 12.0)
    da = 16.0 * lg**15 * 2.457 * 0.9 / re if re > 7.0 else 0.0
    ds = -12.0 * t1 / re - 1.5 * ab**-2.5 * (da - 16.0 * b / re)
    df = 8.0 / 12.0 * s ** (1.0 / 12.0 - 1.0) * ds
    phi = f * re / 64.0
    dphi = (df * re + f) / 64.0  # d(phi)/d(Re)
    return p[P_RPL] * q * phi, p[P_RPL] * (phi + re * dphi)


@njit(cache=True, error_model="numpy", inline="always")
def _motor_flow(om, dpr, p):
    """Motor flow Q_m [m^3/s] (eqs. 23-25 as corrected) through the pipe in series (eq. 18 or Churchill's law),
    its pressure drop dP_mot and the pipe's [Pa], their partials in P_m and omega, and the pipe's slope."""
    dr, klk, rpl = p[P_DR], p[P_KLK], p[P_RPL]
    kvol = p[P_KVOL]  # 1, or 1 / eta_v for eq. (24) read literally (a sensitivity run)
    den = 1.0 + klk * rpl
    q_m = (kvol * dr * om + klk * dpr) / den
    if p[P_PIPELAW] < 0.5 or p[P_RE_Q] * abs(q_m) < RE_LAMINAR:  # eq. (18), linear: closed form
        dpmot = dpr - rpl * q_m
        return q_m, dpmot, klk / den, kvol * dr / den, 1.0 / den, -rpl * kvol * dr / den, rpl * q_m, rpl
    for _ in range(4):  # Q = D w + K_lk (dP - dP_pipe(Q)): Newton from the laminar solution
        g, dg = _churchill(q_m, p)
        q_m -= (q_m - kvol * dr * om - klk * (dpr - g)) / (1.0 + klk * dg)
    g, dg = _churchill(q_m, p)
    den = 1.0 + klk * dg
    dqm_dpm, dqm_dom = klk / den, kvol * dr / den
    return q_m, dpr - g, dqm_dpm, dqm_dom, 1.0 - dg * dqm_dpm, -dg * dqm_dom, g, dg


@njit(cache=True, error_model="numpy", inline="always")
def _motor(pm, om, p):
    """Motor and pipe in series (eqs. 18, 21-25 as corrected): Q_m = D w + K_lk dP_mot with
    dP_mot = P_m - P_r - dP_pipe(Q_m); the torque of eq. (21) with a mechanical loss that never creates energy
    (eta_m when the fluid drives the shaft, 1/eta_m when the shaft drives the fluid, blended over
    p_mech_blend watts of hydraulic power). Returns the flow, the pressure drop, the torque, their partials
    in P_m and omega, the hydraulic power with its blend (for the loss and its partials), and the pipe's
    pressure drop [Pa] with its slope in the flow."""
    dr = p[P_DR]
    dpr = pm - p[P_PR]
    q_m, dpmot, dqm_dpm, dqm_dom, ddp_dpm, ddp_dom, g, dg = _motor_flow(om, dpr, p)
    ph = dr * dpmot * om
    xm = ph / p[P_PMB]
    thm = _tanh(xm)
    eta = p[P_ETAM]
    cf = (1.0 - eta) if xm >= 0.0 else (1.0 / eta - 1.0)
    t_m = dr * dpmot * (1.0 - cf * thm)  # eq. (21)
    sech2 = 1.0 - thm * thm
    dtm_ddp = dr * (1.0 - cf * thm) - dr * dpmot * cf * sech2 * dr * om / p[P_PMB]
    dtm_dom_direct = -dr * dpmot * cf * sech2 * dr * dpmot / p[P_PMB]
    dtm_dpm = dtm_ddp * ddp_dpm
    dtm_dom = dtm_ddp * ddp_dom + dtm_dom_direct
    return q_m, dpmot, dqm_dpm, dqm_dom, ddp_dpm, ddp_dom, t_m, dtm_dpm, dtm_dom, ph, cf, thm, xm * sech2, g, dg


@njit(cache=True, error_model="numpy", inline="always")
def _bypass(pm, opening, p):
    """Bypass valve (extension beyond the paper), motor line -> return at ``opening`` of its full area: the
    flow [m^3/s], the full-open orifice's flow and slope, the clipped opening and the pressure drop [Pa]."""
    dpr = pm - p[P_PR]
    bp = _clip01(opening)
    h_bp, dh_bp = _orifice(dpr, p[P_KBP], p[P_PLAM])
    return bp * h_bp, h_bp, dh_bp, bp, dpr


@njit(cache=True, error_model="numpy", inline="always")
def _node_balances(rate, vacf, valves, acc, motor, byp, p):
    """Net inflow minus dV/dt of chambers A, B and the motor line (eqs. 10, 26 with dP = beta dg) and the
    motor-line volume of eq. (27)."""
    qa_in, _, qa_out, _, qb_in, _, qb_out, _ = valves
    n_a = qa_in - qa_out + p[P_AA] * rate  # eq. (10), A: V_A = A_A (X0 - X)
    n_b = qb_in - qb_out - p[P_AB] * rate  # eq. (10), B: V_B = A_B (X0 + X)
    vm = p[P_VPL] + (vacf if vacf > 0.0 else 0.0)  # eq. (27)
    n_m = qa_out + qb_out - acc[0] - motor[0] - byp[0]  # eq. (26)
    return n_a, n_b, vm, n_m


@njit(cache=True, error_model="numpy", inline="always")
def _jacobian_mechanics(d, p, passive, kc, stops):
    """Partials of the body and wheel accelerations of eq. (3) in the basis."""
    _, dfes_dx, dfes_dxd, _, _, _ = stops
    ms, mus = p[P_MS], p[P_MUS]
    dfd_dxd = p[P_C] if passive else 0.0
    dfd_dpa = 0.0 if passive else p[P_AA]
    dfd_dpb = 0.0 if passive else -p[P_AB]
    d[V_S, _B_X] = (-p[P_KS] - dfes_dx) / ms
    d[V_S, _B_XD] = (-dfd_dxd - dfes_dxd) / ms
    d[V_S, _B_PA] = -dfd_dpa / ms
    d[V_S, _B_PB] = -dfd_dpb / ms
    d[V_US, _B_X] = (p[P_KS] + dfes_dx) / mus
    d[V_US, _B_XD] = (dfd_dxd + dfes_dxd) / mus
    d[V_US, _B_XUS] = -kc / mus
    d[V_US, _B_PA] = dfd_dpa / mus
    d[V_US, _B_PB] = dfd_dpb / mus


@njit(cache=True, error_model="numpy", inline="always")
def _jacobian_nodes(d, p, rl, vacf, vols, valves, acc, motor, byp, nodes):
    """Partials of dg/dt of the chambers and the motor line (``_to_state`` scales them to dz/dt), of the
    accumulator's volume, the shaft, the current and the two valve lags, in the basis."""
    va, dva, vb, dvb = vols
    _, dqa_in, _, dqa_out, _, dqb_in, _, dqb_out = valves
    _, dqac_dpm, dqac_dv, dqac_dav, _, _ = acc
    _, _, dqm_dpm, dqm_dom, _, _, _, dtm_dpm, dtm_dom, _, _, _, _, _, _ = motor
    _, h_bp, dh_bp, bp, _ = byp
    n_a, n_b, vm, n_m = nodes
    aa, ab, tauv = p[P_AA], p[P_AB], p[P_TAUV]
    d[Z_A, _B_PA] = (-dqa_in - dqa_out) / va
    d[Z_A, _B_PM] = dqa_out / va
    d[Z_A, _B_X] = -n_a * dva / (va * va)
    d[Z_A, _B_XD] = aa / va
    d[Z_B, _B_PB] = (-dqb_in - dqb_out) / vb
    d[Z_B, _B_PM] = dqb_out / vb
    d[Z_B, _B_X] = -n_b * dvb / (vb * vb)
    d[Z_B, _B_XD] = -ab / vb
    dnm_dpm = -dqa_out - dqb_out - dqac_dpm - dqm_dpm - bp * dh_bp
    d[Z_M, _B_PA] = dqa_out / vm
    d[Z_M, _B_PB] = dqb_out / vm
    d[Z_M, _B_PM] = dnm_dpm / vm
    d[Z_M, _B_VACF] = -dqac_dv / vm - (n_m / (vm * vm) if vacf > 0.0 else 0.0)
    d[Z_M, _B_OM] = -dqm_dom / vm
    d[Z_M, _B_AV] = -dqac_dav / vm
    d[Z_M, _B_BP] = -h_bp / vm
    d[V_ACF, _B_PM] = dqac_dpm
    d[V_ACF, _B_VACF] = dqac_dv
    d[V_ACF, _B_AV] = dqac_dav
    d[OMEGA, _B_PM] = dtm_dpm / p[P_J]
    d[OMEGA, _B_OM] = (dtm_dom - p[P_CVISC]) / p[P_J]
    d[OMEGA, _B_I] = -p[P_KG] / p[P_J]
    if rl < 1e300:  # an open circuit carries no current
        d[CURRENT, _B_OM] = p[P_KG] / p[P_LIN]
        d[CURRENT, _B_I] = -(p[P_RIN] + rl) / p[P_LIN]
    d[VALVE, _B_AV] = -1.0 / tauv
    d[BYPASS, _B_BP] = -1.0 / tauv
    return dnm_dpm


@njit(cache=True, error_model="numpy", inline="always")
def _jacobian_power(dq, p, rl, om, cur, pressures, valves, acc, motor, byp, nodes, dnm_dpm):
    """Partials of the RHES's power flows in the basis."""
    pa, pb, pm = pressures
    qa_in, dqa_in, qa_out, dqa_out, qb_in, dqb_in, qb_out, dqb_out = valves
    q_ac, dqac_dpm, dqac_dv, dqac_dav, dp_ac, dpac = acc
    q_m, dpmot, dqm_dpm, dqm_dom, ddp_dpm, ddp_dom, _, _, _, _, cf, thm, xsech, g, dg = motor
    q_bp, h_bp, dh_bp, bp, dpr = byp
    n_a, n_b, _, n_m = nodes
    aa, ab, pr, dr, klk, kvol = p[P_AA], p[P_AB], p[P_PR], p[P_DR], p[P_KLK], p[P_KVOL]
    if rl < 1e300:
        dq[E_REGEN, _B_I] = 2.0 * cur * rl
    dq[E_COPPER, _B_I] = 2.0 * cur * p[P_RIN]
    dq[E_FRICTION, _B_OM] = 2.0 * p[P_CVISC] * om
    dphi_dph = cf * (thm + xsech)
    dq[E_MOTOR_MECH, _B_PM] = dphi_dph * dr * om * ddp_dpm
    dq[E_MOTOR_MECH, _B_OM] = dphi_dph * dr * (dpmot + om * ddp_dom)
    dq[E_LEAKAGE, _B_PM] = (2.0 * klk * dpmot + (kvol - 1.0) * dr * om) * ddp_dpm
    dq[E_LEAKAGE, _B_OM] = (2.0 * klk * dpmot + (kvol - 1.0) * dr * om) * ddp_dom + (kvol - 1.0) * dr * dpmot
    dq[E_PIPE, _B_PM] = (q_m * dg + g) * dqm_dpm  # d(dP_pipe Q_m), laminar: 2 R_pl Q_m dQ_m
    dq[E_PIPE, _B_OM] = (q_m * dg + g) * dqm_dom
    dq[E_CHECK_VALVES, _B_PA] = -qa_in - (pr - pa) * dqa_in + qa_out + (pa - pm) * dqa_out
    dq[E_CHECK_VALVES, _B_PB] = -qb_in - (pr - pb) * dqb_in + qb_out + (pb - pm) * dqb_out
    dq[E_CHECK_VALVES, _B_PM] = -qa_out - (pa - pm) * dqa_out - qb_out - (pb - pm) * dqb_out
    dq[E_ACC_PORT, _B_PM] = q_ac + dp_ac * dqac_dpm
    dq[E_ACC_PORT, _B_VACF] = -dpac * q_ac + dp_ac * dqac_dv
    dq[E_ACC_PORT, _B_AV] = dp_ac * dqac_dav
    dq[E_BYPASS, _B_PM] = q_bp + dpr * bp * dh_bp
    dq[E_BYPASS, _B_BP] = dpr * h_bp
    # compressibility: sum (P_i - P_r) N_i
    dq[E_COMPRESSIBILITY, _B_PA] = n_a + (pa - pr) * (-dqa_in - dqa_out) + (pm - pr) * dqa_out
    dq[E_COMPRESSIBILITY, _B_PB] = n_b + (pb - pr) * (-dqb_in - dqb_out) + (pm - pr) * dqb_out
    dq[E_COMPRESSIBILITY, _B_PM] = (pa - pr) * dqa_out + (pb - pr) * dqb_out + n_m + (pm - pr) * dnm_dpm
    dq[E_COMPRESSIBILITY, _B_XD] = (pa - pr) * aa - (pb - pr) * ab
    dq[E_COMPRESSIBILITY, _B_VACF] = (pm - pr) * -dqac_dv
    dq[E_COMPRESSIBILITY, _B_OM] = -(pm - pr) * dqm_dom
    dq[E_COMPRESSIBILITY, _B_AV] = -(pm - pr) * dqac_dav
    dq[E_COMPRESSIBILITY, _B_BP] = -(pm - pr) * h_bp


@njit(cache=True, error_model="numpy", inline="always")
def _map_row(d, r, out, ba, bb, bm):
    out[r, X_S] = d[r, _B_X]
    out[r, X_US] = -d[r, _B_X] + d[r, _B_XUS]
    out[r, V_S] = d[r, _B_XD]
    out[r, V_US] = -d[r, _B_XD]
    out[r, Z_A] = d[r, _B_PA] * ba
    out[r, Z_B] = d[r, _B_PB] * bb
    out[r, Z_M] = d[r, _B_PM] * bm
    out[r, V_ACF] = d[r, _B_VACF]
    out[r, OMEGA] = d[r, _B_OM]
    out[r, CURRENT] = d[r, _B_I]
    out[r, VALVE] = d[r, _B_AV]
    out[r, BYPASS] = d[r, _B_BP]


@njit(cache=True, error_model="numpy")
def _jacobian(wk, jac, jq, ft, qt, f, x, u, p, stops, kc, f_dyn, acc_s, fluid, hyd):
    """The analytic Jacobians of ``evaluate`` (``jac`` = df/dx, ``jq`` = d(integrands)/dx) and the explicit
    time derivatives through the road (``ft``, ``qt``): partials in the basis first, then mapped onto the
    state, dP_i/dz_i = beta_i K e^y_i, with d/dz of the 1/(K e^y) factor of the node equations."""
    passive = p[P_PASSIVE] > 0.5
    rate, wd, wdd, rl = x[V_S] - x[V_US], u[U_WD], u[U_WDD], u[U_RL]
    _, _, _, de, dc, cb = stops
    pa, ba, ya, pb, bb, yb, pm, bm, ym, ka, kb, km = fluid
    wk[:, :] = 0.0
    d = wk[:N_STATE]
    dq = wk[N_STATE:]
    _jacobian_mechanics(d, p, passive, kc, stops)
    if passive:
        dq[E_PASSIVE, _B_XD] = 2.0 * p[P_C] * rate
    else:
        vols, valves, acc, motor, byp, nodes = hyd
        dnm_dpm = _jacobian_nodes(d, p, rl, x[V_ACF], vols, valves, acc, motor, byp, nodes)
        _jacobian_power(dq, p, rl, x[OMEGA], x[CURRENT], (pa, pb, pm), valves, acc, motor, byp, nodes, dnm_dpm)
    dq[E_ROAD, _B_XUS] = -kc * wd
    dq[E_BUMP, _B_X] = cb * ((1.0 if de > 0.0 else 0.0) - (1.0 if dc > 0.0 else 0.0)) * rate * rate
    dq[E_BUMP, _B_XD] = 2.0 * cb * (de + dc) * rate
    sa, sb, sm = ba / ka, bb / kb, bm / km
    for r in range(N_STATE):
        _map_row(d, r, jac, sa, sb, sm)
    if not passive:
        for j in range(N_STATE):
            jac[Z_A, j] *= ka
            jac[Z_B, j] *= kb
            jac[Z_M, j] *= km
        jac[Z_A, Z_A] -= f[Z_A] * ya  # d/dz of the 1/(K e^y) factor
        jac[Z_B, Z_B] -= f[Z_B] * yb
        jac[Z_M, Z_M] -= f[Z_M] * ym
    jac[X_S, V_S] = 1.0
    jac[X_US, V_US] = 1.0
    for r in range(N_POWER):
        _map_row(dq, r, jq, sa, sb, sm)
    for j in range(N_STATE):
        jq[Q_ACC2, j] = 2.0 * acc_s * jac[V_S, j]
        jq[Q_TYRE2, j] = 0.0
    jq[Q_TYRE2, X_US] = -2.0 * f_dyn * kc
    for i in range(N_STATE):
        ft[i] = 0.0
    for i in range(N_QUAD):
        qt[i] = 0.0
    ft[V_US] = kc * wd / p[P_MUS]
    qt[E_ROAD] = kc * wd * wd + f_dyn * wdd
    qt[Q_TYRE2] = 2.0 * f_dyn * kc * wd


@njit(cache=True, error_model="numpy")
def evaluate(x, u, p, f, pw, want_jac, jac, jq, ft, qt, wk):
    """Derivatives ``f`` (N_STATE), quadrature integrands ``pw`` (N_QUAD: the N_POWER power flows of the
    ledger, then ``a_s^2`` and the squared dynamic tyre load) and, if ``want_jac``, their Jacobians.

    ``jac`` (N_STATE x N_STATE) and ``jq`` (N_QUAD x N_STATE) are d/dx of ``f`` and ``pw``; ``ft`` and
    ``qt`` their explicit time derivatives through the road (for the Rosenbrock solver); ``wk`` is a
    (N_STATE + N_POWER) x 11 workspace (``jacobian_workspace()``). Returns the body
    acceleration [m/s^2], the damping force [N] and the end-stop penetration [m].
    """
    passive = p[P_PASSIVE] > 0.5
    defl = x[X_S] - x[X_US]  # eq. (4), positive in extension
    rate = x[V_S] - x[V_US]
    rl = u[U_RL]
    open_circuit = not (rl < 1e300)
    om, cur, vacf = x[OMEGA], x[CURRENT], x[V_ACF]
    # Tyre: unilateral contact (pushes, never pulls); the dynamic load F_t - M g
    dt = p[P_DT0] + u[U_W] - x[X_US]
    f_tyre = p[P_KT] * dt if dt > 0.0 else 0.0
    kc = p[P_KT] if dt > 0.0 else 0.0
    stops = _end_stops(defl, rate, p)
    f_es, _, _, de, dc, cb = stops
    # dz/dt = dg/dt / (K e^y) = k dg/dt, dP/dz = beta K e^y = beta / k
    pa, ba, ya, ka = _node_pressure(x[Z_A], p)
    pb, bb, yb, kb = _node_pressure(x[Z_B], p)
    pm, bm, ym, km = _node_pressure(x[Z_M], p)
    # Damping force: F_h = P_A A_A - P_B A_B replaces the damper of eq. (3), minus its static value
    f_d = p[P_C] * rate if passive else pa * p[P_AA] - pb * p[P_AB] - p[P_FH0]
    acc_s = (-p[P_KS] * defl - f_d - f_es) / p[P_MS]  # eq. (3), body
    acc_us = (p[P_KS] * defl + f_d + f_es + f_tyre - p[P_MG]) / p[P_MUS]  # eq. (3), wheel, unilateral tyre
    f[X_S] = x[V_S]
    f[V_S] = acc_s
    f[X_US] = x[V_US]
    f[V_US] = acc_us
    for i in range(N_QUAD):
        pw[i] = 0.0
    vols = _chamber_volumes(defl, p)
    valves = _valve_flows(pa, pb, pm, p)
    acc = _accumulator_port(pm, vacf, _clip01(x[VALVE]), p)
    motor = _motor(pm, om, p)
    byp = _bypass(pm, x[BYPASS], p)
    nodes = _node_balances(rate, vacf, valves, acc, motor, byp, p)
    if passive:
        for i in range(Z_A, N_STATE):
            f[i] = 0.0
        pw[E_PASSIVE] = p[P_C] * rate * rate
    else:
        qa_in, _, qa_out, _, qb_in, _, qb_out, _ = valves
        q_ac, _, _, _, dp_ac, _ = acc
        q_m, dpmot, _, _, _, _, t_m, _, _, ph, cf, thm, _, g_pipe, _ = motor
        q_bp, _, _, _, dpr = byp
        n_a, n_b, vm, n_m = nodes
        f[Z_A] = ka * n_a / vols[0]
        f[Z_B] = kb * n_b / vols[2]
        f[Z_M] = km * n_m / vm
        f[V_ACF] = q_ac  # eq. (13) in volume form: dV_acf/dt = Q_ac
        f[OMEGA] = (t_m - p[P_CVISC] * om - p[P_KG] * cur) / p[P_J]  # eqs. (19), (20), (29)
        f[CURRENT] = 0.0 if open_circuit else (p[P_KG] * om - cur * (p[P_RIN] + rl)) / p[P_LIN]  # eqs. (30), (31)
        f[VALVE] = (u[U_VALVE] - x[VALVE]) / p[P_TAUV]
        f[BYPASS] = (u[U_BYPASS] - x[BYPASS]) / p[P_TAUV]
        # Power flows [W] of the ledger
        dr, klk, kvol, pr = p[P_DR], p[P_KLK], p[P_KVOL], p[P_PR]
        pw[E_REGEN] = cur * cur * (0.0 if open_circuit else rl)  # eq. (33)
        pw[E_COPPER] = cur * cur * p[P_RIN]
        pw[E_FRICTION] = p[P_CVISC] * om * om
        pw[E_MOTOR_MECH] = ph * cf * thm
        # leakage (eq. 22 through K_lk of eq. 23), plus the displacement flow eq. (24) literally adds
        pw[E_LEAKAGE] = klk * dpmot * dpmot + (kvol - 1.0) * dr * om * dpmot
        pw[E_PIPE] = g_pipe * q_m
        pw[E_CHECK_VALVES] = (pr - pa) * qa_in + (pa - pm) * qa_out + (pr - pb) * qb_in + (pb - pm) * qb_out
        pw[E_ACC_PORT] = dp_ac * q_ac
        pw[E_BYPASS] = dpr * q_bp
        pw[E_COMPRESSIBILITY] = (pa - pr) * n_a + (pb - pr) * n_b + (pm - pr) * n_m
    # Road input, bump-stop damping, comfort and road-holding integrands
    f_dyn = f_tyre - p[P_MG]
    pw[Q_ACC2] = acc_s * acc_s
    pw[Q_TYRE2] = f_dyn * f_dyn
    pw[E_ROAD] = (f_tyre - p[P_MG]) * u[U_WD]
    pw[E_BUMP] = cb * (de + dc) * rate * rate
    if want_jac:
        fluid = (pa, ba, ya, pb, bb, yb, pm, bm, ym, ka, kb, km)
        _jacobian(wk, jac, jq, ft, qt, f, x, u, p, stops, kc, f_dyn, acc_s, fluid,
                  (vols, valves, acc, motor, byp, nodes))
    return acc_s, f_d, (de if de > dc else dc)


# Physical outputs of a state (``outputs``)
(O_ACC, O_FORCE, O_PEN, O_PA, O_PB, O_PM, O_PAC, O_TYRE, O_TRAVEL, O_POWER) = range(10)
N_OUT = 10
OUTPUT_NAMES = (
    "body_accel [m/s^2]", "damping_force [N]", "penetration [m]", "p_a [Pa]", "p_b [Pa]", "p_m [Pa]",
    "p_ac [Pa]", "dynamic_tyre_load [N]", "travel [m]", "power [W]",
)


@njit(cache=True, error_model="numpy")
def outputs(x, u, p, out, scratch):
    """Physical outputs (OUTPUT_NAMES) of state ``x`` under inputs ``u``, in one compiled call; ``scratch``
    holds OUTPUTS_SCRATCH floats (no allocation: the batched env calls this on several threads)."""
    f = scratch[:N_STATE]
    pw = scratch[N_STATE : N_STATE + N_QUAD]
    dummy = scratch[N_STATE + N_QUAD :].reshape((1, 1))
    acc, force, pen = evaluate(x, u, p, f, pw, False, dummy, dummy, f, pw, dummy)
    out[O_ACC] = acc
    out[O_FORCE] = force
    out[O_PEN] = pen
    out[O_PA] = eos_pressure(x[Z_A], p)[0]
    out[O_PB] = eos_pressure(x[Z_B], p)[0]
    out[O_PM] = eos_pressure(x[Z_M], p)[0]
    out[O_PAC] = _accumulator(x[V_ACF], p)[1]
    dt = p[P_DT0] + u[U_W] - x[X_US]
    out[O_TYRE] = (p[P_KT] * dt if dt > 0.0 else 0.0) - p[P_MG]
    out[O_TRAVEL] = x[X_S] - x[X_US]
    out[O_POWER] = pw[E_REGEN]


OUTPUTS_SCRATCH = N_STATE + N_QUAD + 1


def jacobian_workspace() -> np.ndarray:
    """Scratch array for ``evaluate``'s Jacobian."""
    return np.zeros((N_STATE + N_POWER, _NB))


@njit(cache=True, error_model="numpy")
def stored_energy(x, w, p, out):
    """Stored energies [J] (STORED_NAMES) of state ``x`` on road height ``w`` [m]."""
    defl = x[X_S] - x[X_US]
    out[S_KE_BODY] = 0.5 * p[P_MS] * x[V_S] ** 2
    out[S_KE_WHEEL] = 0.5 * p[P_MUS] * x[V_US] ** 2
    out[S_SPRING] = 0.5 * p[P_KS] * defl * defl
    dt = p[P_DT0] + w - x[X_US]
    # tyre spring plus gravity relative to the road, from the rest state: in contact k_t (w - x_us)^2 / 2
    d0 = p[P_DT0]
    out[S_TYRE] = (0.5 * p[P_KT] * dt * dt if dt > 0.0 else 0.0) - 0.5 * p[P_KT] * d0 * d0 + p[P_MG] * (x[X_US] - w)
    de, dc = end_stop_penetrations(defl, p)
    lb = p[P_LBUMP]
    me = de - lb if de > lb else 0.0
    mc = dc - lb if dc > lb else 0.0
    out[S_BUMP] = 0.5 * p[P_KBUMP] * (de * de + dc * dc) + 0.5 * p[P_KEND] * (me * me + mc * mc)
    vacf = x[V_ACF]
    vgas, pac = _accumulator(vacf, p)
    # adiabatic gas (eqs. 12-14) net of the return pressure acting on the fluid it displaced; an empty
    # accumulator (V_acf <= 0, where the state can sit a hair below zero) holds its pre-charge, so the
    # energy of what enters it there is (P_pc - P_r) V_acf: the C1 continuation that keeps the ledger closed
    if vacf > 0.0:
        out[S_GAS] = (pac * vgas - p[P_PPC] * p[P_V0]) / (p[P_KAPPA] - 1.0) - p[P_PR] * vacf
    else:
        out[S_GAS] = (p[P_PPC] - p[P_PR]) * vacf
    out[S_SHAFT] = 0.5 * p[P_J] * x[OMEGA] ** 2
    out[S_INDUCTOR] = 0.5 * p[P_LIN] * x[CURRENT] ** 2


def rest_state(params_vec: np.ndarray, w0: float = 0.0, valve: float = 1.0, bypass: float = 0.0) -> np.ndarray:
    """The rest start of docs/MODEL.md on a road of height ``w0`` [m] at the start: body and wheel at rest on
    it (x_s = x_us = w0, the tyre at its static deflection, the spring at its static length), every pressure
    at the return pressure, the accumulator empty at its pre-charge, shaft and current at zero, the valves at
    their held openings. Such a start stores no energy (``stored_energy`` is zero there)."""
    x = np.zeros(N_STATE)
    x[X_S] = x[X_US] = w0
    x[Z_A] = x[Z_B] = x[Z_M] = z_of_pressure(params_vec[P_PR], params_vec)
    x[VALVE] = valve
    x[BYPASS] = bypass
    return x


def rhs(t: float, x: np.ndarray, u: np.ndarray, params: RHESParams | np.ndarray, damper: str = "rhes"):
    """Right-hand side dx/dt of the RHES model (python-control's ``updfcn(t, x, u, params)`` convention).

    Args:
        t: time [s] (the model is time-invariant; the road enters through ``u``).
        x: state, laid out as ``STATE_NAMES``.
        u: inputs ``[w, dw/dt, d2w/dt2, R_L, valve_cmd, bypass_cmd]`` in m, m/s, m/s^2, ohm, -, -.
        params: an ``RHESParams`` or a vector from ``pack``.
        damper: ``"rhes"`` or ``"passive"`` (ignored when ``params`` is already packed).
    """
    p = pack(params, damper) if isinstance(params, RHESParams) else np.ascontiguousarray(params, float)
    f = np.empty(N_STATE)
    pw = np.empty(N_QUAD)
    x, u = np.ascontiguousarray(x, float), np.ascontiguousarray(u, float)
    if native.ENGINE == "c":  # the compiled core's twin: the same numbers, nothing to compile
        native.evaluate(x, u, p, f, pw, False, f, pw, f, pw)  # no Jacobian: its arrays are never touched
    else:
        dummy = np.empty((1, 1))
        evaluate(x, u, p, f, pw, False, dummy, dummy, f, pw, dummy)
    return f
