"""What a controller is, as data: a ``ControllerSpec`` names its family, the factory that builds it, its
settings and (for a learned one) its algorithm, so that worker processes can build it themselves and no
code ever parses a controller's name back into settings. The grids of fixed settings and heuristics that
the studies sweep are built here too.

Families: ``"rl"`` (a trained SB3 model), ``"fixed"`` (a fixed load and openings, ``baselines.FixedSetting``),
``"heuristic"`` (a switching rule of ``rhes_gym.baselines``), ``"passive"`` (the env run with its passive damper).
"""

from __future__ import annotations

from dataclasses import dataclass

FAMILIES = ("rl", "fixed", "heuristic", "passive")
RULES = ("SkyhookRule", "GroundhookRule", "SkyhookADDRule", "PressureRule")
RULE_NAMES = {"SkyhookRule": "skyhook", "GroundhookRule": "groundhook", "SkyhookADDRule": "skyhook-ADD",
              "PressureRule": "pressure"}
ALGOS = ("ppo", "sac")


def _fmt(v) -> str:
    return f"{v:g}" if isinstance(v, float) else str(v)


@dataclass(frozen=True)
class ControllerSpec:
    """A controller as data. ``settings`` are sorted (key, value) pairs (hashable): the keyword arguments of
    the baseline class, or ``path`` (the model's .zip) for an SB3 model."""

    family: str
    factory: str
    settings: tuple = ()
    algo: str | None = None
    label: str | None = None  # a display name; by default one is made from the settings

    def __post_init__(self):
        if self.family not in FAMILIES:
            raise ValueError(f"family = {self.family!r} is not valid; choose one of {FAMILIES}")
        if (self.family == "rl") != (self.algo is not None) or (self.algo is not None and self.algo not in ALGOS):
            raise ValueError(f"algo = {self.algo!r}: an 'rl' controller needs one of {ALGOS}, no other has one")

    # ----------------------------------------------------------------------------------------- builders
    @classmethod
    def fixed(cls, **settings) -> ControllerSpec:
        """A fixed setting: ``load`` [ohm], ``valve``, ``bypass`` (those given; the env holds the rest)."""
        return cls("fixed", "FixedSetting", tuple(sorted(settings.items())))

    @classmethod
    def rule(cls, factory: str, **settings) -> ControllerSpec:
        """A heuristic of ``rhes_gym.baselines`` (``SkyhookRule``, ``GroundhookRule``, ``PressureRule``)."""
        if factory not in RULES:
            raise ValueError(f"factory = {factory!r} is not valid; choose one of {RULES}")
        return cls("heuristic", factory, tuple(sorted(settings.items())))

    @classmethod
    def passive(cls) -> ControllerSpec:
        return cls("passive", "passive", (), label="passive damper")

    @classmethod
    def sb3(cls, path: str, algo: str, label: str | None = None, limit: float | None = None) -> ControllerSpec:
        """An SB3 model (its .zip); ``limit``: the ride limit a limit-conditioned unit is asked (``agents.conditioned``)."""
        settings = (("limit", float(limit)),) if limit is not None else ()
        return cls("rl", "sb3", (*settings, ("path", str(path))), algo=algo, label=label)

    # ------------------------------------------------------------------------------------------ reading
    def kwargs(self) -> dict:
        return dict(self.settings)

    def setting_text(self) -> str:
        """The settings in words: ``load=200 bypass=0.5``; for a rule, its hard/soft settings."""
        kw = self.kwargs()
        if self.family == "fixed":
            return " ".join(f"{k}={_fmt(kw[k])}" for k in ("load", "valve", "bypass") if k in kw)
        if self.factory == "PressureRule":
            text = f"{kw.get('threshold', 5e5) / 1e5:g} bar"
            return text + (f" load {_fmt(kw['load'])}" if kw.get("load") is not None else "")
        if self.family == "heuristic":
            if kw.get("hard_valve") is not None:
                text = f"valve {_fmt(kw['hard_valve'])}/{_fmt(kw['soft_valve'])}"
            elif "hard_bypass" in kw and kw["hard_bypass"] is None:
                return f"load {_fmt(kw['hard_load'])}/{_fmt(kw['soft_load'])}"
            else:
                text = f"bypass {_fmt(kw.get('hard_bypass', 0.25))}/{_fmt(kw.get('soft_bypass', 1.0))}"
            if self.factory == "SkyhookADDRule":  # its crossover frequency first
                text = f"{_fmt(float(kw.get('crossover_hz', 1.5)))} Hz {text}"
            load = kw.get("hard_load", 200.0)
            return text + (f" load {_fmt(load)}" if load is not None else "")
        return ""

    @property
    def name(self) -> str:
        """The display name (unique within a study: it is made from the settings)."""
        if self.label is not None:
            return self.label
        if self.family == "fixed":
            return f"fixed {self.setting_text()}"
        if self.family == "heuristic":
            return f"{RULE_NAMES[self.factory]} {self.setting_text()}"
        return self.algo.upper() if self.family == "rl" else "passive damper"


# ----------------------------------------------------------------------------------------------- grids
LOADS_1D = (2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0)  # [ohm]
LOADS_2D = (5.0, 20.0, 50.0, 200.0, 500.0)  # [ohm]
OPENINGS = (0.0, 0.1, 0.25, 0.5, 1.0)


def mode_inputs(mode: str) -> list[str]:
    return mode.split("+")


def fixed_grid(mode: str, loads=None, openings=OPENINGS) -> list[ControllerSpec]:
    """The fixed settings of an action mode (inputs outside the mode stay at the env's defaults: 20 ohm,
    accumulator valve open, bypass closed)."""
    inputs = mode_inputs(mode)
    if loads is None:
        loads = LOADS_1D if len(inputs) == 1 else LOADS_2D
    loads = loads if "load" in inputs else (None,)
    opens = openings if len(inputs) > 1 or "load" not in inputs else (None,)
    other = next((i for i in inputs if i != "load"), None)
    out = []
    for load in loads:
        for o in opens:
            kw = {}
            if load is not None:
                kw["load"] = load
            if other is not None:
                kw[other] = o
            out.append(ControllerSpec.fixed(**kw))
    return out


def heuristic_grid(mode: str) -> list[ControllerSpec]:
    """On/off skyhook and groundhook rules on the mode's inputs, and the pressure rule where there is a bypass."""
    inputs = mode_inputs(mode)
    out = []
    for rule in ("SkyhookRule", "GroundhookRule"):
        if inputs == ["load"]:
            out += [ControllerSpec.rule(rule, hard_load=hard, soft_load=500.0, hard_bypass=None, soft_bypass=None)
                    for hard in (5.0, 20.0, 50.0)]
            continue
        other = next(i for i in inputs if i != "load")
        for load in (20.0, 200.0, 500.0) if "load" in inputs else (None,):
            for hard_o, soft_o in ((0.0, 1.0), (0.25, 1.0), (0.0, 0.5), (0.25, 0.5)):
                if other == "valve":  # hard = accumulator isolated (stiffer line), soft = accumulator open
                    kw = {"hard_valve": hard_o, "soft_valve": soft_o, "hard_bypass": None, "soft_bypass": None}
                else:
                    kw = {"hard_bypass": hard_o, "soft_bypass": soft_o}
                soft_load = 500.0 if load is not None else None
                out.append(ControllerSpec.rule(rule, hard_load=load, soft_load=soft_load, **kw))
    if "bypass" in inputs:
        for th in (2e5, 5e5, 10e5):
            for load in (50.0, 200.0) if "load" in inputs else (None,):
                out.append(ControllerSpec.rule("PressureRule", threshold=th, load=load))
    return out


def evaluation_heuristics(mode: str) -> list[ControllerSpec]:
    """The heuristics worth scoring in a mode: the best of each family in the authority study, and the skyhook-ADD
    rule (Savaresi & Spelta 2007) with a bypass."""
    if mode == "load":
        return [ControllerSpec.rule(r, hard_load=50.0, soft_load=500.0, hard_bypass=None, soft_bypass=None)
                for r in ("SkyhookRule", "GroundhookRule")]
    if "bypass" not in mode:
        return []
    # skyhook-ADD at its defaults (1.5 Hz, the same hard and soft settings): the rule the PPO recipe's action
    # corrects, and on train.py's 8 evaluation roads the strongest rule here (-787.7 against skyhook's -865.5)
    return [ControllerSpec.rule("SkyhookRule", hard_load=200.0, soft_load=500.0, hard_bypass=0.25, soft_bypass=1.0),
            ControllerSpec.rule("SkyhookADDRule", crossover_hz=1.5, hard_load=200.0, soft_load=500.0,
                                hard_bypass=0.25, soft_bypass=1.0),
            ControllerSpec.rule("GroundhookRule", hard_load=200.0, soft_load=500.0, hard_bypass=0.25,
                                soft_bypass=1.0),
            ControllerSpec.rule("PressureRule", threshold=5e5, load=200.0)]
