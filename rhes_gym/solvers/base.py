"""The one interface every integrator of the model implements (``FastSolver``, ``ReferenceSolver``).

A solver is built for one packed parameter vector, one road and one speed, then driven interval by interval:
``reset(x0, t0)`` sets the state, ``advance(t1, load, valve, bypass)`` integrates to ``t1`` with those inputs
held, ``advance_many(times, ...)`` does the same through several output times. Between calls it keeps ``x``
(the state), ``t`` (its time) and ``q`` (the time integrals of the ledger's power flows and of the comfort and
road-holding integrands since ``reset``, ``model.N_QUAD`` of them). The physics step is the solver's own
adaptive choice; the control interval is the caller's.
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

import numpy as np

# The keys of ``Solver.stats()``; a value a solver cannot count is None (scipy does not report rejected steps).
STATS_KEYS = ("steps", "rejected", "nfev", "njev", "nlu", "hmin")


@runtime_checkable
class Solver(Protocol):
    """What the env, ``simulate`` and the accuracy budget rely on; nothing else of a solver is used."""

    name: str
    x: np.ndarray  # state, model.STATE_NAMES
    t: float  # time of ``x`` [s]
    q: np.ndarray  # integrals since reset() [J, m^2/s^3, N^2 s], model.N_QUAD; callers may zero it

    def reset(self, x0, t0: float = 0.0) -> None:
        """Start from state ``x0`` at time ``t0`` [s], with the integrals at zero."""

    def advance(self, t1: float, load: float, valve: float, bypass: float) -> np.ndarray:
        """Integrate to ``t1`` [s] with the load [ohm] and the valve and bypass openings held; the state."""

    def advance_many(self, times, load: float, valve: float, bypass: float) -> np.ndarray:
        """Integrate through increasing ``times`` [s] with the inputs held; the states there, a row each."""

    def stats(self) -> dict:
        """Work since construction: ``STATS_KEYS`` (accepted and rejected steps, right-hand sides, Jacobians,
        LU factorisations, smallest accepted step [s])."""

    def max_penetration(self) -> float:
        """The deepest end-stop penetration [m] (0 if none) since the last call, then forgotten."""
