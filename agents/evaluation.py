"""Score controllers on a fixed held-out set of roads (the logic behind ``evaluate.py``).

For each env id: the fixed-setting sweep of its action mode, the best fixed setting for the training
distribution and the per-class oracle (both picked from the sweep on training roads, ``TRAIN_SEED``), the
heuristics, the passive damper and the RL controllers are driven on the same held-out roads
(``HELD_OUT_SEED``): ISO classes A-D with ``seeds`` roads each at 10 m/s and ``fast_seeds`` at 20 m/s, and
``mixed_seeds`` mixed roads (25 m segments of random classes A-D) at 10 m/s. Every episode is scored by the
env's own reward; the W_k-weighted acceleration comes from a 1 kHz replay (``agents.harness``).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from rhes_gym.road import COMMON_CLASSES

from .controllers import ControllerSpec, evaluation_heuristics, fixed_grid
from .harness import HELD_OUT_SEED, TRAIN_SEED, Episode, env_kwargs, run_episodes
from .models import PRETRAINED, check_model, model_files, shipped_models
from .stats import ci95

ENV_IDS = ("RHESSemiActive-v0", "RHES-v0")
CLASSES = COMMON_CLASSES
SPEEDS = (10.0, 20.0)  # [m/s]
SEEDS = 20  # held-out roads a class at 10 m/s (evaluate.py --seeds)


def _make(env_id: str, **kwargs):
    import gymnasium as gym

    import rhes_gym  # noqa: F401

    return gym.make(env_id, **kwargs)


def env_mode(env_id: str) -> str:
    env = _make(env_id)
    mode = env.unwrapped.action_mode
    env.close()
    return mode


# A model's env kwargs that the evaluation sets itself: the road and speed of each episode, and the reward,
# which is the evaluation env's for every controller so that rewards compare. The model's other kwargs (its
# sensors, noise, control interval, ...) are honoured: its episodes run with them.
EVALUATION_KWARGS = ("road_classes", "speed", "episode_length", "warmup_distance", "mixed_segment", "power_weight",
                     "comfort_weight", "travel_weight", "end_stop_penalty", "reward_mode", "comfort_limit",
                     "constraint_penalty", "render_mode")


# The reward's kwargs: a model is scored with those it was trained with (every controller of that env id is,
# so that rewards compare), unless --env-kwarg overrides them (with a printed warning).
REWARD_KWARGS = ("power_weight", "comfort_weight", "travel_weight", "end_stop_penalty", "reward_mode", "comfort_limit",
                 "constraint_penalty")


def _stderr(message: str) -> None:
    import sys

    print(message, file=sys.stderr)


def scoring_kwargs(env_id: str, paths, overrides: dict | None = None, warn=_stderr) -> dict:
    """The env kwargs every controller of ``env_id`` is scored with: the reward settings the models in
    ``paths`` were trained with (they must agree), updated by ``overrides`` (any env kwarg; a warning for
    each that changes a model's training setting). A clear error if the models disagree."""
    found = {}
    for p in paths or []:
        kw = {k: v for k, v in model_files(p).env_kwargs.items() if k in REWARD_KWARGS}
        found.setdefault(tuple(sorted(kw.items())), []).append(str(p))
    overrides = dict(overrides or {})
    if len(found) > 1 and not set(REWARD_KWARGS) & set(overrides):
        listing = "; ".join(f"{dict(k) or 'the defaults'}: {', '.join(v)}" for k, v in found.items())
        raise ValueError(f"the {env_id} models were trained with different reward settings ({listing}); evaluate them "
                         "separately, or set the reward for all with --env-kwarg KEY=VALUE")
    base = dict(next(iter(found))) if len(found) == 1 else {}
    for k, v in overrides.items():
        if k in base and base[k] != v:
            warn(f"evaluate.py: warning: --env-kwarg {k}={v!r} overrides the {k}={base[k]!r} the {env_id} model was "
                 "trained with")
    out = {**base, **overrides}
    if out:
        warn(f"evaluate.py: scoring every {env_id} controller with {out}")
    _make(env_id, **out).close()  # bad kwargs fail here, before any episode
    return out


def honoured_kwargs(files) -> dict:
    """The env kwargs of a model's run that its evaluation episodes keep (``EVALUATION_KWARGS`` are dropped)."""
    return {k: v for k, v in files.env_kwargs.items() if k not in EVALUATION_KWARGS}


def rl_controller(path, env=None) -> ControllerSpec:
    """The spec of a model saved by train.py or rl-zoo3 (its algorithm read from its own file, never its name),
    checked against ``env`` (a gym env) when given."""
    files = model_files(path) if env is None else check_model(path, env)
    name = files.algo.upper()
    # the shipped controllers of evaluate.py's default set are agents/pretrained/<algo>/...; a ride-limit unit
    # under agents/pretrained/ride_limit/ is named by its file like any other model
    shipped = files.zip.resolve().parent.parent.parent == PRETRAINED.resolve()
    if not shipped:  # say which file it is
        name = f"{name} ({files.zip.parent.name}/{files.zip.name})"
    return files.spec(label=name)


def road_set(seeds: int, fast_seeds: int, mixed_seeds: int, classes=CLASSES, base=HELD_OUT_SEED):
    """(class, speed, seed) of the held-out set."""
    out = [(c, SPEEDS[0], base + k) for c in classes for k in range(seeds)]
    out += [(c, SPEEDS[1], base + k) for c in classes for k in range(fast_seeds)]
    out += [("mixed", SPEEDS[0], base + k) for k in range(mixed_seeds)]
    return out


def distinct_labels(rl: list) -> list:
    """``rl`` ((spec, kwargs) pairs) with every display name distinct: the episodes are grouped by name, so two
    models shown alike (``SAC (RHESSemiActive-v0_1/best_model.zip)`` from two log folders) would be pooled into
    one row. A name shared by several models gets as many of their paths' last parts as tell them apart."""
    names = [spec.name for spec, _ in rl]
    out = []
    for spec, kw in rl:
        if names.count(spec.name) == 1:
            out.append((spec, kw))
            continue
        mine = Path(spec.kwargs()["path"]).parts
        others = [Path(s.kwargs()["path"]).parts for s, _ in rl if s.name == spec.name and s is not spec]
        if any(o == mine for o in others):
            raise ValueError(f"model {str(Path(*mine))!r} is given twice; name each model once")
        k = 2
        while any(o[-k:] == mine[-k:] for o in others):
            k += 1
        out.append((replace(spec, label=f"{spec.algo.upper()} ({'/'.join(mine[-k:])})"), kw))
    return out


def evaluate(env_ids=ENV_IDS, models: dict | None = None, seeds: int = SEEDS, fast_seeds: int = 5,
             mixed_seeds: int = 40, train_seeds: int = 5, classes=CLASSES, n_workers=None, progress=True,
             trace_road=("C", 10.0, HELD_OUT_SEED), overrides: dict | None = None) -> dict:
    """Evaluate every controller of each env id; returns {"records": [...], "traces": {...}, "sets": {...}}.

    ``models``: {env_id: [model paths]}; None means the shipped ones. ``overrides``: env kwargs for every
    controller (``scoring_kwargs``)."""
    records, traces = [], {}
    test_roads = road_set(seeds, fast_seeds, mixed_seeds, classes)
    train_roads = road_set(train_seeds, train_seeds, train_seeds, classes, base=TRAIN_SEED)
    for env_id in env_ids:
        mode = env_mode(env_id)
        sweep = fixed_grid(mode)
        paths = (models or {}).get(env_id) if models is not None else [m.zip for m in shipped_models(env_id)]
        scoring = scoring_kwargs(env_id, paths, overrides)
        rl = []  # (spec, the env kwargs its episodes keep)
        for p in paths or []:
            kept = {**honoured_kwargs(model_files(p)), **scoring}
            probe = _make(env_id, **kept)
            rl.append((rl_controller(p, probe), env_kwargs(**kept)))
            probe.close()
        rl = distinct_labels(rl)
        common = env_kwargs(**scoring)
        others = evaluation_heuristics(mode) + [ControllerSpec.passive()]
        # 1. the sweep on training roads: picks the best fixed setting and the per-class oracle
        train_eps = [Episode(env_id, c, cls, v, s, common) for c in sweep for cls, v, s in train_roads]
        train_recs = run_episodes(train_eps, n_workers, progress, desc=f"{env_id}: fixed sweep, training roads")
        best, oracle = _select(train_recs)
        # 2. everything on the held-out roads (W_k from the replay; traces on one road)
        test_eps = [Episode(env_id, c, cls, v, s, kw, wk=True, trace=(cls, v, s) == tuple(trace_road))
                    for c, kw in [(c, common) for c in sweep + others] + rl for cls, v, s in test_roads]
        test_recs = run_episodes(test_eps, n_workers, progress, desc=f"{env_id}: held-out roads")
        for r in test_recs:
            if r.trace is not None:
                traces.setdefault(env_id, {})[r.controller] = r.trace
                r.trace = None
        records += summarise(env_id, test_recs, best, oracle, {c.name: c for c in sweep})
    return {"records": records, "traces": traces,
            "sets": {"held_out": {"seeds": seeds, "fast_seeds": fast_seeds, "mixed_seeds": mixed_seeds,
                                  "classes": classes, "seed_base": HELD_OUT_SEED, "speeds": list(SPEEDS)},
                     "training": {"seeds": train_seeds, "seed_base": TRAIN_SEED}}}


def _select(train_recs):
    """Best fixed setting over the whole training set, and per (class, speed) (the oracle)."""
    by, by_cls = {}, {}
    for r in train_recs:
        by.setdefault(r.controller, []).append(r.reward)
        by_cls.setdefault((r.road_class, r.speed), {}).setdefault(r.controller, []).append(r.reward)
    best = max(by, key=lambda c: np.mean(by[c]))
    oracle = {k: max(v, key=lambda c: np.mean(v[c])) for k, v in by_cls.items()}
    return best, oracle


METRICS = ("mean_power_w", "road_power_w", "rms_body_accel_mps2", "wk_rms_body_accel_mps2", "rms_travel_m",
           "rms_tyre_load_n")
KIND_ORDER = {"rl": 0, "oracle": 1, "fixed": 2, "heuristic": 3, "passive": 4}


def _row(env_id, name, kind, cls, speed, recs, passive) -> dict:
    """One summary record (a row of records.json): a controller on the episodes of one class and speed."""
    rewards = [r.reward for r in recs]
    row = {"env_id": env_id, "controller": name, "kind": kind, "road_class": cls, "speed": speed,
           "episodes": len(recs), "mean_reward": float(np.mean(rewards)), "ci95_reward": ci95(rewards)}
    for m in METRICS:
        row[m] = float(np.mean([getattr(r, m) for r in recs]))
    row["ci95_power_w"] = ci95([r.mean_power_w for r in recs])
    row["ci95_rms_body_accel_mps2"] = ci95([r.rms_body_accel_mps2 for r in recs])
    row["harvest_share"] = row["mean_power_w"] / row["road_power_w"] if row["road_power_w"] > 0 else 0.0
    if passive:
        row["accel_vs_passive"] = row["rms_body_accel_mps2"] / passive["rms_body_accel_mps2"]
        row["wk_vs_passive"] = row["wk_rms_body_accel_mps2"] / passive["wk_rms_body_accel_mps2"]
    row["end_stop_hits"] = int(sum(r.end_stop_hits for r in recs))
    row["terminated"] = int(sum(r.terminated for r in recs))
    row["seeds"] = [r.seed for r in recs]
    return row


def summarise(env_id, recs, best, oracle, sweep: dict) -> list[dict]:
    """One record per controller, class and speed; the best fixed and the oracle as their own rows."""
    groups = {}
    for r in recs:
        groups.setdefault((r.controller, r.family, r.road_class, r.speed), []).append(r)
    passive = {}
    for (c, k, cls, v), rs in groups.items():
        if k == "passive":
            passive[(cls, v)] = {m: float(np.mean([getattr(r, m) for r in rs])) for m in METRICS}
    rows = []
    for (c, k, cls, v), rs in sorted(groups.items(), key=lambda kv: (kv[0][2], kv[0][3], KIND_ORDER[kv[0][1]], kv[0][0])):
        rows.append(_row(env_id, c, k, cls, v, rs, passive.get((cls, v))))
        if k == "fixed" and c == best:
            rows.append({**_row(env_id, f"best fixed ({sweep[c].setting_text()})", "fixed", cls, v, rs,
                                passive.get((cls, v))), "best_fixed": True, "fixed_controller": c})
        if k == "fixed" and c == oracle.get((cls, v)):
            rows.append(_row(env_id, f"oracle ({sweep[c].setting_text()})", "oracle", cls, v, rs, passive.get((cls, v))))
    return rows
