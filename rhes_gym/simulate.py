"""``simulate``: drive the RHES (or the passive damper) over a road and return a ``Trajectory``.

Inputs that a controller would set (load, accumulator valve, bypass) are a constant or a callable of time;
a callable is sampled at the start of every control interval (10 ms by default, the env's) and held, so a
controller's schedule replays offline exactly as the env applied it.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from . import kernels as K
from . import model as M
from . import validation as V
from .params import RHESParams
from .road import Road
from .solvers import make_solver

SPEED_MAX = 60.0  # [m/s]
MAX_SAMPLES = 2e6  # the work limit of one run's samples (22 quantities each: 350 MB; 2000 s at 1 ms)

SAMPLE_FIELDS = (
    ("t", "s"), ("w", "m"), ("x_s", "m"), ("v_s", "m/s"), ("x_us", "m"), ("v_us", "m/s"), ("a_s", "m/s^2"),
    ("travel", "m"), ("p_a", "Pa"), ("p_b", "Pa"), ("p_m", "Pa"), ("p_ac", "Pa"), ("v_acf", "m^3"),
    ("omega", "rad/s"), ("current", "A"), ("damping_force", "N"), ("power", "W"), ("tyre_load", "N"),
    ("load", "ohm"), ("valve", "-"), ("bypass", "-"), ("penetration", "m"),
)


@dataclass
class Trajectory:
    """Samples of one run (arrays named as ``SAMPLE_FIELDS``, SI units) and its energy ledger.

    ``damping_force`` is the suspension force beyond its static value, positive when it resists extension
    (F_h - F_h0 for the RHES, c dX/dt for the passive damper). ``tyre_load`` is the dynamic tyre load
    F_t - (m_s + m_us) g. ``power`` is the regenerated power I^2 R_L (eq. 33).
    """

    data: dict
    energy: dict
    damper: str
    solver: str
    speed: float
    road_power_bound_w: float | None
    stats: dict = field(default_factory=dict)
    wall_time_s: float = 0.0
    integrals: dict = field(default_factory=dict)  # time integrals of a_s^2 [m^2/s^3] and tyre load^2 [N^2 s]

    def __getattr__(self, name):
        data = self.__dict__.get("data")
        if data is not None and name in data:
            return data[name]
        raise AttributeError(name)

    @property
    def duration(self) -> float:
        """Simulated time [s]."""
        return float(self.data["t"][-1] - self.data["t"][0])

    def summary(self) -> dict:
        """Scalar results: powers in W, accelerations in m/s^2, forces in N, travel in m, energies in J."""
        d = self.data
        t = d["t"]
        dur = self.duration

        def mean(a):
            return float(np.trapezoid(a, t) / dur) if dur > 0 else float(a[0])

        def rms(a):
            return math.sqrt(max(mean(a * a), 0.0))

        road = self.energy["road_work"]
        out = {
            "duration_s": dur,
            "mean_power_w": self.energy["regenerated"] / dur if dur > 0 else 0.0,
            "peak_power_w": float(np.max(d["power"])),
            # exact time integrals from the solver where it provides them, else the samples
            "rms_body_accel_mps2": math.sqrt(self.integrals["body_accel_sq"] / dur) if self.integrals else rms(d["a_s"]),
            "mean_abs_damping_force_n": mean(np.abs(d["damping_force"])),
            "rms_travel_m": rms(d["travel"] - d["travel"][0]),
            "rms_dynamic_tyre_load_n": (
                math.sqrt(self.integrals["tyre_load_sq"] / dur) if self.integrals else rms(d["tyre_load"])
            ),
            "max_penetration_m": float(np.max(d["penetration"])),
            "road_work_j": road,
            "road_power_w": road / dur if dur > 0 else 0.0,
            "regenerated_j": self.energy["regenerated"],
            "harvest_share": self.energy["regenerated"] / road if road > 0 else 0.0,
            "ledger_residual_j": self.energy["residual"],
            "ledger_residual_rel": self.energy["residual"] / road if road > 0 else abs(self.energy["residual"]),
        }
        fs = 1.0 / (t[1] - t[0]) if t.size > 1 else 0.0
        if fs > 2 * 100.0 and t.size > 2:  # ISO 2631-1 W_k reaches 100 Hz: needs samples faster than 200 Hz
            from .comfort import wk_weighted_rms

            out["wk_rms_body_accel_mps2"] = wk_weighted_rms(d["a_s"], fs)
        if self.road_power_bound_w is not None:
            out["road_power_bound_w"] = self.road_power_bound_w
        return out


LOAD_MAX = 1e6  # [ohm] the largest finite load; math.inf (a constant) is an open circuit


class _Inputs:
    """The three held inputs, each a constant (validated once) or a callable of time (each sample
    validated), sampled once per control interval."""

    RANGES = {"load": (0.0, LOAD_MAX, "ohm"), "valve": (0.0, 1.0, ""), "bypass": (0.0, 1.0, "")}

    def __init__(self, load, valve, bypass):
        given = {"load": load, "valve": valve, "bypass": bypass}
        self.callables = {n: v for n, v in given.items() if callable(v)}
        self.constants = [None if callable(v) else self._check(n, v) for n, v in given.items()]

    def _check(self, name, value, at=None):
        lo, hi, unit = self.RANGES[name]
        label = name if at is None else f"{name}({at:.4f})"
        if name == "load" and value == math.inf and at is None:
            return math.inf  # an open circuit
        hint = "or inf (a constant) for an open circuit" if name == "load" else ""
        return V.number(label, value, lo, hi, unit, lo_open=name == "load", hint=hint)

    def at(self, t: float) -> list:
        """The commands [ohm, -, -] held from time ``t`` [s]."""
        if not self.callables:
            return self.constants
        cmd = list(self.constants)
        for i, name in enumerate(self.RANGES):
            if name in self.callables:
                cmd[i] = self._check(name, self.callables[name](t), t)
        return cmd


def _check_timing(road, speed, duration, control_interval, sample_interval):
    """Validated speed [m/s], duration [s] and the number of samples per control interval."""
    speed = V.number("speed", speed, 0.0, SPEED_MAX, "m/s", lo_open=True)
    for name, v in (("control_interval", control_interval), ("sample_interval", sample_interval)):
        V.number(name, v, 1e-5, 1.0, "s")
    ratio = control_interval / sample_interval
    if abs(ratio - round(ratio)) > 1e-9 or round(ratio) < 1:
        raise ValueError(f"control_interval = {control_interval!r} s must be a whole multiple of sample_interval = "
                         f"{sample_interval!r} s")
    max_duration = road.length / speed
    whole_road = duration is None
    duration = max_duration if whole_road else duration
    duration = V.number("duration", duration, 0.0, max_duration * (1 + 1e-12), "s", lo_open=True,
                        hint=f"the road's {road.length:g} m at {speed:g} m/s")
    samples = duration / sample_interval
    if samples > MAX_SAMPLES:  # refuse before allocating the samples
        name, value, unit = ("speed", speed, "m/s") if whole_road else ("duration", duration, "s")
        raise V.work_limit_error(name, value, unit, f"{samples:.3g} samples of {duration:.3g} s at {sample_interval:g} s",
                                 f"{MAX_SAMPLES:,.0f} samples", "shorten the duration or sample less often")
    return speed, duration, int(round(ratio))


class _Recorder:
    """The samples of a run, one row per output time, in SAMPLE_FIELDS."""

    def __init__(self, times, road, speed, p):
        self.times, self.road, self.speed, self.p = times, road, speed, p
        self.data = {name: np.zeros(times.size) for name, _ in SAMPLE_FIELDS}
        self.data["t"] = times
        self._u = np.zeros(M.N_INPUT)
        self._out = np.empty(M.N_OUT)
        self._scratch = np.empty(M.OUTPUTS_SCRATCH)

    def record(self, i, xs, cmd):
        r, u, out = self.road, self._u, self._out
        u[M.U_W], u[M.U_WD], u[M.U_WDD] = K.road_inputs(self.times[i], r.knots, r.z, r.dz, r.x_start, self.speed)
        u[M.U_RL], u[M.U_VALVE], u[M.U_BYPASS] = cmd
        K.outputs(np.ascontiguousarray(xs, dtype=float), u, self.p, out, self._scratch)
        row = (
            self.times[i], u[M.U_W], xs[M.X_S], xs[M.V_S], xs[M.X_US], xs[M.V_US], out[M.O_ACC], out[M.O_TRAVEL],
            out[M.O_PA], out[M.O_PB], out[M.O_PM], out[M.O_PAC], max(xs[M.V_ACF], 0.0), xs[M.OMEGA],
            xs[M.CURRENT], out[M.O_FORCE], out[M.O_POWER], out[M.O_TYRE], cmd[0], xs[M.VALVE], xs[M.BYPASS],
            out[M.O_PEN],
        )
        for (name, _), v in zip(SAMPLE_FIELDS, row):
            if not math.isfinite(v) and name != "load":  # an open circuit is a load of inf ohm
                raise FloatingPointError(f"simulate: {name} = {v!r} at t = {self.times[i]:.4f} s (state {xs!r})")
            self.data[name][i] = v


def _drive(sol, inputs, rec, cmd, per_control, progress):
    """Advance ``sol`` through the recorder's times, a control interval at a time, recording every sample."""
    times = rec.times
    rec.record(0, sol.x, cmd)
    bar = None
    if progress:
        from tqdm import tqdm

        dt = times[1] - times[0] if times.size > 1 else 1e-3
        bar = tqdm(total=times.size - 1, desc=f"simulate ({sol.name})", unit="ms", unit_scale=dt * 1e3)
    i = 1
    while i < times.size:
        if i > 1:
            cmd = inputs.at(times[i - 1])
        j = min(i + per_control, times.size)  # samples i .. j-1 lie in this control interval
        states = sol.advance_many(times[i:j], *cmd)
        for k in range(i, j):
            rec.record(k, states[k - i], cmd)
        if bar is not None:
            bar.update(j - i)
        i = j
    if bar is not None:
        bar.close()


def _ledger(sol, stored0, stored1) -> dict:
    """Every ledger term [J] (each its own integral or stored-energy change) and the residual."""
    energy = {name: float(v) for name, v in zip(M.POWER_NAMES, sol.q[: M.N_POWER])}
    for name, a, b in zip(M.STORED_NAMES, stored0, stored1):
        energy["delta_" + name] = float(b - a)
    out = sum(v for k, v in energy.items() if k != "road_work")
    energy["residual"] = energy["road_work"] - out
    return energy


def simulate(
    params: RHESParams | None = None,
    road: Road | None = None,
    speed: float = 10.0,
    load: float | Callable[[float], float] = 20.0,
    duration: float | None = None,
    damper: str = "rhes",
    solver: str = "fast",
    valve: float | Callable[[float], float] = 1.0,
    bypass: float | Callable[[float], float] = 0.0,
    control_interval: float = 0.01,
    sample_interval: float = 0.001,
    rtol: float | None = None,
    progress: bool = False,
    load_jump: str | None = None,
) -> Trajectory:
    """Simulate the quarter car with the RHES (or the passive damper) over a road at a constant speed.

    Args:
        params: the parameter set (defaults of docs/MODEL.md if None).
        road: a ``Road`` (a 100 m class C ISO road with seed 0 if None).
        speed: vehicle speed [m/s], in (0, 60].
        load: electrical load R_L [ohm] in (0, 1e6], ``math.inf`` for an open circuit, or a callable t -> ohm.
        duration: simulated time [s]; None drives the whole road.
        damper: ``"rhes"`` or ``"passive"`` (the conventional damper c of Table 2; hydraulics frozen).
        solver: ``"fast"`` (compiled RODAS4, the env's, within the accuracy budget of ``rhes_gym.accuracy``;
            the default) or ``"reference"`` (scipy Radau at rtol 1e-9, the yardstick: about 50 s per 10 s).
        valve: accumulator-port valve opening in [0, 1] (1 = the paper's open port), or a callable.
        bypass: bypass-valve opening in [0, 1] (0 = the paper's system), or a callable.
        control_interval: how often callables are sampled [s]; a whole multiple of ``sample_interval``.
        sample_interval: output spacing [s].
        rtol: solver tolerance (defaults: 1e-9 reference, 1e-3 fast, the env's; see rhes_gym.accuracy).
        progress: show a progress bar.
        load_jump: ``"resolve"`` or ``"settle"`` (the fast solver only): how a change of the load is integrated
            (``solvers.fast.settle_current``; the env's kwarg of the same name); None: the solver's default
            (``solvers.DEFAULT_LOAD_JUMP``: the fast solver settles, the reference resolves).
    """
    if params is not None and not isinstance(params, RHESParams):
        raise ValueError(f"params = {params!r} must be an RHESParams")
    from .engine import warm_up

    warm_up()
    params = RHESParams() if params is None else params
    road = Road.iso8608("C", 100.0, seed=0) if road is None else road
    if not isinstance(road, Road):
        raise ValueError(f"road = {road!r} must be a Road")
    inputs = _Inputs(load, valve, bypass)
    speed, duration, per_control = _check_timing(road, speed, duration, control_interval, sample_interval)
    sol = make_solver(solver, M.pack(params, damper), road, speed, rtol, load_jump)
    p = sol.p
    n = int(math.floor(duration / sample_interval + 1e-9))
    times = np.arange(n + 1) * sample_interval
    if times[-1] < duration - 1e-12:
        times = np.append(times, duration)
    rec = _Recorder(times, road, speed, p)

    cmd = inputs.at(0.0)
    w0 = float(road.in_time(0.0, speed)[0])
    x = M.rest_state(p, w0, valve=cmd[1], bypass=cmd[2])  # at rest on the road; the valves where commanded
    sol.reset(x, 0.0)
    stored0 = np.empty(M.N_STORED)
    K.stored_energy(x, w0, p, stored0)
    start = time.perf_counter()
    _drive(sol, inputs, rec, cmd, per_control, progress)
    wall = time.perf_counter() - start
    stored1 = np.empty(M.N_STORED)
    K.stored_energy(sol.x, float(rec.data["w"][-1]), p, stored1)
    bound = road.input_power(speed, params.car.k_t) if road.is_standard_iso else None
    integrals = {"body_accel_sq": float(sol.q[M.Q_ACC2]), "tyre_load_sq": float(sol.q[M.Q_TYRE2])}
    return Trajectory(rec.data, _ledger(sol, stored0, stored1), damper, solver, speed, bound, sol.stats(), wall,
                      integrals)
