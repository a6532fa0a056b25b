"""How a policy's actions reach the env: the zoo's ``env_wrapper`` hyperparameter as wrapper classes, and
the same wrappers as action compositions for a batched env that cannot be wrapped per car.

A residual policy (``agents.residual``) is an SB3 model inside an action wrapper; on the single env the
wrapper applies it, on the batched env its ``controller`` form's ``compose(raw_obs, action)`` does, so the two
play the same actions. Training (``agents.training``) and model files (``agents.models``) both use this.
"""

from __future__ import annotations

import numpy as np


def env_wrappers(hp: dict) -> list[tuple[type, dict]]:
    """The zoo's ``env_wrapper`` hyperparameter as (class, kwargs) pairs: a dotted class name, a one-entry
    mapping of one to its kwargs, or a list of either (applied in order), with a clear error for a name that
    does not import."""
    import importlib

    given = hp.get("env_wrapper")
    if given is None:
        return []
    out = []
    for item in given if isinstance(given, list) else [given]:
        name, kwargs = next(iter(item.items())) if isinstance(item, dict) and len(item) == 1 else (item, {})
        module, _, cls = str(name).rpartition(".")
        try:
            out.append((getattr(importlib.import_module(module), cls), dict(kwargs or {})))
        except (ImportError, AttributeError, ValueError):
            raise ValueError(f"env_wrapper = {item!r}: {name!r} is not an importable class "
                             "(a dotted name such as agents.residual.ResidualRule)") from None
    return out


def wrap_env(env, wrappers):
    """``env`` inside ``env_wrappers``' wrappers, innermost first."""
    for cls, kwargs in wrappers:
        env = cls(env, **kwargs)
    return env


def compose_actions(composes, raw, action):
    """``action`` through the action wrappers' compositions (``env_wrapper``'s ``controller`` forms, innermost
    first; the agent's action passes the outermost first), each given the raw observation ``raw``, as the
    wrapped env would apply them."""
    for compose in reversed(composes):
        action = compose(raw, action)
    return action


class Composed:
    """A controller whose action passes the action wrappers' compositions (``compose_actions``)."""

    def __init__(self, ctrl, composes):
        self.ctrl, self.composes = ctrl, composes

    def predict(self, obs, **kw):
        action, state = self.ctrl.predict(obs, **kw)
        return compose_actions(self.composes, np.asarray(obs, dtype=np.float32), action), state
