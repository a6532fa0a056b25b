"""Controllers for the RHES environments: baselines with stable-baselines3's ``predict`` protocol.

Importable from the repository root (``import agents``); deliberately not installed into site-packages,
where other packages use the name ``agents``.
"""

from .baselines import FixedSetting, GroundhookRule, PressureRule, SkyhookADDRule, SkyhookRule, action_for

__all__ = ["FixedSetting", "SkyhookRule", "GroundhookRule", "SkyhookADDRule", "PressureRule", "action_for"]
