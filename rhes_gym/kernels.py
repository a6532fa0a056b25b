"""Python's own calls into the compiled kernels: one state's outputs, stored energy and right-hand side, the road's
inputs at one time. On the compiled core where it is built (``native``: no compile, the same numbers to the bit),
else on the numba kernels (``model``, ``road``), which compile on their first use.

The batch's and the single env's steps do not come here: ``engine.Cars`` calls the core (or numba) itself.
"""

from __future__ import annotations

import numpy as np

from . import model as M
from . import native as N
from . import road as R

ON_CORE = N.ENGINE == "c"


def outputs(x, u, p, out, scratch=None) -> None:
    """``model.outputs`` of state ``x`` under inputs ``u`` into ``out`` (``scratch``: numba's, OUTPUTS_SCRATCH
    floats; the core needs none)."""
    if ON_CORE:
        N.outputs(x, u, p, out)
    else:
        M.outputs(x, u, p, out, np.empty(M.OUTPUTS_SCRATCH) if scratch is None else scratch)


def stored_energy(x, w, p, out) -> None:
    """``model.stored_energy`` of state ``x`` on road height ``w`` [m] into ``out``."""
    (N.stored_energy if ON_CORE else M.stored_energy)(x, w, p, out)


def evaluate(x, u, p, f, pw, want_jac, jac, jq, ft, qt, wk) -> float:
    """``model.evaluate`` (``wk``: numba's workspace, ``model.jacobian_workspace()``; the core has its own);
    returns the body acceleration [m/s^2]."""
    if ON_CORE:
        return N.evaluate(x, u, p, f, pw, want_jac, jac, jq, ft, qt)
    return M.evaluate(x, u, p, f, pw, want_jac, jac, jq, ft, qt, wk)[0]


def end_stop_penetration(defl: float, p) -> float:
    """``model.end_stop_penetration``: the deepest end-stop penetration [m] at deflection ``defl`` [m] (the kernel's
    own arithmetic, run by Python: two subtractions need no compiled call)."""
    de, dc = M.end_stop_penetrations.py_func(defl, p)
    return de if de > dc else dc


def road_inputs(t, knots, z, dz, x_start, speed) -> tuple:
    """``road.road_inputs``: the height w [m], dw/dt [m/s] and d2w/dt2 [m/s^2] a car meets at time ``t`` [s]."""
    return (N.road_inputs if ON_CORE else R.road_inputs)(t, knots, z, dz, x_start, speed)
