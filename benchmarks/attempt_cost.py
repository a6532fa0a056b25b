"""What one RODAS4 attempt of the fast solver costs, piece by piece, on one core.

    python benchmarks/attempt_cost.py [--repeats 50]

States are taken from 1 s of class C at 10 m/s and 20 ohm (after 1 s of settling); each piece is timed in a
compiled loop over those states, so the figures are per call, without Python. Cumulative rows: the
right-hand side with its Jacobian (once per accepted step), then the factorisation of the 7 x 7 core block,
then the six stages (five right-hand sides and six solves), then the error estimates; and one right-hand
side without the Jacobian, and one stage solve after the factorisation (``_stage``: the core block's
triangular solves and the quadratures' part). In brackets, a row's own cost. The best of three passes of
``--repeats`` loops is kept (the machine is shared).
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from numba import njit

from rhes_gym import model as M
from rhes_gym.params import RHESParams
from rhes_gym.road import Road
from rhes_gym.solvers import fast as F


@njit(cache=False)
def _loop(X, p, knots, z, dz, xs, what, reps):
    ws, piv = np.zeros(F.WORKSPACE), np.zeros(F.NC, dtype=np.int64)
    f, pw, ft, qt, jac, jq, e, aux, wv, kk, qk, tmp, wk, dummy, led, qacc, ch = F._carve(ws)
    s0, s1, xn = led
    lu = (e, piv, aux, wv)
    u = np.zeros(M.N_INPUT)
    u[M.U_RL], u[M.U_VALVE] = 20.0, 1.0
    stats = np.zeros(F.N_STATS)
    road = (knots, z, dz, xs, 10.0)
    h, acc = 1e-3, 0.0
    fac = 1.0 / (h * F._GAMMA)
    for _ in range(reps):
        for k in range(X.shape[0]):
            x, t = X[k], 1.0 + k * 1e-3
            F._set_road(u, t, knots, z, dz, xs, 10.0)
            if what == 4:  # one right-hand side alone
                M.evaluate(x, u, p, f, pw, False, dummy, dummy, ft, qt, dummy)
                acc += f[1]
                continue
            M.evaluate(x, u, p, f, pw, True, jac, jq, ft, qt, wk)
            if what >= 1:
                F._factor(jac, fac, e, piv, aux)
            if what == 5:  # one stage solve
                F._stage(jac, fac, e, piv, aux, wv, jq, h * F._GAMMA, f, pw, tmp[5], tmp[6])
                acc += tmp[5][1]
                continue
            if what >= 2:
                F._stages(x, t, h, f, pw, ft, qt, jac, jq, fac, lu, kk, qk, tmp, dummy, ch, p, u, road, stats)
            if what >= 3:
                err = F._error_norm(x, tmp[0], kk[5], qk, qacc, 1e-3)
                acc += err + F._ledger_error(x, tmp[0], kk[5], qk, u[M.U_W], u[M.U_W], p, s0, s1, xn, 1e-3)
            acc += f[1]
    return acc


# (row, the row it adds to): a row's own cost is its time less that row's
ROWS = (("right-hand side and Jacobian", None), ("+ factorisation", 0), ("+ six stages", 1),
        ("+ error estimates", 2), ("one right-hand side", None), ("+ one stage solve", 1))


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeats", type=int, default=50, help="loops over the states per pass")
    args = ap.parse_args(argv)
    if args.repeats < 1:
        ap.error(f"--repeats = {args.repeats} must be at least 1")
    p = M.pack(RHESParams(), "rhes")
    road = Road.iso8608("C", 100.0, seed=3)
    sol = F.FastSolver(p, road, 10.0)
    sol.reset(M.rest_state(p, float(road.in_time(0.0, 10.0)[0]), valve=1.0, bypass=0.0))
    states = np.array([sol.advance(k * 1e-3, 20.0, 1.0, 0.0).copy() for k in range(1, 2001)])[1000:]
    X = np.ascontiguousarray(states)
    print(f"ns per call, over {len(X)} states of class C at 20 ohm, best of 3 passes of {args.repeats} loops")
    times = []
    for what, (name, base) in enumerate(ROWS):
        _loop(X, p, road.knots, road.z, road.dz, road.x_start, what, 1)
        best = np.inf
        for _ in range(3):
            t0 = time.perf_counter()
            _loop(X, p, road.knots, road.z, road.dz, road.x_start, what, args.repeats)
            best = min(best, (time.perf_counter() - t0) / (args.repeats * len(X)) * 1e9)
        times.append(best)
        own = f"  ({best - times[base]:+7.0f})" if base is not None else ""
        print(f"  {name:30s} {best:7.0f}{own}")


if __name__ == "__main__":
    main()
