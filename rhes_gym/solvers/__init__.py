"""Integrators behind one small interface: ``reset(x0, t0)`` then ``advance(t1, load, valve, bypass)``.

Both keep ``x`` (the state), ``q`` (the energy integrals since ``reset``, J) and ``t``. The physics step is
the solver's own adaptive choice; the control interval is the caller's.
"""

from __future__ import annotations

from .fast import FastSolver
from .reference import ReferenceSolver

SOLVERS = {"reference": ReferenceSolver, "fast": FastSolver}
DEFAULT_RTOL = {"reference": 1e-9, "fast": 1e-3}


def make_solver(name: str, params_vec, road, speed: float, rtol: float | None = None):
    """Build a solver by name: ``"reference"`` or ``"fast"``."""
    if name not in SOLVERS:
        raise ValueError(f"solver = {name!r} is not valid; choose one of {sorted(SOLVERS)}")
    rtol = DEFAULT_RTOL[name] if rtol is None else rtol
    if not (isinstance(rtol, (int, float)) and 1e-13 <= rtol <= 1e-2):
        raise ValueError(f"rtol = {rtol!r} is outside its valid range [1e-13, 1e-2]")
    return SOLVERS[name](params_vec, road, speed, rtol=rtol)


__all__ = ["FastSolver", "ReferenceSolver", "make_solver", "SOLVERS"]
