"""rhes-gym: the regenerative hydraulic electric suspension of Zheng & Gao 2019 as a simulator and a
Gymnasium environment.

Public names: ``RHESParams`` (and its subsystems), ``Road``, ``simulate``, ``Trajectory``.
"""

from ._jitcache import ensure_consistent_cache

ensure_consistent_cache()

from .params import Accumulator, Cylinder, Generator, Motor, QuarterCar, RHESParams, Valves  # noqa: E402
from .road import Road, iso_input_power, iso_psd  # noqa: E402
from .simulate import Trajectory, simulate  # noqa: E402

__version__ = "0.1.0"

__all__ = [
    "Accumulator", "Cylinder", "Generator", "Motor", "QuarterCar", "RHESParams", "Valves",
    "Road", "iso_input_power", "iso_psd", "Trajectory", "simulate",
]  # fmt: skip
