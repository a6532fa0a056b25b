"""RHESEnv: the Gymnasium environment. Maps the action, advances the solver, computes the reward terms and
builds the observation, in that order; the physics lives in ``model``, the integrators in ``solvers`` and the
reward's terms and their combination in ``rewards``.

Why one long file: a third of it is the env's manual (the class docstring in Gymnasium's sections), the rest the
kwargs' checks and the episode draws that the batched env shares.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from . import engine as E
from . import kernels as K
from . import layout as L
from . import model as M
from . import validation as V
from .layout import (ACTION_INPUTS, CAR_SENSORS, FULL_SENSORS, INFO_KEYS, LEDGER_KEYS, OBS_CLIP,  # noqa: F401
                     PREVIEW_SCALE, SENSOR_SCALE, SPEED_SCALE, TERM_KEYS, TERMINATIONS)  # (their old home)
from .params import Accumulator, RHESParams, check_field
from .readout import Readout, step_info
from .rewards import Normalisers, NoNormaliser, RewardSpec
from .road import COMMON_CLASSES, DEFAULT_DX, ISO_CLASSES, Road, check_table_work, iso_phi0, table_points
from .solvers import fast as F
from .solvers import load_jump_of, make_solver, solver_name, solver_rtol

P_MAX_VALID = E.P_MAX_VALID  # [Pa] (its old home) above this the Boes law is extrapolated: the episode ends
SPEED_RANGE = (1.0, 60.0)  # [m/s]
MIXED_CLASSES = COMMON_CLASSES  # classes of a mixed road's segments when road_classes names no ISO class
MIXED_BLEND = 2.0  # [m] mixed-road segments cross-fade over this, or MIXED_BLEND_SHARE of a segment if shorter
MIXED_BLEND_SHARE = 0.2
RESET_OPTIONS = ("road_class", "speed", "road", "normalisers")
# The registered TimeLimit: a safety cap only, an episode is a road length and ends (truncated) with the road
MAX_EPISODE_STEPS = 50_000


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
    feeding an electrical load. The action drives the inputs ``action_mode`` names, and only those: the load
    (``"load"``, the paper's control input), the opening of a valve at the accumulator port (``"valve"``) or of
    a bypass valve from the motor line to the return (``"bypass"``, an extension beyond the paper), or several
    joined with ``+``; an input it does not name is held at its kwarg (``action_mode="valve"`` drives the valve
    and holds the load at ``load``). The reward trades the regenerated power against ride comfort. The model is
    ``docs/MODEL.md``; the env integrates it with the compiled RODAS4 solver (``solver="fast"``) within a
    stated accuracy of the scipy Radau reference (``solver="reference"``).

    ## Action Space
    ``Box(-1, 1, (n,), float32)``, one entry per input of ``action_mode`` (``"load"``, ``"valve"``,
    ``"bypass"`` or combinations with ``+`` such as ``"load+bypass"``), in that order:
    - load: ``R_L = R_min (R_max / R_min)^((a + 1) / 2)``, log scale over ``load_range`` (default 2-500 ohm);
    - valve / bypass: opening ``((a + 1) / 2) ** opening_exponent`` in [0, 1] (linear by default; at 3 half of
      the action range opens at most 12.5 %, where the front of power against comfort bends); the valves
      follow with a 3 ms first-order lag.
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

    ## Cost
    Every step's ``info["cost"]`` is the step's ride cost ``(a_rms / a_passive)^2`` (unclipped; the comfort
    term is minus it, clipped at -1e4), so an episode's mean cost is exactly its ride squared, the ride being
    its RMS body acceleration over the passive damper's: "ride at most L" is "mean cost at most L^2".
    Safety-Gymnasium's convention: the cost is reported beside the reward, not in it, for a constrained
    learner (a Lagrangian, for instance) to hold to a limit.

    ## Starting State
    At rest on a new road drawn from ``self.np_random`` (class from ``road_classes``; ``"mixed"`` is a road of
    ``mixed_segment`` m segments of random classes), every pressure at 1 bar, accumulator empty. The first
    ``warmup_distance`` metres are simulated with the held inputs before the first observation, so the
    rest-start transient is not scored. ``reset(options={"road_class": "C", "speed": 12.0, "road": road})``
    fixes the road class, the speed, or the whole road (a ``Road``, a measured profile included).

    ## Research features (each off by default)
    - ``randomize={"subsystem__field": (low, high), ...}``: every episode draws each named parameter of
      ``RHESParams`` uniformly in its range from ``self.np_random`` (after the road and the speed, so the
      roads of a seed are those without it), for example ``{"car__m_s": (300, 450), "car__k_t": (160e3,
      200e3), "generator__k_g": (0.25, 0.35), "motor__displacement": (5e-6, 8e-6)}``; the drawn values are in
      ``info["randomized"]`` at reset and the car in ``env.unwrapped.episode_params``. Unknown fields and
      values outside a field's valid range are refused at construction.
    - ``preview=(distance, points)``: ``points`` road heights evenly spaced up to ``distance`` metres ahead
      of the wheel, relative to the height under it, in centimetres, appended to the observation
      (``preview_<d>m``): exact, from the same road table the simulator drives (held at its last height past
      the road's end). Generated roads are made ``distance`` longer so that the preview is real to the end.
    - ``obs_delay=d``: the sensor entries are those of ``d`` control steps before (the first ``d`` after a
      reset repeat the reset's reading); the last action and the speed are not delayed.

    ## Episode End
    Truncated when the road ends (``episode_length`` metres after the warm-up, at any speed). Terminated on a
    hard end-stop impact (penetration beyond ``QuarterCar.hard_penetration``) or when the state leaves the
    model's validity (a pressure above 400 bar, a non-finite state, a solver failure); ``info["termination"]``
    says which. A ``TimeLimit`` of ``max_episode_steps`` is registered as a safety cap only.

    ## Arguments
    ``params`` (RHESParams), ``precharge`` (Pa, absolute; overrides the accumulator's), ``action_mode``, ``load_range`` (ohm), ``load`` (ohm), ``valve``, ``bypass``, ``opening_exponent`` (1-5),
    ``road_classes``, ``speed`` (m/s, or a (low, high) range), ``episode_length`` and ``warmup_distance``
    (m), ``mixed_segment`` (m), ``control_interval`` (s), ``power_weight``, ``comfort_weight``,
    ``travel_weight``, ``end_stop_penalty``, ``reward_mode``, ``comfort_limit``, ``constraint_penalty``,
    ``sensors``, ``obs_noise``, ``actuation_power`` (W per valve at full opening), ``damper`` ("rhes" or
    "passive", the comfort reference), ``solver`` and ``rtol``, ``load_jump`` (``"settle"``, the fast solver's
    default: it takes the armature current's transient after each change of the load, 2-300 us long, as a
    closed-form layer with its energy booked, ``solvers.fast.settle_current``, about 30 % fewer solver steps
    with random loads, within the accuracy budget, docs/PERFORMANCE.md; ``"resolve"``: it integrates that
    transient, as the reference solver always does and every solver did before rhes-gym 0.5.0),
    ``render_mode``, ``randomize``, ``preview`` (m, points), ``obs_delay`` (control steps).

    ## Version History
    - v0: initial release; randomize, preview and obs_delay added in rhes-gym 0.2.0, opening_exponent in
      0.3.0 (off by default: the episodes of v0 are unchanged), load_jump in 0.4.0 (default "resolve", the
      episodes of v0 unchanged); in 0.5.0 the fast solver's default became "settle": the episodes of
      docs/evaluation moved by up to 0.10 % in mean power at 10 m/s and 0.62 % at 20 m/s (a learned policy on
      class A, 1.4 W), by at most 0.08 of their reward's 95 % half-width (the passive damper and the reference
      solver are unchanged bitwise); ``load_jump="resolve"`` plays every earlier episode bitwise. In the
      release after 0.5.0 the step's info gained ``cost`` (the episodes are unchanged bitwise).
    - The rule from now on (Gymnasium's): a change that moves an id's episodes beyond the accuracy budget
      (``rhes_gym.accuracy.BUDGET``) gets a new id version (``RHES-v1``), and this history says what it changed.
    """

    metadata = {"render_modes": ["human", "rgb_array"], "render_fps": 100}  # per instance: 1 / control_interval

    def __init__(
        self,
        params: RHESParams | None = None,
        precharge: float | None = None,
        action_mode: str = "load",
        load_range: tuple = (2.0, 500.0),
        load: float = 20.0,
        valve: float = 1.0,
        bypass: float = 0.0,
        road_classes=COMMON_CLASSES,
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
        randomize: dict | None = None,
        preview=None,
        obs_delay: int = 0,
        opening_exponent: float = 1.0,
        load_jump: str | None = None,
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
        self.opening_exponent = V.number("opening_exponent", opening_exponent, 1.0, 5.0)
        self.road_classes = parse_road_classes(road_classes)
        if isinstance(speed, (tuple, list)):
            self.speed_range = V.pair("speed", speed, *SPEED_RANGE, "m/s")
        else:
            self.speed_range = (V.number("speed", speed, *SPEED_RANGE, "m/s"),) * 2
        self.episode_length = V.number("episode_length", episode_length, 1.0, 1e5, "m")
        self.warmup_distance = V.number("warmup_distance", warmup_distance, 0.0, 1e4, "m")
        self.mixed_segment = V.number("mixed_segment", mixed_segment, 5.0, 1e4, "m")
        self.dt = V.number("control_interval", control_interval, 1e-3, 0.1, "s")
        self.obs_delay = V.integer("obs_delay", obs_delay, 0, MAX_OBS_DELAY)
        self.preview = check_preview(preview)
        self.randomize = check_randomize(self.params, randomize)
        length, copies = self._road_work()
        check_table_work("episode_length", self.episode_length, "m", length, DEFAULT_DX, copies)
        self.reward_spec = RewardSpec(power_weight, comfort_weight, travel_weight, end_stop_penalty, reward_mode,
                                      comfort_limit, constraint_penalty)
        self.sensors = V.choice("sensors", sensors, ("full", "car"))
        self.obs_noise = V.number("obs_noise", obs_noise, 0.0, 10.0)
        self.actuation_power = V.number("actuation_power", actuation_power, 0.0, 1e4, "W")
        self.damper = V.choice("damper", damper, M.DAMPERS)
        self.solver_name = solver_name(solver)
        self.rtol = None if rtol is None else solver_rtol(solver, rtol)
        self.load_jump = load_jump_of(solver, load_jump)
        if render_mode is not None:
            V.choice("render_mode", render_mode, self.metadata["render_modes"])
        self.render_mode = render_mode
        self.params_row = M.pack(self.params, damper)  # the packed parameters every car starts from
        self._init_spaces()
        self._engine = None
        self._readout = Readout(1, len(self.sensor_names), self.obs_noise, self.obs_delay)
        self._solver = None  # the reference solver, on that path
        E.warm_up()  # without the compiled core: numba's kernels compiled (or loaded) once, under a lock
        self._started = False
        self.road: Road | None = None
        self.speed = self.speed_range[0]
        self._history = None
        self._fig = None
        self._live = None
        # one frame per control step: a video recorded at render_fps plays in real time
        self.metadata = {**self.metadata, "render_fps": round(1.0 / self.dt)}

    def _road_work(self) -> tuple[float, int]:
        """The longest road an episode drives [m] and how many tables it draws (a mixed road: one a class)."""
        length = self.warmup_distance + self.episode_length + 2.0 * self.speed_range[1] * self.dt + self.preview[0]
        return length, len(set(self.segment_classes())) if "mixed" in self.road_classes else 1

    def segment_classes(self) -> list[str]:
        """The ISO classes a mixed road's segments are drawn from, uniformly: the ISO classes of
        ``road_classes``, or ``MIXED_CLASSES`` where it names none."""
        return [c for c in self.road_classes if c != "mixed"] or list(MIXED_CLASSES)

    def mean_normalisers(self) -> Normalisers:
        """The reward normalisers of the env's mean road: ``Phi(Omega_0)`` averaged over its draw of roads (a
        class of ``road_classes`` uniformly; a mixed road's equal segments' classes uniformly, so its mean is
        the mean of theirs) at the middle of the speed range, for the nominal car. On one ISO class at one
        speed it is that class's own pair, the very floats each episode uses; over several classes or mixed
        roads, one pair for every road, whose terms then add up to the roads' pooled power and squared
        acceleration (``agents.ride_limit``'s training reward)."""
        mixed = sum(iso_phi0(c) for c in self.segment_classes()) / len(self.segment_classes())
        phis = [mixed if c == "mixed" else iso_phi0(c) for c in self.road_classes]
        phi0 = phis[0] if len(set(phis)) == 1 else sum(phis) / len(phis)
        lo, hi = self.speed_range
        return Normalisers.of_iso(phi0, lo if lo == hi else 0.5 * (lo + hi), self.params.car, "mean road")

    def road_table_points(self) -> int:
        """Knots of the road table an episode keeps (``road.table_points``): what a car's road weighs."""
        return table_points(self._road_work()[0])

    def _init_spaces(self):
        self.observation_names = L.observation_names(self.sensors, self.action_inputs, self.preview)
        self.sensor_names = tuple(L.SENSOR_SETS[self.sensors])  # the observation's first entries
        n_act = len(self.action_inputs)
        self.action_space = spaces.Box(-1.0, 1.0, (n_act,), dtype=np.float32)
        n_obs = len(self.observation_names)
        self.observation_space = spaces.Box(-OBS_CLIP, OBS_CLIP, (n_obs,), dtype=np.float32)

    def engine_config(self) -> E.CarConfig:
        """The shared settings of the compiled engine for these kwargs (``engine.make_cars`` takes them)."""
        return E.CarConfig(
            dt=self.dt, rtol=solver_rtol("fast", self.rtol), load_range=self.load_range,
            actuation_power=self.actuation_power, reward=tuple(self.reward_spec.as_vector().tolist()),
            action_inputs=self.action_inputs, sensors=self.sensor_names,
            sensor_scales=tuple(SENSOR_SCALE[s] for s in self.sensor_names),
            preview=self.preview, opening_exponent=self.opening_exponent,
            settle=self.load_jump == "settle")

    def make_cars(self, n: int, parallel: bool = True, config: E.CarConfig | None = None) -> E.Cars:
        """A batch of ``n`` cars of these kwargs (``config``: another engine configuration, such as a replay's),
        for ``place_car`` to put on their episodes' roads."""
        return E.make_cars(self.engine_config() if config is None else config, n, self.params_row, parallel)

    def _cars(self) -> E.Cars:
        if self._engine is None:
            self._engine = self.make_cars(1, parallel=False)
        return self._engine

    # ------------------------------------------------------------------------------------------- episodes
    def _make_road(self, road_class: str, length: float, rng) -> Road:
        if road_class == "mixed":
            iso = self.segment_classes()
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

    def check_options(self, options) -> dict:
        """The reset options as a dict, every key and value checked (nothing is drawn or changed)."""
        if options is not None and not isinstance(options, dict):
            raise ValueError(f"options = {options!r} must be a dict with keys among {', '.join(RESET_OPTIONS)}")
        options = dict(options or {})
        unknown = set(options) - set(RESET_OPTIONS)
        if unknown:
            raise ValueError(f"unknown reset option(s) {sorted(unknown)}; valid: {', '.join(RESET_OPTIONS)}")
        if "speed" in options:
            options["speed"] = V.number("options['speed']", options["speed"], *SPEED_RANGE, "m/s")
        if "road" in options and not isinstance(options["road"], Road):
            raise ValueError(f"options['road'] = {options['road']!r} must be a Road")
        if options.get("road_class") not in (None, "mixed"):
            options["road_class"] = parse_road_classes([options["road_class"]], "options['road_class']")[0]
        return options

    def draw_episode(self, rng: np.random.Generator, options: dict) -> Episode:
        """The next episode's speed, road, its class, normalisers and end, drawn from ``rng`` (an env's own
        generator; the batched env keeps one per car) under checked ``options``."""
        speed = options["speed"] if "speed" in options else self.speed_range[0]
        if "speed" not in options and self.speed_range[1] > self.speed_range[0]:
            speed = float(rng.uniform(*self.speed_range))
        if "road" in options:
            road = options["road"]
            if road.length < self.warmup_distance + speed * self.dt:
                raise ValueError(f"options['road'] is {road.length:g} m long, shorter than the warm-up plus one step")
            road_class = road.road_class or road.kind
        else:
            road_class = options.get("road_class") or self.road_classes[int(rng.integers(len(self.road_classes)))]
            length = self.warmup_distance + self.episode_length + 2.0 * speed * self.dt + self.preview[0]
            road = self._make_road(road_class, length, rng)
        # the episode ends when the car reaches the end of the road, or episode_length after the warm-up
        x_end = min(road.x_start + road.length - speed * self.dt * 1.0001,
                    road.x_start + self.warmup_distance + self.episode_length)
        params, drawn = self.params, None
        if self.randomize:  # after the road and speed: without randomize the draws are those of before
            drawn = {k: float(rng.uniform(lo, hi)) for k, (lo, hi) in self.randomize.items()}
            params = self.params.replace(**drawn)
        norm = self._normalisers(road, speed, options, x_end, params)
        return Episode(speed, road, road_class, norm, x_end, params if drawn else None, drawn)

    def _normalisers(self, road: Road, speed: float, options: dict, x_end: float, params) -> Normalisers:
        """The reward's reference pair for this road (``rewards.Normalisers``): given as a reset option, the
        analytic one of an ISO or mixed road, or, for a measured profile, its passive run."""
        if "normalisers" in options:
            return Normalisers.given(options["normalisers"], speed, params.car)
        _, t_w = self.warmup_schedule(speed)
        steps = max(1, int(math.floor((x_end - road.x_start - self.warmup_distance) / (speed * self.dt) + 1e-9)) + 1)
        try:
            return Normalisers.for_road(road, speed, params, t_w, t_w + steps * self.dt, steps)
        except NoNormaliser as exc:
            raise ValueError(f"options['road']: {exc}; score it against an ISO class with reset(options={{'road': "
                             "road, 'normalisers': 'C'}) or give the pair, {'road_power_w': P, "
                             "'passive_accel_mps2': a}") from None

    def place_car(self, cars: E.Cars, i: int, ep: Episode, params_row=None) -> None:
        """Put car ``i`` of ``cars`` at rest at the start of episode ``ep`` with the held inputs."""
        cars.set_road(i, ep.road)
        r = ep.road
        if params_row is None and ep.params is not None:  # a randomised car: its own parameter row
            params_row = M.pack(ep.params, self.damper)
        p = self.params_row if params_row is None else params_row
        w0 = K.road_inputs(0.0, r.knots, r.z, r.dz, r.x_start, ep.speed)[0]
        x0 = M.rest_state(p, w0, valve=self.valve, bypass=self.bypass)
        cars.place(i, x0, ep.speed, ep.x_end, ep.norm, L.commands(self.load, self.valve, self.bypass),
                   self.action_of(self.load, self.valve, self.bypass), params_row)

    def unstartable(self, exc_text: str, params: RHESParams | None = None) -> ValueError:
        """The error of a parameter set the solver cannot integrate from the rest start."""
        suspects = (params or self.params).furthest_from_defaults() or ["none: every parameter is at its default"]
        return ValueError(f"the model cannot be integrated from the rest start with these parameters ({exc_text}, "
                          f"in the warm-up); the likely ones, furthest from their defaults: {'; '.join(suspects)}")

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        options = self.check_options(options)
        ep = self.draw_episode(self.np_random, options)
        self.speed, self.road, self.road_class, self._norm = ep.speed, ep.road, ep.road_class, ep.norm
        cars = self._cars()
        self._started = False
        self.place_car(cars, 0, ep)
        n_w, t_w = self.warmup_schedule()
        if self.solver_name == "fast":
            ok = cars.start(cars.all_cars, np.array([n_w]), np.array([t_w]))[0]
            if not ok:
                raise self.unstartable(f"fast solver: step size collapsed at t = {cars.SC[0, L.SC_T]:.6f} s")
        else:
            self._start_reference(cars, n_w, t_w)
        self._started = True
        self._history = {"t": [], "power": [], "accel": []} if self.render_mode else None
        info = {"road_class": self.road_class, "speed_mps": self.speed, "road_length_m": ep.road.length}
        if ep.drawn:
            info["randomized"] = dict(ep.drawn)
        self.episode_params = ep.params or self.params
        return self._observation(cars, fresh=True), info

    # -------------------------------------------------------------------------------- the reference path
    def _start_reference(self, cars, n_w, t_w):
        """The warm-up with the reference solver (``solvers.reference``), then the same start as the fast path."""
        self._solver = make_solver("reference", cars.P[0], self.road, self.speed, self.rtol)
        self._solver.reset(cars.X[0], 0.0)
        try:
            for k in range(n_w):
                self._solver.advance((k + 1) * t_w / n_w, *cars.CMD[0])
        except FloatingPointError as exc:
            raise self.unstartable(str(exc)) from None
        cars.X[0], cars.SC[0, L.SC_T] = self._solver.x, self._solver.t
        self._solver.max_penetration()
        # the engine's own start with no interval left: zero integrals, the ledger's start, the observation
        cars.begin(0)

    def _step_reference(self, cars, a):
        cars.apply_action(0, a)
        t1 = cars.SC[0, L.SC_T] + self.dt
        self._solver.q[:] = 0.0
        failed = False
        try:
            self._solver.advance(t1, *cars.CMD[0])
        except FloatingPointError:
            failed = True
        cars.X[0], cars.Q[0], cars.SC[0, L.SC_T] = self._solver.x, self._solver.q, t1
        cars.ST[0, F.ST_MAXPEN] = self._solver.max_penetration()
        cars.finish(0, failed)

    # ----------------------------------------------------------------------------------------------- step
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
                a[i] = 2.0 * cmd[ACTION_INPUTS.index(name)] ** (1.0 / self.opening_exponent) - 1.0
        return a

    def check_actions(self, actions, n: int) -> np.ndarray:
        """``n`` actions as an (n, entries) float64 array, refused whole before any of it takes effect: a
        wrong shape, or NaN or inf in car k's action."""
        raw = np.asarray(actions)
        na = len(self.action_inputs)
        if raw.size != n * na:
            raise ValueError(f"action has {raw.size} entries; action_mode {self.action_mode!r} takes {na} in [-1, 1]"
                             + (f" per car, {n * na} for {n} cars" if n > 1 else ""))
        if raw.dtype.kind == "c":  # numpy would cast it to its real part with only a warning
            c = raw.reshape(n, na)
            k = int(np.argmax((c.imag != 0).any(axis=1)))
            where = f"car {k}'s action" if n > 1 else "action"
            shown = "[" + ", ".join(f"{v:.6g}" for v in c[k].tolist()) + "]"
            raise ValueError(f"{where} = {shown} is complex; valid range is [-1, 1] (real numbers)")
        a = np.asarray(raw, dtype=np.float64).reshape(n, na)
        # a few entries are checked faster by math than by two ufuncs and a reduction
        if not (all(map(math.isfinite, a.ravel().tolist())) if a.size <= 16 else np.isfinite(a).all()):
            bad = ~np.isfinite(a)
            k = int(np.argmax(bad.any(axis=1)))
            where = f"car {k}'s action" if n > 1 else "action"
            shown = "[" + ", ".join(f"{v:.6g}" for v in a[k]) + "]"
            raise ValueError(f"{where} = {shown} contains NaN or inf; valid range is [-1, 1]")
        return a

    def step(self, action):
        if not getattr(self, "_started", False):
            raise RuntimeError("call reset() before step()")
        cars = self._engine
        S = cars.arrays
        if S.SC[0, L.SC_DONE]:
            raise RuntimeError("the episode has ended (terminated or truncated): call reset() before step()")
        a = self.check_actions(action, 1)
        if self.solver_name == "fast":
            cars.step(cars.all_cars, a)
        else:
            self._step_reference(cars, a)
        row = S.INFO[0]
        terminated, truncated = row[L.I_CODE] != L.T_NONE, row[L.I_TRUNC] > 0.0
        info = step_info(row, self.reward_spec.mode, self.road, self.road_class)
        if self._history is not None:
            self._history["t"].append(row[L.I_TIME])
            self._history["power"].append(info["power_w"])
            self._history["accel"].append(float(row[L.I_ACC]))
            if self.render_mode == "human":
                self.render()
        return self._observation(cars), float(row[L.I_REWARD]), bool(terminated), bool(truncated), info

    def _observation(self, cars, fresh: bool = False) -> np.ndarray:
        """The observation (``readout.Readout``): the engine's row, the sensors with their noise and
        ``obs_delay`` steps late (the first ones after a reset repeat the reset's reading)."""
        return self._readout.observe(cars.OBS, 0, (self.np_random,), fresh)

    @property
    def state(self) -> np.ndarray:
        """The model state of the car (model.STATE_NAMES) and its time [s]: ``(x, t)``."""
        return self._engine.X[0], float(self._engine.SC[0, L.SC_T])

    # ------------------------------------------------------------------------------------------- rendering
    def render(self):
        """``rgb_array``: the frame (an H x W x 3 uint8 array). ``human``: the frame in a live window in real
        time, frames skipped to keep pace (``render.LiveWindow``); one warning and no window without a display."""
        if self.render_mode is None:
            gym.logger.warn("render() called without a render_mode; pass render_mode='rgb_array' or 'human'")
            return None
        from .render import LiveWindow, env_frame

        if self.render_mode == "rgb_array":
            frame, self._fig = env_frame(self, self._fig)
            return frame
        if self._live is None:
            self._live = LiveWindow(self.dt)
        self._live.show(lambda fig: env_frame(self, fig), self.state[1])
        return None

    def close(self):
        if self._fig is not None:
            import matplotlib.pyplot as plt

            plt.close(self._fig)
            self._fig = None
        if self._live is not None:
            self._live.close()
            self._live = None

    def __getstate__(self):
        state = self.__dict__.copy()
        state["_fig"] = state["_live"] = None
        return state


class Episode(NamedTuple):
    """What ``RHESEnv.draw_episode`` draws: speed [m/s], road, its class, reward normalisers, end [m], and with
    ``randomize`` the car's parameters and the drawn values ({field: value})."""

    speed: float
    road: Road
    road_class: str
    norm: Normalisers
    x_end: float
    params: RHESParams | None = None
    drawn: dict | None = None


MAX_OBS_DELAY = 100  # control steps
MAX_PREVIEW = (20.0, 64)  # [m], points


def check_preview(preview) -> tuple[float, int]:
    """``preview=(distance [m], points)``: road heights at ``points`` positions evenly up to ``distance`` ahead of
    the wheel; None or (0, 0) for none."""
    if preview is None:
        return 0.0, 0
    if not isinstance(preview, (tuple, list)) or len(preview) != 2:
        raise ValueError(f"preview = {preview!r} must be (distance [m], points), such as (2.0, 8), or None")
    dist = V.number("preview distance", preview[0], 0.0, MAX_PREVIEW[0], "m", lo_open=True)
    points = V.integer("preview points", preview[1], 1, MAX_PREVIEW[1])
    return dist, points


def check_randomize(params: RHESParams, randomize) -> dict:
    """``randomize={"subsystem__field": (low, high)}``: each episode draws every named parameter uniformly in
    its range, from the env's own generator. Both ends are checked as the field itself is (a clear error for
    an unknown field, a value outside the field's valid range, or low > high); returned sorted by field."""
    if randomize is None:
        return {}
    if not isinstance(randomize, dict):
        raise ValueError(f"randomize = {randomize!r} must be a dict such as {{'car__m_s': (300.0, 450.0)}}")
    out = {}
    for key in sorted(randomize):
        rng = randomize[key]
        if not isinstance(rng, (tuple, list)) or len(rng) != 2:
            raise ValueError(f"randomize[{key!r}] = {rng!r} must be a (low, high) pair")
        lo, hi = (V.number(f"randomize[{key!r}]", v, -math.inf, math.inf) for v in rng)
        if lo > hi:
            raise ValueError(f"randomize[{key!r}] = ({lo:g}, {hi:g}): low is above high")
        for v in (lo, hi):  # the field's own checks, named by the field
            params.replace(**{key: v})
        out[key] = (lo, hi)
    return out


def info_of(row: np.ndarray, mode: str, road: Road, road_class: str) -> dict:
    """Deprecated: ``rhes_gym.readout.step_info``."""
    import warnings

    warnings.warn("rhes_gym.env.info_of moved to rhes_gym.readout.step_info", DeprecationWarning, stacklevel=2)
    return step_info(row, mode, road, road_class)
