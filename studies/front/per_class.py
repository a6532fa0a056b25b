"""The learned front per road class: where the study's learned front is below the fixed front (rides 1.1 and 1.3
on classes C, D and mixed roads in docs/FRONT.md), is it the pooled ride limit, and what does learning add
over the fixed pick of a class?

    python -m studies.front.per_class [--points all:1.3 C:1.3 D:1.08@1 ...] [--algo ppo] [--seeds 3]
                                         [--timesteps 1000000] [--opening-exponent 3] [--episodes 20]
                                         [--cpus 2] [--runs runs/front_per_class]
                                         [--dual training|evaluation] [--ride env|passive|pooled|segment]
                                         [--json docs/front/per_class.json]
    python -m studies.front.per_class --combine docs/front/per_class*.json   # docs/front/every_unit.json

The front study (``python -m studies.front.study``) trains each point with one Lagrange multiplier on the ride of every
training step pooled over classes A-D; its report reads the front per class. The two disagree where a fixed
setting's ride differs by class: the fixed front's pick at ride 1.3 on classes C, D and mixed roads (200 ohm,
bypass closed: 1.25-1.28 times passive there) rides 1.82 times passive on class A and 1.53 on B, so its
pooled ride over A-D (root mean square of the four) is 1.49, and a pooled multiplier softens the policy on
every class.

Two kinds of unit, each trained as the study's residual PPO (``agents.residual``) through the study's trial code
on Ray Tune (the ``[ray]`` extra):
- ``all:L`` (*per-class limit*): one policy on the study's training classes with one multiplier per class
  (``agents.lagrangian.ClassMultipliers``, ``studies.front.study.ClassConstraintHooks``), from the study's base at
  ``L``; its best model is the periodic evaluation with the most power whose roughest class rides within ``L``.
- ``C:L`` (*class-specialised*): one policy trained on class C alone, from its base at ``L``
  (``studies.front.study.CLASS_BASES``: the fixed front's pick of class C there, or the study's rule at ride 1.0),
  its checkpoints chosen on class C roads. Like a fixed setting picked for a class, it is a controller for
  roads of that class: a car would have to know or estimate the class. On mixed roads ``L`` is in the env's
  ride, about 1.07-1.085 times the ride over the passive damper's own runs there (``CLASS_BASES``).
- ``...@LAMBDA``: either, with the ride multiplier started at ``LAMBDA`` instead of the study's 0.05.
- ``...~LOGSTD``: either (after any ``@LAMBDA``), with PPO's action noise started at log std ``LOGSTD`` instead of
  ppo.yml's -1 (``studies.front.study.Trial.log_std_init``).
- ``--dual evaluation``: the multiplier takes one dual step per periodic evaluation, from the deterministic
  policy's ride on its checkpoint roads, instead of from the training steps' (``studies.front.study.Trial.dual``);
  ``--ride passive``: that ride, and the one its best checkpoint is scored by, is over the passive damper's own
  runs on those roads, as the study measures ride, instead of the env normaliser's (``studies.front.study.Trial.ride``;
  it matters on mixed roads, where the normaliser is an analytic pair from the segments' mean roughness);
  ``--ride pooled``: that, and the training steps' constrained ride over the same passive mean, one reference for
  every road (``agents.lagrangian.RideConstraint``'s ``reference_accel``); ``--ride segment``: the checkpoints as
  ``passive``, and each training step's ride over the env's normaliser of its own segment's class
  (``studies.front.study.segment_normalisers``; ``benchmarks/ride_noise.py`` measures how it spreads).

``--combine`` trains and plays nothing: it pools the units of earlier runs' JSONs with the study's records into
one learned front (``combine``) and writes the acceptance items over all of them, the 10 % target on class C
included (``target``), to ``docs/front/every_unit.json``, from which docs/FRONT.md's *Acceptance with every unit*
is rendered (``python -m studies.front.study --sections-only``).

Every trial is played on the study's selection and held-out roads and compared with the study's picks from
``docs/front/records.json``, made as the study makes them: per class and ride level, each family's unit with the
most power among those riding at or below the level on the selection roads (the fixed settings, the finer
grid of fixed settings this script plays, the heuristic rules, the RL families). The comparisons are paired road
by road on the held-out roads, as the report's are: the mean difference of the seed means, with a two-level
bootstrap interval over training seeds and roads (``studies.front.report.paired_interval``). The JSON keeps
every road's values; the front report appends a section from each such JSON
(``studies.front.report.per_class_section``).

Why one long file: the per-class rounds' trial grid, picks and paired comparisons, which made the records in
docs/front/per_class*.json and the shipped per-class units.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]  # the repository (run as python -m studies.front.<name> from it)

from rhes_gym.baselines import CROSSOVER_RANGE  # noqa: E402
from agents.controllers import ControllerSpec  # noqa: E402
from studies.front.study import (  # noqa: E402
    BASES,
    CLASS_BASES,
    CLASSES,
    DUALS,
    ENV_ID,
    FRONT_ENV_KWARGS,
    LEVELS,
    LOG_STD_RANGE,
    RIDES,
    SEED_BASE,
    SHADD_HZ,
    STUDY_ENV_KWARGS,
    STUDY_TIMESTEPS,
    Trial,
    road_list,
    run_trials,
    shadd_specs,
    ship_front,
)
from agents.harness import HELD_OUT_SEED, TRAIN_SEED, Episode, env_kwargs, run_episodes  # noqa: E402
from agents.lagrangian import LAMBDA_RANGE  # noqa: E402
from agents.stats import BOOTSTRAP, seed_weights  # noqa: E402
from studies.front.report import RL_FAMILIES, paired_interval  # noqa: E402

# this study's two kinds of unit, beside the report's families: one policy with one multiplier per class, and
# one policy per class, trained on that class alone from the fixed pick of its class (studies.front.study.CLASS_BASES)
PER_CLASS, SPECIALISED = "per-class limit", "class-specialised"
# The study's fixed grid is 50, 200, 500 ohm: a policy that lowers the load a little rides just rougher and
# harvests more than the grid's pick without being better than a fixed load between. So every comparison is
# made against a finer grid too (this family's settings and the study's)
FINER = "fixed finer"
# The default run (docs/front/per_class.json): the per-class limit at 1.3; class-specialised units at the cells
# where the study's learned front is below the fixed front (C, D at 1.3, D at 1.1), the same inside the level
# (D at 1.28 and 1.08: the D units at 1.3 and 1.1 rode 1.305 and 1.105 on the selection roads, just out of their
# level), D at 1.08 and 1.09 with the multiplier started at 1 (the fixed front's trade-off there, 0.9-1.7 in
# reward per ride^2), mixed roads at 1.39 and 1.38 in the env's ride (about 1.29 over the passive damper's runs,
# studies.front.study.CLASS_BASES), and at ride 1.0 on class B and mixed roads (0.98; 1.06 and 1.03 in the env's ride)
# from the study's rule
DEFAULT_POINTS = ("all:1.3", "C:1.3", "D:1.1", "D:1.3", "D:1.28", "D:1.08", "D:1.08@1", "D:1.09@1", "mixed:1.39",
                  "mixed:1.38", "B:0.98", "mixed:1.06", "mixed:1.03")
FINER_LOADS = (100.0, 150.0, 175.0, 250.0, 300.0, 400.0)  # [ohm]
FINER_OPENINGS = (0.0, 0.05, 0.1, 0.15, 0.2, 0.25)  # bypass openings [-]
# Issue 13's target: at a ride no worse than the passive damper's on class C, at least 10 % of the road's input
TARGET_RIDE, TARGET_SHARE = 1.0, 0.10


def family_of(trial: Trial) -> str:
    return f"residual {trial.algo.upper()} {SPECIALISED if trial.train_class else PER_CLASS}"


def unit_of(trial: Trial) -> str:
    on = f" on {trial.train_class}" if trial.train_class else ""
    lam = "" if trial.multiplier_start is None else f" from lambda {trial.multiplier_start:g}"
    std = "" if trial.log_std_init is None else f" log std {trial.log_std_init:g}"
    dual = " dual on evaluations" if trial.dual == "evaluation" else ""
    ride = {"env": "", "passive": " over the passive runs", "pooled": " over the passive runs, pooled in training",
            "segment": " over the passive runs, per segment in training"}[trial.ride]
    base = " from skyhook-ADD" if trial.base == "skyhook-ADD" else ""
    base += f" {trial.base_hz:g} Hz" if trial.base_hz is not None else ""
    base += " less a shadow's reward" if trial.shadow else ""
    base += f" lr {trial.learning_rate:g}" if trial.learning_rate is not None else ""
    base += f" critic warm-up {trial.critic_warmup:,} steps" if trial.critic_warmup else ""
    return (f"{family_of(trial)}{on} ride<={trial.limit:.2f}{ride}{lam}{std}{dual}{base}"
            f"{exponent_tag(trial.opening_exponent)}{steps_tag(trial)}")


def steps_tag(trial: Trial) -> str:
    """A unit name's mark of a training length other than the study's (none for the study's own)."""
    return _steps_tag(trial.algo, trial.timesteps)


def _steps_tag(algo: str, steps: int | None) -> str:
    if steps is None or steps == STUDY_TIMESTEPS[algo]:
        return ""
    return f" {steps / 1e6:g} M steps" if steps >= 100_000 else f" {steps:,} steps"


def exponent_tag(exponent: float) -> str:
    """A unit name's mark of a bypass curve other than the study's (none for the study's own)."""
    return "" if exponent == FRONT_ENV_KWARGS["opening_exponent"] else f" bypass exponent {exponent:g}"


def _named(r: dict, steps: str = "") -> dict:
    """A record of a per-class JSON with its unit named as ``unit_of`` names it now: JSONs written before the
    bypass curve was in the name (per_class_linear.json) give a linear-curve unit the cubic one's name, and those
    written before the training length was (per_class_d_long.json: 3 M steps) the study's length's name.
    ``steps``: the JSON's ``_steps_tag``."""
    if r.get("training_seed") is None:
        return r
    tag = exponent_tag(float(r.get("env_kwargs", {}).get("opening_exponent", FRONT_ENV_KWARGS["opening_exponent"])))
    tag += steps
    if not tag or r["unit"].endswith(tag):
        return r
    unit = r["unit"] + tag
    return {**r, "unit": unit, "controller": f"{unit} s{r['training_seed']}"}


def parse_point(text: str, base: str = "class") -> tuple[str | None, float, float | None, float | None]:
    """``all:1.3`` (one policy, a multiplier per class) or ``C:1.3`` (trained on class C alone), either with
    ``@LAMBDA`` appended: the ride multiplier's start (default: the study's, ``studies.front.study.DUAL``), and then
    ``~LOGSTD``: PPO's initial log std of its action noise (default: ppo.yml's). With ``base`` "class" a class's
    limit needs an entry of ``studies.front.study.CLASS_BASES``; the skyhook-ADD base takes any."""
    rest, tilde, std = text.partition("~")
    point, at, lam = rest.partition("@")
    cls, sep, lim = point.partition(":")
    try:
        limit = float(lim)
        lam0 = float(lam) if at else None
        log_std = float(std) if tilde else None
    except ValueError:
        raise ValueError(f"--points {text!r}: not CLASS:LIMIT[@LAMBDA][~LOGSTD] (for example all:1.3, C:1.3, "
                         "D:1.08@1 or C:1@0.05~-3)") from None
    if log_std is not None and not LOG_STD_RANGE[0] <= log_std <= LOG_STD_RANGE[1]:
        raise ValueError(f"--points {text!r}: the log std {log_std:g} is outside its valid range "
                         f"[{LOG_STD_RANGE[0]:g}, {LOG_STD_RANGE[1]:g}]")
    if lam0 is not None and not LAMBDA_RANGE[0] <= lam0 <= LAMBDA_RANGE[1]:
        raise ValueError(f"--points {text!r}: the multiplier's start {lam0:g} is outside its valid range "
                         f"[{LAMBDA_RANGE[0]:g}, {LAMBDA_RANGE[1]:g}]")
    if not sep or (cls != "all" and cls not in CLASSES):
        raise ValueError(f"--points {text!r}: the class must be all or one of {', '.join(CLASSES)}")
    if cls != "all" and base == "class" and (cls, limit) not in CLASS_BASES:
        raise ValueError(f"--points {text!r}: no base for class {cls} at {limit:g} in studies.front.study.CLASS_BASES "
                         f"(it has {', '.join(f'{c}:{x:g}' for c, x in CLASS_BASES)})")
    if not 0.5 <= limit <= 3.0:
        raise ValueError(f"--points {text!r}: the limit {limit:g} is outside its valid range [0.5, 3]")
    return (None if cls == "all" else cls), limit, lam0, log_std


def study_units(records: list[dict]) -> dict:
    """{set: {class: {unit: {"family", "seeds": {seed: {"power": [..], "accel": [..]}}, "roads": [..]}}}} from
    the study's records (docs/front/records.json): per-road values in the order of the records' road seeds."""
    out: dict = {}
    for r in records:
        units = out.setdefault(r["set"], {}).setdefault(r["road_class"], {})
        u = units.setdefault(r["unit"], {"family": r["family"], "seeds": {}, "roads": list(r["road_seeds"])})
        if u["roads"] != list(r["road_seeds"]):
            raise ValueError(f"{r['unit']}: class {r['road_class']} records of one unit on different roads")
        u["seeds"][r.get("training_seed") or 0] = {"power": list(r["power_w_by_road"]),
                                                   "accel": list(r["rms_accel_by_road"])}
    return out


def ride_and_power(units: dict) -> dict:
    """{unit: (mean power [W], ride: mean RMS acceleration over the passive damper's)} of seed means."""
    pa = np.mean(units["passive damper"]["seeds"][0]["accel"])
    out = {}
    for name, u in units.items():
        p = np.mean([v["power"] for v in u["seeds"].values()], axis=0)
        a = np.mean([v["accel"] for v in u["seeds"].values()], axis=0)
        out[name] = (float(p.mean()), float(a.mean() / pa))
    return out


def pick(sel: dict, units: dict, families, level: float) -> str | None:
    """The unit of ``families`` with the most power on the selection roads among those riding at or below
    ``level`` there (the study's ``studies.front.report.pick``)."""
    ok = [n for n, (p, ride) in sel.items() if units[n]["family"] in families and ride <= level]
    return max(ok, key=lambda n: sel[n][0]) if ok else None


def class_sets(study: dict, cls: str) -> tuple[dict, dict, dict, dict]:
    """A class's selection and held-out units (``study_units``) and their ``ride_and_power``."""
    sel_units, test_units = study["selection"][cls], study["held_out"][cls]
    return sel_units, test_units, ride_and_power(sel_units), ride_and_power(test_units)


def compare(study: dict, classes, families, seed: int = 0) -> dict:
    """Per class and ride level: the fixed pick (the study's grid), the fixed pick of the finer grid, the
    heuristic pick (the study's rules), the study's best RL pick, each of ``families``' picks, and the learned
    front with these families in it (the best pick among the study's RL families and these), each with its
    held-out power, ride and paired differences against both fixed picks and the heuristic pick."""
    rng = np.random.default_rng(seed)
    out = {}
    for cls in classes:
        sel_units, test_units, sel, test = class_sets(study, cls)
        rows = []
        for level in LEVELS:
            picks = {"fixed": pick(sel, sel_units, ("fixed",), level),
                     FINER: pick(sel, sel_units, ("fixed", FINER), level),
                     "heuristic": pick(sel, sel_units, ("heuristic",), level),
                     "study RL": pick(sel, sel_units, RL_FAMILIES, level),
                     **{f: pick(sel, sel_units, (f,), level) for f in families},
                     "RL with these": pick(sel, sel_units, (*RL_FAMILIES, *families), level)}
            row = {"level": level}
            for key, name in picks.items():
                if name is None:
                    row[key] = None
                    continue
                cell = {"unit": name, "power_w": test[name][0], "ride": test[name][1],
                        "seeds": len(test_units[name]["seeds"])}
                for ref, tag in (("fixed", "vs_fixed"), (FINER, "vs_finer"), ("heuristic", "vs_heuristic")):
                    if key not in ("fixed", FINER, "heuristic") and picks[ref] is not None:
                        m, lo, hi = paired_interval(test_units[name], test_units[picks[ref]], rng)
                        cell[tag] = {"mean": m, "lo": lo, "hi": hi}
                if key not in ("fixed", FINER, "heuristic") and all(picks[b] is None for b in ("fixed", FINER,
                                                                                                  "heuristic")):
                    # only the passive damper rides this soft: the learned pick is held against it
                    m, lo, hi = paired_interval(test_units[name], test_units["passive damper"], rng)
                    cell["vs_passive"] = {"mean": m, "lo": lo, "hi": hi}
                row[key] = cell
            rows.append(row)
        out[cls] = rows
    return out


def at_own_ride(study: dict, classes, families, seed: int = 1) -> dict:
    """Per class, each unit of ``families`` against the fixed setting (the finer grid with the study's) with the
    most power among those riding at or below the unit's own ride on the selection roads: does a fixed setting
    harvest as much at the ride the policy chose? Paired on the held-out roads."""
    rng = np.random.default_rng(seed)
    out = {}
    for cls in classes:
        sel_units, test_units, sel, test = class_sets(study, cls)
        rows = []
        for name in sorted(n for n, u in sel_units.items() if u["family"] in families):
            ref = pick(sel, sel_units, ("fixed", FINER), sel[name][1])
            row = {"unit": name, "power_w": test[name][0], "ride": test[name][1], "selection_ride": sel[name][1],
                   "per_seed": {str(k): {"power_w": float(np.mean(v["power"]))}
                                for k, v in test_units[name]["seeds"].items()},
                   "fixed": None if ref is None else {"unit": ref, "power_w": test[ref][0], "ride": test[ref][1]}}
            if ref is not None:
                m, lo, hi = paired_interval(test_units[name], test_units[ref], rng)
                row["vs_fixed"] = {"mean": m, "lo": lo, "hi": hi}
            rows.append(row)
        out[cls] = rows
    return out


def pooled_records(paths) -> tuple[list[dict], list[dict]]:
    """The records of every per-class JSON in ``paths`` (``--json`` files of earlier runs), each controller's
    once, and each run's ``{"json", "command", "families", "points"}``. A finer-grid setting, or a trial an
    earlier run also scored, is played by several runs on the same roads: its first copy is kept, and a later
    copy whose values differ is refused (the runs would not be comparable)."""
    out, seen, runs = [], {}, []
    for path in paths:
        d = json.loads(Path(path).read_text())
        if "records" not in d or "families" not in d:
            raise ValueError(f"{path} is not a JSON of studies/front/per_class.py (no records or families)")
        runs.append({"json": _shown(path), "command": d["command"], "families": d["families"],
                     "points": d["points"]})
        steps = _steps_tag(d.get("algo", "ppo"), d.get("timesteps"))
        for r in (_named(r, steps) for r in d["records"]):
            key = (r["set"], r["road_class"], r["controller"])
            if key in seen:
                first, src = seen[key]
                if (first["road_seeds"], first["power_w_by_road"], first["rms_accel_by_road"]) != (
                        r["road_seeds"], r["power_w_by_road"], r["rms_accel_by_road"]):
                    raise ValueError(f"{r['controller']} on the {r['set']} roads of class {r['road_class']}: "
                                     f"{path} and {src} hold different episodes")
                continue
            seen[key] = (r, path)
            out.append(r)
    return out, runs


def _shown(path) -> str:
    """A path as the report names it: relative to the repository when inside it."""
    p = Path(path).resolve()
    return str(p.relative_to(ROOT)) if p.is_relative_to(ROOT) else str(p)


def unit_figures(unit: dict, passive: dict, road_power_w: float, rng) -> dict:
    """A unit's held-out power, ride and share of the road's input (``road_power_w``, the class's analytic input
    [W]) with 95 % intervals from the two-level bootstrap of ``studies.front.report.paired_interval`` (training
    seeds, then roads, resampled with replacement; the ride over the passive damper's on the same resampled
    roads), and each seed's."""
    p = np.array([v["power"] for v in unit["seeds"].values()], float)  # seeds x roads
    a = np.array([v["accel"] for v in unit["seeds"].values()], float)
    pa = np.asarray(passive["seeds"][0]["accel"], float)
    w = seed_weights(p.shape[0], rng)
    roads = rng.integers(0, p.shape[1], (BOOTSTRAP, p.shape[1]))
    power = np.take_along_axis(w @ p, roads, axis=1).mean(1)
    ride = np.take_along_axis(w @ a, roads, axis=1).mean(1) / pa[roads].mean(1)
    (p_lo, p_hi), (r_lo, r_hi) = np.percentile(power, [2.5, 97.5]), np.percentile(ride, [2.5, 97.5])
    return {"power_w": float(p.mean()), "power_lo": float(p_lo), "power_hi": float(p_hi),
            "ride": float(a.mean() / pa.mean()), "ride_lo": float(r_lo), "ride_hi": float(r_hi),
            "share": float(p.mean() / road_power_w), "share_lo": float(p_lo / road_power_w),
            "share_hi": float(p_hi / road_power_w), "road_power_w": road_power_w,
            "per_seed": {str(k): {"power_w": float(np.mean(v["power"])), "ride": float(np.mean(v["accel"]) / pa.mean()),
                                  "share": float(np.mean(v["power"]) / road_power_w)}
                         for k, v in unit["seeds"].items()}}


def road_input_w(cls: str, speed: float = 10.0) -> float:
    """The road's input power [W] into the env's car on an ISO class at ``speed`` [m/s]: the env's own reward
    normaliser (``rhes_gym.rewards.Normalisers.of_iso``), the denominator of every harvest share in the study."""
    from rhes_gym.params import RHESParams
    from rhes_gym.rewards import Normalisers
    from rhes_gym.road import iso_phi0

    return float(Normalisers.of_iso(iso_phi0(cls), speed, RHESParams().car).road_power)


def target(study: dict, families, cls: str = "C", level: float = TARGET_RIDE, seed: int = 2) -> list[dict]:
    """Issue 13's target on class ``cls``: at a ride no worse than the passive damper's, at least
    ``TARGET_SHARE`` of the road's input. Each family's pick at ``level`` (on the selection roads, as every pick
    here) and the learned front's (any learned family), with ``unit_figures`` on the held-out roads."""
    sel_units, test_units, sel, _ = class_sets(study, cls)
    rng = np.random.default_rng(seed)
    road_w = road_input_w(cls)
    groups = [("RL", (*RL_FAMILIES, *families)), ("heuristic", ("heuristic",)), ("fixed", ("fixed", FINER)),
              *((f, (f,)) for f in (*RL_FAMILIES, *families))]
    rows = []
    for key, fams in groups:
        name = pick(sel, sel_units, fams, level)
        if name is None:
            rows.append({"family": key, "unit": None})
            continue
        if key != "RL" and name == rows[0]["unit"]:  # the learned front's pick, already there
            continue
        fig = unit_figures(test_units[name], test_units["passive damper"], road_w, rng)
        fig["met"] = fig["share"] >= TARGET_SHARE and fig["ride"] <= level
        rows.append({"family": key, "unit": name, "unit_family": sel_units[name]["family"],
                     "selection_ride": sel[name][1], **fig})
    return rows


def combine(paths, records: list[dict], classes) -> dict:
    """Every unit of the per-class runs in ``paths`` with the study's (``records``), compared as one learned front:
    the picks per class and level (``compare``) and the target (``target``)."""
    pooled, runs = pooled_records(paths)
    families = sorted({f for r in runs for f in r["families"]})
    full = study_units([r for r in records + pooled if r["road_class"] in classes])
    units = {r["unit"] for r in pooled if r["family"] in families}
    trials = {(r["unit"], r.get("training_seed")) for r in pooled if r["family"] in families}
    return {"runs": runs, "families": families, "classes": list(classes), "units": len(units),
            "trials": len(trials), "comparison": compare(full, classes, families),
            "target": target(full, families) if "C" in classes else []}


def episodes_of(trials, runs: Path, roads) -> list[Episode]:
    eps = []
    for t in trials:
        spec = ControllerSpec.sb3(str((t.run_dir(runs) / "best_model.zip").resolve()), t.algo,
                                  label=f"{unit_of(t)} s{t.seed}")
        eps += [Episode(ENV_ID, spec, c, 10.0, s, env_kwargs(**t.env_kwargs)) for c, s in roads]
    return eps


def finer_specs(loads, openings, skip=()) -> list[ControllerSpec]:
    """The finer grid's settings whose names are not in ``skip`` (the study's own come from its records). They
    are played as the study plays its fixed settings: the env's own bypass curve does not matter for a fixed
    opening."""
    specs = [ControllerSpec.fixed(load=float(x), bypass=float(b)) for x in loads for b in openings]
    return [sp for sp in specs if sp.name not in skip]


def baseline_records(specs, family: str, roads, set_name: str, cpus: int, progress: bool, desc: str) -> list[dict]:
    """Fixed settings or rules (``specs``) played on ``roads`` as the study plays its own baselines, as records of
    ``family``."""
    grid = [Episode(ENV_ID, sp, c, 10.0, s, env_kwargs(**STUDY_ENV_KWARGS)) for sp in specs for c, s in roads]
    recs = run_episodes(grid, cpus, progress, desc=desc)
    return class_records([{"controller": sp.name, "unit": sp.name, "family": family} for sp in specs], recs, roads,
                         set_name)


def class_records(fields: list[dict], recs, roads, set_name: str) -> list[dict]:
    """Episodes as records of docs/front/records.json's form, one per controller and class: ``recs`` holds each
    controller's episodes on ``roads`` in turn, ``fields`` each controller's own entries (name, family, ...)."""
    out, it = [], iter(recs)
    for f in fields:
        by_class: dict = {}
        for (c, s), r in zip(roads, it):
            by_class.setdefault(c, []).append((s, r))
        for c, rs in by_class.items():
            power = [r.mean_power_w for _, r in rs]
            out.append({"set": set_name, "env_id": ENV_ID, **f, "road_class": c, "speed": 10.0, "episodes": len(rs),
                        "mean_power_w": float(np.mean(power)), "road_seeds": [s for s, _ in rs],
                        "power_w_by_road": power, "rms_accel_by_road": [r.rms_body_accel_mps2 for _, r in rs]})
    return out


def trial_fields(t: Trial) -> dict:
    return {"env_kwargs": t.env_kwargs, "controller": f"{unit_of(t)} s{t.seed}", "unit": unit_of(t),
            "family": family_of(t), "algo": t.algo, "training_seed": t.seed, "trade_off_point": t.point,
            "train_class": t.train_class, "multiplier_start": t.multiplier_start, "log_std_init": t.log_std_init,
            "dual": t.dual, "ride": t.ride, "learning_rate": t.learning_rate, "critic_warmup": t.critic_warmup,
            "base": t.hyperparams["env_wrapper"][0]}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--points", nargs="+", default=list(DEFAULT_POINTS),
                    help="CLASS:LIMIT[@LAMBDA]: all (one policy, one multiplier per class of the study's training "
                         "classes) or a class (one policy trained on it alone, from its base in "
                         "studies.front.study.CLASS_BASES), the multiplier started at LAMBDA (default: the study's "
                         "0.05); default %(default)s")
    ap.add_argument("--algo", default="ppo", choices=("ppo", "sac"))
    ap.add_argument("--dual", default="training", choices=DUALS,
                    help="the ride the multiplier follows: the training steps' (default) or the deterministic "
                         "policy's on each periodic evaluation (class-specialised points only)")
    ap.add_argument("--ride", default="env", choices=RIDES,
                    help="the ride a class-specialised trial's checkpoints are held to and scored by: the env's "
                         "normaliser (default) or the passive damper's own runs on the checkpoint roads, as the "
                         "study scores ride; pooled: that, and the training steps' ride over the same passive mean; "
                         "segment: the passive runs, and each training step's ride over its segment class's "
                         "normaliser (studies.front.study.RIDES)")
    ap.add_argument("--base", default="class", choices=BASES,
                    help="a class-specialised point's base: its entry of studies.front.study.CLASS_BASES (default) or the "
                         "mixed skyhook-ADD rule of its class (studies.front.study.SHADD_BASES), at any limit")
    ap.add_argument("--base-hz", type=float, default=None,
                    help="the skyhook-ADD base's crossover [Hz] (default: studies.front.study.SHADD_BASES', 2.5)")
    ap.add_argument("--shadow", action="store_true",
                    help="train on the reward less a shadow car's on the same road under the point's base rule, "
                         "a control variate (studies.front.shadow; class-specialised residual PPO only)")
    ap.add_argument("--learning-rate", type=float, default=None,
                    help="PPO's learning rate for every point (default: agents/hyperparams/ppo.yml's)")
    ap.add_argument("--critic-warmup", type=int, default=0,
                    help="env steps whose updates train the value function alone, the policy frozen at its base "
                         "(default 0: none)")
    ap.add_argument("--rule-hz", type=float, nargs="*", default=list(SHADD_HZ),
                    help="crossover frequencies [Hz] of the skyhook-ADD rules played beside the study's heuristics "
                         "(the study's records predate them; none: play none); default %(default)s")
    ap.add_argument("--seeds", type=int, default=3, help="training seeds per limit (default 3)")
    ap.add_argument("--timesteps", type=int, default=None, help="env steps per trial (default: the study's)")
    ap.add_argument("--opening-exponent", type=float, default=FRONT_ENV_KWARGS["opening_exponent"],
                    help="the policy's bypass curve, opening = ((a + 1) / 2)^x (default: the study's, %(default)g)")
    ap.add_argument("--fixed-loads", type=float, nargs="*", default=list(FINER_LOADS),
                    help="loads [ohm] of the finer fixed grid (default %(default)s)")
    ap.add_argument("--fixed-bypass", type=float, nargs="*", default=list(FINER_OPENINGS),
                    help="bypass openings of the finer fixed grid (default %(default)s)")
    ap.add_argument("--episodes", type=int, default=20, help="held-out roads per class (mixed: twice; default 20)")
    ap.add_argument("--classes", default=",".join(CLASSES), help="road classes (default A,B,C,D,mixed)")
    ap.add_argument("--records", default=str(ROOT / "docs" / "front" / "records.json"),
                    help="the front study's records (default docs/front/records.json)")
    ap.add_argument("--runs", default=str(ROOT / "runs" / "front_per_class"), help="trial run folders")
    ap.add_argument("--cpus", type=int, default=2, help="CPUs for training and evaluation (default 2)")
    ap.add_argument("--json", default=None,
                    help="the results (default docs/front/per_class.json; with --combine docs/front/every_unit.json)")
    ap.add_argument("--combine", nargs="+", metavar="JSON", default=None,
                    help="train and play nothing: pool the units of these earlier runs' JSONs with the study's and "
                         "write the acceptance items over all of them (docs/FRONT.md's *Acceptance with every unit*)")
    ap.add_argument("--ship", default=None, metavar="DEST",
                    help="ship the points' trained trials (training any that are missing) in rl-zoo3's layout, "
                         "DEST/<unit's folder>/ppo/RHESSemiActive-v0_<seed + 1>, and stop: no evaluation, no JSON "
                         "(for example agents/pretrained/front)")
    ap.add_argument("--no-progress", action="store_true")
    args = ap.parse_args(argv)
    for name in ("seeds", "episodes", "cpus"):
        if getattr(args, name) < 1:
            ap.error(f"--{name} {getattr(args, name)} is outside its valid range [1, inf)")
    for x in args.fixed_loads:
        if not 1.0 <= x <= 1e4:
            ap.error(f"--fixed-loads {x:g} is outside its valid range [1, 1e4] ohm")
    for x in args.fixed_bypass:
        if not 0.0 <= x <= 1.0:
            ap.error(f"--fixed-bypass {x:g} is outside its valid range [0, 1]")
    for x in args.rule_hz:
        if not CROSSOVER_RANGE[0] <= x <= CROSSOVER_RANGE[1]:
            ap.error(f"--rule-hz {x:g} is outside its valid range [{CROSSOVER_RANGE[0]:g}, {CROSSOVER_RANGE[1]:g}] Hz")
    if args.timesteps is not None and args.timesteps < 1:
        ap.error(f"--timesteps {args.timesteps} is outside its valid range [1, inf)")
    try:
        points = [parse_point(x, args.base) for x in args.points]
    except ValueError as exc:
        ap.error(str(exc))
    classes = [c.strip() for c in args.classes.split(",") if c.strip()]
    for c in classes:
        if c not in CLASSES:
            ap.error(f"--classes: {c!r} is not one of {', '.join(CLASSES)}")
    if not Path(args.records).is_file():
        ap.error(f"--records {args.records} does not exist (the front study's records: python -m studies.front.study)")
    records = json.loads(Path(args.records).read_text())
    study = study_units([r for r in records if r["road_class"] in classes])
    for set_name in ("selection", "held_out"):
        for c in classes:
            if c not in study.get(set_name, {}):
                ap.error(f"--records {args.records} has no {set_name} records of class {c}")
    if args.combine:
        return write_combined(ap, args, argv, records, classes)
    args.json = args.json or str(ROOT / "docs" / "front" / "per_class.json")
    steps = args.timesteps or STUDY_TIMESTEPS[args.algo]
    if not 1.0 <= args.opening_exponent <= 5.0:
        ap.error(f"--opening-exponent {args.opening_exponent:g} is outside its valid range [1, 5]")
    try:
        trials = [Trial(args.algo, lim, s, steps, args.opening_exponent, residual=True, per_class=cls is None,
                        train_class=cls, multiplier_start=lam0, log_std_init=std, dual=args.dual, ride=args.ride,
                        base=args.base, shadow=args.shadow, learning_rate=args.learning_rate,
                        critic_warmup=args.critic_warmup, base_hz=args.base_hz)
                  for cls, lim, lam0, std in points for s in range(args.seeds)]
    except ValueError as exc:  # such as ~LOGSTD or --learning-rate with --algo sac
        ap.error(str(exc))
    families = sorted({family_of(t) for t in trials})
    # the study's roads: its selection roads (at most 4 per class) and held-out roads, checked against its
    # records before anything is trained
    n_sel = len(study["selection"][classes[0]]["passive damper"]["roads"]) if classes[0] != "mixed" else None
    sets = {"selection": road_list(classes, n_sel or 4, TRAIN_SEED + SEED_BASE),
            "held_out": road_list(classes, args.episodes, HELD_OUT_SEED + SEED_BASE)}
    for set_name, roads in sets.items():
        for c in classes:
            want = [s for cc, s in roads if cc == c]
            have = study[set_name][c]["passive damper"]["roads"]
            if want != have:
                ap.error(f"class {c}: the {set_name} roads {want[:3]}... are not the records' {have[:3]}... "
                         f"(--episodes must be the study's)")
    runs = Path(args.runs)
    t0 = time.perf_counter()
    try:
        results = run_trials(trials, runs, args.cpus, None, not args.no_progress)
    except ValueError as exc:  # a run folder of another length
        ap.error(str(exc))
    t_train = time.perf_counter() - t0
    if args.ship:  # the run that trained them holds their evaluation (its --json)
        for folder in ship_front(trials, runs, Path(args.ship)):
            print(f"per class: shipped {_shown(folder)}")
        return 0
    new = []
    for set_name, roads in sets.items():
        recs = run_episodes(episodes_of(trials, runs, roads), args.cpus, not args.no_progress,
                            desc=f"per class: {set_name} roads")
        new += class_records([trial_fields(t) for t in trials], recs, roads, set_name)
        known = {u for c in classes for u in study[set_name][c]}  # the study's own come from its records
        finer = finer_specs(args.fixed_loads, args.fixed_bypass, known)
        rules = [sp for sp in shadd_specs(args.rule_hz) if sp.name not in known]
        for specs, family, what in ((finer, FINER, "finer fixed grid"), (rules, "heuristic", "skyhook-ADD rules")):
            new += baseline_records(specs, family, roads, set_name, args.cpus, not args.no_progress,
                                    f"{what}: {set_name} roads")
    t_eval = time.perf_counter() - t0 - t_train
    full = study_units([r for r in records + new if r["road_class"] in classes])
    command = "python -m studies.front.per_class " + " ".join(argv if argv is not None else sys.argv[1:])
    out = {"command": command.strip(), "families": families, "points": args.points, "algo": args.algo,
           "opening_exponent": args.opening_exponent,
           "timesteps": steps, "seeds": args.seeds, "train_s": round(t_train, 1), "eval_s": round(t_eval, 1),
           "cpus": args.cpus, "finer_grid": {"loads_ohm": args.fixed_loads, "bypass": args.fixed_bypass},
           "rule_hz": args.rule_hz, "base": args.base, "shadow": args.shadow, "learning_rate": args.learning_rate,
           "critic_warmup": args.critic_warmup, "base_hz": args.base_hz,
           "trials": results, "records": new, "comparison": compare(full, classes, families),
           "at_own_ride": at_own_ride(full, classes, families)}
    Path(args.json).parent.mkdir(parents=True, exist_ok=True)
    from rhes_gym import __version__

    Path(args.json).write_text(json.dumps({"rhes_gym_version": __version__, **out}, indent=1))
    for cls, rows in out["comparison"].items():
        for row in rows:
            cells = []
            for key in ("fixed", FINER, "heuristic", "study RL", *families, "RL with these"):
                c = row[key]
                txt = "-" if c is None else f"{c['power_w']:.2f} ({c['ride']:.2f})"
                for tag in ("vs_fixed", "vs_finer", "vs_heuristic"):
                    if c is not None and tag in c:
                        v = c[tag]
                        txt += f" {tag} {v['mean']:+.2f} [{v['lo']:+.2f}, {v['hi']:+.2f}]"
                cells.append(f"{key}: {txt}")
            print(f"{cls} {row['level']:g}: " + "; ".join(cells))
    for cls, rows in out["at_own_ride"].items():
        for r in rows:
            f, v = r["fixed"], r.get("vs_fixed")
            print(f"{cls} {r['unit']}: {r['power_w']:.2f} W at {r['ride']:.3f}"
                  + ("" if f is None else f"; {f['unit']} {f['power_w']:.2f} W at {f['ride']:.3f}: "
                     f"{v['mean']:+.2f} [{v['lo']:+.2f}, {v['hi']:+.2f}] W"))
    print(f"per class: training {t_train:.0f} s, evaluation {t_eval:.0f} s; wrote {args.json}")
    return 0


def write_combined(ap, args, argv, records: list[dict], classes) -> int:
    """``--combine``: ``combine`` over the named JSONs, written to ``--json``, its acceptance lines printed."""
    from studies.front.report import per_class_checks, target_lines

    path = Path(args.json or ROOT / "docs" / "front" / "every_unit.json")
    for src in args.combine:
        if not Path(src).is_file():
            ap.error(f"--combine {src} does not exist")
        if Path(src).resolve() == path.resolve():
            ap.error(f"--combine {src} is also the output (--json); name another")
    try:
        out = combine(args.combine, records, classes)
    except ValueError as exc:
        ap.error(f"--combine: {exc}")
    out = {"command": ("python -m studies.front.per_class "
                       + " ".join(argv if argv is not None else sys.argv[1:])).strip(),
           "records": _shown(args.records), **out}
    path.parent.mkdir(parents=True, exist_ok=True)
    from rhes_gym import __version__

    path.write_text(json.dumps({"rhes_gym_version": __version__, **out}, indent=1))
    for line in per_class_checks(out["comparison"]) + target_lines(out["target"]):
        print(line)
    print(f"per class, combined: {out['units']} units ({out['trials']} trials) of {len(out['runs'])} runs with the "
          f"study's; wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
