"""Deprecated: the baseline controllers moved to ``rhes_gym.baselines`` (installed with the env) in rhes-gym
0.6.0; this module re-exports them, with a warning, for one release."""

import warnings

from rhes_gym.baselines import *  # noqa: F401,F403
from rhes_gym.baselines import (CROSSOVER_RANGE, FixedSetting, GroundhookRule, PressureRule,  # noqa: F401
                                SkyhookADDRule, SkyhookRule, action_for)

warnings.warn("agents.baselines moved to rhes_gym.baselines; import it from there", DeprecationWarning, stacklevel=2)
