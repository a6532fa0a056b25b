"""Integrators behind one interface (``base.Solver``): the fast compiled RODAS4 and the scipy Radau reference.

The solver names are decided here and only here: ``SOLVERS`` maps each to its class, ``DEFAULT_RTOL`` to
its default tolerance and ``DEFAULT_LOAD_JUMP`` to how it integrates a change of the load by default;
``solver_name`` validates a name for every caller (the env, ``simulate``, the CLI).
"""

from __future__ import annotations

from .. import validation
from .base import STATS_KEYS, Solver
from .fast import LOAD_JUMPS, FastSolver
from .reference import ReferenceSolver

SOLVERS = {"fast": FastSolver, "reference": ReferenceSolver}
DEFAULT_RTOL = {"fast": 1e-3, "reference": 1e-9}
# the fast solver takes a load jump's electrical transient (2-300 us) as a closed-form layer by default (rhes-gym
# 0.5.0; about 30 % fewer steps with random loads, inside the accuracy budget: docs/PERFORMANCE.md); the reference
# always integrates it, as the yardstick must
DEFAULT_LOAD_JUMP = {"fast": "settle", "reference": "resolve"}
RTOL_RANGE = (1e-13, 1e-2)


def solver_name(name) -> str:
    """``name`` if it names a solver, else a clear error."""
    return validation.choice("solver", name, SOLVERS)


def solver_rtol(name: str, rtol=None) -> float:
    """The relative tolerance a solver runs at: ``rtol``, validated, or the solver's default."""
    if rtol is None:
        return DEFAULT_RTOL[solver_name(name)]
    return validation.number("rtol", rtol, *RTOL_RANGE)


def load_jump_of(name: str, load_jump=None) -> str:
    """``load_jump`` if valid for solver ``name``, or the solver's default (``DEFAULT_LOAD_JUMP``) if None:
    ``"settle"`` is the fast solver's only (the reference always integrates the electrical transient)."""
    if load_jump is None:
        return DEFAULT_LOAD_JUMP[solver_name(name)]
    value = validation.choice("load_jump", load_jump, LOAD_JUMPS)
    if value == "settle" and solver_name(name) != "fast":
        raise ValueError(f"load_jump = 'settle' is the fast solver's; solver = {name!r} always resolves "
                         "the transient (use load_jump='resolve')")
    return value


def make_solver(name: str, params_vec, road, speed: float, rtol: float | None = None,
                load_jump: str | None = None) -> Solver:
    """Build a solver by name (``"fast"`` or ``"reference"``) for one parameter vector, road and speed;
    ``load_jump`` (``"resolve"`` or the fast solver's ``"settle"``; None: the solver's default): how a change
    of the load is integrated."""
    load_jump = load_jump_of(name, load_jump)
    kwargs = {"load_jump": load_jump} if solver_name(name) == "fast" else {}
    return SOLVERS[solver_name(name)](params_vec, road, speed, rtol=solver_rtol(name, rtol), **kwargs)


__all__ = ["DEFAULT_LOAD_JUMP", "FastSolver", "LOAD_JUMPS", "ReferenceSolver", "Solver", "STATS_KEYS", "SOLVERS", "load_jump_of",
           "make_solver", "solver_name"]
