"""The report of the held-out evaluation (``python evaluate.py``): text and markdown tables, the acceptance
checks in words, the power/comfort and trace figures, ``EVALUATION.md``; from the summary rows of
``agents.evaluation``."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from ..stats import pareto_front


def headline(rows) -> list[dict]:
    """Rows worth printing: everything but the bare sweep points."""
    return [r for r in rows if r["kind"] != "fixed" or r.get("best_fixed")]


def format_table(rows, env_id) -> str:
    lines = [f"\n{env_id}", "class speed | controller                         | reward (±95%)     | power W | share | "
             "a_rms m/s² | a/a_p | W_k m/s² | W_k/W_k,p | travel mm | tyre N | end-stop hits"]
    for r in headline([r for r in rows if r["env_id"] == env_id]):
        lines.append(
            f"{r['road_class']:>5} {r['speed']:5.0f} | {r['controller'][:34]:34s} | {r['mean_reward']:8.1f} ± "
            f"{r['ci95_reward']:6.1f} | {r['mean_power_w']:7.2f} | {r['harvest_share']:5.3f} | "
            f"{r['rms_body_accel_mps2']:10.3f} | {r.get('accel_vs_passive', math.nan):5.3f} | "
            f"{r['wk_rms_body_accel_mps2']:8.3f} | {r.get('wk_vs_passive', math.nan):9.3f} | "
            f"{1e3 * r['rms_travel_m']:9.2f} | {r['rms_tyre_load_n']:6.0f} | {r['end_stop_hits']}"
        )
    return "\n".join(lines)


def markdown_table(rows, env_id, classes=("A", "B", "C", "D", "mixed"), speed=10.0) -> str:
    """The README table: one env id, 10 m/s, the headline controllers; the best reward of each class in bold."""
    out = ["| class | controller | kind | reward (± 95 %) | power [W] | RMS accel / passive | W_k / passive |",
           "|---|---|---|---|---|---|---|"]
    for cls in classes:
        here = headline([r for r in rows if r["env_id"] == env_id and r["road_class"] == cls and r["speed"] == speed])
        top = max((r["mean_reward"] for r in here), default=None)
        for r in here:
            reward = f"{r['mean_reward']:.1f} ± {r['ci95_reward']:.1f}"
            reward = f"**{reward}**" if r["mean_reward"] == top else reward
            out.append(f"| {cls} | {r['controller']} | {r['kind']} | {reward} | "
                       f"{r['mean_power_w']:.2f} | {r.get('accel_vs_passive', math.nan):.3f} | "
                       f"{r.get('wk_vs_passive', math.nan):.3f} |")
    return "\n".join(out)


# One colour and marker per controller family (the legend has one entry per family)
FAMILIES = {  # family: (label, colour, marker, size)
    "passive": ("passive damper", "black", "*", 13),
    "best_fixed": ("best fixed setting (chosen on training roads)", "tab:green", "s", 7),
    "oracle": ("per-class oracle (best fixed on these roads)", "tab:purple", "D", 6),
    "heuristic": ("heuristic rules (skyhook, groundhook, pressure)", "tab:red", "^", 7),
    "PPO": ("PPO", "tab:blue", "o", 7),
    "SAC": ("SAC", "tab:orange", "P", 8),
    "rl": ("other RL", "tab:cyan", "X", 7),
}


def family_of(row) -> str:
    """The plotting family of a summary row: passive, best_fixed, oracle, heuristic, PPO, SAC or rl."""
    if row.get("best_fixed"):
        return "best_fixed"
    if row["kind"] == "rl":
        algo = str(row.get("algo") or row["controller"]).upper()
        return "PPO" if "PPO" in algo else "SAC" if "SAC" in algo else "rl"
    return row["kind"] if row["kind"] in FAMILIES else "heuristic"


def plot_power_comfort(rows, env_id, path, classes=("A", "B", "C", "D", "mixed"), speed=10.0):
    """Power against RMS body acceleration, one panel per class at ``speed`` (each 4.4 in wide): the fixed sweep
    (grey points, its front as a curve), each controller a point with its 95 % intervals in its family's colour
    and marker, one legend entry per family. Both axes are linear and span the controllers and the part of the
    fixed front around them (sweep points beyond are clipped and counted in the panel)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    here = [c for c in classes if any(r["env_id"] == env_id and r["road_class"] == c and r["speed"] == speed
                                      for r in rows)]
    ncol = min(3, len(here))
    nrow = math.ceil((len(here) + 1) / ncol) if len(here) % ncol == 0 else math.ceil(len(here) / ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.4 * ncol, 3.7 * nrow), squeeze=False)
    flat = list(axes.flat)
    handles = {}
    for ax, cls in zip(flat, here):
        rs = [r for r in rows if r["env_id"] == env_id and r["road_class"] == cls and r["speed"] == speed]
        named = [r for r in rs if r["kind"] != "fixed" or r.get("best_fixed")]
        sweep = {r["controller"]: {"power_w": r["mean_power_w"], "accel_mps2": r["rms_body_accel_mps2"]}
                 for r in rs if r["kind"] == "fixed" and not r.get("best_fixed")}
        px = [r["mean_power_w"] + r.get("ci95_power_w", 0.0) for r in named]
        py = [r["rms_body_accel_mps2"] for r in named]
        lo_y, hi_y = min(py), max(py)
        ylim = (lo_y - 0.15 * (hi_y - lo_y) - 0.03 * lo_y, hi_y + 0.6 * (hi_y - lo_y) + 0.08 * lo_y)
        front = [sweep[n] for n in pareto_front(sweep)] if sweep else []
        inside = [p for p in front if p["accel_mps2"] <= ylim[1]]
        xmax = 1.12 * max(px + [p["power_w"] for p in inside] + [0.1])
        if sweep:
            h = ax.scatter([p["power_w"] for p in sweep.values()], [p["accel_mps2"] for p in sweep.values()], s=10,
                           c="0.72", zorder=1)
            handles.setdefault("fixed settings (sweep)", h)
            (h,) = ax.plot([p["power_w"] for p in front], [p["accel_mps2"] for p in front], "-", c="0.35", lw=1.3,
                           zorder=2)
            handles.setdefault("fixed-setting front", h)
            out = sum(p["power_w"] > xmax or p["accel_mps2"] > ylim[1] for p in sweep.values())
            if out:
                ax.text(0.98, 0.97, f"{out} sweep points beyond the axes", transform=ax.transAxes, ha="right",
                        va="top", fontsize=7, color="0.4")
        for r in named:
            fam = family_of(r)
            label, colour, marker, size = FAMILIES[fam]
            h = ax.errorbar(r["mean_power_w"], r["rms_body_accel_mps2"], xerr=r.get("ci95_power_w"),
                            yerr=r.get("ci95_rms_body_accel_mps2"), fmt=marker, color=colour, ms=size,
                            mec="black" if fam != "passive" else None, mew=0.5, elinewidth=1.4,
                            capsize=size / 2 + 1, zorder=4 if fam != "heuristic" else 3)
            handles.setdefault(label, h)
            if fam in ("heuristic", "oracle", "rl"):  # several per family: a short tag beside each
                tag = r["controller"].split()[0] if fam == "heuristic" else r["controller"].replace("oracle ", "").strip("()")
                ax.annotate(tag, (r["mean_power_w"], r["rms_body_accel_mps2"]), xytext=(4, -9 if fam == "heuristic" else 5),
                            textcoords="offset points", fontsize=6, color=colour)
        ax.set_xlim(-0.03 * xmax, xmax)
        ax.set_ylim(*ylim)
        ax.set_title(f"class {cls}, {speed:g} m/s" if cls != "mixed" else f"mixed roads, {speed:g} m/s", fontsize=10)
        ax.set_xlabel("mean regenerated power [W]", fontsize=9)
        ax.set_ylabel("RMS body acceleration [m/s²]", fontsize=9)
        ax.grid(alpha=0.3)
        ax.tick_params(labelsize=8)
    for ax in flat[len(here):]:
        ax.axis("off")
    legend_ax = flat[len(here)] if len(flat) > len(here) else None
    if legend_ax is not None:
        legend_ax.legend(list(handles.values()), list(handles), loc="center", fontsize=8, frameon=False)
    else:
        fig.legend(list(handles.values()), list(handles), loc="lower center", ncol=3, fontsize=8, frameon=False)
    fig.suptitle(f"{env_id}: power against comfort on held-out roads (bars: 95 % CI over roads)", fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_traces(traces: dict, env_id, path, names, seconds: float = 3.0):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(3, 1, figsize=(8, 6), sharex=True)
    for name in names:
        tr = traces.get(name)
        if tr is None:
            continue
        t = np.asarray(tr["t"])
        keep = t <= t[0] + seconds
        axes[0].plot(t[keep], np.asarray(tr["a_s"])[keep], lw=0.8, label=name)
        axes[1].plot(t[keep], np.asarray(tr["power"])[keep], lw=0.8)
        axes[2].plot(t[keep], 1e3 * np.asarray(tr["travel"])[keep], lw=0.8)
    axes[0].set_ylabel("body accel [m/s²]")
    axes[1].set_ylabel("power [W]")
    axes[2].set_ylabel("travel [mm]")
    axes[2].set_xlabel("time [s]")
    axes[0].legend(fontsize=7, ncol=2)
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle(f"{env_id}: one held-out class C road at 10 m/s (1 kHz replay)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def best_of(rows, env_id, kind, cls="C", speed=10.0):
    rs = [r for r in rows if r["env_id"] == env_id and r["kind"] == kind and r["road_class"] == cls and r["speed"] == speed]
    return max(rs, key=lambda r: r["mean_reward"]) if rs else None


def write_outputs(result: dict, out_dir: Path, json_path: Path | None = None, command: str = "python evaluate.py") -> list[Path]:
    out_dir.mkdir(parents=True, exist_ok=True)
    rows = result["records"]
    paths = []
    for env_id in dict.fromkeys(r["env_id"] for r in rows):
        paths.append(plot_power_comfort(rows, env_id, out_dir / f"eval_{env_id}_power_comfort.png"))
        # the traces of the best RL controller, the best fixed setting, the best heuristic and the passive damper
        names = [r["controller"] for r in (best_of(rows, env_id, k) for k in ("rl", "heuristic", "passive")) if r]
        bf = next((r for r in rows if r["env_id"] == env_id and r.get("best_fixed")), None)
        if bf:
            names.insert(1, bf["fixed_controller"])
        paths.append(plot_traces(result["traces"].get(env_id, {}), env_id, out_dir / f"eval_{env_id}_traces.png", names))
    md = out_dir / "EVALUATION.md"
    md.write_text(report_markdown(result, paths, out_dir, command))
    paths.append(md)
    if json_path is not None:
        json_path.parent.mkdir(parents=True, exist_ok=True)
        json_path.write_text(json.dumps(rows, indent=1))
        paths.append(json_path)
    return paths


def _at(rows, env_id, controller=None, kind=None, cls="C", speed=10.0, best_fixed=False):
    for r in rows:
        if (r["env_id"] == env_id and r["road_class"] == cls and r["speed"] == speed
                and (controller is None or r["controller"] == controller) and (kind is None or r["kind"] == kind)
                and (not best_fixed or r.get("best_fixed"))):
            return r
    return None


def beyond_front(rows, env_id, row, cls="C", speed=10.0) -> bool:
    """No fixed setting of the sweep has both at least this row's power and at most its RMS acceleration."""
    sweep = [r for r in rows if r["env_id"] == env_id and r["road_class"] == cls and r["speed"] == speed
             and r["kind"] == "fixed" and not r.get("best_fixed")]
    return not any(f["mean_power_w"] >= row["mean_power_w"] and f["rms_body_accel_mps2"] <= row["rms_body_accel_mps2"]
                   for f in sweep)


def checks(rows) -> list[str]:
    """The comparisons the issue's acceptance asks for, in words, from the records (10 m/s)."""
    out = []
    ids = list(dict.fromkeys(r["env_id"] for r in rows))
    for env_id in ids:
        rl_names = sorted({r["controller"] for r in rows if r["env_id"] == env_id and r["kind"] == "rl"})
        if not rl_names:
            continue
        out.append(f"\n{env_id} (10 m/s):")
        for name in rl_names:
            for cls in ("A", "B", "C", "D", "mixed"):
                rl = _at(rows, env_id, name, "rl", cls)
                if rl is None:
                    continue
                for label, ref in (("best fixed", _at(rows, env_id, kind="fixed", cls=cls, best_fixed=True)),
                                   ("oracle", _at(rows, env_id, kind="oracle", cls=cls) if cls != "mixed" else None),
                                   ("best heuristic", best_of(rows, env_id, "heuristic", cls))):
                    if ref is None:
                        continue
                    d = rl["mean_reward"] - ref["mean_reward"]
                    ci = rl["ci95_reward"] + ref["ci95_reward"]
                    verdict = ("beats it" if d > ci else "loses to it" if d < -ci else "within the half-widths")
                    who = ref["controller"] if ref["controller"].startswith(label) else f"{label} {ref['controller']}"
                    out.append(f"  {name} on {cls}: {rl['mean_reward']:.1f} ± {rl['ci95_reward']:.1f} vs {who} "
                               f"{ref['mean_reward']:.1f} ± {ref['ci95_reward']:.1f}: "
                               f"{d:+.1f} against {ci:.1f} together, {verdict}")
                if cls == "C":
                    out.append(f"  {name} on C: power {rl['mean_power_w']:.2f} W, RMS accel {rl['rms_body_accel_mps2']:.3f} "
                               f"m/s² ({rl.get('accel_vs_passive', math.nan):.3f} of the passive damper's): "
                               + ("beyond the fixed front" if beyond_front(rows, env_id, rl) else "not beyond the fixed front"))
    return out


def report_markdown(result: dict, figures: list[Path], out_dir: Path, command: str) -> str:
    rows = result["records"]
    sets = result["sets"]["held_out"]
    import time

    from rhes_gym import __version__

    L = ["# Evaluation on held-out roads\n",
         f"*A dated study report ({time.strftime('%Y-%m-%d')}, rhes-gym {__version__}): the shipped controllers "
         "scored with its command and records, not the software's documentation.*\n",
         f"Generated by `{command}`. Held-out roads: classes {sets['classes']} with {sets['seeds']} roads each at "
         f"10 m/s and {sets['fast_seeds']} at 20 m/s, and {sets['mixed_seeds']} mixed roads at 10 m/s (seeds from "
         f"{sets['seed_base']}; the same roads for every controller). The best fixed setting and the per-class "
         f"oracle are picked from the fixed sweep on {result['sets']['training']['seeds']} training roads per class "
         "and speed (on mixed roads the \"oracle\" is the best fixed setting for mixed training roads: no "
         "switching per segment). Reward: the env's, summed over the episode; ± is the 95 % confidence "
         "half-width.\n"]
    for env_id in dict.fromkeys(r["env_id"] for r in rows):
        L.append(f"## {env_id}\n")
        L.append(markdown_table(rows, env_id, classes=("A", "B", "C", "D", "mixed")))
        L.append("")
        fast = [r for r in rows if r["env_id"] == env_id and r["speed"] == 20.0]
        if fast:
            L.append("At 20 m/s:\n")
            L.append(markdown_table(rows, env_id, classes=("A", "B", "C", "D"), speed=20.0))
            L.append("")
    L.append("## Checks\n")
    L.append("```\n" + "\n".join(checks(rows)).strip() + "\n```\n")
    for f in figures:
        if f.suffix == ".png":
            L.append(f"![{f.stem}]({f.name})\n")
    return "\n".join(L)
