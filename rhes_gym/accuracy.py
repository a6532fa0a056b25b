"""The fast solver's accuracy budget against the reference, and the cases it is measured on.

Budget (over 10 s runs at 10 m/s): mean regenerated power within 1 %, RMS body acceleration within 1 %, mean
absolute damping force within 5 %, ledger residual at most 1e-3 of the road work. Cases: classes A-D with
fixed loads of 5, 20 and 100 ohm; a random load schedule changed every 10 ms; and the bypass switched at
random every 10 ms at a 3 bar pre-charge; and classes E-H at 15 m/s with a random load, driven until the
first hard end-stop impact (an episode's end), 0.3-1.7 s. ``benchmarks/make_reference_data.py`` runs the reference on every
case and stores its results in ``tests/data/reference_runs.json``; ``tests/test_accuracy.py`` holds the fast
solver to the budget against them.
"""

from __future__ import annotations

import math

import numpy as np

from .params import RHESParams
from .road import Road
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
# schedule, from a scan of seeds 100-109 with the fast solver (the first seed of each class with an impact
# after 0.25 s: E 100 hits at 3.450 s, F 100 at 0.555 s, G 101 at 0.530 s, H 102 at 0.316 s).
IMPACT_SPEED = 15.0  # [m/s]
IMPACTS = (("E", 100, 3.46), ("F", 100, 0.56), ("G", 101, 0.54), ("H", 102, 0.32))


def cases():
    """Every budget case as (name, kwargs for ``simulate`` minus the solver)."""
    out = []
    for cls in "ABCD":
        road = dict(road_class=cls, seed=100 + "ABCD".index(cls))
        for load in (5.0, 20.0, 100.0):
            out.append((f"{cls}-{load:g}ohm", dict(road=road, load=load)))
        out.append((f"{cls}-random-load", dict(road=road, load=("random_load", 7))))
        out.append((f"{cls}-random-bypass-3bar", dict(road=road, load=20.0, bypass=("random_bypass", 11),
                                                       precharge=3e5)))
    for cls, seed, duration in IMPACTS:
        out.append((f"{cls}-impact", dict(road=dict(road_class=cls, seed=seed), load=("random_load", 7),
                                          speed=IMPACT_SPEED, duration=duration)))
    return out


def run_case(spec: dict, solver: str, rtol: float | None = None, duration: float | None = None, changes=None):
    """Simulate one case with ``solver``; returns its ``summary()``. ``changes`` (``subsystem__field``
    keywords of ``RHESParams.replace``) alter the model, for checking what the budget can detect."""
    duration = spec.get("duration", DURATION) if duration is None else duration
    params = RHESParams().replace(**(changes or {}))
    if "precharge" in spec:
        params = params.replace(accumulator__p_precharge=spec["precharge"])
    road = Road.iso8608(spec["road"]["road_class"], SPEED * DURATION, seed=spec["road"]["seed"])
    load = spec["load"]
    if isinstance(load, (tuple, list)):
        load = schedule(load[1], lambda r: math.exp(r.uniform(math.log(2.0), math.log(500.0))), duration)
    bypass = spec.get("bypass", 0.0)
    if isinstance(bypass, (tuple, list)):
        bypass = schedule(bypass[1], lambda r: float(r.integers(0, 2)), duration)
    tr = simulate(params, road, spec.get("speed", SPEED), load, duration=duration, solver=solver, rtol=rtol, bypass=bypass,
                  sample_interval=CONTROL_INTERVAL, control_interval=CONTROL_INTERVAL)
    out = tr.summary()
    out["wall_time_s"] = tr.wall_time_s
    return out


def relative_errors(fast: dict, ref: dict) -> dict:
    """Relative error of each budget quantity, and the fast run's ledger residual."""
    err = {k: (fast[k] - ref[k]) / abs(ref[k]) if ref[k] != 0 else abs(fast[k]) for k in BUDGET}
    err["ledger_residual_rel"] = fast["ledger_residual_rel"]
    return err
