"""Integrators behind one interface (``base.Solver``): the fast compiled RODAS4 and the scipy Radau reference.

The solver names are decided here and only here: ``SOLVERS`` maps each to its class and ``DEFAULT_RTOL`` to
its default tolerance; ``solver_name`` validates a name for every caller (the env, ``simulate``, the CLI).
"""

from __future__ import annotations

from .. import validation
from .base import STATS_KEYS, Solver
from .fast import FastSolver
from .reference import ReferenceSolver

SOLVERS = {"fast": FastSolver, "reference": ReferenceSolver}
DEFAULT_RTOL = {"fast": 1e-3, "reference": 1e-9}
RTOL_RANGE = (1e-13, 1e-2)


def solver_name(name) -> str:
    """``name`` if it names a solver, else a clear error."""
    return validation.choice("solver", name, SOLVERS)


def solver_rtol(name: str, rtol=None) -> float:
    """The relative tolerance a solver runs at: ``rtol``, validated, or the solver's default."""
    if rtol is None:
        return DEFAULT_RTOL[solver_name(name)]
    return validation.number("rtol", rtol, *RTOL_RANGE)


def make_solver(name: str, params_vec, road, speed: float, rtol: float | None = None) -> Solver:
    """Build a solver by name (``"fast"`` or ``"reference"``) for one parameter vector, road and speed."""
    return SOLVERS[solver_name(name)](params_vec, road, speed, rtol=solver_rtol(name, rtol))


__all__ = ["FastSolver", "ReferenceSolver", "Solver", "STATS_KEYS", "SOLVERS", "make_solver", "solver_name"]
