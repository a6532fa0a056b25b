"""The learned front: how much power learning buys at every level of ride comfort. ``python -m studies.front.study``.

On ``RHESSemiActive-v0``'s physical system (3 bar pre-charge, load + bypass) it trains RL controllers at
several *ride limits* (the episode's RMS body acceleration at most L times the passive damper's) with an
episode-level Lagrangian constraint (``agents.lagrangian``), SAC at every point and PPO at some, each with
several training seeds, plus one weight-conditioned SAC (the comfort weight drawn per episode and given in the
observation), and residual policies whose action is a learned correction added to a base controller's (the
skyhook rule up to limit 1.1, the fixed front's setting at 1.2 and 1.3: ``agents.residual``); then drives every
trained policy, a fine grid of fixed settings, the heuristic families and
the passive damper on the same held-out roads and writes ``docs/FRONT.md`` (``studies/front/report.py``).
``Trial`` also describes the trials of ``studies/front/per_class.py``: a residual policy with one multiplier
per road class (``per_class``, ``ClassConstraintHooks``) or trained on one class from its fixed pick
(``train_class``, ``CLASS_BASES``).

    pip install -e ".[ray]"
    python -m studies.front.study --ship agents/pretrained/front        # the full study (hours; resumable)
    python -m studies.front.study --points 2 --seeds 1 --timesteps 2000 --episodes 2 --out /tmp/front   # a tiny run
    python -m studies.front.study --address auto                         # on a running Ray cluster

Why ride limits, not comfort weights: a weight reaches only the points of the front's convex hull, and the
fixed front is not convex in ride^2 (a policy that time-shares two fixed settings beats the partial openings
between them), so equal weight steps give unequal and road-dependent rides; and a user states a ride, not a
weight. Training runs on Ray Tune (one CPU per trial; each trial a ``train.py`` run folder under ``--runs``);
a trial whose run folder is complete is not trained again, so a study may span several sittings. Trials are
ranked by their power at the ride limit on the periodic evaluation roads, never by episode reward.

Why one long file: it is the trial code of every round of the front study, whose shipped units and records
(docs/front) were made by it and replay through it; it keeps them reproducible until the ride-limit recipe of
``train.py`` replaces it with a thin sweep.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import os
import sys
import time
from pathlib import Path

import numpy as np
import yaml

from agents.controllers import ControllerSpec
from agents.harness import Episode, env_kwargs, run_episodes
from agents.seeds import HELD_OUT_SEED, TRAIN_SEED, offset
from rhes_gym.road import COMMON_CLASSES
from agents.hooks import TrainingHooks

from .report import LEVELS, family_name  # noqa: F401  (LEVELS: the table's ride levels, read here by per_class)

ROOT = Path(__file__).resolve().parents[2]  # the repository
ENV_ID = "RHESSemiActive-v0"
SHIPPED_FRONT = ROOT / "agents" / "pretrained" / "front"  # --ship's destination for the study's own front
LIMITS = (0.95, 1.0, 1.1, 1.2, 1.3)  # ride limits [times the passive damper's RMS body acceleration]
PRIORITY = (1.0, 1.3, 0.95, 1.2, 1.1)  # which limits a study with fewer points keeps first
# PPO's limits, in the order --ppo-points takes them: the ends of the front, then where the fixed front bends
# (rides 1.1-1.2 on classes C and D: the first study's PPO at 1.0 and 1.3 left the learned front below it there)
PPO_PRIORITY = (1.0, 1.3, 1.2, 1.1, 0.95)
# The residual policies' limits, in the order --residual-points takes them: first where the rule leads (rides
# 1.0-1.1 on classes B-D) and a policy from scratch settled below it, then where the fixed front leads (1.2-1.3)
RESIDUAL_PRIORITY = (1.0, 1.1, 1.3, 1.2, 0.95)
# What a residual policy corrects (agents.residual), reach 1. Up to ride 1.1: the best on/off skyhook at ride 1.0 on
# the first study's selection roads (200 ohm with the bypass 25 % open when hard, 500 ohm fully open when soft)
RESIDUAL_WRAPPER = {"agents.residual.ResidualRule": {"rule": "SkyhookRule", "scale": 1.0}}
# ... at 1.2 and 1.3 the fixed setting the fixed front offers there on those roads (class C, D and mixed picks:
# 1.3: 200 ohm closed on all three; 1.2: 500 ohm 2 %, 200 ohm 5 % and 200 ohm 10 % open: the middle one)
RESIDUAL_BASES = {1.2: {"agents.residual.ResidualRule": {"rule": "FixedSetting", "scale": 1.0, "load": 200.0,
                                                         "bypass": 0.05}},
                  1.3: {"agents.residual.ResidualRule": {"rule": "FixedSetting", "scale": 1.0, "load": 200.0,
                                                         "bypass": 0.0}}}


# A class-specialised residual policy (Trial.train_class) corrects a base on one class at its limit: the fixed
# front's pick of its class at the limit on the study's selection roads (docs/FRONT.md, *Power at equal ride*),
# where the study's learned front is below the fixed front, or the study's rule at ride 1.0 (RESIDUAL_WRAPPER).
# Limits inside a level (D at 1.08, 1.09 and 1.28, on the bases of 1.1 and 1.3): the D units trained at 1.1 and
# 1.3 rode 1.105 and 1.305 on the selection roads (their checkpoints are chosen on 8 other roads), so the pick at
# the level skipped them. Mixed roads: the env's ride on a mixed road is over one passive pair from its segments'
# mean roughness, a factor per road (0.92-1.19, the same for every controller) whose mean over the 8 mixed
# checkpoint roads is 1.085 (200 and 175 ohm closed alike: 1.37 in the env where the passive damper's own runs
# give 1.26), and both the multiplier and the checkpoints see the env's ride: a mixed-road limit is given in the
# env's ride. On the study's 8 mixed selection roads the factor came out nearer 1.07 (the unit trained at 1.39
# rode 1.3005 there, at 1.06 rode 1.026), hence 1.38 for 1.29 and 1.03 for a point at or below passive. The unit
# at 1.03 still rode above passive on those roads, so mixed 0.98 aims below it; class C at 1.0 and 1.02 (from the
# rule, as B at 0.98) aim at the 10 % of the road's input at a ride no worse than passive; at 0.99 and 0.98
# with the multiplier on the evaluated ride (Trial.dual), whose units at 1.0 rode 1.003 on the held-out roads.
# Mixed 0.96 and class D 0.98 and 0.96 are limits over the passive damper's own runs (Trial.ride): a mixed road's
# RMS is mostly its class D segments', and on class D no fixed setting, rule or learned unit had ridden below
# 1.036 times passive on the selection roads
def _fixed_base(load: float, bypass: float) -> dict:
    return {"agents.residual.ResidualRule": {"rule": "FixedSetting", "scale": 1.0, "load": load, "bypass": bypass}}


# ... or, with Trial.base "skyhook-ADD", the mixed skyhook-ADD rule (rhes_gym.baselines.SkyhookADDRule) whatever the
# limit: the causal rule that rides softest on mixed roads (on 10 mixed roads, seeds 910000+: 0.988 times passive
# at 4.67 W with a 2.5 Hz crossover, 200 ohm closed when hard, 500 ohm fully open when soft, against the skyhook
# rule's 1.027 at 4.86 W), and on classes B and C the same with the soft bypass half open (0.989 at 1.27 W on B,
# 1.010 at 5.46 W on C, 8 roads each), whose ride is nearest passive there
def _shadd_base(soft_bypass: float) -> dict:
    return {"agents.residual.ResidualRule": {"rule": "SkyhookADDRule", "scale": 1.0, "crossover_hz": 2.5,
                                             "hard_load": 200.0, "soft_load": 500.0, "hard_bypass": 0.0,
                                             "soft_bypass": soft_bypass}}


def shadd_base(road_class: str, crossover_hz: float | None = None) -> dict:
    """SHADD_BASES' entry of the class, at another crossover [Hz] if given (the pick on mixed roads at ride 1.0
    was the rule at 4 Hz, 4.54 W at 0.997 on the held-out roads, where the 2.5 Hz base gave 3.79 W)."""
    entry = SHADD_BASES[road_class]["agents.residual.ResidualRule"]
    hz = {} if crossover_hz is None else {"crossover_hz": float(crossover_hz)}
    return {"agents.residual.ResidualRule": {**entry, **hz}}


BASES = ("class", "skyhook-ADD")  # Trial.base: CLASS_BASES' entry of (class, limit), or SHADD_BASES' of the class
SHADD_BASES = {"A": _shadd_base(0.5), "B": _shadd_base(0.5), "C": _shadd_base(0.5), "D": _shadd_base(1.0),
               "mixed": _shadd_base(1.0)}
CLASS_BASES = {**{(c, lim): _fixed_base(load, bypass)
                  for (c, lim), (load, bypass) in {("C", 1.3): (200.0, 0.0), ("D", 1.3): (200.0, 0.0),
                                                   ("mixed", 1.3): (200.0, 0.0), ("D", 1.1): (500.0, 0.25),
                                                   ("D", 1.08): (500.0, 0.25), ("D", 1.28): (200.0, 0.0),
                                                   ("mixed", 1.39): (200.0, 0.0), ("D", 1.09): (500.0, 0.25),
                                                   ("mixed", 1.38): (200.0, 0.0)}.items()},
               **{key: RESIDUAL_WRAPPER for key in (("B", 0.98), ("mixed", 1.06), ("mixed", 1.03), ("mixed", 0.98),
                                                    ("C", 1.0), ("C", 1.02), ("C", 0.99), ("C", 0.98),
                                                    ("mixed", 0.96), ("D", 0.98), ("D", 0.96))}}


# ... and is evaluated every 20,000 steps (PPO; the study's residual PPO every 100,000): it starts at its limit
# and drifts past it within the first 100,000 steps (class C at 1.3, checkpoints every 100 k: every one at rides
# 1.326-1.361 on its 8 evaluation roads, 3 seeds), so only early checkpoints can be inside the limit
CLASS_EVAL_FREQ = {"ppo": 20_000, "sac": 5_000}
# A residual PPO's initial log std of its action noise (Trial.log_std_init). ppo.yml's -1 (std 0.37 of the action
# range around the rule's action) made the class-specialised units at limits 1.0-1.02 on class C ride 1.03-1.21
# in training while their deterministic policy rode 1.00-1.04: the multiplier follows the noisy ride and grew to
# 221 (class C 1.0, seed 0) without bringing it back, and the only checkpoint within the limit was the first
LOG_STD_RANGE = (-5.0, 1.0)
# A residual PPO's learning rate (Trial.learning_rate) and critic warm-up (Trial.critic_warmup, env steps): tried
# because from the skyhook-ADD rule on mixed roads every unit ended below its base in power and ride, on its own
# objective. Probed (README): a warm-up of 100,000 steps did not keep the policy on its base once it ended; the
# learning rate set how fast it left (1e-3 and 3e-4 within 200,000 steps, 1e-4 after about 500,000), and at 1e-4
# the class C units at ride 1.0 beat the rule (docs/front/per_class_shadd_lr*.json)
LR_RANGE = (1e-6, 1e-2)
# The ride the multiplier follows (Trial.dual): "training", the training steps' (a dual step every DUAL window),
# or "evaluation", the deterministic policy's on each periodic evaluation (the ride that is scored)
DUALS = ("training", "evaluation")
# The ride a periodic evaluation is held to (Trial.ride): "env", the mean over its roads of each episode's ride
# in the env's normaliser (on a mixed road an analytic pair from its segments' mean roughness), or "passive",
# the mean RMS body acceleration over its roads over the passive damper's own runs on them: the ride the study
# scores. On mixed roads the two weigh roads differently: the class-specialised units at 0.98 in the env's ride
# rode 1.027-1.042 there on their checkpoint roads and 1.010-1.021 over the passive runs on the selection roads.
# "pooled": the checkpoints as "passive", and the training steps' constrained ride over that same passive mean
# (agents.lagrangian.RideConstraint's reference_accel) instead of each road's own normaliser. Tried because, held
# to "passive" with the multiplier started at 10, mixed-road policies rode rougher as training went on (0.99 to
# 1.06 over the passive runs), as if smoothing the roads the env's normaliser weighs most; pooled, they did so
# too (docs/front/per_class_pooled.json), so that weighting is not what drives it. "segment": the checkpoints as
# "passive", and each training step's ride over the env's passive normaliser of its own segment's class
# (segment_normalisers) instead of the road's one pair. Tried because a mixed road's episode ride spreads far
# more than a class D road's (benchmarks/ride_noise.py, docs/front/ride_noise.json: the rule's episode ride^2 has
# a coefficient of variation of 0.198 on mixed roads, 0.031 on class D, 32 roads each), and the units trained
# on D get softer while those trained on mixed roads do not. It spreads more, not less (0.458: a smooth
# segment's steps carry the body's response to the rough one before it, far above their own class's passive
# level), and its units rode rougher as they trained like the others (docs/front/per_class_segment.json)
RIDES = ("env", "passive", "pooled", "segment")


def residual_base(limit: float) -> dict:
    """The ``env_wrapper`` entry of a residual policy at this ride limit."""
    return RESIDUAL_BASES.get(limit, RESIDUAL_WRAPPER)


# ... trained with less exploration noise for SAC (target entropy -6 instead of -dim(action) = -2: the noisy
# policy's ride is what the multiplier constrains, the deterministic one is what is scored) and evaluated more
# often (the periodic evaluations are the checkpoints the best model is chosen from). Probes at limit 1.0, seed 0,
# the 8 evaluation roads (the rule there: 2.78 W at ride 0.964): SAC with -2, every 10 k steps: 2.99, 2.16,
# 1.48 W (rides 0.96, 0.93, 0.92); with -6 every 5 k: 2.61, 3.02, 3.47, 1.88, 7.86 W (0.96-0.99) to 25 k steps
RESIDUAL_HYPERPARAMS = {"sac": {"target_entropy": -6.0, "eval_freq": 5_000}, "ppo": {"eval_freq": 100_000}}
# sac.yml's RHESSemiActive-v0 entry (the shipped recipe) makes SAC's action a correction to the skyhook rule's;
# the study's plain policies learn the env's own action, as they did when their records were made
SCRATCH_HYPERPARAMS = {"sac": {"env_wrapper": None, "target_entropy": "auto"}, "ppo": {}}
WEIGHT_RANGE = (0.01, 10.0)  # the conditioned policy's comfort weights, drawn log-uniform per episode
CONDITIONED_EVAL_WEIGHTS = (0.01, 0.1, 0.3, 1.0, 10.0)
WK_MIN_ROADS = 5  # the W_k replay (1 kHz, about twice an episode's cost) on held-out sets of this many roads a class
FRONT_LOADS = (50.0, 200.0, 500.0)  # [ohm] the fine fixed grid ...
FRONT_OPENINGS = (0.0, 0.02, 0.05, 0.1, 0.15, 0.25, 0.5, 1.0)  # ... and bypass openings (the front bends < 0.25)
HEURISTIC_HARD = (0.0, 0.1, 0.25)  # bypass opening when the rule says "hard"
HEURISTIC_SOFT = (0.5, 1.0)  # ... and "soft"
# ... and the mixed skyhook-ADD rule (rhes_gym.baselines.SkyhookADDRule) at these crossovers [Hz] with the same hard /
# soft openings. It came after the study's records (docs/front/records.json hold none): studies/front/per_class.py
# plays it beside them
SHADD_HZ = (1.5, 2.5, 4.0)
CLASSES = ("A", "B", "C", "D", "mixed")
# The dual ascent of the ride constraint: the multiplier starts small (power first: the policy finds the
# harvesting regime before the constraint bites), and moves by up to exp(rate * (ride^2 / L^2 - 1)) per window
DUAL = {"initial": 0.05, "rate": 1.0, "window": {"sac": 5_000, "ppo": 32_768}}

# The study's env: RHESSemiActive-v0 with the bypass opening ((a + 1) / 2)^3, so half of the action range covers
# openings 0-12.5 %, where the fixed front bends (class C: 22.3 W closed, 12.9 W at 0.1 with 200 ohm): the
# resolution sits where the trade-off is decided. One probe seed (benchmarks/front_ablation.py, limit 1.3):
# 11.8 W at 10 k steps with it, 1.3 W without; neither seed's periodic evaluations settle within 40 k steps
# Every episode of the study, learned or not, integrates a load jump's electrical transient (load_jump="resolve"),
# as rhes-gym did by default before 0.5.0: the committed trials (docs/FRONT.md) were trained and scored so, and a
# resumed study stays comparable with them (under the fast solver's "settle", docs/evaluation's episodes at 10 m/s
# moved by up to 0.10 % in mean power: CHANGELOG 0.5.0)
STUDY_ENV_KWARGS = {"load_jump": "resolve"}
FRONT_ENV_KWARGS = {"opening_exponent": 3.0, **STUDY_ENV_KWARGS}
# Env steps per trial unless --timesteps: SAC's periodic evaluations (every 10 k steps) found the points
# of the probes within 20-40 k steps; PPO's batched recipe takes more samples (64 cars)
STUDY_TIMESTEPS = {"sac": 60_000, "ppo": 1_000_000}
SEED_BASE = offset("front")  # this study's held-out roads: HELD_OUT_SEED + SEED_BASE + k (selection: TRAIN_SEED + ...)


def point_name(limit: float | None) -> str:
    return "conditioned" if limit is None else f"ride_{limit:.2f}"


def method_constants() -> dict:
    """The constants the study trains with that its report states (the report imports nothing of the study)."""
    return {"dual": DUAL, "residual_scale": next(iter(RESIDUAL_WRAPPER.values()))["scale"],
            "residual_hyperparams": RESIDUAL_HYPERPARAMS, "residual_bases": RESIDUAL_BASES}


def choose_limits(n: int) -> list[float]:
    if not 1 <= n <= len(LIMITS):
        raise ValueError(f"points = {n!r} is outside its valid range [1, {len(LIMITS)}]")
    return sorted(PRIORITY[:n])


@dataclasses.dataclass(frozen=True)
class Trial:
    """One training run: ``algo`` at ride limit ``limit`` (None: the weight-conditioned policy), ``seed``."""

    algo: str
    limit: float | None
    seed: int
    timesteps: int | None = None
    opening_exponent: float = FRONT_ENV_KWARGS["opening_exponent"]  # the env's bypass curve for this policy
    residual: bool = False  # the policy's action corrects a base controller's (residual_base)
    per_class: bool = False  # the limit holds on each road class (agents.lagrangian.ClassMultipliers), not pooled
    train_class: str | None = None  # trained (and its checkpoints chosen) on this road class alone; None: the study's
    multiplier_start: float | None = None  # the ride multiplier's initial value; None: DUAL["initial"]
    log_std_init: float | None = None  # PPO's initial log std of its action noise; None: ppo.yml's (-1)
    dual: str = "training"  # the ride the multiplier follows (DUALS)
    ride: str = "env"  # the ride its periodic evaluations are held to and scored by (RIDES)
    base: str = "class"  # a class-specialised trial's base (BASES)
    shadow: bool = False  # its reward less a shadow car's under its base on the same road (studies.front.shadow)
    learning_rate: float | None = None  # a residual PPO's learning rate; None: ppo.yml's (1e-3)
    critic_warmup: int = 0  # env steps whose updates train a residual PPO's value function alone (the policy frozen)
    base_hz: float | None = None  # the skyhook-ADD base's crossover [Hz]; None: SHADD_BASES' (2.5)

    def __post_init__(self):
        if self.limit is not None and round(self.limit, 2) != self.limit:
            raise ValueError(f"limit = {self.limit!r} has more than two decimals: its run folder and unit name "
                             f"carry two ({point_name(self.limit)}), and would name another limit's")
        if self.base not in BASES:
            raise ValueError(f"base = {self.base!r} is not valid; choose one of {', '.join(map(repr, BASES))}")
        if self.base != "class" and self.train_class is None:
            raise ValueError(f"base = {self.base!r}: only a class-specialised trial (train_class) takes it")
        if self.base_hz is not None:
            from rhes_gym.baselines import CROSSOVER_RANGE

            if self.base != "skyhook-ADD":
                raise ValueError(f"base_hz = {self.base_hz!r}: only the skyhook-ADD base has a crossover")
            if not (isinstance(self.base_hz, float) and CROSSOVER_RANGE[0] <= self.base_hz <= CROSSOVER_RANGE[1]):
                raise ValueError(f"base_hz = {self.base_hz!r} is outside its valid range [{CROSSOVER_RANGE[0]:g}, "
                                 f"{CROSSOVER_RANGE[1]:g}] [Hz]")
        if self.shadow and (self.algo != "ppo" or self.train_class is None or self.per_class):
            raise ValueError("shadow: only a class-specialised residual PPO trial takes it (SAC's replay buffer "
                             "relabels the reward's own form)")
        if self.ride not in RIDES:
            raise ValueError(f"ride = {self.ride!r} is not valid; choose one of {', '.join(map(repr, RIDES))}")
        if self.ride != "env" and self.train_class is None:
            raise ValueError(f"ride = {self.ride!r}: only a class-specialised trial (train_class) is held to it")
        if self.dual not in DUALS:
            raise ValueError(f"dual = {self.dual!r} is not valid; choose one of {', '.join(map(repr, DUALS))}")
        if self.dual != "training" and (self.limit is None or self.per_class):
            raise ValueError("dual = 'evaluation': only a policy at one pooled ride limit (not per_class)")
        if self.log_std_init is not None:
            if self.algo != "ppo" or not self.residual:
                raise ValueError("log_std_init: only a residual PPO policy takes it")
            lo, hi = LOG_STD_RANGE
            if not lo <= self.log_std_init <= hi:
                raise ValueError(f"log_std_init = {self.log_std_init!r} is outside its valid range [{lo:g}, {hi:g}]")
        if (self.learning_rate is not None or self.critic_warmup) and (self.algo != "ppo" or not self.residual):
            raise ValueError("learning_rate, critic_warmup: only a residual PPO policy takes them")
        if self.learning_rate is not None and not (isinstance(self.learning_rate, float)
                                                   and LR_RANGE[0] <= self.learning_rate <= LR_RANGE[1]):
            raise ValueError(f"learning_rate = {self.learning_rate!r} is outside its valid range "
                             f"[{LR_RANGE[0]:g}, {LR_RANGE[1]:g}]")
        steps = self.timesteps if self.timesteps is not None else STUDY_TIMESTEPS[self.algo]
        if not (isinstance(self.critic_warmup, int) and 0 <= self.critic_warmup < steps):
            raise ValueError(f"critic_warmup = {self.critic_warmup!r} is outside its valid range [0, {steps}) "
                             "[env steps, below the trial's]")
        if self.train_class is not None and self.train_class not in CLASSES:
            raise ValueError(f"train_class = {self.train_class!r} is not one of {', '.join(CLASSES)}")
        if self.train_class is not None and (self.limit is None or not self.residual):
            raise ValueError("train_class: only a residual policy at a ride limit trains on one class")
        if self.multiplier_start is not None:
            if self.limit is None:
                raise ValueError("multiplier_start: only a policy at a ride limit has a multiplier")
            from agents.lagrangian import LAMBDA_RANGE

            lo, hi = LAMBDA_RANGE
            if not lo <= self.multiplier_start <= hi:
                raise ValueError(f"multiplier_start = {self.multiplier_start!r} is outside its valid range "
                                 f"[{lo:g}, {hi:g}]")

    @property
    def env_kwargs(self) -> dict:
        return {**FRONT_ENV_KWARGS, "opening_exponent": float(self.opening_exponent)}

    @property
    def train_env_kwargs(self) -> dict:
        """The env it trains on: ``env_kwargs``, on one road class for a class-specialised trial."""
        return self.env_kwargs if self.train_class is None else {**self.env_kwargs, "road_classes": self.train_class}

    @property
    def point(self) -> str:
        return point_name(self.limit)

    @property
    def family(self) -> str:
        return family_name(self.algo, self.residual)

    @property
    def hyperparams(self) -> dict:
        """What the trial adds to the algorithm's hyperparameter file (written to its config.yml)."""
        if not self.residual:
            return dict(SCRATCH_HYPERPARAMS[self.algo])
        if self.train_class is not None:  # from its class's base (CLASS_BASES), checkpoints on its class
            wrapper = (CLASS_BASES[(self.train_class, self.limit)] if self.base == "class"
                       else shadd_base(self.train_class, self.base_hz))
            hp = {"env_wrapper": [wrapper], **RESIDUAL_HYPERPARAMS[self.algo],
                  "eval_classes": [self.train_class], "eval_freq": CLASS_EVAL_FREQ[self.algo]}
        else:
            hp = {"env_wrapper": [residual_base(self.limit)], **RESIDUAL_HYPERPARAMS[self.algo]}
        if self.log_std_init is not None:  # the file's policy, with less (or more) action noise at the start
            from agents.training import load_hyperparams

            policy = load_hyperparams(self.algo, ENV_ID).get("policy_kwargs", {})
            hp["policy_kwargs"] = {**policy, "log_std_init": float(self.log_std_init)}
        if self.learning_rate is not None:
            hp["learning_rate"] = self.learning_rate
        if self.critic_warmup:
            hp["critic_warmup"] = self.critic_warmup
        return hp

    def run_dir(self, runs: Path) -> Path:
        return runs / self.algo / f"{self.folder}_s{self.seed}"

    def ship_dir(self, dest: Path) -> Path:
        """Its zoo folder's root: ``<dest>/<point>`` (a residual policy: ``<dest>/residual_<point>``)."""
        return dest / self.folder

    @property
    def folder(self) -> str:
        """The point's folder name: ``<point>``, a residual policy's ``residual_<point>``."""
        return (f"{'residual_' if self.residual else ''}{self.point}{'_per_class' if self.per_class else ''}"
                + (f"_on_{self.train_class}" if self.train_class else "")
                + (f"_lam{self.multiplier_start:g}" if self.multiplier_start is not None else "")
                + (f"_logstd{self.log_std_init:g}" if self.log_std_init is not None else "")
                + ("_evaldual" if self.dual == "evaluation" else "")
                + ("_passiveride" if self.ride == "passive" else "")
                + ("_pooledride" if self.ride == "pooled" else "")
                + ("_segmentride" if self.ride == "segment" else "")
                + ("_shadd" if self.base == "skyhook-ADD" else "")
                + (f"{self.base_hz:g}hz" if self.base_hz is not None else "")
                + ("_shadow" if self.shadow else "")
                + (f"_lr{self.learning_rate:g}" if self.learning_rate is not None else "")
                + (f"_warm{self.critic_warmup}" if self.critic_warmup else ""))


def trials_of(algos, limits, seeds: int, timesteps, ppo_points: int, conditioned: bool,
              opening_exponent: float = FRONT_ENV_KWARGS["opening_exponent"], residual_points: int = 0,
              ppo_residual_points: int = 2) -> list[Trial]:
    out = []
    for algo in algos:
        lims = limits if algo == "sac" else [x for x in limits if x in PPO_PRIORITY[:ppo_points]] or limits[:1]
        steps = STUDY_TIMESTEPS[algo] if timesteps is None else timesteps
        out += [Trial(algo, lim, s, steps, opening_exponent) for lim in lims for s in range(seeds)]
        n_res = residual_points if algo == "sac" else min(residual_points, ppo_residual_points)
        res = [x for x in limits if x in RESIDUAL_PRIORITY[:n_res]]
        out += [Trial(algo, lim, s, steps, opening_exponent, residual=True) for lim in res for s in range(seeds)]
    if conditioned:
        steps = 3 * (STUDY_TIMESTEPS["sac"] if timesteps is None else timesteps)
        out.append(Trial("sac", None, 0, steps, opening_exponent))
    return out


# --------------------------------------------------------------------------------------------- training
def condition_feature(weight: float) -> float:
    """The observation entry of the conditioned policy: log10 of the comfort weight."""
    return math.log10(weight)


class ConstraintHooks(TrainingHooks):
    """train()'s hooks for one ride limit: the Lagrangian reward, SAC's relabelling replay buffer, the
    multiplier's log, and the best model chosen by power at the limit."""

    def __init__(self, algo: str, limit: float, comfort_weight: float, initial: float = DUAL["initial"],
                 rate: float = DUAL["rate"], dual: str = "training"):
        from agents.lagrangian import Multiplier

        self.algo, self.limit, self.w_env = algo, limit, comfort_weight
        self.dual = dual  # the ride the multiplier follows: the training steps' or the periodic evaluations'
        window = DUAL["window"][algo] if dual == "training" else None
        self.multiplier = Multiplier(limit, initial=initial, rate=rate, window=window)
        # [m/s^2] the passive damper's mean RMS on the checkpoint roads (Trial.ride "passive"; trial_hooks sets it)
        self.passive_accel: float | None = None
        # [m/s^2] the training steps' ride reference: one (Trial.ride "pooled") or one a road class ("segment")
        self.reference_accel: float | dict | None = None
        # (env id, env kwargs, base wrapper) of the shadow cars whose reward is subtracted (Trial.shadow)
        self.shadow: tuple | None = None

    def ride_of(self, evaluation) -> float:
        """The ride an evaluation is held to: the env's, or over the passive damper's runs (``passive_accel``),
        which ``on_evaluation`` writes into it as ``ride_vs_passive_runs``."""
        return evaluation.get("ride_vs_passive_runs", evaluation["ride_vs_passive"])

    def on_evaluation(self, evaluation):
        if self.passive_accel is not None:
            evaluation["ride_vs_passive_runs"] = float(evaluation["rms_body_accel_mps2"] / self.passive_accel)
        if self.dual == "evaluation":
            self.multiplier.correct(self.ride_of(evaluation))

    def wrap_venv(self, venv, run_dir):
        from agents.lagrangian import RideConstraint

        shadow = None
        if self.shadow is not None:
            from .shadow import ShadowCars, vector_env_of

            shadow = ShadowCars(vector_env_of(venv), *self.shadow)
        return RideConstraint(venv, self.multiplier, self.w_env, self.reference_accel, shadow)

    def algo_kwargs(self, run_dir):
        if self.algo != "sac":
            return {}
        from agents.lagrangian import RelabelledReplayBuffer

        return {"replay_buffer_class": RelabelledReplayBuffer, "replay_buffer_kwargs": {"multiplier": self.multiplier}}

    def callbacks(self, run_dir):
        from agents.lagrangian import MultiplierCallback

        return [MultiplierCallback(self.multiplier, run_dir / "lagrange.csv")]

    def score(self, evaluation):
        return power_at_limit(evaluation["mean_power_w"], self.ride_of(evaluation), self.limit)


class ClassConstraintHooks(ConstraintHooks):
    """``ConstraintHooks`` with one multiplier per road class (``agents.lagrangian.ClassMultipliers``): the limit
    holds on each class, as the report's ride levels are per class; the best model is the periodic evaluation
    with the most power whose roughest class rides within the limit. Each class's window is the pooled one over
    the number of classes, so the multipliers move as often as one pooled multiplier would."""

    def __init__(self, algo: str, limit: float, comfort_weight: float, initial: float = DUAL["initial"],
                 rate: float = DUAL["rate"], classes: str = COMMON_CLASSES):
        from agents.lagrangian import ClassMultipliers

        super().__init__(algo, limit, comfort_weight, initial, rate)
        self.multiplier = ClassMultipliers(limit, classes, initial=initial, rate=rate,
                                           window=DUAL["window"][algo] // len(classes))

    def score(self, evaluation):
        return power_at_limit(evaluation["mean_power_w"], evaluation["ride_worst_class"], self.limit)


def power_at_limit(power_w: float, ride: float, limit: float) -> float:
    """The ranking figure of a trial: its power [W] if its ride is within the limit, else minus the excess."""
    return float(power_w) if ride <= limit else -float(ride - limit)


class ConditionedHooks(TrainingHooks):
    """train()'s hooks for the weight-conditioned policy: ``WeightConditioned`` around the vector env; its
    periodic evaluation runs at weight 1."""

    def __init__(self, comfort_weight: float, seed: int):
        self.w_env, self.seed = comfort_weight, seed

    def wrap_venv(self, venv, run_dir):
        return WeightConditioned(venv, self.w_env, self.seed)

    def controller(self, ctrl):
        return _Conditioned(ctrl, 1.0)


class _Conditioned:
    def __init__(self, ctrl, weight):
        self.ctrl, self.feature = ctrl, condition_feature(weight)

    def predict(self, obs, **kw):  # one observation or a batch: the weight's feature after each one's entries
        obs = np.asarray(obs, dtype=np.float32)
        feature = np.full(obs.shape[:-1] + (1,), self.feature, dtype=np.float32)
        return self.ctrl.predict(np.concatenate([obs, feature], axis=-1), **kw)


def WeightConditioned(venv, w_env: float, seed: int):  # noqa: N802 (a class built lazily: SB3 imported here)
    """The vector env with each car's comfort weight drawn log-uniform in ``WEIGHT_RANGE`` at its episode's
    start, the reward re-weighted with it and ``log10 w`` appended to the observation."""
    import gymnasium as gym
    from stable_baselines3.common.vec_env import VecEnvWrapper

    from agents.lagrangian import ride2_of

    class _WeightConditioned(VecEnvWrapper):
        def __init__(self):
            low = np.append(venv.observation_space.low, np.float32(math.log10(WEIGHT_RANGE[0])))
            high = np.append(venv.observation_space.high, np.float32(math.log10(WEIGHT_RANGE[1])))
            super().__init__(venv, observation_space=gym.spaces.Box(low, high, dtype=np.float32))
            self.rng = np.random.default_rng(seed)
            self.w = self._draw(venv.num_envs)

        def _draw(self, n):
            lo, hi = np.log10(WEIGHT_RANGE)
            return 10.0 ** self.rng.uniform(lo, hi, n)

        def _obs(self, obs):
            return np.concatenate([obs, np.log10(self.w)[:, None].astype(np.float32)], axis=1)

        def reset(self):
            self.w = self._draw(self.num_envs)
            return self._obs(self.venv.reset())

        def step_wait(self):
            obs, rewards, dones, infos = self.venv.step_wait()
            ride2 = ride2_of(infos)
            rewards = (rewards + (w_env - self.w) * ride2).astype(np.float32)
            for k in np.flatnonzero(dones):  # the terminal observation carries the episode's own weight
                infos[k]["terminal_observation"] = np.append(infos[k]["terminal_observation"],
                                                             np.float32(math.log10(self.w[k])))
                self.w[k] = self._draw(1)[0]
            return self._obs(obs), rewards, dones, infos

    return _WeightConditioned()


def train_trial(trial: Trial, runs: Path, progress: bool = False) -> dict:
    """Train one trial (unless its run folder is complete) and return its ranking figures."""
    import gymnasium as gym

    import rhes_gym  # noqa: F401

    run = trial.run_dir(runs)
    if not trial_done(trial, runs):
        _train_into(run, trial, trial_hooks(trial, gym.spec(ENV_ID).kwargs.get("comfort_weight", 1.0)), progress)
    return trial_result(trial, runs)


def trial_hooks(trial: Trial, w_env: float) -> TrainingHooks:
    """train()'s hooks for a trial: the conditioned policy's, or one ride multiplier (one per class with
    ``per_class``) started at ``multiplier_start`` (default ``DUAL["initial"]``); ``w_env`` the env's weight."""
    if trial.limit is None:
        return ConditionedHooks(w_env, trial.seed)
    lam0 = DUAL["initial"] if trial.multiplier_start is None else trial.multiplier_start
    if trial.per_class:
        return ClassConstraintHooks(trial.algo, trial.limit, w_env, lam0)
    hooks = ConstraintHooks(trial.algo, trial.limit, w_env, lam0, dual=trial.dual)
    if trial.ride in ("passive", "pooled", "segment"):
        hooks.passive_accel = passive_accel_on(checkpoint_roads(trial), trial.train_env_kwargs)
    if trial.ride == "pooled":
        hooks.reference_accel = hooks.passive_accel
    if trial.ride == "segment":
        hooks.reference_accel = segment_normalisers(trial.env_kwargs)
    if trial.shadow:
        hooks.shadow = (ENV_ID, trial.train_env_kwargs, trial.hyperparams["env_wrapper"][0])
    return hooks


def segment_normalisers(kwargs: dict, classes: str = COMMON_CLASSES) -> dict:
    """{class: the env's passive normaliser [m/s^2] of a road of that class} at the env's speed: analytic (from
    the class's roughness, the same for every road of it), what the env divides a single-class road's
    acceleration by (Trial.ride "segment", which divides each step of a mixed road by its segment class's)."""
    import gymnasium as gym

    import rhes_gym  # noqa: F401

    out = {}
    for c in classes:
        env = gym.make(ENV_ID, **{**kwargs, "road_classes": c})
        env.reset(seed=0)
        info = env.step(np.zeros(env.action_space.shape, dtype=np.float32))[-1]
        out[c] = float(info["passive_accel_rms_mps2"])
        env.close()
    return out


def checkpoint_roads(trial: Trial) -> list[tuple[str, int]]:
    """The roads of a class-specialised trial's periodic evaluations, as train() draws them (``eval_roads``)."""
    from agents.training import eval_roads

    hp = trial.hyperparams
    return eval_roads(None, int(hp.get("eval_roads", 8)), hp["eval_classes"])


def passive_accel_on(roads, kwargs: dict) -> float:
    """The passive damper's mean RMS body acceleration [m/s^2] over ``roads``, each reset as a periodic
    evaluation resets it (the env's own speed draw)."""
    eps = [Episode(ENV_ID, ControllerSpec.passive(), c, None, s, env_kwargs(**kwargs)) for c, s in roads]
    return float(np.mean([r.rms_body_accel_mps2 for r in run_episodes(eps, 1, False)]))


def _train_into(run: Path, trial: Trial, hooks, progress: bool) -> None:
    from agents.training import train

    # train() writes <log_dir>/<algo>/<run_name>: the trial's folder is <runs>/<algo>/<point>_s<seed>
    train(ENV_ID, trial.algo, trial.timesteps, trial.seed, None, run.parent.parent, trial.train_env_kwargs,
          trial.hyperparams, progress=progress, run_name=run.name, hooks=hooks)


def trial_done(trial: Trial, runs: Path) -> bool:
    """Whether the trial's run folder holds a complete run. A complete run of another length is an error, not a
    done trial: the folder's name does not carry the steps, and it would be scored as this trial."""
    path = trial.run_dir(runs) / ENV_ID / "run.yml"
    cfg = (yaml.safe_load(path.read_text()) or {}) if path.is_file() else {}
    if "wall_time_s" not in cfg:
        return False
    if trial.timesteps is not None and cfg.get("timesteps") not in (None, trial.timesteps):
        raise ValueError(f"{trial.run_dir(runs)} holds a run of {cfg['timesteps']:,} steps, not this trial's "
                         f"{trial.timesteps:,}: give another --runs folder or move that one")
    return True


def trial_result(trial: Trial, runs: Path) -> dict:
    """The trial's best periodic evaluation: power [W], ride over passive, its ranking figure, wall time."""
    import csv

    run = trial.run_dir(runs)
    with open(run / "evaluations.csv") as f:
        rows = list(csv.DictReader(f))
    best = max(rows, key=lambda r: float(r["score"]))
    cfg = yaml.safe_load((run / ENV_ID / "run.yml").read_text())
    held = best.get("ride_vs_passive_runs")  # a trial held to the ride over the passive runs (Trial.ride)
    runs_ride = {"ride_vs_passive_runs": float(held)} if held else {}
    return {"trial": dataclasses.asdict(trial), "point": trial.point, "power_w": float(best["mean_power_w"]),
            "ride_vs_passive": float(best["ride_vs_passive"]), **runs_ride, "score": float(best["score"]),
            "wall_time_s": cfg.get("wall_time_s"), "timesteps": cfg.get("trained_timesteps")}


def _trainable(config):
    from ray import tune

    tune.report(train_trial(Trial(**config["trial"]), Path(config["runs"])))


def warm_cache() -> None:
    """Compile (or load) every numba kernel in this process before the workers start, so that they only read
    the cache: numba's cold parallel compile is not safe with many processes at once."""
    import gymnasium as gym

    import rhes_gym  # noqa: F401

    for make in (lambda: gym.make(ENV_ID), lambda: gym.make_vec(ENV_ID, num_envs=2, num_threads=1)):
        env = make()
        env.reset(seed=0)
        env.step(env.action_space.sample())
        env.close()


def run_trials(trials: list[Trial], runs: Path, cpus: int, address: str | None, progress: bool) -> list[dict]:
    """Train the trials that are not complete on Ray Tune (one CPU each); every trial's result."""
    # the longest first (the conditioned policy, then PPO), so that the two queues end together
    pending = sorted((t for t in trials if not trial_done(t, runs)),
                     key=lambda t: (t.limit is not None, t.algo != "ppo"))
    if pending:
        try:
            import ray
            from ray import tune
        except ImportError:
            raise SystemExit("studies.front.study: error: Ray Tune is not installed; pip install -e '.[ray]'") from None
        warm_cache()
        env_vars = {"NUMBA_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "PYTHONPATH": os.pathsep.join(
            [str(ROOT), *filter(None, [os.environ.get("PYTHONPATH")])]), "TUNE_DISABLE_STRICT_METRIC_CHECKING": "1"}
        if address:
            ray.init(address=address, runtime_env={"env_vars": env_vars}, log_to_driver=False)
        else:
            ray.init(num_cpus=cpus, include_dashboard=False, log_to_driver=False, runtime_env={"env_vars": env_vars})
        print(f"front: training {len(pending)} of {len(trials)} trials on Ray Tune ({cpus} CPUs)", flush=True)
        tuner = tune.Tuner(
            tune.with_resources(_trainable, {"cpu": 1}),
            param_space={"trial": tune.grid_search([dataclasses.asdict(t) for t in pending]),
                         "runs": str(runs.resolve())},
            tune_config=tune.TuneConfig(reuse_actors=True),  # a trial's worker keeps torch, SB3 and numba loaded
            run_config=tune.RunConfig(name="front", storage_path=str((runs / "ray_results").resolve()),
                                      verbose=1 if progress else 0),
        )
        grid = tuner.fit()
        ray.shutdown()
        failed = [r for r in grid if r.error is not None]
        if failed:
            raise RuntimeError(f"{len(failed)} front trials failed; the first: {failed[0].error}")
    return [trial_result(t, runs) for t in trials]


# -------------------------------------------------------------------------------------------- evaluation
def baselines() -> list[ControllerSpec]:
    """The fine fixed grid, the heuristic families with their hard/soft settings swept, the passive damper."""
    fixed = [ControllerSpec.fixed(load=ld, bypass=b) for ld in FRONT_LOADS for b in FRONT_OPENINGS]
    rules = [ControllerSpec.rule(r, hard_load=200.0, soft_load=500.0, hard_bypass=h, soft_bypass=s)
             for r in ("SkyhookRule", "GroundhookRule") for h in HEURISTIC_HARD for s in HEURISTIC_SOFT]
    return fixed + rules + shadd_specs(SHADD_HZ) + [ControllerSpec.passive()]


def shadd_specs(crossovers) -> list[ControllerSpec]:
    """The mixed skyhook-ADD rules at these crossover frequencies [Hz], each with the skyhook grid's hard / soft
    openings (HEURISTIC_HARD x HEURISTIC_SOFT) at 200 / 500 ohm."""
    return [ControllerSpec.rule("SkyhookADDRule", crossover_hz=float(f), hard_load=200.0, soft_load=500.0,
                                hard_bypass=h, soft_bypass=s)
            for f in crossovers for h in HEURISTIC_HARD for s in HEURISTIC_SOFT]


def rl_specs(trials: list[Trial], runs: Path) -> list[tuple[ControllerSpec, dict]]:
    """Each trained policy (the best model of its run) with its metadata; the conditioned one at each weight."""
    out = []
    for t in trials:
        path = str((t.run_dir(runs) / "best_model.zip").resolve())
        meta = {"family": t.family, "algo": t.algo, "train_seed": t.seed, "point": t.point, "limit": t.limit,
                "env_kwargs": t.env_kwargs}
        if t.limit is None:
            for w in CONDITIONED_EVAL_WEIGHTS:
                spec = ControllerSpec("rl", "sb3", (("path", path), ("weight", w)), algo=t.algo,
                                      label=f"conditioned SAC w={w:g} s{t.seed}")
                out.append((spec, {**meta, "family": "conditioned SAC", "weight": w}))
        else:
            label = f"{t.family} ride<={t.limit:.2f} s{t.seed}"
            out.append((ControllerSpec.sb3(path, t.algo, label=label), meta))
    return out


def road_list(classes, per_class: int, base: int) -> list[tuple[str, int]]:
    """(class, seed) pairs: ``per_class`` roads per ISO class and twice as many mixed roads."""
    return [(c, base + k) for c in classes for k in range(2 * per_class if c == "mixed" else per_class)]


def _episode_key(name: str, controller: str, road_class: str, seed: int, wk: bool, kwargs: dict) -> tuple:
    return name, controller, road_class, int(seed), bool(wk), tuple(sorted(kwargs.items()))


def reusable(runs: Path) -> dict:
    """The last evaluation's records (``<runs>/episodes.json``) by episode if the same rhes-gym version wrote
    them, those of a policy only if its model file is older than that evaluation (a retrained trial is
    evaluated again)."""
    cache = runs / "episodes.json"
    if not cache.is_file():
        return {}
    from rhes_gym import __version__

    stamp = cache.stat().st_mtime_ns
    saved = json.loads(cache.read_text())
    if saved.get("version") != __version__:  # another simulator's episodes: play them all again
        print(f"front: {cache} was written by rhes-gym {saved.get('version', 'before 0.4.0')}, this is "
              f"{__version__}: every episode is played again", flush=True)
        return {}
    out = {}
    for name, recs in saved.get("records", {}).items():
        for r in recs:
            model = r.get("model")
            if model is None and "train_seed" in r:  # a policy's record written before records named their model
                model = str(runs / r["algo"] / f"{r['point']}_s{r['train_seed']}" / "best_model.zip")
            if model is not None and not (Path(model).is_file() and Path(model).stat().st_mtime_ns < stamp):
                continue
            out[_episode_key(name, r["controller"], r["road_class"], r["seed"], "wk_rms_body_accel_mps2" in r,
                             r.get("env_kwargs", {}))] = r
    return out


def evaluate(trials, runs: Path, classes, episodes: int, select_episodes: int, workers: int, progress: bool,
             reuse: dict | None = None):
    """Every controller on the selection roads and on the held-out roads; the per-episode records. Episodes in
    ``reuse`` (``reusable``) are not played again."""
    rl = rl_specs(trials, runs)
    specs = baselines() + [s for s, _ in rl]
    meta = {s.name: m for s, m in rl}
    sets = {"selection": road_list(classes, select_episodes, TRAIN_SEED + SEED_BASE),
            "held_out": road_list(classes, episodes, HELD_OUT_SEED + SEED_BASE)}
    # each RL policy acts through the opening curve it was trained with; the baselines through the env's own
    kw = {s.name: env_kwargs(**{**STUDY_ENV_KWARGS, **meta.get(s.name, {}).get("env_kwargs", {})}) for s in specs}
    eps, names = [], []
    for name, roads in sets.items():
        wk = name == "held_out" and episodes >= WK_MIN_ROADS
        eps += [Episode(ENV_ID, s, c, 10.0, seed, kw[s.name], wk=wk) for s in specs for c, seed in roads]
        names += [name] * (len(eps) - len(names))
    reuse = reuse or {}
    keys = [_episode_key(n, e.controller.name, e.road_class, e.seed, e.wk, dict(e.env_kwargs))
            for n, e in zip(names, eps)]
    todo = [k for k, key in enumerate(keys) if key not in reuse]
    if len(todo) < len(eps):
        print(f"front: {len(eps) - len(todo)} of {len(eps)} episodes from the last evaluation, {len(todo)} to play",
              flush=True)
    played = iter(run_episodes([eps[k] for k in todo], workers, progress, desc="front: selection and held-out roads"))
    out = {name: [] for name in sets}
    for name, ep, key in zip(names, eps, keys):
        if key in reuse:
            out[name].append(reuse[key])
            continue
        r = next(played)
        extra = {"model": ep.controller.kwargs()["path"]} if ep.controller.family == "rl" else {}
        out[name].append({**r.to_dict(), **meta.get(r.controller, {"family": family_of(r.controller)}), **extra})
    return out, sets


def family_of(name: str) -> str:
    if name == "passive damper":
        return "passive"
    if name.startswith("fixed"):
        return "fixed"
    return "heuristic"


# -------------------------------------------------------------------------------------------------- CLI
def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--algo", default="sac,ppo", help="algorithms, comma-separated (default sac,ppo)")
    ap.add_argument("--points", type=int, default=5, help=f"ride limits, of {LIMITS} (default 5)")
    ap.add_argument("--ppo-points", type=int, default=4, help=f"of these, how many PPO trains at, in the order "
                    f"{PPO_PRIORITY} (default 4)")
    ap.add_argument("--residual-points", type=int, default=4, help=f"ride limits at which each algorithm also "
                    "trains a residual policy (agents.residual: on the skyhook rule up to 1.1, on the fixed front's "
                    f"setting at 1.2 and 1.3), in the order {RESIDUAL_PRIORITY} (default 4; 0: none)")
    ap.add_argument("--ppo-residual-points", type=int, default=2, help="of these, how many PPO trains at "
                    "(default 2: SAC at every residual point, PPO at the first ones, as for the other points)")
    ap.add_argument("--seeds", type=int, default=3, help="training seeds per point (default 3)")
    ap.add_argument("--timesteps", type=int, default=None,
                    help=f"env steps per trial (default {STUDY_TIMESTEPS}; the conditioned policy 3 times SAC's)")
    ap.add_argument("--no-conditioned", action="store_true", help="skip the weight-conditioned policy")
    ap.add_argument("--classes", default=",".join(CLASSES), help="road classes (default A,B,C,D,mixed)")
    ap.add_argument("--episodes", type=int, default=20, help="held-out roads per class (mixed: twice)")
    ap.add_argument("--select-episodes", type=int, default=None,
                    help="selection roads per class (default: min(4, --episodes))")
    ap.add_argument("--out", default=str(ROOT / "docs" / "front"), help="records and figures (default docs/front)")
    ap.add_argument("--report", default=None, help="the markdown report (default docs/FRONT.md for the default "
                    "--out, else <out>/FRONT.md)")
    ap.add_argument("--opening-exponent", type=float, default=FRONT_ENV_KWARGS["opening_exponent"],
                    help="the RL policies' bypass curve, opening = ((a + 1) / 2)^x (default %(default)g; 1: linear)")
    ap.add_argument("--runs", default=None, help="trial run folders (default <out>/../../runs/front)")
    ap.add_argument("--ship", default=None, metavar="DEST", help="ship the trained policies in the zoo layout "
                    "under DEST/<point>/ (the study's own: agents/pretrained/front)")
    ap.add_argument("--address", default=None, help="a running Ray cluster (ray.init(address=...))")
    ap.add_argument("--cpus", type=int, default=os.cpu_count() or 1, help="CPUs for local trials and evaluation")
    ap.add_argument("--report-only", action="store_true",
                    help="rewrite the report from the last evaluation's episodes (<runs>/episodes.json)")
    ap.add_argument("--sections-only", action="store_true",
                    help="render the report's sections from studies/front/preview_search.py's and "
                         "studies/front/per_class.py's JSONs in --out again, the study's own part kept as it is "
                         "(no episodes needed)")
    ap.add_argument("--re-evaluate", action="store_true", help="play every episode again (default: reuse the last "
                    "evaluation's episodes of unchanged controllers, <runs>/episodes.json)")
    ap.add_argument("--no-progress", action="store_true")
    return ap


def main(argv=None) -> int:
    ap = _parser()
    args = ap.parse_args(argv)
    command = "python -m studies.front.study " + " ".join(argv if argv is not None else sys.argv[1:])
    algos = [a.strip() for a in args.algo.split(",") if a.strip()]
    for a in algos:
        if a not in ("sac", "ppo"):
            ap.error(f"--algo {a!r} is not valid; choose sac, ppo or both")
    if args.ppo_residual_points < 0:
        ap.error(f"--ppo-residual-points {args.ppo_residual_points} is outside its valid range [0, inf)")
    for name in ("seeds", "episodes", "cpus", "ppo_points"):
        if getattr(args, name) < 1:
            ap.error(f"--{name.replace('_', '-')} {getattr(args, name)} is outside its valid range [1, inf)")
    if not 0 <= args.residual_points <= len(RESIDUAL_PRIORITY):
        ap.error(f"--residual-points {args.residual_points} is outside its valid range [0, {len(RESIDUAL_PRIORITY)}]")
    if args.timesteps is not None and args.timesteps < 1:
        ap.error(f"--timesteps {args.timesteps} is outside its valid range [1, inf)")
    classes = [c.strip() for c in args.classes.split(",") if c.strip()]
    for c in classes:
        if c not in CLASSES:
            ap.error(f"--classes: {c!r} is not one of {', '.join(CLASSES)}")
    try:
        limits = choose_limits(args.points)
    except ValueError as exc:
        ap.error(str(exc))
    out = Path(args.out)
    runs = Path(args.runs) if args.runs else (out.parent.parent / "runs" / "front" if out.name == "front" and
                                              out.parent.name == "docs" else out / "runs")
    select = args.select_episodes or min(4, args.episodes)
    if not 1.0 <= args.opening_exponent <= 5.0:
        ap.error(f"--opening-exponent {args.opening_exponent} is outside its valid range [1, 5]")
    default_out = out.resolve() == (ROOT / "docs" / "front").resolve()
    report = Path(args.report) if args.report else (ROOT / "docs" / "FRONT.md" if default_out else out / "FRONT.md")
    t0 = time.perf_counter()
    trials = trials_of(algos, limits, args.seeds, args.timesteps, args.ppo_points, not args.no_conditioned,
                       args.opening_exponent, args.residual_points, args.ppo_residual_points)
    cache = runs / "episodes.json"
    if args.sections_only:
        from .report import rewrite_extra_sections

        try:
            print(f"front: rewrote the benchmark sections of {rewrite_extra_sections(out, report)}")
        except FileNotFoundError as exc:
            ap.error(f"--sections-only: {exc}")
        return 0
    if args.report_only:
        if not cache.is_file():
            ap.error(f"--report-only: {cache} does not exist; run the study first")
        saved = json.loads(cache.read_text())
        records, sets, results, t_train, t_eval = (saved["records"], saved["sets"], saved["results"],
                                                    saved["train_s"], saved["eval_s"])
        # the command that trained and evaluated (a study run before it was saved: the study's defaults)
        command = f"{saved.get('command', 'python -m studies.front.study')}; report: {command.strip()}"
    else:
        try:
            results = run_trials(trials, runs, args.cpus, args.address, not args.no_progress)
        except ValueError as exc:  # a run folder of another length
            ap.error(str(exc))
        t_train = time.perf_counter() - t0
        records, sets = evaluate(trials, runs, classes, args.episodes, select, args.cpus, not args.no_progress,
                                 {} if args.re_evaluate else reusable(runs))
        t_eval = time.perf_counter() - t0 - t_train
        from rhes_gym import __version__

        saved = {"records": records, "sets": sets, "results": results, "train_s": t_train, "eval_s": t_eval,
                 "command": command.strip(), "version": __version__}
        cache.write_text(json.dumps(saved))
    from .report import write_report

    if args.ship:
        shipped = [str(p) for p in ship_front(trials, runs, Path(args.ship))]
        cache.write_text(json.dumps({**saved, "shipped": shipped}))  # a report rewritten from it names them too
    else:
        shipped = saved.get("shipped", [])
    paths = write_report(out, records, results, sets, {"command": command.strip(), "train_s": t_train,
                                                        "eval_s": t_eval, "limits": limits, "classes": classes,
                                                        "shipped": shipped,
                                                        "opening_exponent": args.opening_exponent,
                                                        "cpus": args.cpus, "method": method_constants()}, report)
    print(f"front: {len(trials)} trials, training {t_train:.0f} s, evaluation {t_eval:.0f} s; wrote "
          + ", ".join(str(p) for p in paths))
    return 0


def ship_front(trials, runs: Path, dest: Path) -> list[Path]:
    """The constrained policies in rl-zoo3's layout: ``<dest>/<point>/<algo>/RHESSemiActive-v0_<seed+1>/``."""
    from agents.ship import ship

    return [ship(t.run_dir(runs), dest_root=t.ship_dir(dest), exp_id=t.seed + 1) for t in trials if t.limit is not None]


if __name__ == "__main__":
    sys.exit(main())
