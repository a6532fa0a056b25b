"""One validator for every argument a user gives: numbers, whole numbers, choices, pairs, seeds, output paths.

Every message has one format, so a user reads the same sentence wherever a value is refused:

- a value outside its range: ``speed = 0.0 m/s is outside its valid range (0, 60]``;
- a value of the wrong type: ``rtol = '1e-3' must be a number, not a str``;
- a value not among the choices: ``solver = 'rk4' is not valid; choose one of 'fast', 'reference'``.

The functions return the validated value (a float, an int, a tuple) and never change any state, so a caller
that validates everything before it builds anything leaves no broken state behind when a value is refused.
"""

from __future__ import annotations

import math
import numbers
from pathlib import Path

import numpy as np


def range_text(lo: float, hi: float, lo_open: bool = False, hi_open: bool = False) -> str:
    """``[lo, hi]`` with round brackets on the open ends; infinite ends are always open."""
    left = "(" if lo_open or lo == -math.inf else "["
    right = ")" if hi_open or hi == math.inf else "]"
    return f"{left}{lo:g}, {hi:g}{right}"


def _unit(unit: str) -> str:
    return f" {unit}" if unit and unit != "-" else ""


def _is_real(value) -> bool:
    return isinstance(value, (numbers.Real, np.floating, np.integer)) and not isinstance(value, (bool, np.bool_))


def type_error(name: str, value, expected: str, unit: str = "") -> ValueError:
    """The wrong-type message: the name, the value, what was expected and the type that came."""
    where = f" in {unit}" if unit and unit != "-" else ""
    return ValueError(f"{name} = {value!r} must be {expected}{where}, not a {type(value).__name__}")


def range_error(
    name: str, value, lo: float, hi: float, unit: str = "", lo_open=False, hi_open=False, hint: str = ""
) -> ValueError:
    """The out-of-range message, with an optional hint after a semicolon."""
    text = f"{name} = {value!r}{_unit(unit)} is outside its valid range {range_text(lo, hi, lo_open, hi_open)}"
    return ValueError(text + (f"; {hint}" if hint else ""))


def number(
    name: str,
    value,
    lo: float = -math.inf,
    hi: float = math.inf,
    unit: str = "",
    *,
    lo_open: bool = False,
    hi_open: bool = False,
    allow_inf: bool = False,
    hint: str = "",
) -> float:
    """A real number in [lo, hi] (ends open where asked), finite unless ``allow_inf`` admits +inf.

    Bools and strings are refused as the wrong type (``'1e-3'`` is a string, not a tolerance)."""
    if not _is_real(value):
        raise type_error(name, value, "a number", unit)
    v = float(value)
    if allow_inf and v == math.inf and hi == math.inf:
        return v
    inside = (v > lo or (not lo_open and v == lo)) and (v < hi or (not hi_open and v == hi))
    if not (math.isfinite(v) and inside):
        raise range_error(name, value, lo, hi, unit, lo_open, hi_open, hint)
    return v


def integer(name: str, value, lo: int = -(2**63), hi: int = 2**63 - 1, unit: str = "") -> int:
    """A whole number in [lo, hi]; a float is accepted only when it is whole (``3.0``), never ``3.5``."""
    if isinstance(value, (bool, np.bool_)) or not _is_real(value):
        raise type_error(name, value, "a whole number", unit)
    if isinstance(value, (float, np.floating)) and not (math.isfinite(value) and float(value).is_integer()):
        raise ValueError(f"{name} = {value!r} must be a whole number{' in ' + unit if unit else ''}")
    v = int(value)
    if not lo <= v <= hi:
        raise range_error(name, value, lo, hi, unit)
    return v


def choice(name: str, value, options) -> str:
    """One of ``options`` (strings), compared exactly."""
    options = tuple(options)
    if not isinstance(value, str) or value not in options:
        listed = ", ".join(repr(o) for o in options)
        raise ValueError(f"{name} = {value!r} is not valid; choose one of {listed}")
    return value


def pair(name: str, value, lo: float, hi: float, unit: str = "") -> tuple[float, float]:
    """A ``(low, high)`` pair of numbers in [lo, hi] with low <= high."""
    if isinstance(value, (str, bytes)) or not hasattr(value, "__len__") or len(value) != 2:
        raise ValueError(f"{name} = {value!r} must be a (low, high) pair{' in ' + unit if unit else ''}")
    a = number(f"{name}[0]", value[0], lo, hi, unit)
    b = number(f"{name}[1]", value[1], lo, hi, unit)
    if not a <= b:
        raise ValueError(f"{name} = {value!r} must have low <= high")
    return a, b


def seed(value, name: str = "seed") -> int | None:
    """A seed for ``numpy.random.default_rng``: None or a whole number >= 0."""
    if value is None:
        return None
    return integer(name, value, 0, 2**63 - 1)


def output_path(name: str, path) -> Path:
    """A file to write: its folder must exist, checked before the work that produces it."""
    p = Path(path)
    if p.exists() and p.is_dir():
        raise ValueError(f"{name} = {str(path)!r} is a folder; give a file name")
    if not p.parent.is_dir():
        raise ValueError(f"{name} = {str(path)!r}: the folder {str(p.parent)!r} does not exist")
    return p


def work_limit_error(name: str, value, unit: str, asks: str, limit: str, advice: str) -> ValueError:
    """A request that would allocate or compute beyond a documented work limit (refused before allocating)."""
    return ValueError(f"{name} = {value!r}{_unit(unit)} asks for {asks}, beyond the work limit of {limit}; {advice}")
