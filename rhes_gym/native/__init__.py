"""The compiled core: ``rhes_core.c``, built by pip at install as the module ``rhes_gym.native._core``.

The C kernels are the numba kernels' twin, to the bit (``rhes_core.c`` says how; tests/test_native.py holds them to
it): the model (``model.evaluate``, ``outputs``, ``stored_energy``), the road (``road.road_inputs``), the fast solver
(``solvers.fast.interval``) and the env's control step (``engine.car_step``, ``car_start``, ``apply_action``,
``finish``). Where the core is built, the envs, the batched env, both solvers and ``simulate`` run on it and start
at import speed: numba compiles nothing. Where it is not (no C compiler at install, or ``RHES_GYM_ENGINE=numba``),
they run the numba kernels, which compile on their first use (about a minute, once per install).

``ENGINE``, read once at import: ``"c"`` or ``"numba"``; ``WHY_NUMBA`` says why the core is not used, if it is not.

The batched env's threads (OpenMP's, for the core and for numba's ``omp`` layer) wait passively between calls:
``OMP_WAIT_POLICY`` is set to ``PASSIVE`` unless it is set already. OpenMP's default spins a waiting thread for
a while after every parallel loop, and a batch step returns to Python in 0.05-2 ms, so its threads spin between
steps and take the cores from whatever else runs. Passive against the default (``benchmarks/wait_policy.py``,
2026-12-24, 2-core AMD EPYC, 2 threads): at 64 cars 1.02 x alone, 1.43 x beside a busy core and 1.68 x for two
processes side by side; at 4 cars 0.85 x alone (a sleeping thread's wake-up), 2.31 x and 3.66 x. The setting
takes effect only if OpenMP's runtime is not loaded yet: import rhes_gym before torch, or set
``OMP_WAIT_POLICY=PASSIVE`` yourself. ``WAIT_POLICY`` says what the process got. The setting is the process's
(and its children's): a torch imported after rhes_gym shares the runtime, so its own threads wait passively too
(``train.py`` runs torch on one thread); set ``OMP_WAIT_POLICY`` to keep another.

The build is checked against its sources: a core built from other sources (an editable install whose C or layout
changed since) is not used, and ``WHY_NUMBA`` says to rebuild it with ``pip install -e .``.

The functions here take numpy arrays, check them (float64 or int64, C-contiguous) and pass their addresses.
"""

from __future__ import annotations

import ctypes
import importlib.util
import os
from pathlib import Path

import numpy as np

from .digest import SOURCES, source_digest  # noqa: F401  (one declaration, setup.py's too)

ENGINES = ("c", "numba")
ENV_VAR = "RHES_GYM_ENGINE"
_dbl, _i64 = ctypes.POINTER(ctypes.c_double), ctypes.POINTER(ctypes.c_int64)


def _wait_policy() -> str:
    """Set OpenMP's wait policy to passive before its runtime loads (module docstring); what the process got."""
    if "OMP_WAIT_POLICY" in os.environ:
        return f"{os.environ['OMP_WAIT_POLICY']} (the environment's)"
    try:
        loaded = "libgomp" in Path("/proc/self/maps").read_text()
    except OSError:  # not Linux: no /proc; libgomp is GCC's runtime anyway
        loaded = False
    if loaded:
        return "the OpenMP runtime's default (it was loaded before rhes_gym, by torch perhaps)"
    os.environ["OMP_WAIT_POLICY"] = "PASSIVE"
    return "PASSIVE (rhes_gym's default)"


WAIT_POLICY = _wait_policy()


def _load():
    """The core's module and '', or None and why not."""
    choice = os.environ.get(ENV_VAR, "c").strip().lower() or "c"
    if choice not in ENGINES:
        raise ValueError(f"{ENV_VAR} = {choice!r} is not valid; choose one of {', '.join(ENGINES)}")
    if choice == "numba":
        return None, f"{ENV_VAR}=numba"
    if importlib.util.find_spec(f"{__name__}._core") is None:
        return None, ("the compiled core is not built (no C compiler when rhes-gym was installed?): reinstall "
                      "with gcc or clang on the PATH (`pip install -e .`)")
    try:
        from . import _core
    except ImportError as err:
        return None, f"the compiled core could not be loaded ({err}): reinstall rhes-gym (`pip install -e .`)"
    try:
        digest = source_digest()
    except OSError:  # installed without its sources beside it: trust the build
        digest = _core.DIGEST
    if _core.DIGEST != digest:
        return None, (f"the compiled core {_core.__file__} was built from other sources than the ones beside it "
                      "(they changed since the install): rebuild it with `pip install -e .`")
    return _core, ""


CORE, WHY_NUMBA = _load()
ENGINE = "c" if CORE is not None else "numba"


class CarsStruct(ctypes.Structure):
    """``cars_t`` of rhes_core.c: the addresses of an ``engine.CarArrays`` and the row widths of LAST and OBS."""

    _fields_ = ([(name, _dbl) for name in ("X", "Q", "LQ", "L0", "CMD", "LAST", "US", "SC", "ST", "P", "knots", "z",
                                           "dz")]
                + [("off", _i64), ("CFG", _dbl), ("ICFG", _i64), ("OBS", _dbl), ("INFO", _dbl), ("ES", _dbl),
                   ("n_last", ctypes.c_int64), ("n_obs", ctypes.c_int64)])


_INT_ARRAYS = ("off", "ICFG")


def _addr(a, name: str, dtype=np.float64) -> int:
    """The address of ``a``'s data, refused if it is not a C-contiguous array of ``dtype``."""
    if not isinstance(a, np.ndarray) or a.dtype != dtype or not a.flags.c_contiguous:
        raise TypeError(f"{name} must be a C-contiguous {np.dtype(dtype).name} array; it is "
                        f"{getattr(a, 'dtype', type(a).__name__)}"
                        f"{'' if not isinstance(a, np.ndarray) or a.flags.c_contiguous else ', strided'}")
    return a.ctypes.data


def cars_struct(arrays) -> CarsStruct:
    """The ``cars_t`` of a ``CarArrays`` bundle. It points into the arrays: build it again whenever one of them is
    replaced (``Cars`` does), and keep the arrays alive as long as it is used."""
    s = CarsStruct()
    for name, kind in CarsStruct._fields_[:-2]:
        dtype = np.int64 if name in _INT_ARRAYS else np.float64
        setattr(s, name, ctypes.cast(_addr(getattr(arrays, name), name, dtype), kind))
    s.n_last, s.n_obs = arrays.LAST.shape[1], arrays.OBS.shape[1]
    return s


def layout_sizes() -> tuple:
    """The array widths the core was compiled with (N_STATE, N_QUAD, N_PARAM, N_SC, N_INFO, N_CFG, N_ICFG, N_ES,
    N_STATS, N_INPUT, N_STORED, sizeof(cars_t)); () without the core."""
    return () if CORE is None else tuple(CORE.layout())


def run_cars(struct: CarsStruct, cars: np.ndarray, A: np.ndarray, n_w: np.ndarray, t_w: np.ndarray, ok: np.ndarray,
             start: bool, threads: int) -> None:
    """``engine.run_cars`` on the core: start (``start``: ``n_w`` warm-up intervals of ``t_w`` [s] each, ``ok`` set
    where the solver got through) or step the cars listed in ``cars``, on up to ``threads`` threads. ``A``: the
    actions, a row per car of the batch. ``Cars.step`` calls ``CORE.run_cars`` itself with addresses it checked
    once."""
    if start and not n_w.size == t_w.size == ok.size == cars.size:
        raise ValueError(f"cars, n_w, t_w and ok have {cars.size}, {n_w.size}, {t_w.size} and {ok.size} entries; "
                         "a start takes one of each per car")
    if A.ndim != 2:
        raise ValueError(f"A has {A.ndim} dimensions; the actions are a row per car (2)")
    CORE.run_cars(ctypes.addressof(struct), _addr(cars, "cars", np.int64), cars.size, _addr(A, "A"), A.shape[1],
                  _addr(n_w, "n_w", np.int64), _addr(t_w, "t_w"), _addr(ok, "ok", np.bool_), int(bool(start)),
                  int(threads))


CAR_PARTS = ("apply_action", "finish", "begin")


def car_part(struct: CarsStruct, part: str, i: int, A: np.ndarray | None = None, failed: bool = False) -> bool:
    """One part of car i's step on the core, for the reference solver's path: ``"apply_action"`` (``A``, a row per
    car), ``"finish"`` (after an interval, ``failed`` or not) or ``"begin"`` (``engine.car_start`` with no warm-up
    interval). Returns car_start's success (True for the others)."""
    a_addr, a_cols = (0, 1) if A is None else (_addr(A, "A"), A.shape[1])
    return bool(CORE.car_part(ctypes.addressof(struct), CAR_PARTS.index(part), int(i), a_addr, a_cols, int(failed)))


def interval(x, q, u, p, knots, z, dz, x_start, speed, t0, t1, h, load, valve, bypass, rtol, stats, hmax,
             settle) -> float:
    """``solvers.fast.interval`` on the core (its arguments; the workspace is the core's own)."""
    return CORE.interval(_addr(x, "x"), _addr(q, "q"), _addr(u, "u"), _addr(p, "p"), _addr(knots, "knots"),
                         _addr(z, "z"), _addr(dz, "dz"), knots.size, x_start, speed, t0, t1, h, load, valve, bypass,
                         rtol, _addr(stats, "stats"), hmax, int(settle))


def evaluate(x, u, p, f, pw, want_jac, jac, jq, ft, qt) -> float:
    """``model.evaluate`` on the core (the workspace is its own); returns the body acceleration [m/s^2]."""
    return CORE.evaluate(_addr(x, "x"), _addr(u, "u"), _addr(p, "p"), _addr(f, "f"), _addr(pw, "pw"), int(want_jac),
                         _addr(jac, "jac"), _addr(jq, "jq"), _addr(ft, "ft"), _addr(qt, "qt"))


def outputs(x, u, p, out) -> None:
    """``model.outputs`` on the core."""
    CORE.outputs(_addr(x, "x"), _addr(u, "u"), _addr(p, "p"), _addr(out, "out"))


def stored_energy(x, w, p, out) -> None:
    """``model.stored_energy`` on the core."""
    CORE.stored_energy(_addr(x, "x"), float(w), _addr(p, "p"), _addr(out, "out"))


def road_inputs(t, knots, z, dz, x_start, speed) -> tuple:
    """``road.road_inputs`` on the core: (w [m], dw/dt [m/s], d2w/dt2 [m/s^2])."""
    return CORE.road_inputs(float(t), _addr(knots, "knots"), _addr(z, "z"), _addr(dz, "dz"), knots.size,
                            float(x_start), float(speed))


def hermite_many(xq, knots, z, dz, out_z, out_dz) -> None:
    """``road._hermite_arrays`` on the core: the table's heights [m] and slopes [-] at the points ``xq`` [m]."""
    if not xq.size == out_z.size == out_dz.size:
        raise ValueError(f"xq, out_z and out_dz have {xq.size}, {out_z.size} and {out_dz.size} entries; one each")
    CORE.hermite_many(_addr(xq, "xq"), xq.size, _addr(knots, "knots"), _addr(z, "z"), _addr(dz, "dz"), knots.size,
                      _addr(out_z, "out_z"), _addr(out_dz, "out_dz"))
