"""The reference solver: scipy's Radau IIA (order 5, L-stable, adaptive) at tight tolerance.

The yardstick the fast solver is measured against, so it is chosen for accuracy, not speed: an independent
implicit collocation method (not a Rosenbrock method), the model's analytic Jacobian, and the energy ledger's
power flows integrated as quadrature components of the same ODE. It restarts at every call, so held inputs
that jump between calls (a load schedule) never sit inside a step.
"""

from __future__ import annotations

import numpy as np

from .. import kernels as K
from .. import model as M

NS, NQ = M.N_STATE, M.N_QUAD


def _rate(t, ya):
    """The suspension's rate: its zeros are the deflection's extremes (a solve_ivp event, not terminal)."""
    return ya[M.V_S] - ya[M.V_US]


class ReferenceSolver:
    """scipy Radau behind the solver interface (``solvers.base.Solver``).

    Args:
        params_vec: packed parameters (``model.pack``).
        road: the ``Road`` to drive; ``speed`` in m/s.
        rtol: relative tolerance; absolute tolerances are ``rtol * model.STATE_SCALE`` (and 1e-12 J for energies).
        max_step: largest step [s] (each call is one control interval at most anyway).
    """

    name = "reference"

    def __init__(self, params_vec, road, speed, rtol: float = 1e-9, max_step: float = np.inf):
        self.p = np.ascontiguousarray(params_vec, dtype=float)
        self.road = road
        self.speed = float(speed)
        self.rtol = float(rtol)
        self.max_step = float(max_step)
        self.atol = np.concatenate([self.rtol * M.STATE_SCALE, np.full(NQ, 1e-12)])
        self.u = np.zeros(M.N_INPUT)
        self._stats = {"nfev": 0, "njev": 0, "nlu": 0}
        self._max_pen = 0.0
        self._f = np.empty(NS)
        self._pw = np.empty(NQ)
        self._jac = np.zeros((NS, NS))
        self._jq = np.zeros((NQ, NS))
        self._ft = np.empty(NS)
        self._qt = np.empty(NQ)
        self._wk = M.jacobian_workspace()
        self.x = None
        self.q = np.zeros(NQ)
        self.t = 0.0

    def reset(self, x0, t0: float = 0.0) -> None:
        """Start from state ``x0`` at time ``t0`` [s], with the energy integrals at zero."""
        self.x = np.array(x0, dtype=float)
        self.t = float(t0)
        self.q[:] = 0.0

    def _set_road(self, t):
        r = self.road
        self.u[M.U_W], self.u[M.U_WD], self.u[M.U_WDD] = K.road_inputs(t, r.knots, r.z, r.dz, r.x_start, self.speed)

    def stats(self) -> dict:
        """Right-hand sides, Jacobians and LU factorisations as scipy counts them; it reports no steps."""
        return {"steps": None, "rejected": None, **self._stats, "hmin": None}

    def max_penetration(self) -> float:
        """Deepest end-stop penetration [m] since the last call, inside the intervals too, then reset."""
        pen, self._max_pen = self._max_pen, 0.0
        return pen

    def _fun(self, t, ya):
        self._set_road(t)
        K.evaluate(ya[:NS], self.u, self.p, self._f, self._pw, False, self._jac, self._jq, self._ft, self._qt, self._wk)
        return np.concatenate([self._f, self._pw])

    def _jacobian(self, t, ya):
        self._set_road(t)
        K.evaluate(ya[:NS], self.u, self.p, self._f, self._pw, True, self._jac, self._jq, self._ft, self._qt, self._wk)
        full = np.zeros((NS + NQ, NS + NQ))
        full[:NS, :NS] = self._jac
        full[NS:, :NS] = self._jq
        return full

    def advance(self, t1: float, load: float, valve: float, bypass: float) -> np.ndarray:
        """Integrate to ``t1`` [s] with the load [ohm] and the valve/bypass commands held."""
        return self.advance_many([t1], load, valve, bypass)[-1]

    def advance_many(self, times, load: float, valve: float, bypass: float) -> np.ndarray:
        """Integrate through increasing ``times`` [s] with the inputs held, in one solve (one restart);
        the states there (Radau's dense output at intermediate times), one row each."""
        self.u[M.U_RL] = load
        self.u[M.U_VALVE] = valve
        self.u[M.U_BYPASS] = bypass
        times = np.asarray(times, dtype=float)
        t1 = float(times[-1])
        y0 = np.concatenate([self.x, np.zeros(NQ)])
        from scipy.integrate import solve_ivp  # here, not at import: scipy.integrate alone takes 0.6 s to load

        sol = solve_ivp(
            self._fun, (self.t, t1), y0, method="Radau", rtol=self.rtol, atol=self.atol, jac=self._jacobian,
            max_step=self.max_step, first_step=min(1e-6, t1 - self.t), t_eval=times, events=_rate,
        )
        if sol.status != 0:
            raise FloatingPointError(f"reference solver failed at t = {self.t:.6f} s: {sol.message}")
        self._stats["nfev"] += sol.nfev
        self._stats["njev"] += sol.njev
        self._stats["nlu"] += sol.nlu
        self.x = sol.y[:NS, -1].copy()
        # the deepest penetration lies at an extreme of the deflection: a zero of its rate inside the
        # interval (located on Radau's dense output) or the interval's end
        for y in [*sol.y_events[0], self.x]:
            self._max_pen = max(self._max_pen, K.end_stop_penetration(y[M.X_S] - y[M.X_US], self.p))
        self.q += sol.y[NS:, -1]
        self.t = t1
        return sol.y[:NS].T
