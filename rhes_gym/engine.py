"""The env's engine: every car's state in arrays and its control step in compiled code.

One ``Cars`` holds any number of cars (the single env is one, the batched env many): their states, inputs,
energy integrals, roads and results as arrays with one row per car, bundled as one ``CarArrays`` (a named
tuple of arrays, which numba compiles as a struct, so no kernel takes a long positional list that two arrays
of one type could be swapped in). A control step of a car maps its action onto the commands, advances the
fast solver over the interval (``solvers.fast.interval``) and then, in ``finish``, builds the observation,
the reward terms and their combination (``rewards``), the termination, the ledger at an episode's end and
the info values; ``run_cars`` starts or steps many cars in one call, on the machine's cores (numba ``prange``;
the serial twin ``run_cars_serial`` serves the single env). Both call the same ``car_step``, so car i of a
batch and a single env driven alike give the same numbers, to the bit. The Python side resets cars (roads,
normalisers, rest state) and reads the results.

These numba kernels are the step's definition; ``Cars`` runs their C twin, the compiled core (``native``, the
same numbers to the bit), where it is built, and the kernels here where it is not (``Cars.engine``).

Every column index comes from ``layout`` (sensors, commands, per-car scalars SC_*, step results I_*, shared
settings CF_* and IC_*); the rows of ``CarArrays`` are documented on the class. ``CarConfig`` is the shared
configuration as named values, ``make_cars`` the one factory of a batch; ``warm_up`` compiles every kernel on
arrays of its own (it builds no env).

Why one long file: the compiled step of one car and its batch loops, the arrays they share and the one factory of
a batch belong together: a kernel and the bundle it reads change together.
"""

from __future__ import annotations

import ctypes
import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numba import njit, prange

from . import layout as L
from . import model as M
from . import native as N
from . import validation as V
from .layout import (CF_ACT_POWER, CF_CLIP, CF_DT, CF_HI, CF_HMAX, CF_LO, CF_OPEN_EXP, CF_PMAX, CF_PREV_DIST,
                     CF_PREV_SCALE, CF_RTOL, CF_SCALE, CF_SETTLE, CF_SPEC, CF_SPEED_SCALE, CMD_BYPASS, CMD_LOAD,
                     CMD_VALVE, IC_ACT, IC_BYPASS_ACT, IC_NACT, IC_NPREV, IC_NSENS, IC_SENS, IC_VALVE_ACT, N_SC,
                     N_SENSORS, SC_APASS, SC_DONE, SC_H, SC_PROAD, SC_SPEED, SC_T, SC_XEND, SC_XSTART, T_IMPACT,
                     T_NONE, T_NONFINITE, T_PRESSURE, T_SOLVER)
from .params import BAR
from .rewards import N_SPEC, REWARD_TERMS, S_PEN, T_COMFORT, T_END, T_POWER, T_TRAVEL, combine_kernel, terms_kernel
from .road import hermite, road_inputs
from .solvers import fast as F

NS, NQ = M.N_STATE, M.N_QUAD
N_TERMS = len(REWARD_TERMS)
P_MAX_VALID = 400 * BAR  # [Pa] above this the Boes law (eq. 11) is extrapolated: the episode ends

# Per-car scratch (columns of ES): inputs, outputs, reward terms, stored energies, the raw sensors,
# model.outputs' scratch
ES_U, ES_OUT = 0, M.N_INPUT
ES_TERMS = ES_OUT + M.N_OUT
ES_STORED = ES_TERMS + N_TERMS
ES_RAW = ES_STORED + M.N_STORED
ES_MODEL = ES_RAW + N_SENSORS
N_ES = ES_MODEL + M.OUTPUTS_SCRATCH


class CarArrays(NamedTuple):
    """Every array of a batch of cars, one row per car (but the shared settings and the road tables).

    ``X`` state (model.STATE_NAMES), ``Q`` the step's integrals, ``LQ`` the episode's, ``L0`` stored energies at
    the episode's start, ``CMD`` the held commands (layout.ACTIONS), ``LAST`` the last action, ``US`` the
    solver's held inputs, ``SC`` scalars (layout.CAR_SCALARS), ``ST`` solver statistics (fast.ST_*), ``P``
    packed parameters (a row per car: a batch may randomise its cars); the roads' tables ``knots``, ``z``,
    ``dz`` concatenated, car i's in ``off[i]:off[i + 1]``; ``CFG`` and ``ICFG`` the shared settings
    (layout.CONFIG_FLOATS, CONFIG_INTS); ``OBS`` observations, ``INFO`` step results (layout.STEP_RESULTS);
    the solver's workspaces ``WS`` and ``PIV``; ``ES`` per-car scratch (ES_*)."""

    X: np.ndarray
    Q: np.ndarray
    LQ: np.ndarray
    L0: np.ndarray
    CMD: np.ndarray
    LAST: np.ndarray
    US: np.ndarray
    SC: np.ndarray
    ST: np.ndarray
    P: np.ndarray
    knots: np.ndarray
    z: np.ndarray
    dz: np.ndarray
    off: np.ndarray
    CFG: np.ndarray
    ICFG: np.ndarray
    OBS: np.ndarray
    INFO: np.ndarray
    WS: np.ndarray
    PIV: np.ndarray
    ES: np.ndarray


@njit(cache=True, error_model="numpy")
def apply_action(i, A, S):
    """Clip car i's action to [-1, 1] and map it onto its commands: the load on a log scale over
    [CF_LO, CF_HI] ohm, the openings as ((a + 1) / 2) ** CF_OPEN_EXP over [0, 1] (linear at 1)."""
    CFG, ICFG, LAST, CMD = S.CFG, S.ICFG, S.LAST, S.CMD  # each field read once (not once per use in a loop)
    lo, hi = CFG[CF_LO], CFG[CF_HI]
    for j in range(ICFG[IC_NACT]):
        v = A[i, j]
        v = -1.0 if v < -1.0 else (1.0 if v > 1.0 else v)  # documented: out-of-range actions are clipped
        LAST[i, j] = v
        inp = ICFG[IC_ACT + j]
        if inp == CMD_LOAD:
            CMD[i, CMD_LOAD] = lo * (hi / lo) ** ((v + 1.0) / 2.0)
        else:
            CMD[i, inp] = ((v + 1.0) / 2.0) ** CFG[CF_OPEN_EXP]


@njit(cache=True, error_model="numpy")
def observe(i, S, knots, z, dz):
    """Car i's physical outputs (``model.outputs``, into its ES_OUT scratch) and its observation row: the chosen
    sensors over their scales, the last action, the speed, and the road preview (the heights of the road's
    own table at IC_NPREV points evenly up to CF_PREV_DIST ahead of the wheel, relative to the height under
    it, over CF_PREV_SCALE; held at the table's last height beyond its end); clipped to +-CF_CLIP (NaN, only
    outside the model's validity where the step terminates, maps to +CF_CLIP)."""
    CFG, ICFG, SC, CMD, LAST, es = S.CFG, S.ICFG, S.SC, S.CMD, S.LAST, S.ES[i]
    x, speed = S.X[i], SC[i, SC_SPEED]
    u, out = es[ES_U : ES_U + M.N_INPUT], es[ES_OUT : ES_OUT + M.N_OUT]
    u[M.U_W], u[M.U_WD], u[M.U_WDD] = road_inputs(SC[i, SC_T], knots, z, dz, SC[i, SC_XSTART], speed)
    u[M.U_RL], u[M.U_VALVE], u[M.U_BYPASS] = CMD[i, CMD_LOAD], CMD[i, CMD_VALVE], CMD[i, CMD_BYPASS]
    M.outputs(x, u, S.P[i], out, es[ES_MODEL:])
    pr = S.P[i, M.P_PR]
    raw = es[ES_RAW : ES_RAW + N_SENSORS]  # layout.SENSORS, by name
    raw[L.S_TRAVEL], raw[L.S_TRAVEL_RATE] = out[M.O_TRAVEL], x[M.V_S] - x[M.V_US]
    raw[L.S_BODY_VEL], raw[L.S_WHEEL_VEL], raw[L.S_BODY_ACC] = x[M.V_S], x[M.V_US], out[M.O_ACC]
    raw[L.S_PA], raw[L.S_PB] = out[M.O_PA] - pr, out[M.O_PB] - pr  # gauge pressures
    raw[L.S_PM], raw[L.S_PAC] = out[M.O_PM] - pr, out[M.O_PAC] - pr
    raw[L.S_OMEGA], raw[L.S_CURRENT] = x[M.OMEGA], x[M.CURRENT]
    obs = S.OBS[i]
    n, clip = ICFG[IC_NSENS], CFG[CF_CLIP]
    for k in range(n):
        obs[k] = raw[ICFG[IC_SENS + k]] / CFG[CF_SCALE + k]
    na = ICFG[IC_NACT]
    for j in range(na):
        obs[n + j] = LAST[i, j]
    obs[n + na] = speed / CFG[CF_SPEED_SCALE]
    npv = ICFG[IC_NPREV]
    if npv > 0:
        x_wheel = SC[i, SC_XSTART] + speed * SC[i, SC_T]
        x_last = knots[knots.size - 1]
        for k in range(npv):
            xq = x_wheel + CFG[CF_PREV_DIST] * (k + 1) / npv
            h = hermite(xq if xq < x_last else x_last, knots, z, dz)[0]
            obs[n + na + 1 + k] = (h - u[M.U_W]) / CFG[CF_PREV_SCALE]
    for k in range(n + na + 1 + npv):
        v = obs[k]
        if not (v <= clip):  # also NaN
            obs[k] = clip
        elif v < -clip:
            obs[k] = -clip


@njit(cache=True, error_model="numpy", inline="always")
def _ledger(i, S, knots, z, dz):
    """The episode's energy ledger at its end: road work, regenerated, and the residual of road work =
    regenerated + losses + change of stored energy, also over the episode's energy scale (the largest of
    |road work|, regenerated plus losses, and the stored energy's swing: in a long episode the road work,
    in one an impact cut short the car's energy may have swung more than the road did net work)."""
    SC, LQ, L0 = S.SC, S.LQ, S.L0
    w = road_inputs(SC[i, SC_T], knots, z, dz, SC[i, SC_XSTART], SC[i, SC_SPEED])[0]
    stored = S.ES[i, ES_STORED : ES_STORED + M.N_STORED]
    M.stored_energy(S.X[i], w, S.P[i], stored)
    road = LQ[i, M.E_ROAD]
    out = 0.0
    for r in range(1, M.N_POWER):
        out += LQ[i, r]
    ds = 0.0
    swing = 0.0
    for j in range(M.N_STORED):
        ds += stored[j] - L0[i, j]
        swing += abs(stored[j] - L0[i, j])
    residual = road - out - ds
    scale = max(abs(road), out, swing)
    row = S.INFO[i]
    row[L.I_LED_ROAD], row[L.I_LED_REGEN], row[L.I_LED_RES] = road, LQ[i, M.E_REGEN], residual
    row[L.I_LED_REL] = residual / scale if scale > 0.0 else 0.0


@njit(cache=True, error_model="numpy")
def finish(i, failed, S, knots, z, dz):
    """After car i's interval: observation, reward terms and reward, termination, truncation, ledger, info."""
    observe(i, S, knots, z, dz)
    CFG, ICFG, SC, ST, CMD, Q, LQ, X = S.CFG, S.ICFG, S.SC, S.ST, S.CMD, S.Q, S.LQ, S.X
    es = S.ES[i]
    out = es[ES_OUT : ES_OUT + M.N_OUT]
    dt = CFG[CF_DT]
    valve = CMD[i, CMD_VALVE] if ICFG[IC_VALVE_ACT] else 0.0
    bypass = CMD[i, CMD_BYPASS] if ICFG[IC_BYPASS_ACT] else 0.0
    power = Q[i, M.E_REGEN] / dt - CFG[CF_ACT_POWER] * (valve + bypass)
    accel_ms = Q[i, M.Q_ACC2] / dt
    accel_ms = accel_ms if accel_ms > 0.0 else 0.0
    pen = ST[i, F.ST_MAXPEN]
    ST[i, F.ST_MAXPEN] = 0.0
    code = T_NONE
    if failed:
        code = T_SOLVER
    else:
        for k in range(NS):
            if not math.isfinite(X[i, k]):
                code = T_NONFINITE
        if code == T_NONE and max(out[M.O_PA], out[M.O_PB], out[M.O_PM]) > CFG[CF_PMAX]:
            code = T_PRESSURE
        elif code == T_NONE and pen > S.P[i, M.P_HARD]:
            code = T_IMPACT
    spec = CFG[CF_SPEC : CF_SPEC + N_SPEC]
    terms = es[ES_TERMS : ES_TERMS + N_TERMS]
    terms_kernel(power, accel_ms, out[M.O_TRAVEL], code == T_IMPACT, SC[i, SC_PROAD], SC[i, SC_APASS], spec[S_PEN],
                 terms)
    reward, excess = combine_kernel(terms, spec)
    x_pos = SC[i, SC_XSTART] + SC[i, SC_SPEED] * SC[i, SC_T]
    trunc = code == T_NONE and x_pos >= SC[i, SC_XEND] - 1e-9
    for r in range(NQ):
        LQ[i, r] += Q[i, r]
    row = S.INFO[i]
    row[L.I_REWARD], row[L.I_T_POWER], row[L.I_T_COMFORT] = reward, terms[T_POWER], terms[T_COMFORT]
    row[L.I_T_TRAVEL], row[L.I_T_END], row[L.I_EXCESS] = terms[T_TRAVEL], terms[T_END], -excess
    row[L.I_POWER], row[L.I_REGEN], row[L.I_ACC_RMS] = power, Q[i, M.E_REGEN] / dt, math.sqrt(accel_ms)
    row[L.I_FORCE], row[L.I_TYRE], row[L.I_TRAVEL] = out[M.O_FORCE], out[M.O_TYRE], out[M.O_TRAVEL]
    row[L.I_PEN], row[L.I_LOAD] = pen, CMD[i, CMD_LOAD]
    row[L.I_VALVE], row[L.I_BYPASS] = CMD[i, CMD_VALVE], CMD[i, CMD_BYPASS]
    row[L.I_PROAD], row[L.I_APASS] = SC[i, SC_PROAD], SC[i, SC_APASS]
    row[L.I_SPEED], row[L.I_XPOS] = SC[i, SC_SPEED], x_pos
    row[L.I_TIME], row[L.I_CODE], row[L.I_TRUNC], row[L.I_ACC] = SC[i, SC_T], code, 1.0 if trunc else 0.0, out[M.O_ACC]
    row[L.I_COST] = accel_ms / (SC[i, SC_APASS] * SC[i, SC_APASS])  # ride^2 = the episode mean of this, exactly
    if code != T_NONE or trunc:
        _ledger(i, S, knots, z, dz)
        SC[i, SC_DONE] = 1.0


@njit(cache=True, error_model="numpy", inline="always")
def _interval(i, S, t0, t1, knots, z, dz):
    """Car i's fast solver from ``t0`` to ``t1`` [s] at its held commands; the next step size, < 0 on failure."""
    CFG, SC, CMD = S.CFG, S.SC, S.CMD
    return F.interval(S.X[i], S.Q[i], S.US[i], S.P[i], knots, z, dz, SC[i, SC_XSTART], SC[i, SC_SPEED], t0, t1,
                      SC[i, SC_H], CMD[i, CMD_LOAD], CMD[i, CMD_VALVE], CMD[i, CMD_BYPASS], CFG[CF_RTOL], S.ST[i],
                      CFG[CF_HMAX], S.WS[i], S.PIV[i], CFG[CF_SETTLE] > 0.5)


@njit(cache=True, error_model="numpy")
def car_step(i, S, A):
    """One control step of car i: the action, the interval, then ``finish``."""
    apply_action(i, A, S)
    SC, Q = S.SC, S.Q
    t0 = SC[i, SC_T]
    t1 = t0 + S.CFG[CF_DT]
    for r in range(NQ):
        Q[i, r] = 0.0
    a, b = S.off[i], S.off[i + 1]
    knots, z, dz = S.knots[a:b], S.z[a:b], S.dz[a:b]
    h = _interval(i, S, t0, t1, knots, z, dz)
    if h >= 0.0:
        SC[i, SC_H] = h
    SC[i, SC_T] = t1
    finish(i, h < 0.0, S, knots, z, dz)


@njit(cache=True, error_model="numpy")
def car_start(i, n_w, t_w, S):
    """Car i's warm-up: ``n_w`` intervals of ``t_w / n_w`` [s] at the held commands from its rest state,
    then the episode's ledger starts and the first observation is built. False if the solver failed."""
    SC = S.SC
    a, b = S.off[i], S.off[i + 1]
    knots, z, dz = S.knots[a:b], S.z[a:b], S.dz[a:b]
    for k in range(n_w):
        t1 = (k + 1) * t_w / n_w
        h = _interval(i, S, SC[i, SC_T], t1, knots, z, dz)
        if h < 0.0:
            return False
        SC[i, SC_H] = h
        SC[i, SC_T] = t1
    Q, LQ = S.Q, S.LQ
    for r in range(NQ):
        Q[i, r] = 0.0
        LQ[i, r] = 0.0
    S.ST[i, F.ST_MAXPEN] = 0.0
    w = road_inputs(SC[i, SC_T], knots, z, dz, SC[i, SC_XSTART], SC[i, SC_SPEED])[0]
    M.stored_energy(S.X[i], w, S.P[i], S.L0[i])
    observe(i, S, knots, z, dz)
    SC[i, SC_DONE] = 0.0
    return True


# One loop that starts the cars (``n_w`` given: car_start, on a reset) or steps them (car_step): one parallel
# loop to compile instead of two (a fresh process compiled start and step loops in 15 s, this one in 11 s).
# The loop twice, on the machine's cores (a batch) and serial (one car: no thread start per step). They are
# separate functions, not one function compiled twice: numba's cache keys an entry by the function, so two
# dispatchers of one function would load each other's compiled code (a parallel loop would run serially).
# Python calls them with the bundle's arrays spread (``*cars.arrays``, in CarArrays' own order) and they bundle
# them again: numba types a call's separate arrays in C but a named tuple in Python, which costs the single
# env a measurable share of its step; spread, the bundle runs at the speed of separate arrays.
@njit(cache=True, error_model="numpy", parallel=True)
def run_cars(cars, A, n_w, t_w, ok, *arrays):
    S = CarArrays(*arrays)
    start = n_w.size > 0
    for k in prange(cars.size):
        if start:
            ok[k] = car_start(cars[k], n_w[k], t_w[k], S)
        else:
            car_step(cars[k], S, A)


@njit(cache=True, error_model="numpy")
def run_cars_serial(cars, A, n_w, t_w, ok, *arrays):
    S = CarArrays(*arrays)
    start = n_w.size > 0
    for k in range(cars.size):
        if start:
            ok[k] = car_start(cars[k], n_w[k], t_w[k], S)
        else:
            car_step(cars[k], S, A)


# The arguments of run_cars' other half (no warm-up steps when stepping, no action when starting), typed as the
# real ones so that starting and stepping share one compiled signature
_NO_START = (np.zeros(0, dtype=np.int64), np.zeros(0), np.zeros(0, dtype=np.bool_))
_NO_ACTION = np.zeros((0, 1))


@dataclass(frozen=True)
class CarConfig:
    """The settings every car of a batch shares, by name (``arrays`` packs them as the kernels read them).

    ``action_inputs`` and ``sensors`` are names of ``layout.ACTIONS`` and ``layout.SENSORS``, in the order of
    the action's and the observation's entries; ``sensor_scales`` their scales (the value that maps to 1);
    ``reward`` the reward spec's vector (``rewards.RewardSpec.as_vector``)."""

    dt: float  # [s] control interval
    rtol: float  # [-] the fast solver's relative tolerance
    load_range: tuple  # [ohm] the action's load range
    actuation_power: float  # [W] per valve at full opening
    reward: tuple  # rewards.RewardSpec.as_vector()
    action_inputs: tuple
    sensors: tuple
    sensor_scales: tuple
    preview: tuple  # ([m] distance, points)
    opening_exponent: float  # [-]
    settle: bool  # a load jump's electrical transient as a closed-form layer (fast.settle_current)
    hmax: float = F.HMAX  # [s] the fast solver's largest step
    p_max: float = P_MAX_VALID  # [Pa]
    obs_clip: float = L.OBS_CLIP  # [scale units]
    speed_scale: float = L.SPEED_SCALE  # [m/s]
    preview_scale: float = L.PREVIEW_SCALE  # [m]

    def __post_init__(self):
        unknown = [a for a in self.action_inputs if a not in L.ACTION_INPUTS]
        unknown += [s for s in self.sensors if s not in L.SENSOR_FIELDS.names]
        if unknown or len(self.sensor_scales) != len(self.sensors) or len(self.reward) != N_SPEC:
            raise ValueError(f"CarConfig: unknown inputs or sensors {unknown}, or {len(self.sensor_scales)} scales "
                             f"for {len(self.sensors)} sensors, or a reward vector of {len(self.reward)} slots "
                             f"(needs {N_SPEC})")

    @property
    def n_obs(self) -> int:
        """Entries of the observation: the sensors, the last action, the speed, the preview."""
        return len(self.sensors) + len(self.action_inputs) + 1 + int(self.preview[1])

    def arrays(self) -> tuple[np.ndarray, np.ndarray]:
        """The settings as the kernels read them: ``CFG`` (layout.CONFIG_FLOATS) and ``ICFG`` (CONFIG_INTS)."""
        cfg = np.zeros(L.N_CFG)
        cfg[CF_DT], cfg[CF_RTOL], cfg[CF_HMAX] = self.dt, self.rtol, self.hmax
        cfg[CF_LO], cfg[CF_HI] = self.load_range
        cfg[CF_ACT_POWER], cfg[CF_PMAX], cfg[CF_CLIP] = self.actuation_power, self.p_max, self.obs_clip
        cfg[CF_SPEED_SCALE] = self.speed_scale
        cfg[CF_SPEC : CF_SPEC + N_SPEC] = self.reward
        icfg = np.zeros(L.N_ICFG, dtype=np.int64)
        icfg[IC_NACT], icfg[IC_NSENS] = len(self.action_inputs), len(self.sensors)
        icfg[IC_VALVE_ACT], icfg[IC_BYPASS_ACT] = "valve" in self.action_inputs, "bypass" in self.action_inputs
        for j, name in enumerate(self.action_inputs):
            icfg[IC_ACT + j] = L.ACTIONS.index(name)
        for k, (name, scale) in enumerate(zip(self.sensors, self.sensor_scales)):
            icfg[IC_SENS + k] = L.SENSOR_FIELDS.index(name)
            cfg[CF_SCALE + k] = scale
        cfg[CF_PREV_DIST], cfg[CF_PREV_SCALE], icfg[IC_NPREV] = self.preview[0], self.preview_scale, self.preview[1]
        cfg[CF_OPEN_EXP] = self.opening_exponent
        cfg[CF_SETTLE] = 1.0 if self.settle else 0.0
        return cfg, icfg


class Cars:
    """The state of ``n`` cars and their roads (``arrays``, a ``CarArrays``), and the calls that start and step
    them. Made by ``make_cars``.

    The roads' tables are kept concatenated (``knots``, ``z``, ``dz``, car i's in ``off[i]:off[i + 1]``),
    rebuilt only when a car's new road has another table size."""

    def __init__(self, n: int, config: CarConfig, p_row: np.ndarray, parallel: bool, engine: str | None = None):
        cfg, icfg = config.arrays()
        self.n, self.config = n, config
        ws, piv = F.workspace(n)
        self.arrays = CarArrays(
            X=np.zeros((n, NS)), Q=np.zeros((n, NQ)), LQ=np.zeros((n, NQ)), L0=np.zeros((n, M.N_STORED)),
            CMD=np.zeros((n, len(L.ACTIONS))), LAST=np.zeros((n, max(len(config.action_inputs), 1))),
            US=np.zeros((n, M.N_INPUT)), SC=np.zeros((n, N_SC)), ST=np.zeros((n, F.N_STATS)),
            P=np.repeat(np.asarray(p_row, dtype=float)[None, :], n, axis=0),
            knots=np.zeros(0), z=np.zeros(0), dz=np.zeros(0), off=np.zeros(n + 1, dtype=np.int64),
            CFG=cfg, ICFG=icfg, OBS=np.zeros((n, config.n_obs)), INFO=np.zeros((n, L.N_INFO)), WS=ws, PIV=piv,
            ES=np.zeros((n, N_ES)))
        self.roads = [None] * n
        self.all_cars = np.arange(n, dtype=np.int64)
        self.engine = _engine(engine)  # "c": the compiled core runs the steps; "numba": the numba kernels
        self.threads = _threads() if parallel else 1  # the core's threads (numba's are numba.set_num_threads')
        self._run = run_cars if parallel else run_cars_serial
        self._actions = np.zeros((n, max(len(config.action_inputs), 1)))  # the core reads the actions from here
        self._bind()

    def _bind(self) -> None:
        """The core's view of the arrays (``native.cars_struct``) and the addresses a step of every car passes,
        checked once, here; None on numba."""
        self._struct = self._step_args = None
        if self.engine == "c":
            self._struct = N.cars_struct(self.arrays)
            self._step_args = (ctypes.addressof(self._struct), self.all_cars.ctypes.data, self.n,
                               self._actions.ctypes.data, self._actions.shape[1], 0, 0, 0, 0)

    def __getstate__(self):  # a pickle (an env's copy, a SubprocVecEnv) keeps the arrays, not their addresses
        state = self.__dict__.copy()
        state["_struct"] = state["_step_args"] = None
        return state

    def __setstate__(self, state):
        self.__dict__.update(state)
        if self.engine == "c" and N.ENGINE != "c":  # unpickled where the core is not used: numba steps the cars
            self.engine = "numba"
        self._bind()

    def set_road(self, i: int, road) -> None:
        """Car i drives ``road`` (a ``Road``) from now on."""
        old = self.roads[i]
        self.roads[i] = road
        S = self.arrays
        a, b = S.off[i], S.off[i + 1]
        if old is not None and road.knots.size == b - a:
            S.knots[a:b], S.z[a:b], S.dz[a:b] = road.knots, road.z, road.dz
            return
        S.off[1:] = np.cumsum([0 if r is None else r.knots.size for r in self.roads])
        roads = [r for r in self.roads if r is not None]
        self.arrays = S._replace(knots=np.concatenate([r.knots for r in roads]),
                                 z=np.concatenate([r.z for r in roads]), dz=np.concatenate([r.dz for r in roads]))
        if self._struct is not None:  # the core's pointers follow the new tables (the struct keeps its address)
            fresh = N.cars_struct(self.arrays)
            ctypes.memmove(ctypes.addressof(self._struct), ctypes.addressof(fresh), ctypes.sizeof(fresh))

    def road_arrays(self, i: int):
        """Car i's road table: knots [m], heights [m] and slopes [-]."""
        S = self.arrays
        a, b = S.off[i], S.off[i + 1]
        return S.knots[a:b], S.z[a:b], S.dz[a:b]

    def set_interval(self, dt: float) -> None:
        """The control interval [s] of the next steps (a replay's sub-steps)."""
        self.arrays.CFG[CF_DT] = dt

    def place(self, i: int, x0, speed: float, x_end: float, norm, cmd, last, params_row=None) -> None:
        """Put car i at rest at the start of its road (``set_road`` first): state, speed [m/s], end of the
        episode [m], reward normalisers (``rewards.Normalisers``), held commands (layout.ACTIONS) and the action
        they are."""
        S, road = self.arrays, self.roads[i]
        if params_row is not None:
            S.P[i] = params_row
        S.X[i] = x0
        S.Q[i] = S.LQ[i] = 0.0
        S.CMD[i] = cmd
        S.LAST[i, : len(last)] = last
        S.US[i] = 0.0
        S.ST[i] = 0.0
        S.ST[i, F.ST_HMIN] = np.inf
        S.SC[i] = 0.0
        S.SC[i, SC_H] = F.H_START
        S.SC[i, SC_SPEED], S.SC[i, SC_XSTART], S.SC[i, SC_XEND] = speed, road.x_start, x_end
        S.SC[i, SC_PROAD], S.SC[i, SC_APASS] = norm.road_power, norm.passive_accel

    def start(self, cars: np.ndarray, n_w: np.ndarray, t_w: np.ndarray) -> np.ndarray:
        """Warm the given cars up (in one compiled call); True where the solver got through."""
        ok = np.zeros(cars.size, dtype=np.bool_)
        if self._struct is not None:
            N.run_cars(self._struct, np.ascontiguousarray(cars, dtype=np.int64), _NO_ACTION,
                       np.ascontiguousarray(n_w, dtype=np.int64), np.ascontiguousarray(t_w, dtype=np.float64), ok, True,
                       self.threads)
        else:
            self._run(cars, _NO_ACTION, n_w, t_w, ok, *self.arrays)
        return ok

    def step(self, cars: np.ndarray, actions: np.ndarray) -> None:
        """One control step of the given cars (in one compiled call); results in OBS and INFO. ``actions`` has a
        row for every car of the batch, car i's in row i, whichever cars step (the kernel reads row i
        unchecked: a shorter array would be read past its end)."""
        if actions.shape[0] != self.n:
            raise ValueError(f"actions has {actions.shape[0]} rows; the batch has {self.n} cars, one row each "
                             "(car i's in row i, whichever cars step)")
        if self._struct is not None:
            if actions.shape != self._actions.shape:
                raise ValueError(f"actions has shape {actions.shape}; the batch takes {self._actions.shape}")
            self._actions[...] = actions
            if cars is self.all_cars:
                N.CORE.run_cars(*self._step_args, self.threads)
            else:
                N.run_cars(self._struct, np.ascontiguousarray(cars, dtype=np.int64), self._actions, *_NO_START, False,
                           self.threads)
        else:
            self._run(cars, actions, *_NO_START, *self.arrays)

    # The parts of a step, for the reference solver's path (the env drives the interval itself): on the core where
    # the batch runs on it, else the numba kernels
    def apply_action(self, i: int, actions: np.ndarray) -> None:
        """Car i's action (row i of ``actions``) clipped and mapped onto its held commands (``apply_action``)."""
        if self._struct is not None:
            N.car_part(self._struct, "apply_action", i, np.ascontiguousarray(actions, dtype=np.float64))
        else:
            apply_action(i, actions, self.arrays)

    def finish(self, i: int, failed: bool) -> None:
        """After car i's interval: its observation, reward, termination and info (``finish``)."""
        if self._struct is not None:
            N.car_part(self._struct, "finish", i, failed=failed)
        else:
            finish(i, failed, self.arrays, *self.road_arrays(i))

    def begin(self, i: int) -> None:
        """Car i's episode begins where it stands: zero integrals, the ledger's start and the first observation
        (``car_start`` with no warm-up interval)."""
        if self._struct is not None:
            N.car_part(self._struct, "begin", i)
        else:
            car_start(i, 0, 0.0, self.arrays)


for _name in CarArrays._fields:  # each array read by name: cars.X is cars.arrays.X (read-only)
    setattr(Cars, _name, property(lambda self, _n=_name: getattr(self.arrays, _n), doc=f"``arrays.{_name}``"))
del _name


def make_cars(config: CarConfig, n: int, params_row: np.ndarray, parallel: bool = True,
              engine: str | None = None) -> Cars:
    """A batch of ``n`` cars of one configuration (``CarConfig``) and packed parameters (``model.pack``), each
    at rest on no road yet (``Cars.set_road`` and ``Cars.place`` put it on one). ``parallel``: its steps run on
    the machine's cores (a batch) or serially (one car: no thread start per step). ``engine``: ``"c"`` (the
    compiled core), ``"numba"`` or None (``native.ENGINE``, the core where it is built)."""
    engine = _engine(engine)
    if engine == "numba":  # the batch loop compiles on a batch's first use, not on a single env's
        warm_up(parallel=parallel, numba=True)
    return Cars(int(n), config, params_row, parallel, engine)


def _engine(engine: str | None) -> str:
    if engine is None:
        return N.ENGINE
    V.choice("engine", engine, N.ENGINES)
    if engine == "c" and N.ENGINE != "c":
        raise ValueError(f"engine = 'c' is not available here: {N.WHY_NUMBA}")
    return engine


def _threads() -> int:
    """The threads a batch runs on: numba's setting (``NUMBA_NUM_THREADS``, by default the machine's cores)."""
    from numba.core import config

    return int(config.NUMBA_NUM_THREADS)


_WARM = {"serial": False, "parallel": False, "busy": False}


def warm_up(parallel: bool = False, numba: bool = False) -> None:
    """Compile (or load from numba's cache) every numba kernel the single env and ``simulate`` call, and with
    ``parallel`` the batch loop (``run_cars``: a sixth of the compile, which a single env never runs), once
    per process and under ``_jitcache.compile_lock``, so that processes starting together never compile the
    cache at once. It drives a car of its own on a flat road (no env, no ``simulate``). With the compiled core
    (``native.ENGINE == "c"``) nothing needs them: it returns at once unless ``numba`` asks for them (as
    ``make_cars(..., engine="numba")`` does)."""
    if N.ENGINE == "c" and not numba:
        return
    parts = [part for part in ("serial", "parallel")[: 2 if parallel else 1] if not _WARM[part]]
    if _WARM["busy"] or not parts:
        return
    from ._jitcache import compile_lock
    from .params import RHESParams
    from .rewards import Normalisers, RewardSpec
    from .road import Road

    _WARM["busy"] = True
    notice = _CompileNotice()
    try:
        with compile_lock():
            p = M.pack(RHESParams(), "rhes")
            road = Road.flat(2.0)
            x0 = M.rest_state(p, 0.0)
            # any valid settings compile the same kernels; these drive one car on the load alone
            config = CarConfig(dt=0.01, rtol=1e-3, load_range=(2.0, 500.0), actuation_power=0.0,
                               reward=tuple(RewardSpec().as_vector().tolist()), action_inputs=("load",),
                               sensors=L.SENSOR_FIELDS.names, sensor_scales=tuple(s for _, s, _ in L.FULL_SENSORS),
                               preview=(0.0, 0), opening_exponent=1.0, settle=True)
            for part in parts:
                cars = make_cars(config, 1, p, part == "parallel", engine="numba")
                cars.set_road(0, road)
                cars.place(0, x0, 10.0, 1.5, Normalisers(1.0, 1.0, "warm-up"), (20.0, 1.0, 0.0), (0.0,))
                cars.start(cars.all_cars, np.array([1]), np.array([0.01]))
                cars.step(cars.all_cars, np.zeros((1, 1)))
                if part == "serial":
                    _warm_python_calls(cars, p, road, x0)
                _WARM[part] = True
    finally:
        _WARM["busy"] = False
        notice.close()


def _warm_python_calls(cars: Cars, p: np.ndarray, road, x0: np.ndarray) -> None:
    """The kernels Python calls itself: the reference solver's path, ``simulate`` and the solvers."""
    S, track = cars.arrays, cars.road_arrays(0)
    apply_action(0, np.zeros((1, 1)), S)
    finish(0, False, S, *track)
    car_start(0, 0, 0.0, S)
    sol = F.FastSolver(p, road, 10.0)
    sol.reset(x0)
    sol.advance_many(np.array([0.001, 0.002]), 20.0, 1.0, 0.0)
    u, out = np.zeros(M.N_INPUT), np.empty(M.N_OUT)
    scratch, stored = np.empty(M.OUTPUTS_SCRATCH), np.empty(M.N_STORED)
    u[:] = road_inputs(0.0, *track, road.x_start, 10.0) + (20.0, 1.0, 0.0)
    M.outputs(sol.x, u, p, out, scratch)
    M.stored_energy(sol.x, 0.0, p, stored)


class _CompileNotice:
    """A line on stderr when the warm-up takes long (a fresh install or a changed source compiles every kernel,
    a cached one loads in about a second), and one when it is done, so a first ``gym.make`` never sits silent."""

    AFTER = 3.0  # [s] of warm-up before the notice shows

    def __init__(self):
        import threading
        import time

        self._t0, self._shown = time.perf_counter(), False
        self._timer = threading.Timer(self.AFTER, self._show)
        self._timer.daemon = True
        self._timer.start()

    def _show(self):
        import sys

        self._shown = True
        why = N.WHY_NUMBA or "engine='numba' asked for"
        print(f"rhes_gym: compiling the solver and the engine (numba, once per install, then cached; the compiled "
              f"core is not used: {why}) ...", file=sys.stderr, flush=True)

    def close(self):
        import sys
        import time

        self._timer.cancel()
        if self._shown:
            print(f"rhes_gym: compiled in {time.perf_counter() - self._t0:.0f} s", file=sys.stderr, flush=True)


def __getattr__(name):
    """The column constants (I_*, SC_*, CF_*, IC_*, T_*, N_*) lived here before rhes-gym 0.6.0: read from
    ``rhes_gym.layout`` with a deprecation warning, for one release."""
    if hasattr(L, name) and name.split("_")[0] in ("I", "SC", "CF", "IC", "T", "N"):
        import warnings

        warnings.warn(f"rhes_gym.engine.{name} moved to rhes_gym.layout.{name}", DeprecationWarning, stacklevel=2)
        return getattr(L, name)
    raise AttributeError(f"module 'rhes_gym.engine' has no attribute {name!r}")
