"""The fast solver's accuracy budget against the reference, and the cases it is measured on.

Budget (over 10 s runs at 10 m/s): mean regenerated power within 1 %, RMS body acceleration within 1 %, mean
absolute damping force within 5 %, ledger residual at most 1e-3 of the road work. Cases: classes A-D with
fixed loads of 5, 20 and 100 ohm; a random load schedule changed every 10 ms; and the bypass switched at
random every 10 ms at a 3 bar pre-charge; and classes E-H at 15 m/s with a random load, driven until the
first hard end-stop impact (an episode's end), 0.27-0.69 s. ``benchmarks/make_reference_data.py`` runs the reference on every
case and stores its results in ``tests/data/reference_runs.json``; ``tests/test_accuracy.py`` holds the fast
solver to the budget against them.

``run_cases_engine`` runs the same cases through the envs' own compiled step (``rhes_gym.engine``): every case
a car of one batch advanced by the batched env's parallel call, or each case alone in the single env's serial
call. ``benchmarks/accuracy.py`` holds both paths to the budget too.
"""

from __future__ import annotations

import math

import numpy as np

from .params import RHESParams
from .road import COMMON_CLASSES, Road
from .simulate import simulate

BUDGET = {"mean_power_w": 0.01, "rms_body_accel_mps2": 0.01, "mean_abs_damping_force_n": 0.05}
LEDGER_BUDGET = 1e-3
DURATION = 10.0  # [s]
SPEED = 10.0  # [m/s]
CONTROL_INTERVAL = 0.01  # [s]


def schedule(seed: int, values, duration: float = DURATION, dt: float = CONTROL_INTERVAL):
    """A reproducible piecewise-constant schedule: a random draw from ``values`` (a callable rng -> value)
    every ``dt`` seconds, as a callable of time."""
    rng = np.random.default_rng(seed)
    n = int(round(duration / dt)) + 1
    table = np.array([values(rng) for _ in range(n)])

    def at(t: float) -> float:
        return float(table[min(int(t / dt + 1e-9), n - 1)])

    return at


# Rough roads driven until the first hard end-stop impact, where an env episode terminates: (class, road
# seed, duration [s] to the end of the 10 ms interval of the impact) at IMPACT_SPEED with the random load
# schedule. From a scan of seeds 100-115 (fast solver at rtol 1e-6, 0.1 ms samples): the first seed of each
# class whose impact comes after 0.25 s and at least 2.5 ms from an interval's ends, so that no solver's
# error can move it into the next interval (E 108 hits at 0.6871 s, F 100 at 0.5545 s, G 107 at 0.2627 s,
# H 102 at 0.3159 s). E 100 and G 101, the cases before, hit 0.0 and 0.9 ms from an interval's end: the env
# ended the episode an interval before the reference's window.
IMPACT_SPEED = 15.0  # [m/s]
IMPACTS = (("E", 108, 0.69), ("F", 100, 0.56), ("G", 107, 0.27), ("H", 102, 0.32))


def cases():
    """Every budget case as (name, kwargs for ``simulate`` minus the solver)."""
    out = []
    for k, cls in enumerate(COMMON_CLASSES):
        road = dict(road_class=cls, seed=100 + k)
        for load in (5.0, 20.0, 100.0):
            out.append((f"{cls}-{load:g}ohm", dict(road=road, load=load)))
        out.append((f"{cls}-random-load", dict(road=road, load=("random_load", 7))))
        out.append((f"{cls}-random-bypass-3bar", dict(road=road, load=20.0, bypass=("random_bypass", 11),
                                                       precharge=3e5)))
    for cls, seed, duration in IMPACTS:
        out.append((f"{cls}-impact", dict(road=dict(road_class=cls, seed=seed), load=("random_load", 7),
                                          speed=IMPACT_SPEED, duration=duration)))
    return out


def _params(spec: dict, changes=None) -> RHESParams:
    params = RHESParams().replace(**(changes or {}))
    if "precharge" in spec:
        params = params.replace(accumulator__p_precharge=spec["precharge"])
    return params


def _road(spec: dict) -> Road:
    return Road.iso8608(spec["road"]["road_class"], SPEED * DURATION, seed=spec["road"]["seed"])


def _schedules(spec: dict, duration: float):
    """The case's load [ohm] and bypass opening [-]: constants, or callables of time for the schedules."""
    load = spec["load"]
    if isinstance(load, (tuple, list)):
        load = schedule(load[1], lambda r: math.exp(r.uniform(math.log(2.0), math.log(500.0))), duration)
    bypass = spec.get("bypass", 0.0)
    if isinstance(bypass, (tuple, list)):
        bypass = schedule(bypass[1], lambda r: float(r.integers(0, 2)), duration)
    return load, bypass


def run_case(spec: dict, solver: str, rtol: float | None = None, duration: float | None = None, changes=None,
             load_jump: str | None = None):
    """Simulate one case with ``solver``; returns its ``summary()``. ``changes`` (``subsystem__field``
    keywords of ``RHESParams.replace``) alter the model, for checking what the budget can detect;
    ``load_jump``: ``simulate``'s."""
    duration = spec.get("duration", DURATION) if duration is None else duration
    params = _params(spec, changes)
    road = _road(spec)
    load, bypass = _schedules(spec, duration)
    tr = simulate(params, road, spec.get("speed", SPEED), load, duration=duration, solver=solver, rtol=rtol, bypass=bypass,
                  sample_interval=CONTROL_INTERVAL, control_interval=CONTROL_INTERVAL, load_jump=load_jump)
    out = tr.summary()
    out["wall_time_s"] = tr.wall_time_s
    return out


def relative_errors(fast: dict, ref: dict) -> dict:
    """Relative error of each budget quantity, and the fast run's ledger residual."""
    err = {k: (fast[k] - ref[k]) / abs(ref[k]) if ref[k] != 0 else abs(fast[k]) for k in BUDGET}
    err["ledger_residual_rel"] = fast["ledger_residual_rel"]
    return err


def run_cases_engine(specs: list[dict], rtol: float | None = None, batched: bool = True,
                     load_jump: str | None = None) -> list[dict]:
    """Every case of ``specs`` through the envs' compiled step (``engine.Cars``), driven by actions that set its
    load and bypass schedules, from the rest start (no warm-up) to the end of its duration; returns the
    quantities of the budget as ``run_case`` does. ``batched``: all cases are the cars of one batch, advanced
    together by the batched env's parallel call; else each case alone in the single env's serial call."""
    import time

    from . import engine as E
    from . import layout as L
    from . import model as M
    from .env import Episode, RHESEnv
    from .rewards import Normalisers

    proto = RHESEnv(action_mode="load+bypass", warmup_distance=0.0, rtol=rtol, load_jump=load_jump)
    durations = [spec.get("duration", DURATION) for spec in specs]
    plans = [[f if callable(f) else (lambda t, c=f: c) for f in _schedules(spec, d)] for spec, d in zip(specs, durations)]
    groups = [list(range(len(specs)))] if batched else [[k] for k in range(len(specs))]
    out = [None] * len(specs)
    for group in groups:
        cars = proto.make_cars(len(group), parallel=batched)
        for i, k in enumerate(group):
            spec, (load, bypass) = specs[k], plans[k]
            speed, road = spec.get("speed", SPEED), _road(spec)
            p = M.pack(_params(spec), "rhes")
            ep = Episode(speed, road, road.road_class, Normalisers(1.0, 1.0, "accuracy"),
                         road.x_start + speed * (durations[k] - 0.5 * CONTROL_INTERVAL))  # truncates at the last step
            proto.place_car(cars, i, ep, p)
            cmd = L.commands(load(0.0), 1.0, bypass(0.0))  # at rest, the valves where first commanded (simulate's)
            cars.X[i] = M.rest_state(p, float(road.in_time(0.0, speed)[0]), valve=cmd[L.CMD_VALVE],
                                     bypass=cmd[L.CMD_BYPASS])
            cars.CMD[i] = cmd
        t0 = time.perf_counter()
        cars.start(cars.all_cars, np.zeros(len(group), dtype=np.int64), np.zeros(len(group)))
        force = [[cars.ES[i, E.ES_OUT + M.O_FORCE]] for i in range(len(group))]
        acc2 = np.zeros(len(group))
        live = np.ones(len(group), dtype=bool)
        for step in range(int(round(max(durations[k] for k in group) / CONTROL_INTERVAL))):
            t = step * CONTROL_INTERVAL
            actions = np.array([proto.action_of(plans[k][0](t), 1.0, plans[k][1](t))
                                for k in group]).reshape(len(group), 2)
            moving = np.flatnonzero(live)
            cars.step(moving, actions)
            for i in moving:
                row = cars.INFO[i]
                force[i].append(row[L.I_FORCE])
                acc2[i] += row[L.I_ACC_RMS] ** 2 * CONTROL_INTERVAL
                if row[L.I_CODE] != L.T_NONE or row[L.I_TRUNC] > 0.0:
                    live[i] = False
        wall = time.perf_counter() - t0
        for i, k in enumerate(group):
            row = cars.INFO[i]
            dur = len(force[i]) * CONTROL_INTERVAL - CONTROL_INTERVAL
            f = np.abs(np.array(force[i]))
            road_j = row[L.I_LED_ROAD]
            out[k] = {"duration_s": dur, "mean_power_w": row[L.I_LED_REGEN] / dur,
                      "rms_body_accel_mps2": math.sqrt(acc2[i] / dur),
                      "mean_abs_damping_force_n": float(np.trapezoid(f, dx=CONTROL_INTERVAL) / dur),
                      "road_work_j": road_j, "ledger_residual_rel": row[L.I_LED_RES] / road_j if road_j > 0 else 0.0,
                      "termination": int(row[L.I_CODE]), "wall_time_s": wall / len(group)}
    return out


# ------------------------------------------------------------------------------- the ledger, fuzzed
# The budget cases above are a handful of episodes; a ledger that fails only in a rare episode (an impact on a
# particular bump, the pressure limit crossed within a step) needs many. ``ledger_fuzz`` drives the batched env
# (bitwise the single env) over every road class, speeds drawn over the envs' range and the action patterns a
# controller can produce at its extremes, and reports every episode's own ``ledger_residual_rel``.
FUZZ_MODES = ("load", "load+bypass", "load+valve")
FUZZ_PATTERNS = ("held at -1", "held at a random corner", "bang-bang", "uniform")
FUZZ_CLASSES = "ABCDEFGH"
FUZZ_SPEEDS = (5.0, 40.0)  # [m/s]
FUZZ_EPISODE = 20.0  # [m] short episodes, so that many end (and close their ledgers)
FUZZ_WARMUP = 2.0  # [m]


def ledger_fuzz(steps: int, seed: int = 0, cars: int = 32, classes: str = FUZZ_CLASSES, modes=FUZZ_MODES,
                speed=FUZZ_SPEEDS, progress=None) -> list[dict]:
    """Every episode's ledger over about ``steps`` car-steps of seeded fuzzing: ``cars`` cars per (action
    mode, road class) group, car i driving pattern ``FUZZ_PATTERNS[i % 4]``, each group
    ``steps // (groups * cars)`` control steps long. Returns one dict per episode that ended (terminated or
    truncated): its mode, class, speed [m/s], pattern, termination ('' when truncated), length in steps, road
    work [J] and ``ledger_residual_rel``. ``progress``: called with (group, groups) after each group."""
    import gymnasium as gym
    from gymnasium.vector import AutoresetMode

    from . import validation as V

    steps = V.integer("steps", steps, 1)
    cars = V.integer("cars", cars, len(FUZZ_PATTERNS))
    groups = [(m, c) for m in modes for c in classes]
    per_group = max(1, steps // (len(groups) * cars))
    rng = np.random.default_rng(seed)
    out = []
    for g, (mode, cls) in enumerate(groups):
        env = gym.make_vec("RHES-v0", num_envs=cars, autoreset_mode=AutoresetMode.SAME_STEP, action_mode=mode,
                           road_classes=(cls,), speed=speed, episode_length=FUZZ_EPISODE,
                           warmup_distance=FUZZ_WARMUP)
        env.reset(seed=int(rng.integers(1 << 30)))
        n_act = env.single_action_space.shape[0]
        pattern = np.arange(cars) % len(FUZZ_PATTERNS)
        corner = rng.choice([-1.0, 1.0], size=(cars, n_act))
        length = np.zeros(cars, dtype=np.int64)
        for _ in range(per_group):
            a = rng.uniform(-1.0, 1.0, size=(cars, n_act))
            a[pattern == 0] = -1.0
            a[pattern == 1] = corner[pattern == 1]
            bang = rng.choice([-1.0, 1.0], size=(cars, n_act))
            a[pattern == 2] = bang[pattern == 2]
            _, _, term, trunc, info = env.step(a.astype(np.float32))
            length += 1
            final = info.get("final_info", {})
            for i in np.flatnonzero(term | trunc):
                ended = "_termination" in final and final["_termination"][i]
                out.append({"mode": mode, "road_class": cls, "speed_mps": float(final["speed_mps"][i]),
                            "pattern": FUZZ_PATTERNS[pattern[i]],
                            "termination": final["termination"][i] if ended else "",
                            "steps": int(length[i]), "road_work_j": float(final["ledger_road_work_j"][i]),
                            "ledger_residual_rel": float(final["ledger_residual_rel"][i])})
                length[i] = 0
        env.close()
        if progress is not None:
            progress(g + 1, len(groups))
    return out


def fuzz_summary(episodes: list[dict]) -> dict:
    """The fuzz's episodes by how they ended (truncated, or each termination): their number and the worst
    ``|ledger_residual_rel|`` with its episode."""
    out = {}
    for ep in episodes:
        kind = ep["termination"] or "truncated"
        row = out.setdefault(kind, {"episodes": 0, "worst": None})
        row["episodes"] += 1
        if row["worst"] is None or abs(ep["ledger_residual_rel"]) > abs(row["worst"]["ledger_residual_rel"]):
            row["worst"] = ep
    return out
