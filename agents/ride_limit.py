"""Train for the ride you accept: the recipe behind ``python train.py --ride-limit L``.

A user states a ride limit ``L``: the controller's RMS body acceleration at most ``L`` times the passive
damper's on the same roads (``info["cost"]``'s episode mean is the ride squared, so it is "mean cost <= L^2" in
Safety-Gymnasium's terms). The recipe is what the front study found to work (docs/FRONT.md), as one rule with
no per-class or per-limit tuning; its numbers are in ``agents/hyperparams/ride_limit/{ppo,sac}.yml``:

1. **Start at the best baseline.** Before training, every controller of ``base_grid`` (the mixed skyhook-ADD
   rule of Savaresi & Spelta 2007, on/off skyhook and groundhook, fixed settings) drives the *base roads*
   (training-side roads of the training classes, ``agents.seeds`` block ``ride_limit_base``) beside the passive
   damper. The base is the one with the most power riding at or below ``L (1 + base_slack)`` there (1 % above
   the limit: the multiplier of step 3 takes the ride down from the base's), or, where none does, the softest
   (``choose_base``). A base just inside the limit is often the weaker rule: on class C at 1.0 the units on the
   skyhook-ADD rule at 2.5 Hz (riding 1.003 on the base roads) harvest 5.51 W at ride 0.995 on the held-out
   roads, those on the one at 1.5 Hz (0.989) 4.93 W at 0.988 (docs/RESULTS.md, "Earlier rounds").
2. **Learn a correction to it.** The policy's action is added to the base's (``agents.residual``), so a policy
   whose action is 0 is the base: learning starts on its point of the power/comfort plane.
3. **Hold the ride with a PID Lagrangian.** The reward is the env's with the comfort weight replaced by a
   multiplier ``lambda`` (``agents.lagrangian.RideConstraint``: ``(power - lambda ride^2 + ...) / (1 + lambda)``),
   and ``lambda`` is set by ``agents.multiplier.PIDLagrangian`` (Stooke, Achiam & Abbeel, "Responsive safety
   in reinforcement learning by PID Lagrangian methods", ICML 2020, Algorithm 2) from the ride of the
   *deterministic* policy on the periodic evaluation roads, the ride that is scored (the training steps'
   action noise rides rougher). Every road's power and ride terms are taken over one pair of normalisers, the
   training roads' mean (``RHESEnv.mean_normalisers``), so that the reward follows the pooled power and the
   pooled ride the limit is scored on; on one ISO class that pair is each road's own (the env's reward, bit
   for bit), on mixed roads it is not (``RideConstraint``).
4. **Keep the best checkpoint within the limit.** The periodic evaluation's ride is the mean RMS body
   acceleration over the passive damper's own runs on those roads; the best model is the evaluation with the
   most power whose ride is at most ``L`` (none within: the least excess). With ``margin_se`` > 0, steps 3 and
   4 use the ride plus that many of its standard errors over the evaluation roads (``ride_and_error``).

``RideLimitHooks`` is the recipe as ``agents.training.TrainingHooks``; ``train(..., ride_limit=L)`` uses it.
One ride holds over the pooled roads of the training classes (the ratio of mean RMS accelerations, which the
roughest class dominates): train one unit per class for a limit on each.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from rhes_gym import validation

from .controllers import ControllerSpec
from .seeds import cycled_roads
from .hooks import TrainingHooks
from .multiplier import PIDLagrangian


# The base's candidates: the rules a residual can start from (on/off skyhook and groundhook over
# agents.controllers.heuristic_grid's hard and soft settings, the mixed skyhook-ADD rule of
# rhes_gym.baselines.SkyhookADDRule at these crossovers [Hz] and bypass openings [-], 200 ohm hard and 500 ohm
# soft) and the fixed settings of these loads [ohm] and bypass openings [-] (the front study's grids)
BASE_CROSSOVERS_HZ = (1.5, 2.5, 4.0)
BASE_HARD_BYPASS = (0.0, 0.1, 0.25)
BASE_SOFT_BYPASS = (0.5, 1.0)
BASE_LOADS = (200.0, 500.0)  # [ohm] hard, soft
BASE_HARD_LOADS = (5.0, 20.0, 50.0)  # [ohm] an env without a bypass (RHES-v0): the hard load instead, 500 soft
FIXED_LOADS = (50.0, 200.0, 500.0)  # [ohm]
FIXED_OPENINGS = (0.0, 0.02, 0.05, 0.1, 0.15, 0.25, 0.5, 1.0)  # [-] (the trade-off bends below 0.25)


def base_grid(action_inputs=("load", "bypass")) -> list[ControllerSpec]:
    """The controllers ``choose_base`` picks from, for an env of these action inputs (the residual's bases:
    ``agents.residual.RULES``)."""
    from .controllers import LOADS_1D, heuristic_grid

    hard_load, soft_load = BASE_LOADS
    if "bypass" not in action_inputs:
        shadd = [ControllerSpec.rule("SkyhookADDRule", crossover_hz=hz, hard_load=hl, soft_load=soft_load,
                                     hard_bypass=None, soft_bypass=None)
                 for hz in BASE_CROSSOVERS_HZ for hl in BASE_HARD_LOADS]
        fixed = [ControllerSpec.fixed(load=load) for load in LOADS_1D]  # an env without a bypass: the load alone
        mode = "load"
    else:
        shadd = [ControllerSpec.rule("SkyhookADDRule", crossover_hz=hz, hard_load=hard_load, soft_load=soft_load,
                                     hard_bypass=hb, soft_bypass=sb)
                 for hz in BASE_CROSSOVERS_HZ for hb in BASE_HARD_BYPASS for sb in BASE_SOFT_BYPASS]
        fixed = [ControllerSpec.fixed(load=load, bypass=o) for load in FIXED_LOADS for o in FIXED_OPENINGS]
        mode = "load+bypass"
    on_off = [s for s in heuristic_grid(mode) if s.factory in ("SkyhookRule", "GroundhookRule")]
    return [*shadd, *on_off, *fixed]


SETTING_DEFAULTS = {"initial": 1.0, "base_roads": 12, "scale": 1.0, "base_slack": 0.01, "margin_se": 0.0,
                    "balance_limits": False}  # the last: several limits only (agents.conditioned)
BASE_SLACK_RANGE = (0.0, 0.1)  # [-] how far above the limit a base may ride on the base roads, as a fraction of it
MARGIN_SE_RANGE = (0.0, 5.0)  # [-] standard errors of the evaluated ride the checkpoints keep below the limit
REQUIRED_SETTINGS = ("kp", "ki", "kd")


def recipe_settings(limit: float, settings: dict | None) -> tuple[dict, PIDLagrangian]:
    """The hyperparameter file's ``ride_limit`` entry with its defaults, and the multiplier it describes: each
    key and gain checked by name before any episode is played."""
    settings = dict(settings or {})
    missing = [k for k in REQUIRED_SETTINGS if k not in settings]
    if missing:
        raise ValueError(f"ride_limit needs {', '.join(missing)} in the hyperparameter file's train_py ride_limit "
                         f"entry (it has {sorted(settings)})")
    unknown = set(settings) - {*REQUIRED_SETTINGS, *SETTING_DEFAULTS}
    if unknown:
        raise ValueError(f"ride_limit settings {sorted(unknown)} are not known; valid: "
                         f"{', '.join((*REQUIRED_SETTINGS, *SETTING_DEFAULTS))}")
    settings = {**SETTING_DEFAULTS, **settings}
    check_base_slack(settings["base_slack"])
    if not isinstance(settings["balance_limits"], bool):
        raise validation.type_error("balance_limits", settings["balance_limits"], "true or false")
    validation.number("margin_se", settings["margin_se"], *MARGIN_SE_RANGE, hint="standard errors of the ride")
    return settings, PIDLagrangian(limit, settings["kp"], settings["ki"], settings["kd"], settings["initial"])


def check_base_slack(slack) -> float:
    return validation.number("base_slack", slack, *BASE_SLACK_RANGE, hint="a fraction of the ride limit")


def choose_base(env_id: str, env_kwargs: dict, classes, limit: float, roads: int, action_inputs=("load", "bypass"),
                workers: int | None = 1, progress: bool = False,
                slack: float = SETTING_DEFAULTS["base_slack"]) -> tuple[ControllerSpec, list[dict]]:
    """The base rule of a residual at ``limit`` (module docstring, step 1) and every candidate's figures on the
    base roads: ``{"rule", "power_w", "ride"}``, ride the mean RMS body acceleration over the passive damper's.
    The base is the most power riding at or below ``limit * (1 + slack)``, else the softest."""
    check_base_slack(slack)
    table = base_table(env_id, env_kwargs, classes, roads, action_inputs, workers, progress)
    return pick_base(table, limit, slack), [{k: v for k, v in t.items() if k != "spec"} for t in table]


def base_table(env_id: str, env_kwargs: dict, classes, roads: int, action_inputs=("load", "bypass"),
               workers: int | None = 1, progress: bool = False) -> list[dict]:
    """Every candidate of ``base_grid`` on the base roads: ``{"rule", "spec", "power_w", "ride"}``."""
    from .harness import Episode, env_kwargs as kw_tuple, run_episodes

    kw = kw_tuple(**env_kwargs)
    road_list = cycled_roads("ride_limit_base", classes, roads)
    specs = [ControllerSpec.passive(), *base_grid(action_inputs)]
    eps = [Episode(env_id, s, c, None, seed, kw) for s in specs for c, seed in road_list]
    recs = run_episodes(eps, workers, progress, desc="ride limit: bases")
    n = len(road_list)
    by = [recs[k * n:(k + 1) * n] for k in range(len(specs))]
    passive = float(np.mean([r.rms_body_accel_mps2 for r in by[0]]))
    return [{"rule": s.name, "spec": s, "power_w": float(np.mean([r.mean_power_w for r in rs])),
             "ride": float(np.mean([r.rms_body_accel_mps2 for r in rs]) / passive)} for s, rs in zip(specs[1:], by[1:])]


def pick_base(table: list[dict], limit: float, slack: float = SETTING_DEFAULTS["base_slack"]) -> ControllerSpec:
    """``base_table``'s candidate with the most power riding at or below ``limit * (1 + slack)``, else the softest."""
    slack = check_base_slack(slack)
    within = [t for t in table if t["ride"] <= limit * (1.0 + slack)]
    best = max(within, key=lambda t: t["power_w"]) if within else min(table, key=lambda t: t["ride"])
    return best["spec"]


def base_entry(spec: ControllerSpec) -> dict:
    """A base as a residual wrapper's kwargs name it: ``{"rule": <factory>, **its settings}``."""
    return {"rule": spec.factory, **spec.kwargs()}


def base_wrapper(spec: ControllerSpec, scale: float) -> dict:
    """The ``env_wrapper`` entry (rl-baselines3-zoo's form) of a residual on ``spec`` (a rule or a fixed setting)."""
    return {"agents.residual.ResidualRule": {**base_entry(spec), "scale": float(scale)}}


def passive_accels_on(env_id: str, env_kwargs: dict, roads, workers: int | None = 1) -> np.ndarray:
    """The passive damper's RMS body acceleration [m/s^2] on each of ``roads`` ((class, seed) pairs), each reset
    as a periodic evaluation resets it (the env's own speed draw)."""
    from .harness import Episode, env_kwargs as kw_tuple, run_episodes

    kw = kw_tuple(**env_kwargs)
    recs = run_episodes([Episode(env_id, ControllerSpec.passive(), c, None, s, kw) for c, s in roads], workers,
                        progress=False)
    return np.array([r.rms_body_accel_mps2 for r in recs], dtype=float)


def ride_and_error(accels, passive) -> tuple[float, float]:
    """The ride over some roads, ``sum(a) / sum(a_passive)`` (the ratio of mean RMS body accelerations), and its
    standard error over the roads by the delta method for a ratio of paired means:
    ``sqrt(sum(d^2) / (n (n - 1))) / mean(a_passive)`` with ``d = a - ride a_passive`` (0 for one road)."""
    a, p = np.asarray(accels, dtype=float), np.asarray(passive, dtype=float)
    if a.shape != p.shape or a.ndim != 1 or a.size == 0:
        raise ValueError(f"accels and passive must be 1-D and of one length, got shapes {a.shape} and {p.shape}")
    ride = float(a.mean() / p.mean())
    n = a.size
    se = float(np.sqrt(np.sum((a - ride * p) ** 2) / (n * (n - 1))) / p.mean()) if n > 1 else 0.0
    return ride, se


def power_at_limit(power_w: float, ride: float, limit: float) -> float:
    """The checkpoint score: the power [W] if the ride is within the limit, else minus the excess."""
    return float(power_w) if ride <= limit else -float(ride - limit)


class RideLimitHooks(TrainingHooks):
    """The recipe (module docstring) as ``train()``'s hooks, for PPO or SAC. ``multiplier``: the ride limit's
    (``recipe_settings``); ``passive_accel`` [m/s^2]: the passive damper's RMS on each periodic evaluation road,
    in their order; ``comfort_weight``: the env's; ``margin_se``: the evaluated ride the multiplier
    holds and the checkpoints are kept on is the ride plus this many of its standard errors over the evaluation
    roads (``ride_and_error``; 0: the ride itself); ``reference`` and ``power_weight``: the training reward's
    one pair of normalisers (``RHESEnv.mean_normalisers``) and the env's power weight (``RideConstraint``)."""

    by_road = True  # the evaluations give each road's RMS, for the ride's standard error

    def __init__(self, algo: str, multiplier: PIDLagrangian, comfort_weight: float, passive_accel,
                 margin_se: float = 0.0, reference=None, power_weight: float = 1.0):
        self.algo, self.multiplier, self.limit, self.w_env = algo, multiplier, multiplier.limit, float(comfort_weight)
        passive = np.atleast_1d(np.asarray(passive_accel, dtype=float))
        if passive.ndim != 1 or passive.size == 0 or not np.all(np.isfinite(passive) & (passive > 0)):
            raise ValueError(f"passive_accel = {passive_accel!r} m/s^2 must be finite and above 0")
        self.passive_by_road = passive
        self.margin_se = float(margin_se)
        self.reference, self.power_weight = reference, float(power_weight)

    def on_evaluation(self, evaluation):
        ride, se = ride_and_error(evaluation["rms_by_road_mps2"], self.passive_by_road)
        evaluation["ride_vs_passive_runs"] = ride
        evaluation["ride_se"] = se
        evaluation["ride_bound"] = ride + self.margin_se * se  # what the multiplier holds and the best model keeps
        evaluation["ride_lambda"] = self.multiplier.value  # the multiplier the evaluated policy was trained under
        self.multiplier.correct(evaluation["ride_bound"])

    def score(self, evaluation):
        return power_at_limit(evaluation["mean_power_w"], evaluation["ride_bound"], self.limit)

    def wrap_venv(self, venv, run_dir):
        from .lagrangian import RideConstraint

        return RideConstraint(venv, self.multiplier, self.w_env, self.reference, self.power_weight)

    def algo_kwargs(self, run_dir):
        from .lagrangian import algo_kwargs_for

        return algo_kwargs_for(self.algo, self.multiplier)

    def callbacks(self, run_dir):
        return [_MultiplierLog(self.multiplier, run_dir / "lagrange.csv")]


def _MultiplierLog(multiplier: PIDLagrangian, path: Path):  # noqa: N802 (SB3 imported here)
    from stable_baselines3.common.callbacks import BaseCallback

    class MultiplierLog(BaseCallback):
        """Logs lambda and the ride it was corrected with (``ride_bound``: the evaluated ride, plus ``margin_se``
        of its standard errors) to TensorBoard; writes ``lagrange.csv`` as training goes."""

        def __init__(self):
            super().__init__()
            self._logged = 0

        def _on_step(self) -> bool:
            if len(multiplier.history) > self._logged:
                self._logged = len(multiplier.history)
                self.logger.record("constraint/lambda", multiplier.value)
                self.logger.record("constraint/ride_bound", multiplier.last_ride)
                with open(path, "w", newline="") as f:
                    w = csv.writer(f)
                    w.writerow(["timesteps", "lambda", "ride_bound"])
                    w.writerows(multiplier.history)
            return True

    return MultiplierLog()
