"""The library for training and scoring controllers of the RHES environments: controller specs, the
evaluation harness, training, model files, statistics and the road-seed registry (``agents.seeds``).

Importable from the repository root (``import agents``); deliberately not installed into site-packages,
where other packages use the name ``agents``. The baseline rules are installed with the env
(``rhes_gym.baselines``) and re-exported here; the studies that use this library live in ``studies/``.
"""

from rhes_gym.baselines import FixedSetting, GroundhookRule, PressureRule, SkyhookADDRule, SkyhookRule, action_for

__all__ = ["FixedSetting", "SkyhookRule", "GroundhookRule", "SkyhookADDRule", "PressureRule", "action_for"]
