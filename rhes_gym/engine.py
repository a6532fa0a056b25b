"""The env's engine: every car's state in arrays and its control step in compiled code.

One ``Cars`` holds any number of cars (the single env is one, the batched env many): their states, inputs,
energy integrals, roads and results as arrays with one row per car. A control step of a car maps its
action onto the commands, advances the fast solver over the interval (``solvers.fast.interval``) and then,
in ``finish``, builds the observation, the reward terms and their combination (``rewards``), the
termination, the ledger at an episode's end and the info values; ``step_cars`` runs it for many cars in one
call, on the machine's cores (numba ``prange``; the serial twin ``step_cars_serial`` serves the single env).
Both call the same ``car_step``, so car i of a batch and a single env driven alike give the same numbers, to
the bit. The Python side resets cars (roads, normalisers, rest state) and reads the results.

Rows of the arrays: ``X`` state (model.STATE_NAMES), ``Q`` the step's integrals, ``LQ`` the episode's,
``L0`` stored energies at the episode's start, ``CMD`` load [ohm], valve, bypass, ``LAST`` the last action,
``US`` the solver's held inputs, ``SC`` scalars (SC_*), ``ST`` solver statistics (fast.ST_*), ``P`` packed
parameters (a row per car: a batch may randomise its cars). ``CFG`` and ``ICFG`` are the shared settings.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from . import model as M
from .rewards import N_SPEC, S_PEN, combine_kernel, terms_kernel
from .road import hermite, road_inputs
from .solvers import fast as F

NS, NQ = M.N_STATE, M.N_QUAD

# Per-car scalars (columns of SC)
SC_T, SC_H, SC_SPEED, SC_XSTART, SC_XEND, SC_PROAD, SC_APASS, SC_DONE = range(8)
N_SC = 8

# Results of a step (columns of INFO)
(I_REWARD, I_T_POWER, I_T_COMFORT, I_T_TRAVEL, I_T_END, I_EXCESS, I_POWER, I_REGEN, I_ACC_RMS, I_FORCE, I_TYRE,
 I_TRAVEL, I_PEN, I_LOAD, I_VALVE, I_BYPASS, I_PROAD, I_APASS, I_SPEED, I_XPOS, I_TIME, I_CODE, I_TRUNC,
 I_LED_ROAD, I_LED_REGEN, I_LED_RES, I_LED_REL, I_ACC) = range(28)
N_INFO = 28

# Why an episode terminated (INFO[:, I_CODE])
T_NONE, T_SOLVER, T_NONFINITE, T_PRESSURE, T_IMPACT = range(5)

# Per-car scratch (columns of ES): inputs, outputs, reward terms, stored energies, model.outputs' scratch
ES_U, ES_OUT, ES_TERMS, ES_STORED = 0, M.N_INPUT, M.N_INPUT + M.N_OUT, M.N_INPUT + M.N_OUT + 4
ES_MODEL = ES_STORED + M.N_STORED
N_ES = ES_MODEL + M.OUTPUTS_SCRATCH

# Shared float settings (CFG): interval, tolerance, action map, validity, reward spec, observation scales
CF_DT, CF_RTOL, CF_HMAX, CF_LO, CF_HI, CF_ACT_POWER, CF_PMAX, CF_CLIP, CF_SPEED_SCALE = range(9)
CF_SPEC = 9  # + the N_SPEC slots of rewards.RewardSpec.as_vector
CF_SCALE = CF_SPEC + N_SPEC  # + k: the scale of the k-th observed sensor
N_SENSORS = 11  # rhes_gym.env.FULL_SENSORS
CF_PREV_DIST = CF_SCALE + N_SENSORS  # [m] how far the road preview reaches ahead of the wheel
CF_PREV_SCALE = CF_PREV_DIST + 1  # [m] the preview heights' scale
CF_OPEN_EXP = CF_PREV_SCALE + 1  # [-] the openings' curve: opening = ((a + 1) / 2) ** CF_OPEN_EXP
CF_SETTLE = CF_OPEN_EXP + 1  # 1: a load jump's electrical transient as a closed-form layer (fast.settle_current)
N_CFG = CF_SETTLE + 1
# Shared int settings (ICFG): the action's inputs (0 load, 1 valve, 2 bypass) and the observed sensors
IC_NACT, IC_NSENS, IC_VALVE_ACT, IC_BYPASS_ACT = range(4)
IC_ACT = 4  # + j, 3 slots
IC_SENS = IC_ACT + 3  # + k, N_SENSORS slots
IC_NPREV = IC_SENS + N_SENSORS  # points of the road preview (0: none)
N_ICFG = IC_NPREV + 1


@njit(cache=True, error_model="numpy")
def apply_action(i, A, CMD, LAST, CFG, ICFG):
    """Clip car i's action to [-1, 1] and map it onto its commands: the load on a log scale over
    [CF_LO, CF_HI] ohm, the openings as ((a + 1) / 2) ** CF_OPEN_EXP over [0, 1] (linear at 1)."""
    lo, hi = CFG[CF_LO], CFG[CF_HI]
    for j in range(ICFG[IC_NACT]):
        v = A[i, j]
        v = -1.0 if v < -1.0 else (1.0 if v > 1.0 else v)  # documented: out-of-range actions are clipped
        LAST[i, j] = v
        inp = ICFG[IC_ACT + j]
        if inp == 0:
            CMD[i, 0] = lo * (hi / lo) ** ((v + 1.0) / 2.0)
        else:
            CMD[i, inp] = ((v + 1.0) / 2.0) ** CFG[CF_OPEN_EXP]


@njit(cache=True, error_model="numpy")
def observe(i, X, CMD, LAST, SC, P, knots, z, dz, CFG, ICFG, OBS, ES):
    """Car i's physical outputs (``model.outputs``, into its ES_OUT scratch) and its observation row: the chosen
    sensors over their scales, the last action, the speed, and the road preview (the heights of the road's
    own table at IC_NPREV points evenly up to CF_PREV_DIST ahead of the wheel, relative to the height under
    it, over CF_PREV_SCALE; held at the table's last height beyond its end); clipped to +-CF_CLIP (NaN, only
    outside the model's validity where the step terminates, maps to +CF_CLIP)."""
    x, speed = X[i], SC[i, SC_SPEED]
    u, out = ES[i, ES_U : ES_U + M.N_INPUT], ES[i, ES_OUT : ES_OUT + M.N_OUT]
    u[M.U_W], u[M.U_WD], u[M.U_WDD] = road_inputs(SC[i, SC_T], knots, z, dz, SC[i, SC_XSTART], speed)
    u[M.U_RL], u[M.U_VALVE], u[M.U_BYPASS] = CMD[i, 0], CMD[i, 1], CMD[i, 2]
    M.outputs(x, u, P[i], out, ES[i, ES_MODEL:])
    pr = P[i, M.P_PR]
    raw = (out[M.O_TRAVEL], x[M.V_S] - x[M.V_US], x[M.V_S], x[M.V_US], out[M.O_ACC], out[M.O_PA] - pr,
           out[M.O_PB] - pr, out[M.O_PM] - pr, out[M.O_PAC] - pr, x[M.OMEGA], x[M.CURRENT])  # FULL_SENSORS
    obs = OBS[i]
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


@njit(cache=True, error_model="numpy")
def _ledger(i, X, LQ, L0, SC, P, knots, z, dz, INFO, ES):
    """The episode's energy ledger at its end: road work, regenerated, and the residual of road work =
    regenerated + losses + change of stored energy, also over the episode's energy scale (the largest of
    |road work|, regenerated plus losses, and the stored energy's swing: in a long episode the road work,
    in one an impact cut short the car's energy may have swung more than the road did net work)."""
    w = road_inputs(SC[i, SC_T], knots, z, dz, SC[i, SC_XSTART], SC[i, SC_SPEED])[0]
    stored = ES[i, ES_STORED : ES_STORED + M.N_STORED]
    M.stored_energy(X[i], w, P[i], stored)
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
    INFO[i, I_LED_ROAD], INFO[i, I_LED_REGEN], INFO[i, I_LED_RES] = road, LQ[i, M.E_REGEN], residual
    INFO[i, I_LED_REL] = residual / scale if scale > 0.0 else 0.0


@njit(cache=True, error_model="numpy")
def finish(i, failed, X, Q, LQ, L0, CMD, LAST, SC, ST, P, knots, z, dz, CFG, ICFG, OBS, INFO, ES):
    """After car i's interval: observation, reward terms and reward, termination, truncation, ledger, info."""
    observe(i, X, CMD, LAST, SC, P, knots, z, dz, CFG, ICFG, OBS, ES)
    out = ES[i, ES_OUT : ES_OUT + M.N_OUT]
    dt = CFG[CF_DT]
    valve = CMD[i, 1] if ICFG[IC_VALVE_ACT] else 0.0
    bypass = CMD[i, 2] if ICFG[IC_BYPASS_ACT] else 0.0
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
        elif code == T_NONE and pen > P[i, M.P_HARD]:
            code = T_IMPACT
    spec = CFG[CF_SPEC : CF_SPEC + N_SPEC]
    terms = ES[i, ES_TERMS : ES_TERMS + 4]
    terms_kernel(power, accel_ms, out[M.O_TRAVEL], code == T_IMPACT, SC[i, SC_PROAD], SC[i, SC_APASS], spec[S_PEN],
                 terms)
    reward, excess = combine_kernel(terms, spec)
    x_pos = SC[i, SC_XSTART] + SC[i, SC_SPEED] * SC[i, SC_T]
    trunc = code == T_NONE and x_pos >= SC[i, SC_XEND] - 1e-9
    for r in range(NQ):
        LQ[i, r] += Q[i, r]
    row = INFO[i]
    row[I_REWARD], row[I_T_POWER], row[I_T_COMFORT], row[I_T_TRAVEL] = reward, terms[0], terms[1], terms[2]
    row[I_T_END], row[I_EXCESS], row[I_POWER], row[I_REGEN] = terms[3], -excess, power, Q[i, M.E_REGEN] / dt
    row[I_ACC_RMS], row[I_FORCE], row[I_TYRE], row[I_TRAVEL] = math.sqrt(accel_ms), out[M.O_FORCE], out[M.O_TYRE], out[M.O_TRAVEL]
    row[I_PEN], row[I_LOAD], row[I_VALVE], row[I_BYPASS] = pen, CMD[i, 0], CMD[i, 1], CMD[i, 2]
    row[I_PROAD], row[I_APASS], row[I_SPEED], row[I_XPOS] = SC[i, SC_PROAD], SC[i, SC_APASS], SC[i, SC_SPEED], x_pos
    row[I_TIME], row[I_CODE], row[I_TRUNC], row[I_ACC] = SC[i, SC_T], code, 1.0 if trunc else 0.0, out[M.O_ACC]
    if code != T_NONE or trunc:
        _ledger(i, X, LQ, L0, SC, P, knots, z, dz, INFO, ES)
        SC[i, SC_DONE] = 1.0


@njit(cache=True, error_model="numpy")
def car_step(i, X, Q, LQ, L0, CMD, LAST, US, SC, ST, P, knots, z, dz, off, CFG, ICFG, A, OBS, INFO, WS, PIV, ES):
    """One control step of car i: the action, the interval, then ``finish``."""
    apply_action(i, A, CMD, LAST, CFG, ICFG)
    t0 = SC[i, SC_T]
    t1 = t0 + CFG[CF_DT]
    for r in range(NQ):
        Q[i, r] = 0.0
    a, b = off[i], off[i + 1]
    h = F.interval(X[i], Q[i], US[i], P[i], knots[a:b], z[a:b], dz[a:b], SC[i, SC_XSTART], SC[i, SC_SPEED], t0, t1,
                   SC[i, SC_H], CMD[i, 0], CMD[i, 1], CMD[i, 2], CFG[CF_RTOL], ST[i], CFG[CF_HMAX], WS[i], PIV[i],
                   CFG[CF_SETTLE] > 0.5)
    if h >= 0.0:
        SC[i, SC_H] = h
    SC[i, SC_T] = t1
    finish(i, h < 0.0, X, Q, LQ, L0, CMD, LAST, SC, ST, P, knots[a:b], z[a:b], dz[a:b], CFG, ICFG, OBS, INFO, ES)


@njit(cache=True, error_model="numpy")
def car_start(i, n_w, t_w, X, Q, LQ, L0, CMD, LAST, US, SC, ST, P, knots, z, dz, off, CFG, ICFG, OBS, WS, PIV, ES):
    """Car i's warm-up: ``n_w`` intervals of ``t_w / n_w`` [s] at the held commands from its rest state,
    then the episode's ledger starts and the first observation is built. False if the solver failed."""
    a, b = off[i], off[i + 1]
    for k in range(n_w):
        t1 = (k + 1) * t_w / n_w
        h = F.interval(X[i], Q[i], US[i], P[i], knots[a:b], z[a:b], dz[a:b], SC[i, SC_XSTART], SC[i, SC_SPEED],
                       SC[i, SC_T], t1, SC[i, SC_H], CMD[i, 0], CMD[i, 1], CMD[i, 2], CFG[CF_RTOL], ST[i],
                       CFG[CF_HMAX], WS[i], PIV[i], CFG[CF_SETTLE] > 0.5)
        if h < 0.0:
            return False
        SC[i, SC_H] = h
        SC[i, SC_T] = t1
    for r in range(NQ):
        Q[i, r] = 0.0
        LQ[i, r] = 0.0
    ST[i, F.ST_MAXPEN] = 0.0
    w = road_inputs(SC[i, SC_T], knots[a:b], z[a:b], dz[a:b], SC[i, SC_XSTART], SC[i, SC_SPEED])[0]
    M.stored_energy(X[i], w, P[i], L0[i])
    observe(i, X, CMD, LAST, SC, P, knots[a:b], z[a:b], dz[a:b], CFG, ICFG, OBS, ES)
    SC[i, SC_DONE] = 0.0
    return True


# Each loop twice, on the machine's cores (a batch) and serial (one car: no thread start per step). They are
# separate functions, not one function compiled twice: numba's cache keys an entry by the function, so two
# dispatchers of one function would load each other's compiled code (a parallel loop would run serially).
@njit(cache=True, error_model="numpy", parallel=True)
def step_cars(cars, X, Q, LQ, L0, CMD, LAST, US, SC, ST, P, knots, z, dz, off, CFG, ICFG, A, OBS, INFO, WS, PIV, ES):
    for k in prange(cars.size):
        car_step(cars[k], X, Q, LQ, L0, CMD, LAST, US, SC, ST, P, knots, z, dz, off, CFG, ICFG, A, OBS, INFO, WS, PIV, ES)


@njit(cache=True, error_model="numpy")
def step_cars_serial(cars, X, Q, LQ, L0, CMD, LAST, US, SC, ST, P, knots, z, dz, off, CFG, ICFG, A, OBS, INFO, WS, PIV,
                     ES):
    for k in range(cars.size):
        car_step(cars[k], X, Q, LQ, L0, CMD, LAST, US, SC, ST, P, knots, z, dz, off, CFG, ICFG, A, OBS, INFO, WS, PIV, ES)


@njit(cache=True, error_model="numpy", parallel=True)
def start_cars(cars, n_w, t_w, ok, X, Q, LQ, L0, CMD, LAST, US, SC, ST, P, knots, z, dz, off, CFG, ICFG, OBS, WS, PIV,
               ES):
    for k in prange(cars.size):
        ok[k] = car_start(cars[k], n_w[k], t_w[k], X, Q, LQ, L0, CMD, LAST, US, SC, ST, P, knots, z, dz, off, CFG, ICFG,
                          OBS, WS, PIV, ES)


@njit(cache=True, error_model="numpy")
def start_cars_serial(cars, n_w, t_w, ok, X, Q, LQ, L0, CMD, LAST, US, SC, ST, P, knots, z, dz, off, CFG, ICFG, OBS, WS,
                      PIV, ES):
    for k in range(cars.size):
        ok[k] = car_start(cars[k], n_w[k], t_w[k], X, Q, LQ, L0, CMD, LAST, US, SC, ST, P, knots, z, dz, off, CFG, ICFG,
                          OBS, WS, PIV, ES)


class Cars:
    """The state of ``n`` cars and their roads, and the calls that start and step them.

    The roads' tables are kept concatenated (``knots``, ``z``, ``dz``, car i's in ``off[i]:off[i + 1]``),
    rebuilt only when a car's new road has another table size."""

    def __init__(self, n: int, n_act: int, n_obs: int, cfg: np.ndarray, icfg: np.ndarray, p_row: np.ndarray,
                 parallel: bool):
        self.n = n
        self.X, self.Q, self.LQ = np.zeros((n, NS)), np.zeros((n, NQ)), np.zeros((n, NQ))
        self.L0, self.CMD, self.LAST = np.zeros((n, M.N_STORED)), np.zeros((n, 3)), np.zeros((n, max(n_act, 1)))
        self.US, self.SC, self.ST = np.zeros((n, M.N_INPUT)), np.zeros((n, N_SC)), np.zeros((n, F.N_STATS))
        self.P = np.repeat(np.asarray(p_row, dtype=float)[None, :], n, axis=0)
        self.OBS, self.INFO = np.zeros((n, n_obs)), np.zeros((n, N_INFO))
        self.WS, self.PIV = F.workspace(n)
        self.ES = np.zeros((n, N_ES))
        self.CFG, self.ICFG = np.ascontiguousarray(cfg, dtype=float), np.ascontiguousarray(icfg, dtype=np.int64)
        self.roads = [None] * n
        self.knots = self.z = self.dz = np.zeros(0)
        self.off = np.zeros(n + 1, dtype=np.int64)
        self.all_cars = np.arange(n, dtype=np.int64)
        self._step = step_cars if parallel else step_cars_serial
        self._start = start_cars if parallel else start_cars_serial

    def set_road(self, i: int, road) -> None:
        """Car i drives ``road`` (a ``Road``) from now on."""
        old = self.roads[i]
        self.roads[i] = road
        a, b = self.off[i], self.off[i + 1]
        if old is not None and road.knots.size == b - a:
            self.knots[a:b], self.z[a:b], self.dz[a:b] = road.knots, road.z, road.dz
            return
        self.off[1:] = np.cumsum([0 if r is None else r.knots.size for r in self.roads])
        self.knots = np.concatenate([r.knots for r in self.roads if r is not None])
        self.z = np.concatenate([r.z for r in self.roads if r is not None])
        self.dz = np.concatenate([r.dz for r in self.roads if r is not None])

    def road_arrays(self, i: int):
        a, b = self.off[i], self.off[i + 1]
        return self.knots[a:b], self.z[a:b], self.dz[a:b]

    def place(self, i: int, x0, speed: float, x_end: float, norm, cmd, last, params_row=None) -> None:
        """Put car i at rest at the start of its road (``set_road`` first): state, speed [m/s], end of the
        episode [m], reward normalisers, held commands and the action they are."""
        road = self.roads[i]
        if params_row is not None:
            self.P[i] = params_row
        self.X[i] = x0
        self.Q[i] = self.LQ[i] = 0.0
        self.CMD[i] = cmd
        self.LAST[i, : len(last)] = last
        self.US[i] = 0.0
        self.ST[i] = 0.0
        self.ST[i, F.ST_HMIN] = np.inf
        self.SC[i] = 0.0
        self.SC[i, SC_H] = F.H_START
        self.SC[i, SC_SPEED], self.SC[i, SC_XSTART], self.SC[i, SC_XEND] = speed, road.x_start, x_end
        self.SC[i, SC_PROAD], self.SC[i, SC_APASS] = norm.road_power, norm.passive_accel

    def start(self, cars: np.ndarray, n_w: np.ndarray, t_w: np.ndarray) -> np.ndarray:
        """Warm the given cars up (in one compiled call); True where the solver got through."""
        ok = np.zeros(cars.size, dtype=np.bool_)
        self._start(cars, n_w, t_w, ok, self.X, self.Q, self.LQ, self.L0, self.CMD, self.LAST, self.US, self.SC,
                    self.ST, self.P, self.knots, self.z, self.dz, self.off, self.CFG, self.ICFG, self.OBS, self.WS,
                    self.PIV, self.ES)
        return ok

    def step(self, cars: np.ndarray, actions: np.ndarray) -> None:
        """One control step of the given cars (in one compiled call); results in OBS and INFO. ``actions`` has a
        row for every car of the batch, car i's in row i, whichever cars step (the kernel reads row i
        unchecked: a shorter array would be read past its end)."""
        if actions.shape[0] != self.n:
            raise ValueError(f"actions has {actions.shape[0]} rows; the batch has {self.n} cars, one row each "
                             "(car i's in row i, whichever cars step)")
        self._step(cars, self.X, self.Q, self.LQ, self.L0, self.CMD, self.LAST, self.US, self.SC, self.ST, self.P,
                   self.knots, self.z, self.dz, self.off, self.CFG, self.ICFG, actions, self.OBS, self.INFO, self.WS,
                   self.PIV, self.ES)


_WARM = {"done": False, "busy": False}


def warm_up() -> None:
    """Compile (or load from numba's cache) every kernel the envs and ``simulate`` call, once per process and
    under ``_jitcache.compile_lock``, so that processes starting together never compile the cache at once."""
    if _WARM["done"] or _WARM["busy"]:
        return
    from ._jitcache import compile_lock
    from .env import Episode, RHESEnv
    from .params import RHESParams
    from .rewards import Normalisers
    from .road import Road
    from .simulate import simulate

    _WARM["busy"] = True
    try:
        with compile_lock():
            env = RHESEnv()
            cfg, icfg = env.engine_config()
            road = Road.flat(2.0)
            for parallel in (False, True):
                cars = Cars(1, 1, len(env.observation_names), cfg, icfg, env._p, parallel)
                env.place_car(cars, 0, Episode(10.0, road, "flat", Normalisers(1.0, 1.0, "warm-up"), 1.5))
                cars.start(cars.all_cars, np.array([1]), np.array([0.01]))
                cars.step(cars.all_cars, np.zeros((1, 1)))
            apply_action(0, np.zeros((1, 1)), cars.CMD, cars.LAST, cars.CFG, cars.ICFG)
            finish(0, False, cars.X, cars.Q, cars.LQ, cars.L0, cars.CMD, cars.LAST, cars.SC, cars.ST, cars.P,
                   cars.knots, cars.z, cars.dz, cars.CFG, cars.ICFG, cars.OBS, cars.INFO, cars.ES)
            car_start(0, 0, 0.0, cars.X, cars.Q, cars.LQ, cars.L0, cars.CMD, cars.LAST, cars.US, cars.SC, cars.ST,
                      cars.P, cars.knots, cars.z, cars.dz, cars.off, cars.CFG, cars.ICFG, cars.OBS, cars.WS, cars.PIV,
                      cars.ES)
            simulate(RHESParams(), Road.flat(1.0), 10.0, 20.0, duration=0.01, solver="fast")
        _WARM["done"] = True
    finally:
        _WARM["busy"] = False
