"""The fast solver's accuracy budget against the reference, and the cases it is measured on.

Budget (over 10 s runs at 10 m/s): mean regenerated power within 1 %, RMS body acceleration within 1 %, mean
absolute damping force within 5 %, ledger residual at most 1e-3 of the road work. Cases: classes A-D with
fixed loads of 5, 20 and 100 ohm; a random load schedule changed every 10 ms; and the bypass switched at
random every 10 ms at a 3 bar pre-charge. ``benchmarks/make_reference_data.py`` runs the reference on every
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
    return out


def run_case(spec: dict, solver: str, rtol: float | None = None, duration: float = DURATION, changes=None):
    """Simulate one case with ``solver``; returns its ``summary()``. ``changes`` (``subsystem__field``
    keywords of ``RHESParams.replace``) alter the model, for checking what the budget can detect."""
    params = RHESParams().replace(**(changes or {}))
    if "precharge" in spec:
        params = params.replace(accumulator__p_precharge=spec["precharge"])
    road = Road.iso8608(spec["road"]["road_class"], SPEED * DURATION, seed=spec["road"]["seed"])
    load = spec["load"]
    if isinstance(load, (tuple, list)):
        load = schedule(load[1], lambda r: math.exp(r.uniform(math.log(2.0), math.log(500.0))))
    bypass = spec.get("bypass", 0.0)
    if isinstance(bypass, (tuple, list)):
        bypass = schedule(bypass[1], lambda r: float(r.integers(0, 2)))
    tr = simulate(params, road, SPEED, load, duration=duration, solver=solver, rtol=rtol, bypass=bypass,
                  sample_interval=CONTROL_INTERVAL, control_interval=CONTROL_INTERVAL)
    out = tr.summary()
    out["wall_time_s"] = tr.wall_time_s
    return out


def relative_errors(fast: dict, ref: dict) -> dict:
    """Relative error of each budget quantity, and the fast run's ledger residual."""
    err = {k: (fast[k] - ref[k]) / abs(ref[k]) if ref[k] != 0 else abs(fast[k]) for k in BUDGET}
    err["ledger_residual_rel"] = fast["ledger_residual_rel"]
    return err
