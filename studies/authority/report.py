"""The report of the control-authority study (``python -m studies.authority.study``): ``docs/CONTROL.md`` and
the figures of the fixed-setting fronts, written from the study's JSON-able dict alone (it imports nothing of
the study; the study imports ``choose`` and ``config_name`` from here)."""

from __future__ import annotations

import math
import os
from pathlib import Path

from studies import study_note


def _fmt(v):
    return f"{v:g}"


def config_name(cfg) -> str:
    return f"{cfg['precharge_pa'] / 1e5:g} bar, {cfg['action_mode']}"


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


def _intro(study: dict) -> list[str]:
    length = float((study.get("env_kwargs") or {}).get("episode_length", 100.0))  # [m] the env's default: 100 m
    steps = round(length / study["speed_mps"] / 0.01)  # 10 ms control steps
    return [
        "# Control authority: where feedback can beat a fixed setting\n",
        study_note() + "\n",
        f"Generated by `python -m studies.authority.study` ({study['episodes']} episodes, {study['wall_time_s']:.0f} s on "
        f"{os.cpu_count()} cores). Classes {', '.join(study['classes'])} at {study['speed_mps']:g} m/s, {length:g} m "
        f"after a 10 m warm-up; {study['train_seeds']} training roads per class select the best fixed setting and "
        f"the best heuristic for each comfort weight, {study['test_seeds']} held-out roads per class score them. "
        f"Reward per episode: sum over its {steps} steps of `P/P_road - w (a/a_passive)^2` (so the passive damper "
        f"scores about -{steps} w). Margins are paired road by road (same roads for both); SE is the standard error "
        "of the mean paired difference.\n",
        "All configurations are `RHES-v0` with `precharge` and `action_mode` set; inputs outside the mode "
        "are held at 20 ohm, accumulator valve open, bypass closed. The bypass valve is an extension beyond "
        "the paper (docs/MODEL.md).\n",
    ]


def _margin_tables(study: dict) -> list[str]:
    ws = study["weights"]
    L = ["## Margin of the best heuristic over the best fixed setting (held-out roads)\n",
         "Each cell: margin per episode, in standard errors in brackets. Bold: at least 5 SE.\n"]
    for cls in study["classes"]:
        L += [f"### Class {cls}\n", "| configuration | " + " | ".join(f"w = {_fmt(w)}" for w in ws) + " |",
              "|---|" + "---|" * len(ws)]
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
    return L


def _winners(study: dict) -> list[str]:
    L = ["## The winners\n",
         "Best fixed setting and best heuristic (selected on training roads) at each weight, per configuration "
         "and class; rewards on held-out roads.\n",
         "| configuration | class | w | best fixed | reward | best heuristic | reward |", "|---|---|---|---|---|---|---|"]
    for cfg in study["configurations"]:
        for cls in study["classes"]:
            for w in study["weights"]:
                m = cfg["classes"][cls]["margins"][_fmt(w)]
                L.append(f"| {config_name(cfg)} | {cls} | {_fmt(w)} | {m['best_fixed']} | {m['fixed_reward']:.1f} | "
                         f"{m.get('best_heuristic') or '-'} | {m.get('heuristic_reward', float('nan')):.1f} |")
    return L + [""]


def _fronts(study: dict, figures: list[Path], doc_dir: Path) -> list[str]:
    L = ["## Fronts\n",
         "Power against RMS body acceleration of every fixed setting (grey, the non-dominated ones joined) and "
         "every heuristic (red), the passive damper as a star at zero power.\n"]
    L += [f"![{f.stem}]({os.path.relpath(f, doc_dir)})\n" for f in figures]
    L += ["### Heuristics against the fixed front at equal power\n",
          "RMS acceleration of each configuration's best heuristics relative to the fixed front at the same "
          "power (negative: below the front, a ride no fixed setting gives at that power). Passive damper: "
          + ", ".join(f"class {c} {study['passive'][c]['accel_mps2']:.3f} m/s²" for c in study["classes"]) + ".\n",
          "| configuration | class | heuristic | power [W] | RMS accel [m/s²] | vs passive | vs fixed front |",
          "|---|---|---|---|---|---|---|"]
    for cfg in study["configurations"]:
        for cls in study["classes"]:
            pts = cfg["classes"][cls]["points"]
            hs = sorted((n for n, p in pts.items() if p["kind"] == "heuristic" and p["accel_vs_front"] is not None),
                        key=lambda n: pts[n]["accel_vs_front"])[:2]
            for n in hs:
                p = pts[n]
                L.append(f"| {config_name(cfg)} | {cls} | {n} | {p['power_w']:.2f} | {p['accel_mps2']:.3f} | "
                         f"{p['accel_mps2'] / study['passive'][cls]['accel_mps2']:.3f} | {100 * p['accel_vs_front']:+.1f} % |")
    return L + [""]


def _confirmation(study: dict) -> list[str]:
    if study.get("confirmation") is None:
        return []
    conf = study["confirmation"]
    L = ["## Confirmation on fresh held-out roads\n",
         f"Every configuration and weight whose screening margin is at least 2 SE on both B and C, re-run "
         f"on {conf[0]['seeds'] if conf else 0} fresh held-out roads per "
         f"class ({study['confirmation_episodes']} episodes, {study['confirmation_wall_time_s']:.0f} s): "
         "the best fixed setting against the best heuristic, both as selected on the training roads.\n",
         "| configuration | w | class | best fixed | reward | best heuristic | reward | margin | SE | margin/SE |",
         "|---|---|---|---|---|---|---|---|---|---|"]
    for c in conf:
        for cls, m in c["classes"].items():
            z = m["margin_in_se"]
            zt = f"**{z:.1f}**" if z and z >= 5 else (f"{z:.1f}" if z is not None else "-")
            L.append(f"| {c['configuration']} | {_fmt(c['comfort_weight'])} | {cls} | {m['best_fixed']} | "
                     f"{m['fixed_reward']:.1f} | {m['best_heuristic']} | {m['heuristic_reward']:.1f} | "
                     f"{m['margin']:+.1f} | {m['margin_se']:.1f} | {zt} |")
    return L + [""]


def _passing(study: dict) -> list[str]:
    chosen = choose(study)
    L = ["## Where the best heuristic beats the best fixed setting by at least 5 SE on both B and C\n"]
    if not chosen:
        return L + ["None in this run.", ""]
    L += ["| configuration | comfort weight | smaller of the two margins [SE] | margins per episode (B, C) |",
          "|---|---|---|---|"]
    conf = {(c["configuration"], c["comfort_weight"]): c for c in study.get("confirmation") or []}
    for c in chosen:
        e = conf.get((c["configuration"], c["comfort_weight"]))
        ms = ", ".join(f"{e['classes'][k]['margin']:+.1f}" for k in ("B", "C") if k in e["classes"]) if e else "-"
        L.append(f"| {c['configuration']} | {_fmt(c['comfort_weight'])} | {c['min_margin_in_se']:.1f} | {ms} |")
    L.append("\nThe margin per episode is what a learned controller has to show against the road-to-road "
             "spread of unpaired episode rewards (`evaluate.py` compares 95 % confidence intervals), so the "
             "configuration with the largest margin that passes is the benchmark's.")
    return L + [""]


def markdown(study: dict, figures: list[Path], doc_dir: Path) -> str:
    """CONTROL.md: the choice, the margins, the winners, the fronts, the confirmation, what passes."""
    sections = (_intro(study), summary(study), _margin_tables(study), _winners(study),
                _fronts(study, figures, doc_dir), _confirmation(study), _passing(study))
    return "\n".join(line for section in sections for line in section)
