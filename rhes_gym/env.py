"""RHESEnv: the Gymnasium environment. Maps the action, advances the solver, computes the reward terms and
builds the observation, in that order; the physics lives in ``model``, the integrators in ``solvers`` and the
reward's terms and their combination in ``rewards``."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from numba import njit

from . import model as M
from . import validation as V
from .params import BAR, Accumulator, RHESParams, check_field
from .rewards import REWARD_TERMS, Normalisers, NoNormaliser, RewardSpec, step_terms
from .road import DEFAULT_DX, ISO_CLASSES, Road, check_table_work, road_inputs
from .solvers import make_solver, solver_name, solver_rtol

ACTION_INPUTS = ("load", "valve", "bypass")

# Observation entries: name, scale (the value that maps to 1), unit
FULL_SENSORS = (
    ("travel", 0.05, "m"), ("travel_rate", 0.5, "m/s"), ("body_velocity", 0.5, "m/s"),
    ("wheel_velocity", 1.0, "m/s"), ("body_accel", 5.0, "m/s^2"), ("p_a", 20 * BAR, "Pa gauge"),
    ("p_b", 20 * BAR, "Pa gauge"), ("p_m", 20 * BAR, "Pa gauge"), ("p_ac", 20 * BAR, "Pa gauge"),
    ("shaft_speed", 300.0, "rad/s"), ("current", 5.0, "A"),
)
SENSOR_SCALE = {name: scale for name, scale, _ in FULL_SENSORS}
CAR_SENSORS = ("travel", "travel_rate", "body_accel", "p_m", "current")
SPEED_SCALE = 20.0  # [m/s] the observation's last entry is the speed over this
OBS_CLIP = 10.0  # observations saturate at +-10 scale units (far outside any valid state)
P_MAX_VALID = 400 * BAR  # [Pa] above this the Boes law is extrapolated: the episode ends
SPEED_RANGE = (1.0, 60.0)  # [m/s]
MIXED_CLASSES = "ABCD"  # classes of a mixed road's segments when road_classes names no ISO class
MIXED_BLEND = 2.0  # [m] mixed-road segments cross-fade over this, or MIXED_BLEND_SHARE of a segment if shorter
MIXED_BLEND_SHARE = 0.2
RESET_OPTIONS = ("road_class", "speed", "road", "normalisers")


@njit(cache=True, error_model="numpy")
def _observe_kernel(x, t, knots, z, dz, x_start, speed, load, valve, bypass, p, u, out, raw, idx, scale, last,
                    obs):
    """Physical outputs of the state (``model.outputs``), the raw sensor values of FULL_SENSORS and the
    observation: the chosen sensors over their scales, the last action, the speed; clipped to +-OBS_CLIP
    (NaN, only outside the model's validity where the step terminates, maps to +OBS_CLIP)."""
    u[M.U_W], u[M.U_WD], u[M.U_WDD] = road_inputs(t, knots, z, dz, x_start, speed)
    u[M.U_RL] = load
    u[M.U_VALVE] = valve
    u[M.U_BYPASS] = bypass
    M.outputs(x, u, p, out)
    pr = p[M.P_PR]
    raw[0] = out[M.O_TRAVEL]
    raw[1] = x[M.V_S] - x[M.V_US]
    raw[2] = x[M.V_S]
    raw[3] = x[M.V_US]
    raw[4] = out[M.O_ACC]
    raw[5] = out[M.O_PA] - pr
    raw[6] = out[M.O_PB] - pr
    raw[7] = out[M.O_PM] - pr
    raw[8] = out[M.O_PAC] - pr
    raw[9] = x[M.OMEGA]
    raw[10] = x[M.CURRENT]
    n = idx.size
    for i in range(n):
        obs[i] = raw[idx[i]] / scale[i]
    for i in range(last.size):
        obs[n + i] = last[i]
    obs[obs.size - 1] = speed / SPEED_SCALE
    for i in range(obs.size):
        v = obs[i]
        if not (v <= OBS_CLIP):  # also NaN
            obs[i] = OBS_CLIP
        elif v < -OBS_CLIP:
            obs[i] = -OBS_CLIP


def parse_action_mode(mode) -> tuple:
    """The inputs an action mode drives, in ACTION_INPUTS order (``"load+bypass"`` -> ("load", "bypass"))."""
    parts = mode.split("+") if isinstance(mode, str) and mode else None
    if parts is None or any(p not in ACTION_INPUTS for p in parts) or len(set(parts)) != len(parts):
        raise ValueError(f"action_mode = {mode!r} is not valid; combine {', '.join(ACTION_INPUTS)} with '+' (each "
                         "once), such as 'load' or 'load+bypass'")
    return tuple(p for p in ACTION_INPUTS if p in parts)


def parse_road_classes(classes, name: str = "road_classes") -> tuple:
    """ISO classes A-H and "mixed": a string of letters ("ABCD"), "mixed", or a sequence of them."""
    if isinstance(classes, str):
        items = ["mixed"] if classes == "mixed" else list(classes)
    elif isinstance(classes, (list, tuple)):
        items = list(classes)
    else:
        raise ValueError(f"{name} = {classes!r} must be a string of ISO classes such as 'ABCD', 'mixed', or a list "
                         "of them")
    out = []
    for c in items:
        c = c if c == "mixed" else str(c).upper()
        if c != "mixed" and c not in ISO_CLASSES:
            raise ValueError(f"{name} entry {c!r} is not valid; use ISO classes A-H or 'mixed'")
        out.append(c)
    if not out:
        raise ValueError(f"{name} = {classes!r} must name at least one class")
    return tuple(out)


class RHESEnv(gym.Env):
    """Semi-active control of the regenerative hydraulic electric suspension (Zheng & Gao 2019).

    ## Description
    A quarter car drives a random ISO 8608 road. Its suspension is a hydraulic cylinder whose two chambers are
    rectified by check valves into a motor line with a gas accumulator; a hydraulic motor turns a DC generator
    feeding an electrical load. The agent sets the load (the paper's control input), and optionally the
    opening of a valve at the accumulator port and of a bypass valve from the motor line to the return (an
    extension beyond the paper). The reward trades the regenerated power against ride comfort. The model is
    ``docs/MODEL.md``; the env integrates it with the compiled RODAS4 solver (``solver="fast"``) within a
    stated accuracy of the scipy Radau reference (``solver="reference"``).

    ## Action Space
    ``Box(-1, 1, (n,), float32)``, one entry per input of ``action_mode`` (``"load"``, ``"valve"``,
    ``"bypass"`` or combinations with ``+`` such as ``"load+bypass"``), in that order:
    - load: ``R_L = R_min (R_max / R_min)^((a + 1) / 2)``, log scale over ``load_range`` (default 2-500 ohm);
    - valve / bypass: opening ``(a + 1) / 2`` in [0, 1]; the valves follow with a 3 ms first-order lag.
    Inputs that are not actions are held at the ``load``, ``valve`` and ``bypass`` kwargs. Actions outside
    [-1, 1] are clipped to it; a NaN or inf action raises ``ValueError``.

    ## Observation Space
    ``Box(-10, 10, (n,), float32)``: physical quantities divided by their scale (value mapped to 1), clipped
    to +-10. ``sensors="full"``: travel (0.05 m), travel rate (0.5 m/s), body velocity (0.5 m/s), wheel
    velocity (1 m/s), body acceleration (5 m/s^2), gauge pressures P_A, P_B, P_m, P_ac (20 bar), shaft speed
    (300 rad/s), current (5 A), then the last action, then the speed (20 m/s). ``sensors="car"``: what a car
    can measure: travel, travel rate, body acceleration, P_m, current, last action, speed.
    ``obs_noise`` adds Gaussian noise of that standard deviation (in scale units) to the sensor entries.

    ## Rewards
    Per control step, ``r = power_weight * power + comfort_weight * comfort + travel_weight * travel +
    end_stop`` with the terms of ``rhes_gym.rewards``: ``power = P / P_road`` (regenerated power net of valve
    actuation, over the road's input power), ``comfort = -(a_rms / a_passive)^2`` (the step's mean squared body
    acceleration over the passive damper's on the same road; on a mixed road, one pair for the whole road
    from its segments' mean roughness), ``travel = -(X / 5 cm)^2``, ``end_stop = -end_stop_penalty`` on a
    hard impact. ``reward_mode="constrained"``: ``r = power - constraint_penalty *
    max(0, (a_rms / a_passive)^2 - comfort_limit^2)``: harvest as much as possible while the ride stays
    within ``comfort_limit`` times the passive damper's RMS acceleration. Each term is in
    ``info["rewards"]``.

    ## Starting State
    At rest on a new road drawn from ``self.np_random`` (class from ``road_classes``; ``"mixed"`` is a road of
    ``mixed_segment`` m segments of random classes), every pressure at 1 bar, accumulator empty. The first
    ``warmup_distance`` metres are simulated with the held inputs before the first observation, so the
    rest-start transient is not scored. ``reset(options={"road_class": "C", "speed": 12.0, "road": road})``
    fixes the road class, the speed, or the whole road (a ``Road``, a measured profile included).

    ## Episode End
    Truncated when the road ends (``episode_length`` metres after the warm-up, at any speed). Terminated on a
    hard end-stop impact (penetration beyond ``QuarterCar.hard_penetration``) or when the state leaves the
    model's validity (a pressure above 400 bar, a non-finite state, a solver failure); ``info["termination"]``
    says which. A ``TimeLimit`` of ``max_episode_steps`` is registered as a safety cap only.

    ## Arguments
    ``params`` (RHESParams), ``precharge`` (Pa, absolute; overrides the accumulator's), ``action_mode``, ``load_range`` (ohm), ``load`` (ohm), ``valve``, ``bypass``,
    ``road_classes``, ``speed`` (m/s, or a (low, high) range), ``episode_length`` and ``warmup_distance``
    (m), ``mixed_segment`` (m), ``control_interval`` (s), ``power_weight``, ``comfort_weight``,
    ``travel_weight``, ``end_stop_penalty``, ``reward_mode``, ``comfort_limit``, ``constraint_penalty``,
    ``sensors``, ``obs_noise``, ``actuation_power`` (W per valve at full opening), ``damper`` ("rhes" or
    "passive", the comfort reference), ``solver`` and ``rtol``, ``render_mode``.

    ## Version History
    - v0: initial release.
    """

    metadata = {"render_modes": ["human", "rgb_array"], "render_fps": 25}

    def __init__(
        self,
        params: RHESParams | None = None,
        precharge: float | None = None,
        action_mode: str = "load",
        load_range: tuple = (2.0, 500.0),
        load: float = 20.0,
        valve: float = 1.0,
        bypass: float = 0.0,
        road_classes="ABCD",
        speed=10.0,
        episode_length: float = 100.0,
        warmup_distance: float = 10.0,
        mixed_segment: float = 25.0,
        control_interval: float = 0.01,
        power_weight: float = 1.0,
        comfort_weight: float = 0.02,
        travel_weight: float = 0.0,
        end_stop_penalty: float = 10.0,
        reward_mode: str = "weighted",
        comfort_limit: float = 1.0,
        constraint_penalty: float = 1.0,
        sensors: str = "full",
        obs_noise: float = 0.0,
        actuation_power: float = 0.0,
        damper: str = "rhes",
        solver: str = "fast",
        rtol: float | None = None,
        render_mode: str | None = None,
    ):
        # Validate every argument before anything is built: a refused value leaves no half-made env.
        if params is not None and not isinstance(params, RHESParams):
            raise ValueError(f"params = {params!r} must be an RHESParams")
        self.params = RHESParams() if params is None else params
        if precharge is not None:  # the field's own check, named as the kwarg
            pre = check_field(Accumulator, "p_precharge", precharge, self.params.accumulator.unusual, "precharge")
            self.params = self.params.replace(accumulator__p_precharge=pre)
        self.action_inputs = parse_action_mode(action_mode)
        self.action_mode = action_mode
        self.load_range = V.pair("load_range", load_range, 1e-3, 1e6, "ohm")
        self.load = V.number("load", load, *self.load_range, "ohm")
        self.valve = V.number("valve", valve, 0.0, 1.0)
        self.bypass = V.number("bypass", bypass, 0.0, 1.0)
        self.road_classes = parse_road_classes(road_classes)
        if isinstance(speed, (tuple, list)):
            self.speed_range = V.pair("speed", speed, *SPEED_RANGE, "m/s")
        else:
            self.speed_range = (V.number("speed", speed, *SPEED_RANGE, "m/s"),) * 2
        self.episode_length = V.number("episode_length", episode_length, 1.0, 1e5, "m")
        self.warmup_distance = V.number("warmup_distance", warmup_distance, 0.0, 1e4, "m")
        self.mixed_segment = V.number("mixed_segment", mixed_segment, 5.0, 1e4, "m")
        self.dt = V.number("control_interval", control_interval, 1e-3, 0.1, "s")
        length = self.warmup_distance + self.episode_length + 2.0 * self.speed_range[1] * self.dt
        n_mixed = len({c for c in self.road_classes if c != "mixed"} or set(MIXED_CLASSES))
        copies = n_mixed if "mixed" in self.road_classes else 1  # a mixed road draws one road per class
        check_table_work("episode_length", self.episode_length, "m", length, DEFAULT_DX, copies)
        self.reward_spec = RewardSpec(power_weight, comfort_weight, travel_weight, end_stop_penalty, reward_mode,
                                      comfort_limit, constraint_penalty)
        self.sensors = V.choice("sensors", sensors, ("full", "car"))
        self.obs_noise = V.number("obs_noise", obs_noise, 0.0, 10.0)
        self.actuation_power = V.number("actuation_power", actuation_power, 0.0, 1e4, "W")
        self.damper = V.choice("damper", damper, M.DAMPERS)
        self.solver_name = solver_name(solver)
        self.rtol = None if rtol is None else solver_rtol(solver, rtol)
        if render_mode is not None:
            V.choice("render_mode", render_mode, self.metadata["render_modes"])
        self.render_mode = render_mode
        self._p = M.pack(self.params, damper)
        self._init_spaces()
        self._solver = None
        self.road: Road | None = None
        self.speed = self.speed_range[0]
        self._history = None
        self._fig = None

    def _init_spaces(self):
        names = [n for n, _, _ in FULL_SENSORS] if self.sensors == "full" else list(CAR_SENSORS)
        self.observation_names = names + [f"last_{a}" for a in self.action_inputs] + ["speed"]
        self._sensor_idx = np.array([[n for n, _, _ in FULL_SENSORS].index(n) for n in names], dtype=np.int64)
        self._sensor_scale = np.array([SENSOR_SCALE[n] for n in names], dtype=np.float64)
        n_act = len(self.action_inputs)
        self.action_space = spaces.Box(-1.0, 1.0, (n_act,), dtype=np.float32)
        n_obs = len(self.observation_names)
        self.observation_space = spaces.Box(-OBS_CLIP, OBS_CLIP, (n_obs,), dtype=np.float32)
        self._raw = np.zeros(len(FULL_SENSORS))
        self._obs = np.zeros(n_obs)
        self._out = np.empty(M.N_OUT)
        self._u = np.zeros(M.N_INPUT)
        self._last_action = np.zeros(n_act, dtype=np.float64)

    # ------------------------------------------------------------------------------------------- episodes
    def _make_road(self, road_class: str, length: float) -> Road:
        rng = self.np_random
        if road_class == "mixed":
            iso = [c for c in self.road_classes if c != "mixed"] or list(MIXED_CLASSES)
            n = max(2, math.ceil(length / self.mixed_segment))
            seq = [iso[int(i)] for i in rng.integers(0, len(iso), size=n)]
            seg = length / n
            return Road.mixed(seq, segment_length=seg, rng=rng, blend=min(MIXED_BLEND, MIXED_BLEND_SHARE * seg))
        return Road.iso8608(road_class, length, rng=rng)

    def warmup_schedule(self, speed: float | None = None) -> tuple[int, float]:
        """The warm-up at ``speed`` [m/s] (default: the current episode's): how many intervals and how long
        [s] the held inputs drive the car before the first observation (``warmup_distance`` / speed, in
        intervals of about ``control_interval``)."""
        speed = self.speed if speed is None else speed
        t_w = self.warmup_distance / speed
        return (max(1, int(round(t_w / self.dt))) if t_w > 0 else 0), t_w

    def _episode_road(self, options: dict) -> Road:
        needed = self.warmup_distance + self.episode_length + 2.0 * self.speed * self.dt
        if "road" in options:
            road = options["road"]
            if not isinstance(road, Road):
                raise ValueError(f"options['road'] = {road!r} must be a Road")
            if road.length < self.warmup_distance + self.speed * self.dt:
                raise ValueError(f"options['road'] is {road.length:g} m long, shorter than the warm-up plus one step")
            self.road_class = road.road_class or road.kind
            return road
        cls = options.get("road_class")
        if cls is None:
            cls = self.road_classes[int(self.np_random.integers(len(self.road_classes)))]
        elif cls != "mixed":
            cls = parse_road_classes([cls], "options['road_class']")[0]
        self.road_class = cls
        return self._make_road(cls, needed)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        if options is not None and not isinstance(options, dict):
            raise ValueError(f"options = {options!r} must be a dict with keys among {', '.join(RESET_OPTIONS)}")
        options = dict(options or {})
        unknown = set(options) - set(RESET_OPTIONS)
        if unknown:
            raise ValueError(f"unknown reset option(s) {sorted(unknown)}; valid: {', '.join(RESET_OPTIONS)}")
        if "speed" in options:
            self.speed = V.number("options['speed']", options["speed"], *SPEED_RANGE, "m/s")
        else:
            lo, hi = self.speed_range
            self.speed = float(self.np_random.uniform(lo, hi)) if hi > lo else lo
        road = self._episode_road(options)
        # episode ends when the car reaches the end of the road, or episode_length after the warm-up
        x_end = min(road.x_start + road.length - self.speed * self.dt * 1.0001,
                    road.x_start + self.warmup_distance + self.episode_length)
        self._norm = self._normalisers(road, options, x_end)
        self.road, self._x_end = road, x_end
        self._solver = make_solver(self.solver_name, self._p, road, self.speed, self.rtol)
        w0 = road_inputs(0.0, road.knots, road.z, road.dz, road.x_start, self.speed)[0]
        self._solver.reset(M.rest_state(self._p, w0, valve=self.valve, bypass=self.bypass), 0.0)
        self._cmd = [self.load, self.valve, self.bypass]
        self._last_action = self.action_of(*self._cmd)
        n_w, t_w = self.warmup_schedule()
        try:
            for k in range(n_w):
                self._solver.advance((k + 1) * t_w / n_w, *self._cmd)
        except FloatingPointError as exc:
            self._solver = None  # no half-started episode: step() asks for a reset
            suspects = self.params.furthest_from_defaults() or ["none: every parameter is at its default"]
            raise ValueError(f"the model cannot be integrated from the rest start with these parameters ({exc}, "
                             f"in the warm-up); the likely ones, furthest from their defaults: "
                             f"{'; '.join(suspects)}") from None
        self._t = t_w
        self._solver.q[:] = 0.0
        self._solver.max_penetration()
        self._ledger0 = self._stored_energy()  # the episode's ledger starts after the warm-up
        self._done = False
        self._ledger_q = np.zeros(M.N_QUAD)
        self._history = {"t": [], "power": [], "accel": []} if self.render_mode else None
        obs = self._observe()
        info = {"road_class": self.road_class, "speed_mps": self.speed, "road_length_m": road.length}
        return obs, info

    def _normalisers(self, road: Road, options: dict, x_end: float) -> Normalisers:
        """The reward's reference pair for this road (``rewards.Normalisers``): given as a reset option, the
        analytic one of an ISO or mixed road, or, for a measured profile, its passive run."""
        if "normalisers" in options:
            return Normalisers.given(options["normalisers"], self.speed, self.params.car)
        _, t_w = self.warmup_schedule()
        steps = max(1, int(math.floor((x_end - road.x_start - self.warmup_distance) / (self.speed * self.dt) + 1e-9)) + 1)
        try:
            return Normalisers.for_road(road, self.speed, self.params, t_w, t_w + steps * self.dt, steps)
        except NoNormaliser as exc:
            raise ValueError(f"options['road']: {exc}; score it against an ISO class with reset(options={{'road': "
                             "road, 'normalisers': 'C'}) or give the pair, {'road_power_w': P, "
                             "'passive_accel_mps2': a}") from None

    def action_of(self, load: float, valve: float, bypass: float) -> np.ndarray:
        """The action (float64, one entry per input of ``action_mode``) that commands this load [ohm] and
        these openings [0-1]: the inverse of the action mapping of ``step``. Inputs outside the mode are
        ignored; values are not range-checked (``agents.action_for`` checks them)."""
        cmd = (load, valve, bypass)
        a = np.zeros(len(self.action_inputs), dtype=np.float64)
        lo, hi = self.load_range
        for i, name in enumerate(self.action_inputs):
            if name == "load":
                a[i] = 2.0 * math.log(load / lo) / math.log(hi / lo) - 1.0 if hi > lo else 0.0
            else:
                a[i] = 2.0 * cmd[ACTION_INPUTS.index(name)] - 1.0
        return a

    def _apply_action(self, action):
        """Check the whole action before any of it takes effect, then map it onto the commands."""
        a = np.asarray(action, dtype=np.float64).reshape(-1)
        if a.shape[0] != len(self.action_inputs):
            raise ValueError(f"action has {a.shape[0]} entries; action_mode {self.action_mode!r} takes "
                             f"{len(self.action_inputs)} in [-1, 1]")
        if not np.all(np.isfinite(a)):
            raise ValueError(f"action = {a.tolist()!r} contains NaN or inf; valid range is [-1, 1]")
        lo, hi = self.load_range
        for i, name in enumerate(self.action_inputs):
            v = float(a[i])
            v = -1.0 if v < -1.0 else (1.0 if v > 1.0 else v)  # documented: out-of-range actions are clipped
            self._last_action[i] = v
            if name == "load":
                self._cmd[0] = lo * (hi / lo) ** ((v + 1.0) / 2.0)
            else:
                self._cmd[ACTION_INPUTS.index(name)] = (v + 1.0) / 2.0

    def _advance(self, t1):
        """Advance the solver to ``t1`` [s]; the state and, if the solver failed, why."""
        try:
            return self._solver.advance(t1, *self._cmd), None
        except FloatingPointError as exc:
            return self._solver.x, f"solver failure: {exc}"

    def _termination(self, x, pen, failure):
        """Why the physics ends the episode at this step, or None."""
        if failure is not None:
            return failure
        if not np.all(np.isfinite(x)):
            return "non-finite state"
        if max(self._out[M.O_PA], self._out[M.O_PB], self._out[M.O_PM]) > P_MAX_VALID:
            return "pressure above 400 bar (outside the model's validity)"
        if pen > self.params.car.hard_penetration:
            return "hard end-stop impact"
        return None

    def _reward(self, power, accel_ms, hard):
        """The named terms of the step and the reward they make (``rewards.RewardSpec``)."""
        spec = self.reward_spec
        if math.isfinite(power) and math.isfinite(accel_ms):
            terms = step_terms(power_w=power, accel_ms=accel_ms, travel_m=self._out[M.O_TRAVEL], hard_impact=hard,
                               normalisers=self._norm, end_stop_penalty=spec.end_stop_penalty)
        else:  # only outside the model's validity, where the step terminates
            terms = {k: 0.0 for k in REWARD_TERMS}
            terms["end_stop"] = -spec.end_stop_penalty
        reward = spec.combine(terms)
        if spec.mode == "constrained":
            terms["comfort_excess"] = -spec.comfort_excess(terms)
        return reward, terms

    def step(self, action):
        if self._solver is None:
            raise RuntimeError("call reset() before step()")
        if self._done:
            raise RuntimeError("the episode has ended (terminated or truncated): call reset() before step()")
        self._apply_action(action)
        t1 = self._t + self.dt
        q = self._solver.q
        q.fill(0.0)
        x, failure = self._advance(t1)
        self._t = t1
        x_pos = self.road.x_start + self.speed * t1
        energy_reg = float(q[M.E_REGEN])
        actuation = self.actuation_power * (self._cmd[1] * ("valve" in self.action_inputs)
                                            + self._cmd[2] * ("bypass" in self.action_inputs))
        power = energy_reg / self.dt - actuation
        accel_ms = max(float(q[M.Q_ACC2]) / self.dt, 0.0)
        obs = self._observe()
        pen = self._solver.max_penetration()
        termination = self._termination(x, pen, failure)
        reward, terms = self._reward(power, accel_ms, termination == "hard end-stop impact")
        terminated = termination is not None
        truncated = (not terminated) and x_pos >= self._x_end - 1e-9
        info = self._info(terms, power, energy_reg, accel_ms, pen, x_pos)
        self._ledger_q += q
        if terminated:
            info["termination"] = termination
        if terminated or truncated:
            info.update(self.episode_ledger())
            self._done = True
        if self._history is not None:
            self._history["t"].append(t1)
            self._history["power"].append(power)
            self._history["accel"].append(float(self._out[M.O_ACC]))
            if self.render_mode == "human":
                self.render()
        return obs, float(reward), terminated, truncated, info

    def _stored_energy(self) -> np.ndarray:
        r = self.road
        w = road_inputs(self._solver.t, r.knots, r.z, r.dz, r.x_start, self.speed)[0]
        out = np.empty(M.N_STORED)
        M.stored_energy(self._solver.x, w, self._p, out)
        return out

    def episode_ledger(self) -> dict:
        """The energy ledger of the episode so far (after the warm-up): the road's work [J], the regenerated
        energy [J] and the residual of road work = regenerated + losses + change of stored energy [J], also
        relative to the episode's energy scale (the largest of |road work|, regenerated plus losses, and the
        stored energy's swing; in a long episode this is the road work, in one cut short by an impact the
        road may have done little net work while the car's energy swung). ``info`` carries it at the
        episode's last step; docs/MODEL.md, energy ledger."""
        q = self._ledger_q
        stored = self._stored_energy() - self._ledger0
        road = float(q[M.E_ROAD])
        out = float(np.sum(q[1 : M.N_POWER]))
        residual = road - out - float(np.sum(stored))
        scale = max(abs(road), out, float(np.sum(np.abs(stored))))
        return {"ledger_road_work_j": road, "ledger_regenerated_j": float(q[M.E_REGEN]),
                "ledger_residual_j": residual, "ledger_residual_rel": residual / scale if scale > 0 else 0.0}

    def _info(self, terms, power, energy_reg, accel_ms, pen, x_pos) -> dict:
        return {
            "rewards": terms,
            "power_w": power,
            "regenerated_power_w": energy_reg / self.dt,
            "body_accel_rms_mps2": math.sqrt(accel_ms),
            "damping_force_n": float(self._out[M.O_FORCE]),
            "dynamic_tyre_load_n": float(self._out[M.O_TYRE]),
            "travel_m": float(self._out[M.O_TRAVEL]),
            "penetration_m": pen,
            "load_ohm": self._cmd[0],
            "valve": self._cmd[1],
            "bypass": self._cmd[2],
            "road_power_w": self._norm.road_power,
            "passive_accel_rms_mps2": self._norm.passive_accel,
            "road_class": self.road.class_at(x_pos) if self.road.kind == "mixed" else self.road_class,
            "speed_mps": self.speed,
        }

    def _observe(self):
        obs = self._obs
        _observe_kernel(
            self._solver.x, self._solver.t, self.road.knots, self.road.z, self.road.dz, self.road.x_start,
            self.speed, self._cmd[0], self._cmd[1], self._cmd[2], self._p, self._u, self._out, self._raw,
            self._sensor_idx, self._sensor_scale, self._last_action, obs,
        )
        if self.obs_noise > 0:
            n = self._sensor_idx.size
            obs[:n] += self.obs_noise * self.np_random.standard_normal(n)
            np.clip(obs, -OBS_CLIP, OBS_CLIP, out=obs)
        return obs.astype(np.float32)

    # ------------------------------------------------------------------------------------------- rendering
    def render(self):
        if self.render_mode is None:
            gym.logger.warn("render() called without a render_mode; pass render_mode='rgb_array' or 'human'")
            return None
        from .render import env_frame

        frame, self._fig = env_frame(self, self._fig)
        if self.render_mode == "rgb_array":
            return frame
        return None

    def close(self):
        if self._fig is not None:
            import matplotlib.pyplot as plt

            plt.close(self._fig)
            self._fig = None

    def __getstate__(self):
        state = self.__dict__.copy()
        state["_fig"] = None
        return state
