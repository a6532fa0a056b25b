"""The results page (docs/RESULTS.md), its figure and the README's tables, rendered from the records of the
sweep of ``train.py --ride-limit`` (the JSONs in docs/ride_limit/, each written by one ``python -m
studies.front.sweep`` command) alone, so the pages cannot disagree with the records or with each other.

    python -m studies.front.results            # rewrites docs/RESULTS.md, its figure and the README's tables

Every number here is read from that file; ``tests/test_docs.py`` fails when a page differs from what this
renders.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from agents.reports.at_ride import word
from studies.front.sweep import ALGO, ENV_ID, unit_folder

ROOT = Path(__file__).resolve().parents[2]
RECORDS = ROOT / "docs" / "ride_limit"  # one JSON a sweep command
EARLIER = RECORDS / "earlier"  # a folder a round (an earlier recipe, a probed setting): sweep JSONs, ROUND.md
CONDITIONED = RECORDS / "conditioned"  # studies.front.conditioned's records: one policy for several limits
ROAD_DRAW = RECORDS / "road_draw" / "cells.json"  # studies.front.road_draw's record: the units on other roads
DRAW_SETS = ("evaluation", "held_out", "fresh_a", "fresh_b")  # its road sets, in its tables' order
RESULTS = ROOT / "docs" / "RESULTS.md"
FIGURE = ROOT / "docs" / "figures" / "results_power_ride.png"
TRAINING_FIGURE = ROOT / "docs" / "figures" / "results_ride_training.png"
README = ROOT / "README.md"
SHIPPED = ROOT / "agents" / "pretrained" / "ride_limit"
BEGIN, END = "<!-- results table: python -m studies.front.results -->", "<!-- end of results table -->"
IDS_BEGIN, IDS_END = "<!-- ids table: python -m studies.front.results -->", "<!-- end of ids table -->"
TOLERANCE = 0.01  # [-] the acceptance's margin on the unit's upper ride interval over the limit
# the earlier round that holds today's units scored on the held-out roads of the rounds before it (20 a class):
# those rounds are set beside it, like for like, and it beside today's records
SAME_UNITS_EARLIER_ROADS = "held_out_20"
CLASS_ORDER = ("A", "B", "C", "D", "E", "F", "G", "H", "mixed")


def load(folder: Path = RECORDS) -> dict:
    """Every sweep JSON in ``folder``: their commands, versions and cells (a cell given twice is refused)."""
    files = sorted(Path(folder).glob("*.json"))
    if not files:
        raise FileNotFoundError(f"{folder} holds no sweep records (*.json): run python -m studies.front.sweep --json")
    out = {"commands": [], "versions": [], "hosts": [], "cells": [], "files": [f.relative_to(ROOT).as_posix() if f.is_relative_to(ROOT) else str(f) for f in files]}
    seen = set()
    for f in files:
        d = json.loads(f.read_text())
        out["commands"].append(d["command"])
        out["versions"].append(d.get("version", "unknown"))
        out["hosts"].append(f"{d['machine']}, {d['date']}" if "machine" in d and "date" in d else None)
        for c in d["cells"]:
            key = (tuple(c["classes"]), c["limit"])
            if key in seen:
                raise ValueError(f"{f}: the cell {key} is in another record too")
            seen.add(key)
            out["cells"].append(c)
    return out


def earlier_rounds(folder: Path = EARLIER) -> list[tuple[str, str, dict, list[dict]]]:
    """The records of earlier recipes and probed settings, kept as data: (round, what differed, its records, its
    runs' training traces where it kept them, ``training_traces``), by folder name."""
    if not Path(folder).is_dir():
        return []
    out = []
    for d in sorted(p for p in Path(folder).iterdir() if p.is_dir()):
        note = d / "ROUND.md"
        if not note.is_file():
            raise FileNotFoundError(f"{d} holds an earlier round's records but no ROUND.md saying what differed")
        records = load(d)
        out.append((d.name, " ".join(note.read_text().split()), records, training_traces(records, round_trace(d))))
    return out


def earlier_section(rounds, now: dict, mine: list[dict]) -> list[str]:
    """Each earlier round's cells beside today's: the unit, its base and the verdict by today's acceptance, and how
    its runs held their ride beside ``mine`` (today's ``training_traces``)."""
    if not rounds:
        return []
    def by_cell(data):
        return {(c["class"], c["limit"]): c for c in cells(data)}

    def roads(data):
        return cells(data)[0]["result"]["held_out_roads"]

    now_roads = roads(now)
    # today's units on each road count the rounds were scored on: today's records, and the round that scored
    # today's units again on the earlier rounds' roads
    today_on = {now_roads: by_cell(now)}
    today_on.update({roads(d): by_cell(d) for name, _, d, _ in rounds if name == SAME_UNITS_EARLIER_ROADS})
    lines = ["## Earlier rounds", "",
             "The records of earlier recipes, and of probes of settings the recipe does not use, stay as data "
             "(`docs/ride_limit/earlier/`, each with a ROUND.md saying what differed); each round's cells beside "
             "today's units on the same held-out roads, judged by the same acceptance (the rounds scored on "
             f"fewer roads beside `{SAME_UNITS_EARLIER_ROADS}`, today's units on those roads; that round beside "
             "today's records).", ""]
    for name, note, data, theirs in rounds:
        same = name == SAME_UNITS_EARLIER_ROADS
        today = today_on[now_roads] if same else today_on.get(roads(data), {})
        label = f"today ({now_roads} roads a class)" if same else f"today's units ({roads(data)} roads a class)"
        lines += [f"### {name}", "", note, "",
                  f"| class | ride <= | that round: unit (ride [95 %]) | its base | met | {label}: unit "
                  "(ride [95 %]) | its base | met |", "|---|---|---|---|---|---|---|---|"]
        for c in cells(data):
            u, n = c["unit"], today.get((c["class"], c["limit"]))
            then = _unit(u)
            base = u["vs"].get("its base", {}).get("against", "")
            if n is None:
                lines.append(f"| {c['class']} | {_lim(c['limit'])} | {then} | {base} | {'yes' if met(c) else 'no'} "
                             "| not run | | |")
                continue
            nu = n["unit"]
            lines.append(f"| {c['class']} | {_lim(c['limit'])} | {then} | {base} | {'yes' if met(c) else 'no'} | "
                         f"{_unit(nu)} | "
                         f"{nu['vs'].get('its base', {}).get('against', '')} | {'yes' if met(n) else 'no'} |")
        lines += ["", f"Records: {', '.join(f'`{f}`' for f in data['files'])}.", ""]
        if theirs:
            lines += [f"Its runs' evaluated ride over the second half of training (kept in "
                      f"`docs/ride_limit/earlier/{name}/lagrange/`): {rms_summary(theirs)}"
                      + (f"; today's: {rms_summary(mine)}." if mine else "."), "",
                      f"![That round's ride and multiplier over training](figures/{round_figure(name).name})", ""]
    return lines


def cells(data: dict) -> list[dict]:
    """One row a cell: its class and limit, the unit's row and the baseline rows, sorted by class and limit."""
    out = []
    for res in data["cells"]:
        (cls,) = res["classes"]
        model = next(r for r in res["rows"] if r["kind"] == "model")
        base = {r["family"]: r for r in res["rows"] if r["kind"] != "model"}
        out.append({"class": cls, "limit": res["limit"], "unit": model, "baselines": base, "result": res})
    return sorted(out, key=lambda c: (CLASS_ORDER.index(c["class"]), c["limit"]))


def _lim(limit: float) -> str:
    """A limit as the tables show it: 1.0, 1.1, 1.25."""
    text = f"{limit:g}"
    return text if "." in text else text + ".0"


def _fmt(power: float, ride: float) -> str:
    return f"{power:.2f} W ({ride:.3f})"


def _unit(u: dict) -> str:
    """A unit's seed-mean power and ride with the ride's interval: 5.51 W (0.995 [0.987, 1.004])."""
    return f"{u['power_w']:.2f} W ({u['ride']:.3f} [{u['ride_lo']:.3f}, {u['ride_hi']:.3f}])"


def _diff(d: dict | None) -> str:
    return "" if d is None else f"{d['mean']:+.2f} W [{d['lo']:+.2f}, {d['hi']:+.2f}]"


def pick_cell(cell: dict, key: str) -> str:
    """The figures of the pick the unit is compared with under ``key`` (``fixed``, ``best rule``, ``its base``)."""
    d = cell["unit"]["vs"].get(key)
    if d is None:
        return ""
    row = next((r for r in cell["baselines"].values() if r["unit"] == d["against"]), None)
    text = _fmt(row["power_w"], row["ride"]) if row else d["against"]
    return text + ("" if d["within_limit_on_selection"] else " *")


def verdict(cell: dict) -> str:
    """The acceptance in words: the unit rides within the limit (seed mean, and its upper interval within
    ``TOLERANCE`` of it) and harvests more than the best fixed setting and the best rule riding at or below it
    (paired interval above 0); a pick with no member at or below the limit is the softest (marked *), and the
    comparison says so."""
    u, limit = cell["unit"], cell["limit"]
    ride_ok = u["ride"] <= limit and u["ride_hi"] <= limit + TOLERANCE
    words = [("rides within" if ride_ok else "rides above") + f" {_lim(limit)}"]
    for key, name in (("fixed", "best fixed"), ("best rule", "best rule")):
        d = u["vs"].get(key)
        if d is None:
            continue
        soft = "" if d["within_limit_on_selection"] else " (none rides so softly: its softest)"
        words.append(f"{word(d)} the {name}{soft}")
    return ", ".join(words)


def own_ride(cell: dict, key: str = "rules") -> str:
    """The unit against a family's front at the unit's own ride (``agents.at_ride``'s step 4): the difference and,
    for the rules, the family that is best there; empty for a record made before that step."""
    own = cell["unit"].get("at_own_ride")
    if own is None or key not in own:
        return ""
    d = own[key]
    if d is None:
        return "softer than every member"
    return _diff(d) + (f" ({d['family']})" if key == "rules" else "")


def own_ride_word(cell: dict) -> str:
    d = (cell["unit"].get("at_own_ride") or {}).get("rules")
    if d is None:
        return ""
    return word(d)


def met(cell: dict) -> bool:
    u, limit = cell["unit"], cell["limit"]
    ride_ok = u["ride"] <= limit and u["ride_hi"] <= limit + TOLERANCE
    return ride_ok and all(u["vs"][k]["lo"] > 0 for k in ("fixed", "best rule") if k in u["vs"])


def not_below(cell: dict) -> bool:
    """The weaker item (the issue's for class D): the unit is not below the best rule by more than its interval."""
    d = cell["unit"]["vs"].get("best rule")
    return d is None or d["hi"] >= 0.0


def _seeds(rows) -> str:
    """The cells' training seeds a unit, as the pages say it ("5", or "3-5" where cells differ)."""
    n = sorted({len(c["unit"]["per_seed"]) for c in rows})
    return str(n[0]) if len(n) == 1 else f"{n[0]}-{n[-1]}"


def readme_table(data: dict) -> str:
    rows = cells(data)
    lines = [BEGIN, "",
             f"`python train.py --ride-limit L --road-classes K`, {_seeds(rows)} training seeds a cell, scored by "
             "`python evaluate.py "
             "--at-ride L` on held-out roads at 10 m/s (`RHESSemiActive-v0`): the unit's seed-mean power (ride, 95 % "
             "interval), the best fixed setting and the best rule riding at or below L on the selection roads (* none "
             "does: the softest), and the unit's paired power difference to each (95 % interval over roads and "
             "seeds). The last column reads the rules at the unit's own ride instead of at the limit (each rule "
             "family's front on the held-out roads, between its two members around that ride; the best family "
             "there named): a unit above it harvests more than the rules' grid gives at the unit's ride, one level "
             "with it has bought its power with ride. All of it, every seed, in [docs/RESULTS.md](docs/RESULTS.md).",
             "",
             "| class | ride <= | unit | best fixed | best rule | unit - best fixed | unit - best rule | verdict | "
             "unit - the rules at its own ride |",
             "|---|---|---|---|---|---|---|---|---|"]
    for c in rows:
        u = c["unit"]
        lines.append(f"| {c['class']} | {_lim(c['limit'])} | {_unit(u)} | {pick_cell(c, 'fixed')} | {pick_cell(c, 'best rule')} | "
                     f"{_diff(u['vs'].get('fixed'))} | {_diff(u['vs'].get('best rule'))} | {verdict(c)} | "
                     f"{own_ride(c)} |")
    return "\n".join(lines + ["", END])


def results_page(data: dict, traces: list[dict] | None = None, rounds=None) -> str:
    """The results page from the records; ``traces`` (``training_traces(data)``) and ``rounds``
    (``earlier_rounds()``) are read here unless given."""
    from agents.reports.at_ride import per_seed

    rows = cells(data)
    first = rows[0]["result"]
    lines = ["# Results: power at a chosen ride", "",
             "How much `python train.py --ride-limit L` harvests on `RHESSemiActive-v0` (3 bar pre-charge, load and "
             "bypass) when the ride may be no rougher than `L` times the passive damper's, against every baseline "
             "family at the same ride. Generated from the sweep records in `docs/ride_limit/` by `python -m "
             "studies.front.results`; the recipe is [training for a ride limit](guides/ride-limit.md), the study "
             "that found it the [front study report](FRONT.md).", "",
             "## Protocol", "",
             f"- **Units**: one a cell (class, limit), {_seeds(rows)} training seeds each, every "
             "seed trained by the same command with its seed; nothing tuned per class or limit.",
             f"- **Roads** (10 m/s, 100 m scored after a 10 m warm-up): {first['selection_roads']} selection roads a "
             f"class (mixed: {2 * first['selection_roads']}) pick each baseline family's member; "
             f"{first['held_out_roads']} held-out roads a class (mixed: {2 * first['held_out_roads']}) score it, "
             "the unit and the passive damper. The training's own evaluation and base roads are other seeds.",
             "- **Ride**: the mean RMS body acceleration over the passive damper's on the same held-out roads; its "
             "interval and the power differences' are 95 % intervals of a two-level bootstrap over training seeds "
             "and roads.",
             f"- **Acceptance** of a cell: the unit rides at or below `L` (seed mean, upper interval at most `L` + "
             f"{TOLERANCE:g}) and harvests more than the best fixed setting and the best rule riding at or below `L` "
             "(paired interval above 0). Where no member of a family rides that softly on the selection roads, its "
             "softest is compared (marked *).",
             "- **At the unit's own ride**: a pick riding softer than the unit leaves it ride to spend. So each "
             "family is also read at the unit's own held-out ride: the members of its Pareto front near the limit "
             "drive the held-out roads, and the family's power there is read linearly between its two members "
             "around that ride (what a member tuned between them would give if the front is straight there; the "
             f"same bootstrap); where those two ride more than {first.get('front_gap', 0.06):g} apart, the softer "
             "one's power (no line across members nobody measured). *The rules* are the best rule family there. "
             "This is not the acceptance; it says whether the unit's power is more than its ride buys from the "
             "rules.", "",
             "## Verdicts", "",
             "| class | ride <= | unit: power (ride [95 %]) | share of the road's input | best fixed | best rule | "
             "its base | unit - best fixed | unit - best rule | unit - its base | verdict | met | not below the best "
             "rule | unit - the rules at its own ride | unit - the fixed settings at its own ride |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for c in rows:
        u = c["unit"]
        lines.append(f"| {c['class']} | {_lim(c['limit'])} | {_unit(u)} | {100 * u['harvest_share']:.1f} % | {pick_cell(c, 'fixed')} | "
                     f"{pick_cell(c, 'best rule')} | {pick_cell(c, 'its base')} | {_diff(u['vs'].get('fixed'))} | "
                     f"{_diff(u['vs'].get('best rule'))} | {_diff(u['vs'].get('its base'))} | {verdict(c)} | "
                     f"{'yes' if met(c) else 'no'} | {'yes' if not_below(c) else 'no'} | {own_ride(c)} | "
                     f"{own_ride(c, 'fixed')} |")
    n_met = sum(met(c) for c in rows)
    words = [own_ride_word(c) for c in rows]
    lines += ["", f"{n_met} of {len(rows)} cells meet the acceptance (*met*); {sum(not_below(c) for c in rows)} of "
              f"{len(rows)} are not below the best rule by more than the interval (*not below the best rule*, the "
              "issue's item for class D). Learning helps where the verdict says *above*; "
              "where it says *level with* or *below*, the rule or fixed setting named there does as well or better "
              "at that ride, and a user who needs that ride should start from it."]
    if any(words):
        lines[-1] += (f" At the unit's own ride, {words.count('above')} of {len(rows)} units harvest more than the "
                      f"rules there, {words.count('level with')} {'is' if words.count('level with') == 1 else 'are'} "
                      f"level with them and {words.count('below')} below.")
    lines += ["",
              "## The picks and the bases", "",
              "| class | ride <= | best fixed | best rule | its base (each seed's run picks its own on its base roads) |",
              "|---|---|---|---|---|"]
    for c in rows:
        vs = c["unit"]["vs"]
        lines.append(f"| {c['class']} | {_lim(c['limit'])} | {vs['fixed']['against'] if 'fixed' in vs else ''} | "
                     f"{vs['best rule']['against'] if 'best rule' in vs else ''} | "
                     f"{vs['its base']['against'] if 'its base' in vs else ''} |")
    lines += ["", "## Every seed", ""]
    for c in rows:
        lines += [f"### {c['class']} at {_lim(c['limit'])}", "", per_seed(c["result"]), ""]
    traces = training_traces(data) if traces is None else traces
    lines += holding_section(traces)
    lines += draw_section(ROAD_DRAW)
    lines += conditioned_section(conditioned_records())
    lines += earlier_section(earlier_rounds() if rounds is None else rounds, data, traces)
    lines += ["## The figure", "", "![Power against ride per class](figures/results_power_ride.png)", "",
              "## Configuration, version and commands", "",
              f"- Records: {', '.join(f'`{f}`' for f in data['files'])}, rhes-gym "
              f"{', '.join(sorted(set(data['versions'])))}; env "
              f"`{first['env_id']}` with {first['env_kwargs']} (the recipe's bypass curve).",
              "- Scored on: " + "; ".join(sorted({h for h in data["hosts"] if h}) or {"(not recorded)"}) + ".",
              "- Training time a run (2-core machine, as the records say): "
              + ", ".join(f"{c['class']} {_lim(c['limit'])}: {', '.join(f'{t:.0f} s' for t in c['result']['train_s'] if t)}"
                          for c in rows) + ".",
              "- The sweeps that made them (each trains what is missing and scores its cells; the same command with "
              "`--ship agents/pretrained/ride_limit` ships their units, `--no-evaluation` without scoring again):",
              "", "```bash", *data["commands"], "```", "",
              "- Score a shipped unit again (every seed of it): `python evaluate.py --at-ride L --road-classes K "
              "--model agents/pretrained/ride_limit/<K>_<L>`; play one with `python -m rl_zoo3.enjoy --algo ppo --env "
              "RHESSemiActive-v0 -f agents/pretrained/ride_limit/<K>_<L> --exp-id 1` (the `[zoo]` extra).", ""]
    return "\n".join(lines)


def conditioned_records(folder: Path = CONDITIONED) -> list[tuple[Path, dict, Path]]:
    """``studies.front.conditioned``'s records: (its file, its data, its figure's path)."""
    files = sorted(Path(folder).glob("*.json")) if Path(folder).is_dir() else []
    return [(f, json.loads(f.read_text()), ROOT / "docs" / "figures" / f"results_{f.stem}.png") for f in files]


def conditioned_section(records) -> list[str]:
    """One limit-conditioned policy against the units of one limit each, with its figure (``figure`` in
    ``studies.front.conditioned``, drawn by ``main``)."""
    from .conditioned import markdown

    if not records:
        return []
    lines = ["## One policy for every limit", "",
             "`python train.py --ride-limit 1.0 1.1 1.2 1.3` trains one policy that takes the limit as an input "
             "(`agents/conditioned.py`: each limit its base and multiplier, the cars holding the limits in turn, "
             "each limit the steps and evaluations of a unit of its own). Scored at each limit on the held-out "
             "roads beside that limit's unit (paired over both units' seeds and the roads); *within 5 %* is the "
             "issue's aim, the conditioned unit's mean power at least 95 % of the unit's. The hypervolume is the "
             "area of the power/ride plane a front dominates up to the reference point; the rules' and fixed "
             "settings' counts every held-out member the comparisons played, more points than limits.", ""]
    for f, d, png in records:
        train = ", ".join(f"{t:.0f} s" for t in d.get("train_s", []) if t)
        lines += [markdown(d["summary"]), "",
                  f"![The conditioned policy against the units of one limit](figures/{png.name})", "",
                  f"Record `{f.relative_to(ROOT).as_posix()}` ({d['machine']}, {d['date']}, rhes-gym {d['version']}; "
                  f"training a conditioned run: {train}): `{d['command']}`.", ""]
    for round_dir in sorted(p for p in (CONDITIONED / "earlier").glob("*") if p.is_dir()):
        note = round_dir / "ROUND.md"
        if not note.is_file():
            raise FileNotFoundError(f"{round_dir} holds an earlier round's records but no ROUND.md saying what differed")
        lines += [f"#### Earlier: {round_dir.name}", "", " ".join(note.read_text().split()), ""]
        for f in sorted(round_dir.glob("*.json")):
            table = markdown(json.loads(f.read_text())["summary"]).split("\n", 2)[2]  # without its heading
            lines += [table, "", f"Record `{f.relative_to(ROOT).as_posix()}`.", ""]
    return lines


def figure(data: dict, path: Path = FIGURE) -> Path:
    """Power against ride per class: each cell's unit (with its ride interval), best fixed setting and best rule
    (held-out power and ride), the limits as dotted lines."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = cells(data)
    classes = [c for c in CLASS_ORDER if any(r["class"] == c for r in rows)]
    style = {"fixed": ("0.45", "s", "best fixed setting"), "best rule": ("tab:red", "^", "best rule")}
    fig, axes = plt.subplots(1, len(classes), figsize=(3.4 * len(classes), 3.3), squeeze=False)
    for ax, cls in zip(axes[0], classes):
        mine = [r for r in rows if r["class"] == cls]
        for key, (color, marker, label) in style.items():
            pts = []
            for c in mine:
                d = c["unit"]["vs"].get(key)
                row = next((b for b in c["baselines"].values() if d and b["unit"] == d["against"]), None)
                if row is not None:
                    pts.append((row["ride"], row["power_w"]))
            if pts:
                ax.plot(*zip(*sorted(set(pts))), marker=marker, color=color, lw=0.8, ms=5, ls="--", label=label)
        u = sorted((c["unit"]["ride"], c["unit"]["power_w"], c["unit"]["ride_lo"], c["unit"]["ride_hi"]) for c in mine)
        ax.errorbar([p[0] for p in u], [p[1] for p in u], xerr=[[p[0] - p[2] for p in u], [p[3] - p[0] for p in u]],
                    color="tab:blue", marker="o", ms=6, lw=1.2, capsize=3,
                    label=f"ride-limit unit ({_seeds(rows)} seeds)")
        for c in mine:
            ax.axvline(c["limit"], color="k", lw=0.5, ls=":")
        ax.set_title(f"class {cls}" if cls != "mixed" else "mixed roads", fontsize=10)
        ax.set_xlabel("ride (RMS body accel. / passive)")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("power [W]")
    axes[0][0].legend(fontsize=7)
    fig.suptitle("train.py --ride-limit against the best baselines at each limit (dotted)\nRHESSemiActive-v0, "
                 "held-out roads at 10 m/s", fontsize=9)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def shipped_trace(cls: str, limit: float, seed: int, shipped: Path = SHIPPED) -> Path:
    """Where a shipped unit's seed keeps its training trace (``agents.ship`` copies the run's ``lagrange.csv``)."""
    return shipped / unit_folder(cls, limit) / ALGO / f"{ENV_ID}_{seed + 1}" / ENV_ID / "lagrange.csv"


def round_trace(folder: Path):
    """An earlier round's traces, kept as data beside its records: ``<folder>/lagrange/<unit>_s<seed>.csv``."""
    return lambda cls, limit, seed: Path(folder) / "lagrange" / f"{unit_folder(cls, limit)}_s{seed}.csv"


def training_traces(data: dict, where=shipped_trace) -> list[dict]:
    """Each cell's seeds as their runs trained: the periodic evaluations' ride and the multiplier (the run's
    ``lagrange.csv``, found by ``where(class, limit, seed)``), one dict a seed: ``{"class", "limit", "seed",
    "steps", "ride", "lambda"}``, the ride the one the multiplier held (``ride_bound``). A seed without its
    trace is left out."""
    import csv

    out = []
    for c in cells(data):
        for s in range(len(c["unit"]["per_seed"])):
            path = where(c["class"], c["limit"], s)
            if not path.is_file():
                continue
            rows = list(csv.DictReader(path.open()))
            ride_key = "ride_bound" if rows and "ride_bound" in rows[0] else "ride_vs_passive"
            out.append({"class": c["class"], "limit": c["limit"], "seed": s,
                        "steps": [int(r["timesteps"]) for r in rows], "ride": [float(r[ride_key]) for r in rows],
                        "lambda": [float(r["lambda"]) for r in rows]})
    return out


def holding(trace: dict, band: float = TOLERANCE) -> dict:
    """How the evaluated ride held its limit over the second half of a run's evaluations: its mean and RMS
    deviation from the limit, the share within ``band`` of it, and the multiplier's range there."""
    import numpy as np

    half = len(trace["ride"]) // 2
    dev = np.array(trace["ride"][half:]) - trace["limit"]
    lam = trace["lambda"][half:]
    return {"n": int(dev.size), "mean": float(dev.mean()), "rms": float(np.sqrt(np.mean(dev**2))),
            "within": float(np.mean(np.abs(dev) <= band)), "lambda": (float(min(lam)), float(max(lam)))}


def rms_summary(traces: list[dict]) -> str:
    held = [holding(t) for t in traces]
    rms = sorted(h["rms"] for h in held)
    within = sorted(h["within"] for h in held)
    return (f"RMS deviation {rms[0]:.4f}-{rms[-1]:.4f} (median {rms[len(rms) // 2]:.4f}), within ±{TOLERANCE:g} "
            f"in {100 * within[0]:.0f}-{100 * within[-1]:.0f} % of the evaluations (median "
            f"{100 * within[len(within) // 2]:.0f} %)")


def round_figure(name: str) -> Path:
    return FIGURE.parent / f"results_ride_training_{name}.png"


def holding_section(traces: list[dict]) -> list[str]:
    if not traces:
        return []
    lines = ["## How the ride held during training", "",
             "The multiplier is set after each periodic evaluation from the deterministic policy's ride on the "
             "evaluation roads; the issue asks that the ride settle at the limit instead of crossing it. Over the "
             "second half of each run's evaluations: the evaluated ride's mean and RMS deviation from the limit, "
             f"the share of evaluations within {TOLERANCE:g} of it, and the multiplier's range (from each shipped "
             "unit's `lagrange.csv`; the training's roads, not the held-out ones).", "",
             f"| class | ride <= | seed | evaluations | ride - L: mean | ride - L: RMS | within ±{TOLERANCE:g} | "
             "multiplier |",
             "|---|---|---|---|---|---|---|---|"]
    for t in traces:
        h = holding(t)
        lines.append(f"| {t['class']} | {_lim(t['limit'])} | {t['seed']} | {h['n']} | {h['mean']:+.4f} | "
                     f"{h['rms']:.4f} | {100 * h['within']:.0f} % | {h['lambda'][0]:.2f}-{h['lambda'][1]:.2f} |")
    lines += ["", f"Over all {len(traces)} runs: {rms_summary(traces)}.", "",
              "![The evaluated ride and the multiplier over training](figures/results_ride_training.png)", ""]
    return lines


def offsets(m: dict) -> dict:
    """The two fresh sets' pooled ride of the unit, and the held-out and evaluation rides less it (the unit's,
    and each pick's)."""
    s = m["sets"]

    def fresh(key, k=None):
        v = [s[f][key] if k is None else s[f][key][k] for f in ("fresh_a", "fresh_b")]
        return (v[0] + v[1]) / 2

    return {"unit_fresh": fresh("unit_ride"), "unit_held_out": s["held_out"]["unit_ride"] - fresh("unit_ride"),
            "unit_evaluation": s["evaluation"]["unit_ride"] - fresh("unit_ride"),
            "fresh_a_less_b": s["fresh_a"]["unit_ride"] - s["fresh_b"]["unit_ride"],
            "picks_held_out": [s["held_out"]["pick_rides"][k] - fresh("pick_rides", k)
                               for k in range(len(m["picks"]))]}


def draw_table(results: list[dict]) -> list[str]:
    """Per cell, the unit's seed-mean ride on each set and the offsets, as a markdown table."""
    lines = ["| class | ride <= | evaluation | held-out | fresh a | fresh b | held-out - fresh | "
             "evaluation - fresh | the picks' held-out - fresh |", "|---|---|---|---|---|---|---|---|---|"]
    for m in results:
        s, o = m["sets"], offsets(m)
        rides = " | ".join(f"{s[k]['unit_ride']:.4f} ({m['roads'][k]})" for k in DRAW_SETS)
        picks = ", ".join(f"{d:+.4f}" for d in o["picks_held_out"])
        lines.append(f"| {m['class']} | {m['limit']:g} | {rides} | {o['unit_held_out']:+.4f} | "
                     f"{o['unit_evaluation']:+.4f} | {picks} |")
    return lines


def draw_section(path: Path) -> list[str]:
    """How far the held-out roads' draw moves each shipped unit's ride (``studies.front.road_draw``'s record;
    nothing without it)."""
    if not Path(path).is_file():
        return []
    d = json.loads(Path(path).read_text())
    o = [offsets(m) for m in d["cells"]]
    held = [x["unit_held_out"] for x in o]
    picks = [p for x in o for p in x["picks_held_out"]]
    ab = [x["fresh_a_less_b"] for x in o]
    se = [e for m in d["cells"] for e in m["sets"]["held_out"]["seed_ride_se"]]
    within = sum(x["unit_fresh"] <= m["limit"] for x, m in zip(o, d["cells"]))
    return ["## How much the held-out roads' draw moves a ride", "",
            "The acceptance reads each unit's ride on one fixed set of held-out roads. Each shipped unit (every "
            "seed) and its cell's family picks drove four sets beside the passive damper: the training's "
            "evaluation roads (the ones its best checkpoint was picked on), the held-out roads, and two fresh "
            "sets of twice as many roads that no controller was trained, picked or scored on; the unit's "
            "seed-mean ride on each (road counts in brackets), and the held-out and evaluation rides less the "
            "two fresh sets' mean.", "", *draw_table(d["cells"]), "",
            f"The two fresh sets differ by {min(abs(x) for x in ab):.4f}-{max(abs(x) for x in ab):.4f} on the "
            f"units' rides. The held-out roads read the units {min(held):+.4f} to {max(held):+.4f} from the fresh "
            f"ones, the picks {min(picks):+.4f} to {max(picks):+.4f}; one seed's ride on the held-out roads has a "
            f"standard error of {min(se):.4f}-{max(se):.4f}. On the fresh roads {within} of the {len(o)} units ride "
            "at or below their limits. A unit that sits at its limit on other roads lands on either side of it on "
            "one set of held-out roads by that set's draw alone.", "",
            f"Record: `{Path(path).relative_to(ROOT).as_posix() if Path(path).is_relative_to(ROOT) else path}` "
            f"(`{d['command']}`; {d['machine']}, {d['date']}, rhes-gym {d['version']}).", ""]


def training_figure(traces: list[dict], path: Path = TRAINING_FIGURE,
                    title: str = "train.py --ride-limit: the ride on the periodic evaluation roads (limit dashed) "
                                 "and the PID multiplier") -> Path | None:
    """The evaluated ride against training steps, a panel a cell (each seed a line, the limit dashed), with the
    multiplier below it."""
    if not traces:
        return None
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    keys = sorted({(t["class"], t["limit"]) for t in traces}, key=lambda k: (CLASS_ORDER.index(k[0]), k[1]))
    ncol = min(5, len(keys))
    nrow = -(-len(keys) // ncol)
    fig, axes = plt.subplots(2 * nrow, ncol, figsize=(2.9 * ncol, 3.6 * nrow), squeeze=False,
                             gridspec_kw={"height_ratios": [2, 1] * nrow})
    for ax in axes.flat:
        ax.set_visible(False)
    for j, key in enumerate(keys):
        top, low = axes[2 * (j // ncol)][j % ncol], axes[2 * (j // ncol) + 1][j % ncol]
        top.set_visible(True)
        low.set_visible(True)
        for t in (t for t in traces if (t["class"], t["limit"]) == key):
            steps = [x / 1e6 for x in t["steps"]]
            top.plot(steps, t["ride"], lw=0.9, label=f"seed {t['seed']}")
            low.plot(steps, t["lambda"], lw=0.9)
        top.axhline(key[1], color="k", ls="--", lw=0.8)
        top.set_title(f"{key[0]} at {_lim(key[1])}", fontsize=9)
        top.grid(alpha=0.3)
        low.grid(alpha=0.3)
        low.set_xlabel("steps [M]", fontsize=8)
        for ax in (top, low):
            ax.tick_params(labelsize=7)
    for r in range(nrow):
        axes[2 * r][0].set_ylabel("evaluated ride", fontsize=8)
        axes[2 * r + 1][0].set_ylabel("multiplier", fontsize=8)
    axes[0][0].legend(fontsize=6)
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def _fill(text: str, begin: str, end: str, block: str) -> str:
    if begin not in text or end not in text:
        raise ValueError(f"README.md has no block between {begin!r} and {end!r}")
    head, rest = text.split(begin, 1)
    return head + block + rest.split(end, 1)[1]


def render(data: dict | None = None, traces: list[dict] | None = None, rounds=None) -> tuple[str, str]:
    """(the results page, the README with its tables rendered: the ids, from the code, and the results); the
    records, traces and earlier rounds are read here unless given (``results_page``)."""
    from rhes_gym.manual import ids_table

    data = load() if data is None else data
    readme = _fill(README.read_text(), BEGIN, END, readme_table(data))
    readme = _fill(readme, IDS_BEGIN, IDS_END, "\n".join([IDS_BEGIN, ids_table(), IDS_END]))
    return results_page(data, traces, rounds), readme


def main(argv=None) -> int:
    data = load()  # the records, traces and earlier rounds read once for the page, the README and the figures
    traces, rounds = training_traces(data), earlier_rounds()
    page, readme = render(data, traces, rounds)
    RESULTS.write_text(page)
    README.write_text(readme)
    figure(data)
    drawn = training_figure(traces)
    from .conditioned import figure as conditioned_figure

    for _, d, png in conditioned_records():
        conditioned_figure(d["summary"], png)
    for name, _, _, then in rounds:
        if then:
            training_figure(then, round_figure(name), f"The round {name}: the ride on the periodic evaluation "
                            "roads (limit dashed) and the PID multiplier")
    print(f"wrote {RESULTS}, {FIGURE}{f', {drawn}' if drawn else ''} and the tables of {README}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
