"""Where can feedback beat a fixed setting? The control-authority study: ``python -m agents.authority``.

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
the reward at any w is a sum of recorded terms (``agents.harness.reward_at``). Writes ``docs/CONTROL.md``
(tables), ``docs/control_study.json`` (every number) and ``docs/figures/control_front_*.png``.

    python -m agents.authority                       # the full study, both cores (13 minutes here)
    python -m agents.authority --train-seeds 1 --test-seeds 2 --modes load --classes C --out /tmp/study
"""

from __future__ import annotations

import argparse
import json
import math
import os
import time
from pathlib import Path

import numpy as np

from .harness import HELD_OUT_SEED, TRAIN_SEED, Controller, Episode, env_kwargs, reward_at, run_episodes

MODES = ("load", "valve", "bypass", "load+valve", "load+bypass")
PRECHARGES = (20e5, 3e5)  # [Pa] absolute: the paper's Table 3 value, and a low one that keeps the accumulator active
WEIGHTS = (0.02, 0.1, 0.2, 0.5, 1.0, 2.0)
LOADS_1D = (2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0)  # [ohm]
LOADS_2D = (5.0, 20.0, 50.0, 200.0, 500.0)  # [ohm]
OPENINGS = (0.0, 0.1, 0.25, 0.5, 1.0)
ENV_ID = "RHES-v0"  # every configuration is RHES-v0 with kwargs (precharge, action_mode, bypass closed)
SPEED = 10.0  # [m/s]


def _fmt(v):
    return f"{v:g}"


def fixed_grid(mode: str) -> list[Controller]:
    """The fixed settings of an action mode (inputs outside the mode stay at the env's defaults:
    20 ohm, accumulator valve open, bypass closed)."""
    inputs = mode.split("+")
    loads = (LOADS_1D if len(inputs) == 1 else LOADS_2D) if "load" in inputs else (None,)
    opens = OPENINGS if len(inputs) > 1 or "load" not in inputs else (None,)
    other = next((i for i in inputs if i != "load"), None)
    out = []
    for load in loads:
        for o in opens:
            kw = {}
            if load is not None:
                kw["load"] = load
            if other is not None:
                kw[other] = o
            name = "fixed " + " ".join(f"{k}={_fmt(v)}" for k, v in kw.items())
            out.append(Controller.make(name, "fixed", "FixedSetting", **kw))
    return out


def heuristic_grid(mode: str) -> list[Controller]:
    """On/off skyhook and groundhook rules on the mode's inputs, and the pressure rule where there is a bypass."""
    inputs = mode.split("+")
    out = []
    for rule in ("SkyhookRule", "GroundhookRule"):
        short = "skyhook" if rule == "SkyhookRule" else "groundhook"
        if inputs == ["load"]:
            for hard in (5.0, 20.0, 50.0):
                out.append(Controller.make(f"{short} load {_fmt(hard)}/500", "heuristic", rule, hard_load=hard,
                                           soft_load=500.0, hard_bypass=None, soft_bypass=None))
        else:
            other = next(i for i in inputs if i != "load")
            loads = (20.0, 200.0, 500.0) if "load" in inputs else (None,)
            for load in loads:
                for hard_o, soft_o in ((0.0, 1.0), (0.25, 1.0), (0.0, 0.5), (0.25, 0.5)):
                    if other == "valve":  # hard = accumulator isolated (stiffer line), soft = accumulator open
                        kw = {"hard_valve": hard_o, "soft_valve": soft_o, "hard_bypass": None, "soft_bypass": None}
                    else:
                        kw = {"hard_bypass": hard_o, "soft_bypass": soft_o}
                    soft_load = 500.0 if load is not None else None
                    name = f"{short} {other} {_fmt(hard_o)}/{_fmt(soft_o)}" + (f" load {_fmt(load)}" if load else "")
                    out.append(Controller.make(name, "heuristic", rule, hard_load=load, soft_load=soft_load, **kw))
    if "bypass" in inputs:
        for th in (2e5, 5e5, 10e5):
            for load in (50.0, 200.0) if "load" in inputs else (None,):
                name = f"pressure {th / 1e5:g} bar" + (f" load {_fmt(load)}" if load else "")
                out.append(Controller.make(name, "heuristic", "PressureRule", threshold=th, load=load))
    return out


def configurations(modes=MODES, precharges=PRECHARGES):
    for pre in precharges:
        for mode in modes:
            yield {"precharge_pa": pre, "action_mode": mode}


def run_study(modes=MODES, precharges=PRECHARGES, classes="BCD", train_seeds=4, test_seeds=8, weights=WEIGHTS,
              n_workers=None, progress=True) -> dict:
    """Run every configuration's episodes and analyse them; returns the study as a JSON-able dict."""
    episodes = []
    configs = list(configurations(modes, precharges))
    for cfg in configs:
        kw = env_kwargs(precharge=cfg["precharge_pa"], action_mode=cfg["action_mode"])
        ctrls = fixed_grid(cfg["action_mode"]) + heuristic_grid(cfg["action_mode"])
        for c in ctrls:
            for cls in classes:
                episodes += [Episode(ENV_ID, c, cls, SPEED, TRAIN_SEED + k, kw) for k in range(train_seeds)]
                episodes += [Episode(ENV_ID, c, cls, SPEED, HELD_OUT_SEED + k, kw) for k in range(test_seeds)]
    passive = Controller.make("passive damper", "passive", "passive")
    for cls in classes:
        episodes += [Episode(ENV_ID, passive, cls, SPEED, HELD_OUT_SEED + k) for k in range(test_seeds)]
    t0 = time.time()
    records = run_episodes(episodes, n_workers=n_workers, progress=progress, desc="authority study")
    wall = time.time() - t0
    for ep, rec in zip(episodes, records):
        rec["split"] = "train" if ep.seed >= TRAIN_SEED else "test"
        rec["precharge_pa"] = dict(ep.env_kwargs).get("precharge")
        rec["action_mode"] = dict(ep.env_kwargs).get("action_mode")
    out = {"classes": list(classes), "weights": list(weights), "train_seeds": train_seeds, "test_seeds": test_seeds,
           "speed_mps": SPEED, "episodes": len(episodes), "wall_time_s": round(wall, 1), "configurations": []}
    out["passive"] = {cls: _point([r for r in records if r["kind"] == "passive" and r["road_class"] == cls])
                      for cls in classes}
    for cfg in configs:
        recs = [r for r in records if r["precharge_pa"] == cfg["precharge_pa"] and r["action_mode"] == cfg["action_mode"]]
        out["configurations"].append({**cfg, "classes": {cls: analyse(recs, cls, weights) for cls in classes}})
    return out


def _point(recs) -> dict:
    return {"power_w": float(np.mean([r["mean_power_w"] for r in recs])),
            "accel_mps2": float(np.mean([r["rms_body_accel_mps2"] for r in recs])),
            "power_term": float(np.mean([r["power_term"] for r in recs])),
            "comfort_term": float(np.mean([r["comfort_term"] for r in recs])),
            "end_stop_hits": float(np.mean([r["end_stop_hits"] for r in recs])), "episodes": len(recs)}


def pareto_front(points: dict) -> list[str]:
    """Names of the non-dominated points (more power, less acceleration), by increasing power."""
    names = sorted(points, key=lambda n: (points[n]["power_w"], -points[n]["accel_mps2"]))
    front = []
    for n in names:
        p = points[n]
        if not any(q["power_w"] >= p["power_w"] and q["accel_mps2"] <= p["accel_mps2"] and
                   (q["power_w"] > p["power_w"] or q["accel_mps2"] < p["accel_mps2"]) for q in points.values()):
            front.append(n)
    return front


def front_accel_at(points: dict, front: list[str], power: float) -> float:
    """The fixed front's RMS acceleration at a power (linear between front points; NaN beyond its range)."""
    pw = np.array([points[n]["power_w"] for n in front])
    ac = np.array([points[n]["accel_mps2"] for n in front])
    if power > pw.max():
        return math.nan
    if power <= pw.min():
        return float(ac[0])
    return float(np.interp(power, pw, ac))


def analyse(recs, cls, weights) -> dict:
    """Fronts and margins of one configuration on one class."""
    by = {}
    for r in recs:
        if r["road_class"] == cls:
            by.setdefault((r["controller"], r["kind"], r["split"]), []).append(r)
    names = sorted({(c, k) for c, k, _ in by})
    test = {c: sorted(by[(c, k, "test")], key=lambda r: r["seed"]) for c, k in names if (c, k, "test") in by}
    train = {c: by.get((c, k, "train"), []) for c, k in names}
    kinds = dict(names)
    points = {c: {**_point(rs), "kind": kinds[c]} for c, rs in test.items()}
    fixed = {c: p for c, p in points.items() if p["kind"] == "fixed"}
    front = pareto_front(fixed)
    for c, p in points.items():
        a_front = front_accel_at(fixed, front, p["power_w"])
        p["accel_vs_front"] = (p["accel_mps2"] / a_front - 1.0) if math.isfinite(a_front) else None
    margins = {}
    for w in weights:
        def pick(kind):
            pool = [c for c in points if kinds[c] == kind]
            split = train if all(train[c] for c in pool) else test  # no training roads: select on held-out
            return max(pool, key=lambda c: np.mean([reward_at(r, w) for r in split[c]])) if pool else None

        bf, bh = pick("fixed"), pick("heuristic")
        entry = {"best_fixed": bf, "best_heuristic": bh,
                 "fixed_reward": float(np.mean([reward_at(r, w) for r in test[bf]]))}
        if bh is not None:
            d = np.array([reward_at(h, w) - reward_at(f, w) for h, f in zip(test[bh], test[bf])])
            se = float(d.std(ddof=1) / math.sqrt(d.size)) if d.size > 1 else math.nan
            entry.update(heuristic_reward=float(np.mean([reward_at(r, w) for r in test[bh]])),
                         margin=float(d.mean()), margin_se=se,
                         margin_in_se=float(d.mean() / se) if se and math.isfinite(se) and se > 0 else None)
        margins[_fmt(w)] = entry
    return {"points": points, "front": front, "margins": margins}


# -------------------------------------------------------------------------------------------------- output
def config_name(cfg) -> str:
    return f"{cfg['precharge_pa'] / 1e5:g} bar, {cfg['action_mode']}"


CONFIRM_SEED = HELD_OUT_SEED + 10_000  # the confirmation roads: disjoint from the screening's held-out roads


def confirm(study: dict, n_seeds: int = 32, screen_z: float = 2.0, classes=("B", "C"), n_workers=None,
            progress=True) -> list[dict]:
    """Second stage: every (configuration, weight) whose screening margin is at least ``screen_z`` SE on
    each of ``classes`` is re-run, its best fixed setting against its best heuristic (both as selected on
    the training roads), on ``n_seeds`` fresh held-out roads per class. Fresh roads keep the screening's
    selection from flattering the margin; more roads pin it down."""
    classes = [c for c in classes if c in study["classes"]]
    cands = []
    for cfg in study["configurations"]:
        for w in study["weights"]:
            ms = [cfg["classes"][c]["margins"][_fmt(w)] for c in classes]
            if classes and all((m.get("margin_in_se") or -math.inf) >= screen_z for m in ms):
                cands.append((cfg, w))
    episodes, keys = [], set()
    for cfg, w in cands:
        by_name = {c.name: c for c in fixed_grid(cfg["action_mode"]) + heuristic_grid(cfg["action_mode"])}
        kw = env_kwargs(precharge=cfg["precharge_pa"], action_mode=cfg["action_mode"])
        for cls in classes:
            m = cfg["classes"][cls]["margins"][_fmt(w)]
            for name in (m["best_fixed"], m["best_heuristic"]):
                for k in range(n_seeds):
                    key = (name, kw, cls, k)
                    if key not in keys:
                        keys.add(key)
                        episodes.append(Episode(ENV_ID, by_name[name], cls, SPEED, CONFIRM_SEED + k, kw))
    t0 = time.time()
    recs = run_episodes(episodes, n_workers=n_workers, progress=progress, desc="confirmation") if episodes else []
    wall = time.time() - t0
    got = {}
    for ep, r in zip(episodes, recs):
        got.setdefault((ep.controller.name, ep.env_kwargs, ep.road_class), []).append(r)
    out = []
    for cfg, w in cands:
        kw = env_kwargs(precharge=cfg["precharge_pa"], action_mode=cfg["action_mode"])
        entry = {"configuration": config_name(cfg), "precharge_pa": cfg["precharge_pa"],
                 "action_mode": cfg["action_mode"], "comfort_weight": w, "seeds": n_seeds, "classes": {}}
        for cls in classes:
            m = cfg["classes"][cls]["margins"][_fmt(w)]
            f = sorted(got[(m["best_fixed"], kw, cls)], key=lambda r: r["seed"])
            h = sorted(got[(m["best_heuristic"], kw, cls)], key=lambda r: r["seed"])
            d = np.array([reward_at(a, w) - reward_at(b, w) for a, b in zip(h, f)])
            se = float(d.std(ddof=1) / math.sqrt(d.size)) if d.size > 1 else math.nan
            entry["classes"][cls] = {
                "best_fixed": m["best_fixed"], "best_heuristic": m["best_heuristic"],
                "fixed_reward": float(np.mean([reward_at(r, w) for r in f])),
                "heuristic_reward": float(np.mean([reward_at(r, w) for r in h])),
                "margin": float(d.mean()), "margin_se": se,
                "margin_in_se": float(d.mean() / se) if se > 0 else None,
            }
        out.append(entry)
    study["confirmation"] = out
    study["confirmation_wall_time_s"] = round(wall, 1)
    study["confirmation_episodes"] = len(episodes)
    return out


def choose(study: dict, classes=("B", "C"), min_se: float = 5.0) -> list[dict]:
    """Configurations and weights where the best heuristic beats the best fixed setting by >= min_se
    standard errors on every one of ``classes``, best (smallest of the per-class z-scores) first: from the
    confirmation stage where the study has one, else from the screening."""
    out = []
    if "confirmation" in study:
        for c in study["confirmation"]:
            zs = [(c["classes"].get(cls) or {}).get("margin_in_se") or -math.inf for cls in classes]
            if min(zs) >= min_se:
                out.append({k: c[k] for k in ("configuration", "precharge_pa", "action_mode", "comfort_weight")}
                           | {"min_margin_in_se": min(zs)})
        return sorted(out, key=lambda d: -d["min_margin_in_se"])
    for cfg in study["configurations"]:
        for w in study["weights"]:
            zs = []
            for cls in classes:
                m = cfg["classes"].get(cls, {}).get("margins", {}).get(_fmt(w), {})
                zs.append(m.get("margin_in_se") or -math.inf)
            if zs and min(zs) >= min_se:
                out.append({"configuration": config_name(cfg), "precharge_pa": cfg["precharge_pa"],
                            "action_mode": cfg["action_mode"], "comfort_weight": w, "min_margin_in_se": min(zs)})
    return sorted(out, key=lambda d: -d["min_margin_in_se"])


def plot_fronts(study: dict, out_dir: Path) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import ticker

    paths = []
    pres = sorted({c["precharge_pa"] for c in study["configurations"]}, reverse=True)
    modes = list(dict.fromkeys(c["action_mode"] for c in study["configurations"]))
    classes = study["classes"]
    for pre in pres:
        fig, axes = plt.subplots(len(classes), len(modes), figsize=(3.2 * len(modes), 2.8 * len(classes)),
                                 squeeze=False)
        for j, mode in enumerate(modes):
            cfg = next((c for c in study["configurations"] if c["precharge_pa"] == pre and c["action_mode"] == mode), None)
            for i, cls in enumerate(classes):
                ax = axes[i][j]
                if cfg is None:
                    ax.axis("off")
                    continue
                res = cfg["classes"][cls]
                pts = res["points"]
                fx = [p for p in pts.values() if p["kind"] == "fixed"]
                ax.scatter([p["power_w"] for p in fx], [p["accel_mps2"] for p in fx], s=10, c="0.6", label="fixed")
                fr = [pts[n] for n in res["front"]]
                ax.plot([p["power_w"] for p in fr], [p["accel_mps2"] for p in fr], "-", c="0.3", lw=1, label="fixed front")
                hs = [p for p in pts.values() if p["kind"] == "heuristic"]
                ax.scatter([p["power_w"] for p in hs], [p["accel_mps2"] for p in hs], s=14, c="tab:red", marker="^",
                           label="heuristics")
                pv = study["passive"][cls]
                ax.scatter([0.0], [pv["accel_mps2"]], marker="*", s=80, c="tab:blue", label="passive damper")
                ax.set_yscale("log")
                ax.yaxis.set_major_formatter(ticker.FormatStrFormatter("%.2g"))
                ax.yaxis.set_minor_formatter(ticker.FormatStrFormatter("%.2g"))
                ax.grid(alpha=0.3)
                if i == 0:
                    ax.set_title(f"{mode}", fontsize=9)
                if j == 0:
                    ax.set_ylabel(f"class {cls}\nRMS body accel [m/s²]", fontsize=8)
                if i == len(classes) - 1:
                    ax.set_xlabel("mean regenerated power [W]", fontsize=8)
                ax.tick_params(labelsize=7)
        axes[0][0].legend(fontsize=6, loc="upper left")
        fig.suptitle(f"Fixed-setting fronts and heuristics, pre-charge {pre / 1e5:g} bar, held-out roads, 10 m/s", fontsize=10)
        fig.tight_layout()
        path = out_dir / f"control_front_{pre / 1e5:g}bar.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        paths.append(path)
    return paths


WHY = (
    "The physical reading the tables test: with the motor line closed and the accumulator idle (20 bar "
    "pre-charge), the line is nearly incompressible, so the piston drives the motor like a gear and the shaft "
    "inertia acts on the suspension as an inerter (docs/MODEL.md). The load only changes the torque on that "
    "inertia, through the shaft's dynamics, and the accumulator valve only matters when the accumulator moves, "
    "so feedback on either can move the ride along the fixed settings' front but hardly below it. A bypass "
    "valve from the motor line to the return (an extension beyond the paper) takes the inerter out within the "
    "valve's 3 ms lag, and a low pre-charge keeps the accumulator compliant: a skyhook rule then has a soft "
    "state to switch to."
)


def summary(study: dict) -> list[str]:
    """The data-driven choice of RHESSemiActive-v0, checked against its registration."""
    import rhes_gym

    reg = rhes_gym.SEMI_ACTIVE_KWARGS
    L = ["## Summary and the choice of `RHESSemiActive-v0`\n", WHY + "\n"]
    chosen = choose(study)
    cls = [c for c in ("B", "C") if c in study["classes"]]
    if not chosen:
        L.append(f"In this run no configuration and weight beats the best fixed setting by 5 SE on {', '.join(cls)}.\n")
        return L
    L.append(f"Configurations and comfort weights where the best heuristic beats the best fixed setting by at "
             f"least 5 standard errors on classes {' and '.join(cls)} (held-out roads): "
             + "; ".join(f"{c['configuration']} at w = {_fmt(c['comfort_weight'])} ({c['min_margin_in_se']:.1f} SE)"
                         for c in chosen) + ".\n")
    match = [c for c in chosen if abs(c["precharge_pa"] - reg["precharge"]) < 1 and c["action_mode"] == reg["action_mode"]
             and abs(c["comfort_weight"] - reg["comfort_weight"]) < 1e-9]
    cfg = next((c for c in study["configurations"] if abs(c["precharge_pa"] - reg["precharge"]) < 1
                and c["action_mode"] == reg["action_mode"]), None)
    w = _fmt(reg["comfort_weight"])
    L.append(f"`RHESSemiActive-v0` is registered with pre-charge {reg['precharge'] / 1e5:g} bar, action mode "
             f"`{reg['action_mode']}` and comfort weight {w} "
             + ("- one of these." if match else "- **not** one of these in this run: revisit the registration.") + "\n")
    conf = next((c for c in study.get("confirmation") or [] if abs(c["precharge_pa"] - reg["precharge"]) < 1
                 and c["action_mode"] == reg["action_mode"] and _fmt(c["comfort_weight"]) == w), None)
    if conf is not None:
        L.append(f"On the {conf['seeds']} confirmation roads per class:\n")
        for c, m in conf["classes"].items():
            L.append(f"- class {c}: best heuristic `{m['best_heuristic']}` {m['heuristic_reward']:.1f} against best "
                     f"fixed `{m['best_fixed']}` {m['fixed_reward']:.1f} per episode: margin {m['margin']:+.1f} "
                     f"({m['margin_in_se']:.1f} SE)")
        L.append("\nOn the screening's held-out roads:\n")
    if cfg is not None:
        for c in study["classes"]:
            m = cfg["classes"][c]["margins"].get(w)
            if m and m.get("margin") is not None:
                z = m.get("margin_in_se")
                L.append(f"- class {c}: best heuristic `{m['best_heuristic']}` {m['heuristic_reward']:.1f} against best "
                         f"fixed `{m['best_fixed']}` {m['fixed_reward']:.1f} per episode: margin {m['margin']:+.1f}"
                         + (f" ({z:.1f} SE)" if z is not None else ""))
        L.append("")
    return L


def markdown(study: dict, figures: list[Path], doc_dir: Path) -> str:
    L = []
    L.append("# Control authority: where feedback can beat a fixed setting\n")
    L.append(f"Generated by `python -m agents.authority` ({study['episodes']} episodes, {study['wall_time_s']:.0f} s on "
             f"{os.cpu_count()} cores). Classes {', '.join(study['classes'])} at {study['speed_mps']:g} m/s, 100 m "
             f"after a 10 m warm-up; {study['train_seeds']} training roads per class select the best fixed setting and "
             f"the best heuristic for each comfort weight, {study['test_seeds']} held-out roads per class score them. "
             "Reward per episode: sum over its 1000 steps of `P/P_road - w (a/a_passive)^2` (so the passive damper "
             "scores about -1000 w). Margins are paired road by road (same roads for both); SE is the standard error "
             "of the mean paired difference.\n")
    L.append("All configurations are `RHES-v0` with `precharge` and `action_mode` set; inputs outside the mode "
             "are held at 20 ohm, accumulator valve open, bypass closed. The bypass valve is an extension beyond "
             "the paper (docs/MODEL.md).\n")
    L.extend(summary(study))
    L.append("## Margin of the best heuristic over the best fixed setting (held-out roads)\n")
    ws = study["weights"]
    L.append("Each cell: margin per episode, in standard errors in brackets. Bold: at least 5 SE.\n")
    for cls in study["classes"]:
        L.append(f"### Class {cls}\n")
        L.append("| configuration | " + " | ".join(f"w = {_fmt(w)}" for w in ws) + " |")
        L.append("|---|" + "---|" * len(ws))
        for cfg in study["configurations"]:
            cells = []
            for w in ws:
                m = cfg["classes"][cls]["margins"][_fmt(w)]
                if m.get("margin") is None:
                    cells.append("-")
                    continue
                z = m.get("margin_in_se")
                txt = f"{m['margin']:+.1f} ({z:+.1f})" if z is not None else f"{m['margin']:+.1f}"
                cells.append(f"**{txt}**" if z is not None and z >= 5 else txt)
            L.append(f"| {config_name(cfg)} | " + " | ".join(cells) + " |")
        L.append("")
    L.append("## The winners\n")
    L.append("Best fixed setting and best heuristic (selected on training roads) at each weight, per configuration "
             "and class; rewards on held-out roads.\n")
    L.append("| configuration | class | w | best fixed | reward | best heuristic | reward |")
    L.append("|---|---|---|---|---|---|---|")
    for cfg in study["configurations"]:
        for cls in study["classes"]:
            for w in ws:
                m = cfg["classes"][cls]["margins"][_fmt(w)]
                L.append(f"| {config_name(cfg)} | {cls} | {_fmt(w)} | {m['best_fixed']} | {m['fixed_reward']:.1f} | "
                         f"{m.get('best_heuristic') or '-'} | {m.get('heuristic_reward', float('nan')):.1f} |")
    L.append("")
    L.append("## Fronts\n")
    L.append("Power against RMS body acceleration of every fixed setting (grey, the non-dominated ones joined) and "
             "every heuristic (red), the passive damper as a star at zero power.\n")
    for f in figures:
        L.append(f"![{f.stem}]({os.path.relpath(f, doc_dir)})\n")
    L.append("### Heuristics against the fixed front at equal power\n")
    L.append("RMS acceleration of each configuration's best heuristics relative to the fixed front at the same "
             "power (negative: below the front, a ride no fixed setting gives at that power). Passive damper: "
             + ", ".join(f"class {c} {study['passive'][c]['accel_mps2']:.3f} m/s²" for c in study["classes"]) + ".\n")
    L.append("| configuration | class | heuristic | power [W] | RMS accel [m/s²] | vs passive | vs fixed front |")
    L.append("|---|---|---|---|---|---|---|")
    for cfg in study["configurations"]:
        for cls in study["classes"]:
            pts = cfg["classes"][cls]["points"]
            hs = sorted((n for n, p in pts.items() if p["kind"] == "heuristic" and p["accel_vs_front"] is not None),
                        key=lambda n: pts[n]["accel_vs_front"])[:2]
            for n in hs:
                p = pts[n]
                L.append(f"| {config_name(cfg)} | {cls} | {n} | {p['power_w']:.2f} | {p['accel_mps2']:.3f} | "
                         f"{p['accel_mps2'] / study['passive'][cls]['accel_mps2']:.3f} | {100 * p['accel_vs_front']:+.1f} % |")
    L.append("")
    if study.get("confirmation") is not None:
        L.append("## Confirmation on fresh held-out roads\n")
        L.append(f"Every configuration and weight whose screening margin is at least 2 SE on both B and C, re-run "
                 f"on {study['confirmation'][0]['seeds'] if study['confirmation'] else 0} fresh held-out roads per "
                 f"class ({study['confirmation_episodes']} episodes, {study['confirmation_wall_time_s']:.0f} s): "
                 "the best fixed setting against the best heuristic, both as selected on the training roads.\n")
        L.append("| configuration | w | class | best fixed | reward | best heuristic | reward | margin | SE | margin/SE |")
        L.append("|---|---|---|---|---|---|---|---|---|---|")
        for c in study["confirmation"]:
            for cls, m in c["classes"].items():
                z = m["margin_in_se"]
                L.append(f"| {c['configuration']} | {_fmt(c['comfort_weight'])} | {cls} | {m['best_fixed']} | "
                         f"{m['fixed_reward']:.1f} | {m['best_heuristic']} | {m['heuristic_reward']:.1f} | "
                         f"{m['margin']:+.1f} | {m['margin_se']:.1f} | " + (f"**{z:.1f}**" if z and z >= 5 else
                         (f"{z:.1f}" if z is not None else "-")) + " |")
        L.append("")
    chosen = choose(study)
    L.append("## Where the best heuristic beats the best fixed setting by at least 5 SE on both B and C\n")
    if chosen:
        L.append("| configuration | comfort weight | smaller of the two margins [SE] | margins per episode (B, C) |")
        L.append("|---|---|---|---|")
        conf = {(c["configuration"], c["comfort_weight"]): c for c in study.get("confirmation") or []}
        for c in chosen:
            e = conf.get((c["configuration"], c["comfort_weight"]))
            ms = ", ".join(f"{e['classes'][k]['margin']:+.1f}" for k in ("B", "C") if k in e["classes"]) if e else "-"
            L.append(f"| {c['configuration']} | {_fmt(c['comfort_weight'])} | {c['min_margin_in_se']:.1f} | {ms} |")
        L.append("\nThe margin per episode is what a learned controller has to show against the road-to-road "
                 "spread of unpaired episode rewards (`evaluate.py` compares 95 % confidence intervals), so the "
                 "configuration with the largest margin that passes is the benchmark's.")
    else:
        L.append("None in this run.")
    L.append("")
    return "\n".join(L)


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
    ap.add_argument("--no-progress", action="store_true")
    args = ap.parse_args(argv)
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
    root = Path(__file__).resolve().parent.parent
    out = Path(args.out) if args.out else root / "docs"
    (out / "figures").mkdir(parents=True, exist_ok=True)
    if args.from_json:
        study = json.loads(Path(args.from_json).read_text())
    else:
        study = run_study(args.modes, [p * 1e5 for p in args.precharges], args.classes, args.train_seeds,
                          args.test_seeds, args.weights, args.workers, not args.no_progress)
    if args.confirm_seeds >= 2:
        confirm(study, args.confirm_seeds, n_workers=args.workers, progress=not args.no_progress)
    figs = plot_fronts(study, out / "figures")
    (out / "control_study.json").write_text(json.dumps(study, indent=1))
    (out / "CONTROL.md").write_text(markdown(study, figs, out))
    print(f"wrote {out / 'CONTROL.md'}, {out / 'control_study.json'} and {len(figs)} figures "
          f"({study['episodes']} episodes in {study['wall_time_s']:.0f} s)")
    for c in choose(study)[:5]:
        print(f"  >= 5 SE on B and C: {c['configuration']}, w = {_fmt(c['comfort_weight'])} "
              f"({c['min_margin_in_se']:.1f} SE)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
