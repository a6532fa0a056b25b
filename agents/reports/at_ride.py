"""The report of ``python evaluate.py --at-ride L``: the table per class and the power-against-ride figure, from
the result of ``agents.at_ride.run``."""

from __future__ import annotations

import json
from pathlib import Path

FAMILY_STYLE = {"fixed": ("0.45", "s"), "skyhook": ("tab:red", "^"), "groundhook": ("tab:orange", "v"),
                "skyhook-ADD": ("tab:purple", "D"), "pressure": ("tab:brown", "x"), "model": ("tab:blue", "o"),
                "passive": ("black", "*")}


def _diff(d: dict) -> str:
    return f"{d['mean']:+.2f} W [{d['lo']:+.2f}, {d['hi']:+.2f}]"


def word(d: dict) -> str:
    """A paired difference's interval in words: "above" (all of it above 0), "below" or "level with"."""
    return "above" if d["lo"] > 0 else "below" if d["hi"] < 0 else "level with"


def verdict(row: dict, limit: float) -> str:
    """A model row in words: does it ride within the limit, and does it harvest more than each family's pick."""
    rides = (f"rides {row['ride']:.3f} [{row['ride_lo']:.3f}, {row['ride_hi']:.3f}]: "
             + ("within the limit" if row["ride"] <= limit and row["ride_hi"] <= limit + 0.01 else
                "within the limit on average, its interval reaching beyond it" if row["ride"] <= limit
                else "above the limit"))
    # the verdict is against the best fixed setting, the best rule and its base; the table has every family
    vs = {k: row["vs"][k] for k in ("fixed", "best rule", "its base") if k in row["vs"]}
    above = [f for f, d in vs.items() if d["lo"] > 0]
    below = [f for f, d in vs.items() if d["hi"] < 0]
    parts = [rides]
    if above:
        parts.append("more power than " + ", ".join(above))
    if below:
        parts.append("less than " + ", ".join(below))
    level = [f for f in vs if f not in above and f not in below]
    soft = [f for f, d in vs.items() if not d["within_limit_on_selection"]]
    if soft:
        parts.append(f"({', '.join(soft)}: none rides at or below the limit; the softest is compared)")
    if level:
        parts.append("level with " + ", ".join(level))
    seeds = row.get("per_seed", [])
    untrained = sum(1 for s in seeds if s.get("best_in_warmup"))
    if untrained:
        parts.append(f"{untrained} of {len(seeds)} seeds' best models are checkpoints of the critic's warm-up: "
                     "their base rule with the untrained residual")
    return "; ".join(parts)


def markdown(result: dict) -> str:
    """Per class: each family's pick and each model, with the paired differences model - pick."""
    limit = result["limit"]
    lines = [f"Power at a ride of at most {limit:g} times the passive damper's ({result['env_id']}, "
             f"{result['env_kwargs'] or 'default settings'}; picks on {result['selection_roads']} selection roads a "
             f"class, scores on {result['held_out_roads']} held-out roads a class, mixed roads twice as many). "
             "A pick marked * has no member riding at or below the limit on the selection roads: the softest is shown.",
             "",
             "| class | controller | family | seeds | power [W] | ride [95 %] | model - it [95 %] |",
             "|---|---|---|---|---|---|---|"]
    for cls in result["classes"]:
        rows = [r for r in result["rows"] if r["road_class"] == cls]
        models = [r for r in rows if r["kind"] == "model"]
        for r in sorted(rows, key=lambda r: (r["kind"] != "model", -r["power_w"])):
            star = "" if r["kind"] == "model" or r["within_limit_on_selection"] else "*"
            diffs = ""
            key = "its base" if r["kind"] == "base" else r["family"]
            mine = [m for m in models if key in m["vs"] and m["vs"][key]["against"] == r["unit"]]
            if r["kind"] != "model" and mine:
                diffs = "; ".join(f"{m['unit']}: {_diff(m['vs'][key])}" for m in mine) if len(models) > 1 \
                    else _diff(mine[0]["vs"][key])
            lines.append(f"| {cls} | {r['unit']}{star} | {r['family']} | {r['seeds']} | {r['power_w']:.2f} | "
                         f"{r['ride']:.3f} [{r['ride_lo']:.3f}, {r['ride_hi']:.3f}] | {diffs} |")
    verdicts = [f"- **{r['road_class']}, {r['unit']}**: {verdict(r, limit)}." for r in result["rows"] if r["kind"] == "model"]
    if verdicts:
        lines += ["", *verdicts]
    own = own_ride_table(result)
    if own:
        lines += ["", own]
    pairs = units_table(result)
    if pairs:
        lines += ["", pairs]
    return "\n".join(lines)


def units_table(result: dict) -> str:
    """With several units: each one's paired power difference to each other on the held-out roads (two-level
    bootstrap over both units' seeds and the roads), and its power over the other's."""
    models = [r for r in result["rows"] if r["kind"] == "model" and r.get("vs_units")]
    if not models:
        return ""
    lines = ["Unit against unit (held-out roads, paired over both units' seeds and the roads):", "",
             "| class | unit | against | unit - it [95 %] | unit / it |", "|---|---|---|---|---|"]
    for m in models:
        for other, d in m["vs_units"].items():
            ratio = f"{d['ratio']:.3f}" if d.get("ratio") is not None else "-"
            lines.append(f"| {m['road_class']} | {m['unit']} | {other} | {_diff(d)} | {ratio} |")
    return "\n".join(lines)


def own_ride_table(result: dict) -> str:
    """Each model against each family's front at the model's own ride on the held-out roads (read between the
    family's two front members around that ride; ``agents.stats.front_difference``)."""
    models = [r for r in result["rows"] if r["kind"] == "model" and r.get("at_own_ride")]
    if not models:
        return ""
    lines = ["At the model's own ride (held-out roads): each family's front there, read linearly between its two "
             "Pareto-front members around that ride (the weight is the softer one's; `rules`: the best rule family "
             f"there). Where those two ride more than {result.get('front_gap', 0.06):g} apart, or beyond the "
             "family's roughest member, the "
             "reading is the softer member's power (marked staircase). A family none of whose members rides as "
             "softly as the model has no point there (-).", "",
             "| class | model | ride | family | front at that ride [W] | from (weight) | model - front [95 %] |",
             "|---|---|---|---|---|---|---|"]
    for r in models:
        for fam, d in r["at_own_ride"].items():
            if d is None:
                lines.append(f"| {r['road_class']} | {r['unit']} | {r['ride']:.3f} | {fam} | - | softer than every "
                             "member | |")
                continue
            a, b = d["between"]
            src = f"{a} (staircase)" if a == b else f"{a} ({d['weight']:.2f}), {b} ({1 - d['weight']:.2f})"
            name = f"rules ({d['family']})" if fam == "rules" else fam
            lines.append(f"| {r['road_class']} | {r['unit']} | {r['ride']:.3f} | {name} | {d['front_power_w']:.2f} | "
                         f"{src} | {_diff(d)} |")
    lines += ["", *(f"- **{r['road_class']}, {r['unit']}** at its own ride {r['ride']:.3f}: {own_verdict(r)}."
                    for r in models)]
    return "\n".join(lines)


def own_verdict(row: dict) -> str:
    """A model against the rules' front and the fixed settings' front at its own ride, in words."""
    own = row.get("at_own_ride", {})
    parts = []
    for fam, label in (("rules", "the rules"), ("fixed", "the fixed settings")):
        if fam not in own:
            continue
        d = own[fam]
        if d is None:
            parts.append(f"softer than every member of {label}")
        else:
            best = f", {d['family']} the best there" if "family" in d else ""
            parts.append(f"{word(d)} {label} ({_diff(d)}{best})")
    return "; ".join(parts)


def per_seed(result: dict) -> str:
    lines = ["| class | unit | run | power [W] | ride |", "|---|---|---|---|---|"]
    for r in result["rows"]:
        for s in r.get("per_seed", []):
            lines.append(f"| {r['road_class']} | {r['unit']} | {s['run']} | {s['power_w']:.2f} | {s['ride']:.3f} |")
    return "\n".join(lines)


def figure(result: dict, path: Path) -> Path:
    """Power against ride per class: every baseline on the selection roads (small), the picks and the models on
    the held-out roads (large, the models with their ride interval), the limit as a line."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    classes = result["classes"]
    fig, axes = plt.subplots(1, len(classes), figsize=(max(6.0, 4.2 * len(classes)), 4.0), squeeze=False)
    for ax, cls in zip(axes[0], classes):
        pts = result["points"][cls]
        for fam, (color, marker) in FAMILY_STYLE.items():
            sel = [p for p in pts["selection"].values() if p["family"] == fam]
            if sel and fam != "passive":
                ax.scatter([p["ride"] for p in sel], [p["power_w"] for p in sel], s=10, color=color, marker=marker,
                           alpha=0.35)
            held = [(n, p) for n, p in pts["held_out"].items() if p["family"] == fam]
            for n, p in held:
                if fam == "model":
                    ax.errorbar(p["ride"], p["power_w"], xerr=[[p["ride"] - p["ride_lo"]], [p["ride_hi"] - p["ride"]]],
                                color=color, marker=marker, ms=7, capsize=3)
                    ax.annotate(n, (p["ride"], p["power_w"]), fontsize=6, xytext=(3, 3), textcoords="offset points")
                else:
                    ax.scatter([p["ride"]], [p["power_w"]], s=60, color=color, marker=marker,
                               **({} if marker == "x" else {"edgecolors": "k"}), label=fam)
        gap = result.get("front_gap", float("inf"))
        for fam, front in pts.get("fronts", {}).items():  # each family's front on the held-out roads, as it is read:
            if fam not in FAMILY_STYLE:                   # straight between close members, a step across a wide gap
                continue
            for a, b in zip(front, front[1:]):
                close = b["ride"] - a["ride"] <= gap
                xs, ys = ([a["ride"], b["ride"]], [a["power_w"], b["power_w"]]) if close else \
                    ([a["ride"], b["ride"], b["ride"]], [a["power_w"], a["power_w"], b["power_w"]])
                ax.plot(xs, ys, color=FAMILY_STYLE[fam][0], lw=1.0, alpha=0.8, ls="-" if close else ":")
        ax.axvline(result["limit"], color="k", ls="--", lw=0.8)
        # the neighbourhood of the limit, where the comparison is made: the picks, the models and the limit
        held = list(pts["held_out"].values())
        lo = min([result["limit"], *(p.get("ride_lo", p["ride"]) for p in held)]) - 0.05
        hi = max(result["limit"] + 0.25, max(p["ride"] for p in held) + 0.05)
        inside = [p["power_w"] for p in [*held, *pts["selection"].values()] if lo <= p["ride"] <= hi]
        ax.set_xlim(lo, hi)
        ax.set_ylim(min(0.0, *inside) - 0.5, max(inside) * 1.1 + 0.5)
        ax.set_title(f"class {cls}" if cls != "mixed" else "mixed roads")
        ax.set_xlabel("ride: RMS body accel. / passive [-]")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("mean regenerated power [W]")
    handles, labels = axes[0][-1].get_legend_handles_labels()
    if handles:
        axes[0][-1].legend(fontsize=7, loc="upper left")
    fig.suptitle(f"Power at ride <= {result['limit']:g}: each family's pick and the models on held-out roads "
                 "(large),\neach family's front there (lines; dotted: a step across a wide gap),\nevery baseline on "
                 "the selection roads (faint)", fontsize=8)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def write(result: dict, out: Path, json_path: Path | None, command: str) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    tag = f"at_ride_{result['limit']:.2f}"
    paths = [figure(result, out / f"{tag}.png")]
    md = out / f"{tag}.md"
    md.write_text(f"# {tag}\n\n{markdown(result)}\n\n## Each run\n\n{per_seed(result)}\n\n```bash\n{command}\n```\n")
    paths.append(md)
    if json_path is not None:
        json_path.parent.mkdir(parents=True, exist_ok=True)
        json_path.write_text(json.dumps({**result, "command": command}, indent=1, default=str))
        paths.append(json_path)
    return paths
