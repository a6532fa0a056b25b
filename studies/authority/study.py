"""Where can feedback beat a fixed setting? The control-authority study: ``python -m studies.authority.study``.

For each action mode (load, valve, bypass, load+valve, load+bypass) and each accumulator pre-charge (20 bar,
the paper's; 3 bar), on ISO roads of classes B-D at 10 m/s:

1. the fixed-setting front: a grid of fixed loads and openings, each driven on the same roads;
2. physics-informed heuristics on the same roads: on/off skyhook and groundhook (on the load, the valve or
   the bypass) and a motor-line pressure rule on the bypass;
3. for several comfort weights w of the reward ``power - w (a / a_passive)^2`` (per step, summed over an
   episode): the best fixed setting and the best heuristic, each *selected on training roads*, and the
   margin of the heuristic over the fixed setting on *held-out roads*, paired road by road, with its
   standard error.

Fronts and margins use the same episodes: a grid point's power and comfort terms do not depend on w, so
the reward at any w is a sum of recorded terms (``EpisodeRecord.reward_at``). Writes ``docs/CONTROL.md``
(tables, by ``studies.authority.report``), ``docs/control_study.json`` (every number) and
``docs/figures/control_front_*.png``.

    python -m studies.authority.study                       # the full study, both cores (13 minutes here)
    python -m studies.authority.study --train-seeds 1 --test-seeds 2 --modes load --classes C --out /tmp/study \
        --episode-length 20                                 # a quick look: 20 m episodes
"""

from __future__ import annotations

import argparse
import json
import math
import time
from pathlib import Path

import numpy as np

from rhes_gym.rewards import RewardSpec

from agents.controllers import ControllerSpec, fixed_grid, heuristic_grid
from agents.harness import Episode, env_kwargs, run_episodes
from agents.seeds import HELD_OUT_SEED, TRAIN_SEED, offset
from agents.stats import front_accel_at, paired, pareto_front

from .report import _fmt, choose, config_name

MODES = ("load", "valve", "bypass", "load+valve", "load+bypass")
PRECHARGES = (20e5, 3e5)  # [Pa] absolute: the paper's Table 3 value, and a low one that keeps the accumulator active
WEIGHTS = (0.02, 0.1, 0.2, 0.5, 1.0, 2.0)
ENV_ID = "RHES-v0"  # every configuration is RHES-v0 with kwargs (precharge, action_mode, bypass closed)
SPEED = 10.0  # [m/s]
CONFIRM_SEED = HELD_OUT_SEED + offset("authority_confirmation")  # the confirmation roads: disjoint from the screening's held-out roads




def reward_at(rec, w: float) -> float:
    """An episode's reward at comfort weight ``w`` (the env's other weights: power 1, travel 0)."""
    return rec.reward_at(RewardSpec(comfort_weight=w))


def configurations(modes=MODES, precharges=PRECHARGES):
    for pre in precharges:
        for mode in modes:
            yield {"precharge_pa": pre, "action_mode": mode}




def _config_of(rec) -> tuple:
    return rec.env_kwargs.get("precharge"), rec.env_kwargs.get("action_mode")


def run_study(modes=MODES, precharges=PRECHARGES, classes="BCD", train_seeds=4, test_seeds=8, weights=WEIGHTS,
              n_workers=None, progress=True, episode_length: float | None = None) -> dict:
    """Run every configuration's episodes and analyse them; returns the study as a JSON-able dict.
    ``episode_length`` [m]: the scored distance of every episode (default: the env's, 100 m)."""
    episodes = []
    common = {} if episode_length is None else {"episode_length": float(episode_length)}
    configs = list(configurations(modes, precharges))
    for cfg in configs:
        kw = env_kwargs(precharge=cfg["precharge_pa"], action_mode=cfg["action_mode"], **common)
        for c in fixed_grid(cfg["action_mode"]) + heuristic_grid(cfg["action_mode"]):
            for cls in classes:
                episodes += [Episode(ENV_ID, c, cls, SPEED, TRAIN_SEED + k, kw) for k in range(train_seeds)]
                episodes += [Episode(ENV_ID, c, cls, SPEED, HELD_OUT_SEED + k, kw) for k in range(test_seeds)]
    passive = ControllerSpec.passive()
    for cls in classes:
        episodes += [Episode(ENV_ID, passive, cls, SPEED, HELD_OUT_SEED + k, env_kwargs(**common))
                     for k in range(test_seeds)]
    t0 = time.time()
    records = run_episodes(episodes, n_workers=n_workers, progress=progress, desc="authority study")
    wall = time.time() - t0
    out = {"classes": list(classes), "weights": list(weights), "train_seeds": train_seeds, "test_seeds": test_seeds,
           "speed_mps": SPEED, "env_kwargs": common, "episodes": len(episodes), "wall_time_s": round(wall, 1),
           "configurations": []}
    out["passive"] = {cls: _point([r for r in records if r.family == "passive" and r.road_class == cls])
                      for cls in classes}
    for cfg in configs:
        recs = [r for r in records if _config_of(r) == (cfg["precharge_pa"], cfg["action_mode"])]
        out["configurations"].append({**cfg, "classes": {cls: analyse(recs, cls, weights) for cls in classes}})
    return out


def _point(recs) -> dict:
    return {"power_w": float(np.mean([r.mean_power_w for r in recs])),
            "accel_mps2": float(np.mean([r.rms_body_accel_mps2 for r in recs])),
            "power_term": float(np.mean([r.terms["power"] for r in recs])),
            "comfort_term": float(np.mean([r.terms["comfort"] for r in recs])),
            "end_stop_hits": float(np.mean([r.end_stop_hits for r in recs])), "episodes": len(recs)}


def _margin(test, bf, bh, w) -> dict:
    """The best heuristic against the best fixed setting at weight ``w``, paired on the held-out roads."""
    entry = {"best_fixed": bf, "best_heuristic": bh, "fixed_reward": float(np.mean([reward_at(r, w) for r in test[bf]]))}
    if bh is not None:
        d = paired([reward_at(h, w) for h in test[bh]], [reward_at(f, w) for f in test[bf]])
        entry.update(heuristic_reward=float(np.mean([reward_at(r, w) for r in test[bh]])), margin=d.mean,
                     margin_se=d.se, margin_in_se=d.z)
    return entry


def analyse(recs, cls, weights) -> dict:
    """Fronts and margins of one configuration on one class."""
    by = {}
    for r in recs:
        if r.road_class == cls:
            by.setdefault((r.controller, r.family, "train" if r.seed >= TRAIN_SEED else "test"), []).append(r)
    names = sorted({(c, k) for c, k, _ in by})
    test = {c: sorted(by[(c, k, "test")], key=lambda r: r.seed) for c, k in names if (c, k, "test") in by}
    train = {c: by.get((c, k, "train"), []) for c, k in names}
    kinds = dict(names)
    points = {c: {**_point(rs), "kind": kinds[c]} for c, rs in test.items()}
    fixed = {c: p for c, p in points.items() if p["kind"] == "fixed"}
    front = pareto_front(fixed)
    for p in points.values():
        a_front = front_accel_at(fixed, front, p["power_w"])
        p["accel_vs_front"] = (p["accel_mps2"] / a_front - 1.0) if math.isfinite(a_front) else None

    def pick(kind, w):
        pool = [c for c in points if kinds[c] == kind]
        split = train if all(train[c] for c in pool) else test  # no training roads: select on held-out
        return max(pool, key=lambda c: np.mean([reward_at(r, w) for r in split[c]])) if pool else None

    margins = {_fmt(w): _margin(test, pick("fixed", w), pick("heuristic", w), w) for w in weights}
    return {"points": points, "front": front, "margins": margins}


def _candidates(study, screen_z, classes):
    for cfg in study["configurations"]:
        for w in study["weights"]:
            ms = [cfg["classes"][c]["margins"][_fmt(w)] for c in classes]
            if classes and all((m.get("margin_in_se") or -math.inf) >= screen_z for m in ms):
                yield cfg, w


def confirm(study: dict, n_seeds: int = 32, screen_z: float = 2.0, classes=("B", "C"), n_workers=None,
            progress=True) -> list[dict]:
    """Second stage: every (configuration, weight) whose screening margin is at least ``screen_z`` SE on
    each of ``classes`` is re-run, its best fixed setting against its best heuristic (both as selected on
    the training roads), on ``n_seeds`` fresh held-out roads per class. Fresh roads keep the screening's
    selection from flattering the margin; more roads pin it down."""
    classes = [c for c in classes if c in study["classes"]]
    common = study.get("env_kwargs") or {}  # the screening's own episode length
    cands = list(_candidates(study, screen_z, classes))
    episodes, keys = [], set()
    for cfg, w in cands:
        by_name = {c.name: c for c in fixed_grid(cfg["action_mode"]) + heuristic_grid(cfg["action_mode"])}
        kw = env_kwargs(precharge=cfg["precharge_pa"], action_mode=cfg["action_mode"], **common)
        for cls in classes:
            m = cfg["classes"][cls]["margins"][_fmt(w)]
            for name in (m["best_fixed"], m["best_heuristic"]):
                for k in range(n_seeds):
                    if (name, kw, cls, k) not in keys:
                        keys.add((name, kw, cls, k))
                        episodes.append(Episode(ENV_ID, by_name[name], cls, SPEED, CONFIRM_SEED + k, kw))
    t0 = time.time()
    recs = run_episodes(episodes, n_workers=n_workers, progress=progress, desc="confirmation") if episodes else []
    got = {}
    for ep, r in zip(episodes, recs):
        got.setdefault((ep.controller.name, ep.env_kwargs, ep.road_class), []).append(r)
    out = []
    for cfg, w in cands:
        kw = env_kwargs(precharge=cfg["precharge_pa"], action_mode=cfg["action_mode"], **common)
        entry = {"configuration": config_name(cfg), "precharge_pa": cfg["precharge_pa"],
                 "action_mode": cfg["action_mode"], "comfort_weight": w, "seeds": n_seeds, "classes": {}}
        for cls in classes:
            m = cfg["classes"][cls]["margins"][_fmt(w)]
            test = {n: sorted(got[(n, kw, cls)], key=lambda r: r.seed) for n in (m["best_fixed"], m["best_heuristic"])}
            entry["classes"][cls] = _margin(test, m["best_fixed"], m["best_heuristic"], w)
        out.append(entry)
    study["confirmation"] = out
    study["confirmation_wall_time_s"] = round(time.time() - t0, 1)
    study["confirmation_episodes"] = len(episodes)
    return out




def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--modes", nargs="+", default=list(MODES), choices=list(MODES))
    ap.add_argument("--precharges", nargs="+", type=float, default=[p / 1e5 for p in PRECHARGES],
                    help="accumulator pre-charges [bar absolute] (default 20 3)")
    ap.add_argument("--classes", default="BCD")
    ap.add_argument("--train-seeds", type=int, default=4, help="training roads per class (selection)")
    ap.add_argument("--test-seeds", type=int, default=8, help="held-out roads per class (scoring)")
    ap.add_argument("--weights", nargs="+", type=float, default=list(WEIGHTS))
    ap.add_argument("--workers", type=int, default=None, help="processes (default: all cores)")
    ap.add_argument("--out", default=None, help="output folder (default docs/: CONTROL.md, control_study.json, figures/)")
    ap.add_argument("--confirm-seeds", type=int, default=32,
                    help="fresh held-out roads per class for the confirmation stage (0: skip it)")
    ap.add_argument("--from-json", default=None, metavar="PATH",
                    help="reuse a screening saved in control_study.json; run only the confirmation and the report")
    ap.add_argument("--episode-length", type=float, default=None, metavar="M",
                    help="scored distance of every episode [m] (default: the env's, 100 m; shorter for a quick look)")
    ap.add_argument("--no-progress", action="store_true")
    args = ap.parse_args(argv)
    if args.episode_length is not None and not (math.isfinite(args.episode_length) and args.episode_length > 0):
        ap.error(f"--episode-length = {args.episode_length:g} m is outside its valid range (0, inf)")
    for name in ("train_seeds", "test_seeds"):
        if getattr(args, name) < (0 if name == "train_seeds" else 2):
            ap.error(f"--{name.replace('_', '-')} = {getattr(args, name)} is outside its valid range "
                     f"[{0 if name == 'train_seeds' else 2}, inf)")
    for p in args.precharges:
        if not (1.05 <= p <= 300.0):
            ap.error(f"--precharges entry {p:g} bar is outside its valid range [1.05, 300]")
    from rhes_gym.road import ISO_CLASSES

    bad = [c for c in args.classes if c not in ISO_CLASSES]
    if bad:
        ap.error(f"--classes = {args.classes!r} has {bad}; use ISO classes A-H")
    root = Path(__file__).resolve().parents[2]  # the repository
    out = Path(args.out) if args.out else root / "docs"
    (out / "figures").mkdir(parents=True, exist_ok=True)
    if args.from_json:
        study = json.loads(Path(args.from_json).read_text())
    else:
        study = run_study(args.modes, [p * 1e5 for p in args.precharges], args.classes, args.train_seeds,
                          args.test_seeds, args.weights, args.workers, not args.no_progress, args.episode_length)
    if args.confirm_seeds >= 2:
        confirm(study, args.confirm_seeds, n_workers=args.workers, progress=not args.no_progress)
    from .report import markdown, plot_fronts

    figs = plot_fronts(study, out / "figures")
    from rhes_gym import __version__

    (out / "control_study.json").write_text(json.dumps({"rhes_gym_version": __version__, **study}, indent=1))
    (out / "CONTROL.md").write_text(markdown(study, figs, out))
    print(f"wrote {out / 'CONTROL.md'}, {out / 'control_study.json'} and {len(figs)} figures "
          f"({study['episodes']} episodes in {study['wall_time_s']:.0f} s)")
    for c in choose(study)[:5]:
        print(f"  >= 5 SE on B and C: {c['configuration']}, w = {_fmt(c['comfort_weight'])} "
              f"({c['min_margin_in_se']:.1f} SE)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
