"""rhes-gym: the regenerative hydraulic electric suspension of Zheng & Gao 2019 as a simulator and a
Gymnasium environment.

Public names: ``RHESParams`` (and its subsystems), ``Road``, ``simulate``, ``Trajectory``.
"""

__version__ = "0.5.0"  # the one place the version is written (pyproject.toml reads it; CHANGELOG.md, CITATION.cff)

from ._jitcache import ensure_consistent_cache

ensure_consistent_cache()

from .params import Accumulator, Cylinder, Generator, Motor, QuarterCar, RHESParams, Valves  # noqa: E402
from .road import Road, iso_input_power, iso_psd  # noqa: E402
from .simulate import Trajectory, simulate  # noqa: E402
from .env import MAX_EPISODE_STEPS, RHESEnv  # noqa: E402

from gymnasium.envs.registration import register  # noqa: E402


# RHES-v0: the paper's system (Table 3, 20 bar pre-charge), electrical load as the action.
register(id="RHES-v0", entry_point="rhes_gym.env:RHESEnv", vector_entry_point="rhes_gym.vector:make",
         max_episode_steps=MAX_EPISODE_STEPS)
# RHESSemiActive-v0: the configuration where feedback has authority (docs/CONTROL.md): a 3 bar pre-charge,
# load and bypass valve (an extension beyond the paper), and a reward that weights ride comfort.
SEMI_ACTIVE_KWARGS = {"precharge": 3.0e5, "action_mode": "load+bypass", "comfort_weight": 1.0}
register(
    id="RHESSemiActive-v0", entry_point="rhes_gym.env:RHESEnv", vector_entry_point="rhes_gym.vector:make",
    max_episode_steps=MAX_EPISODE_STEPS,
    kwargs=dict(SEMI_ACTIVE_KWARGS),
)
# The multi-objective forms (MO-Gymnasium's convention: an "mo-" id, a vector reward and a reward_space):
# rhes_gym.multi_objective
register(id="mo-RHES-v0", entry_point="rhes_gym.multi_objective:MORHESEnv", max_episode_steps=MAX_EPISODE_STEPS)
register(id="mo-RHESSemiActive-v0", entry_point="rhes_gym.multi_objective:MORHESEnv",
         max_episode_steps=MAX_EPISODE_STEPS, kwargs=dict(SEMI_ACTIVE_KWARGS))

__all__ = [
    "Accumulator", "Cylinder", "Generator", "Motor", "QuarterCar", "RHESParams", "Valves",
    "Road", "iso_input_power", "iso_psd", "Trajectory", "simulate", "RHESEnv",
]
