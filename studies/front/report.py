"""The report of the learned-front study, ``docs/FRONT.md``. The study's trial code (``studies.front.study``,
``per_class``, ``shadow``) and the renderer of the page's own part were removed once its finding became
``train.py --ride-limit``; its records in docs/front are data, and ``python -m studies.front.report`` renders
the page's appended sections from them (the names of the removed code in the page's text are the page's
history).

Units of comparison: a fixed setting, a rule or the passive damper is one controller; an RL *point* (an
algorithm at a ride limit, or the conditioned policy at a weight) is the mean over its training seeds, road by
road. At each ride level the unit of each family with the most power among those whose mean ride on the
*selection* roads is at or below the level is picked there and scored on the *held-out* roads. Differences
are paired road by road; an RL point's interval comes from a two-level bootstrap (training seeds, then roads,
resampled with replacement), which covers both sources of variation.

Why one long file: every section of docs/FRONT.md, each rendered from the records of one round of the study.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from agents.stats import two_level_difference

LEVELS = (0.95, 1.0, 1.1, 1.2, 1.3)  # ride levels of the power-at-equal-ride table (the study's limits too)
FAMILIES = ("fixed", "heuristic", "SAC", "PPO", "residual SAC", "residual PPO", "conditioned SAC", "passive")
# the learned families; a residual policy (agents.residual) is learned on top of the skyhook rule
RL_FAMILIES = ("SAC", "PPO", "residual SAC", "residual PPO", "conditioned SAC")


def pick(sel: dict, family: str, level: float) -> str | None:
    """The unit of ``family`` (``"RL"``: of any learned family) with the most power on the selection roads
    among those riding at or below ``level`` there (None if it has none)."""
    fams = RL_FAMILIES if family == "RL" else (family,)
    ok = [n for n, s in sel.items() if s["family"] in fams and s["accel_vs_passive"] <= level]
    return max(ok, key=lambda n: sel[n]["mean_power_w"]) if ok else None


def paired_interval(a_unit: dict, b_unit: dict, rng) -> tuple[float, float, float]:
    """Mean paired power difference a - b [W] (seed means, road by road) and its 95 % interval: a two-level
    bootstrap over a's (and b's) training seeds and the roads (``agents.stats.two_level_difference``)."""
    return two_level_difference([v["power"] for v in a_unit["seeds"].values()],
                                [v["power"] for v in b_unit["seeds"].values()], rng)


def equal_ride(sel_units, test_units, sel_sum, test_sum, classes, seed=0) -> list[dict]:
    """The table *power at equal ride*: per class and level, each family's pick and its paired differences
    against the fixed and heuristic picks at that level."""
    rng = np.random.default_rng(seed)
    rows = []
    for cls in classes:
        for level in LEVELS:
            picks = {f: pick(sel_sum[cls], f, level) for f in (*FAMILIES, "RL") if f != "passive"}
            for fam, name in picks.items():
                row = {"road_class": cls, "level": level, "family": fam, "unit": name}
                if name is not None and name in test_sum[cls]:
                    t = test_sum[cls][name]
                    row.update(power_w=t["mean_power_w"], ci95_power_w=t["ci95_power_w"], ride=t["accel_vs_passive"],
                               n_seeds=t["n_seeds"], per_seed=t["per_seed"])
                    for base in ("fixed", "heuristic"):
                        other = picks.get(base)
                        if fam != base and other is not None:
                            m, lo, hi = paired_interval(test_units[cls][name], test_units[cls][other], rng)
                            row[f"vs_{base}"] = {"mean": m, "lo": lo, "hi": hi, "against": other}
                    if fam in (*RL_FAMILIES, "RL") and picks.get("fixed") is None and picks.get("heuristic") is None:
                        # only the passive damper rides this soft (_beats_baselines)
                        m, lo, hi = paired_interval(test_units[cls][name], test_units[cls]["passive damper"], rng)
                        row["vs_passive"] = {"mean": m, "lo": lo, "hi": hi, "against": "passive damper"}
                rows.append(row)
    return rows


def hindsight(units: dict, level: float = 1.0) -> dict:
    """On each road, the most power of any evaluated controller and training seed riding at most ``level``
    times the passive damper on that road: a choice made knowing the road, so an optimistic figure for
    these controllers (not a bound on every controller). Its mean power [W], share of the road's input, and
    which units supplied it."""
    a_pass = np.asarray(units["passive damper"]["seeds"][0]["accel"], float)
    best, share, who = np.zeros(a_pass.size), np.zeros(a_pass.size), [""] * a_pass.size
    for name, u in units.items():
        for v in u["seeds"].values():
            p, ride = np.asarray(v["power"], float), np.asarray(v["accel"], float) / a_pass
            for k in np.flatnonzero((ride <= level) & (p > best)):
                best[k], share[k], who[k] = p[k], p[k] / v["road_power"][k], name
    return {"power_w": float(best.mean()), "share": float(share.mean()), "units": sorted(set(who) - {""})}


def _diff(d: dict) -> str:
    """A paired difference as the acceptance lines write it: mean W [lo, hi]."""
    return f"{d['mean']:+.2f} W [{d['lo']:+.2f}, {d['hi']:+.2f}]"


def _beats_baselines(cell: dict, names: dict | None = None) -> tuple[list[str], list[str], bool]:
    """Ride 1.0's item for an RL pick with its ``vs_fixed`` / ``vs_heuristic`` differences: the text of each,
    the baselines that have a point, and whether it is above every one of them. A family with no point at the
    level is marked, not compared (the issue's rule for the table). Where neither has one, the pick is held
    against the passive damper (``vs_passive``), the only baseline that rides that soft: it harvests nothing, so
    the pick beats every baseline at that ride if its power is measurably above zero. ``names``: a family's
    pick's name, given where the text should say which it is."""
    names = names or {}
    parts = [f"{_diff(cell[f'vs_{b}'])} vs the {b} pick" + (f" ({names[b]})" if names.get(b) else "")
             if cell.get(f"vs_{b}") is not None else f"no {b} point" for b in ("fixed", "heuristic")]
    there = [b for b in ("fixed", "heuristic") if cell.get(f"vs_{b}") is not None]
    if not there and cell.get("vs_passive") is not None:
        parts.append(f"{_diff(cell['vs_passive'])} vs the passive damper, the only baseline riding this soft")
        there = ["passive"]
    return parts, there, bool(there) and all(cell[f"vs_{b}"]["lo"] > 0 for b in there)


def _front_text(worse: list[tuple[float, str, dict]]) -> str:
    """Where the RL front is measurably below the fixed front: (level, unit, difference) of each such level."""
    if not worse:
        return "nowhere measurably below the fixed front"
    return "below the fixed front at ride " + ", ".join(f"{lv:g} ({unit}: {_diff(d)})" for lv, unit, d in worse)


def checks(rows, test_sum, classes, test_units=None) -> list[str]:
    """The issue's acceptance items in words, from the table."""
    out = []
    for cls in [c for c in ("B", "C", "mixed") if c in classes]:
        best = next((r for r in rows if r["road_class"] == cls and r["level"] == 1.0 and r["family"] == "RL"
                     and r.get("power_w") is not None), None)  # the RL point picked on the selection roads
        if best is None:
            out.append(f"- class {cls}, ride 1.0: no RL point rides within 1.0 on the selection roads: not met.")
            continue
        parts, there, ok = _beats_baselines(best)
        missing = [b for b in ("fixed", "heuristic") if b not in there]
        verdict = "met" if ok else "not met"
        if ok and there == ["passive"]:
            verdict += " (no fixed setting or rule rides this soft)"
        elif ok and missing:
            verdict += f" (against the {' and '.join(there)} pick; no {' or '.join(missing)} setting rides this soft)"
        out.append(f"- class {cls}, ride 1.0: best RL point {best['unit']} harvests {best['power_w']:.2f} W: "
                   f"{'; '.join(parts)}: {verdict}.")
    for cls in classes:
        # the RL front at a level: the learned point picked there on the selection roads, of any learned family
        both = [r for r in rows if r["road_class"] == cls and r["family"] == "RL" and r.get("vs_fixed")]
        worse = [(r["level"], r["unit"], r["vs_fixed"]) for r in both if r["vs_fixed"]["hi"] < 0]
        out.append(f"- class {cls}: at {len(both)} ride levels with both fronts, the RL front is {_front_text(worse)}"
                   + (": met." if not worse else ": not met."))
    if "C" in classes:
        # the target: at ride no worse than the passive damper's on class C, harvest at least 10 % of the road's
        # input; each family's pick at level 1.0 (chosen on the selection roads), its share on the held-out roads
        here = [r for r in rows if r["road_class"] == "C" and r["level"] == 1.0 and r.get("power_w") is not None
                and r["family"] != "RL"]
        for r in sorted(here, key=lambda r: -r["power_w"]):
            t = test_sum["C"][r["unit"]]
            ok = t["harvest_share"] >= 0.10 and t["accel_vs_passive"] <= 1.0
            out.append(f"- class C, ride at most passive, {r['family']}: {r['unit']} harvests "
                       f"{100 * t['harvest_share']:.1f} ± {100 * t['ci95_harvest_share']:.1f} % of the road's input "
                       f"at ride {t['accel_vs_passive']:.3f} on the held-out roads; target 10 %: "
                       f"{'met' if ok else 'not met'}.")
        if test_units is not None:
            h = hindsight(test_units["C"])
            out.append(f"- class C, ride at most passive, chosen road by road knowing the road (the best of every "
                       f"evaluated controller and seed on each held-out road): {h['power_w']:.2f} W, "
                       f"{100 * h['share']:.1f} % of the road's input, from {len(h['units'])} units"
                       + (": with these controllers even hindsight does not reach 10 %" if h["share"] < 0.10 else "")
                       + "; no bound on every controller is computed.")
    return out


def preview_section(paths) -> list[str]:
    """The section on ``studies/front/preview_search.py``'s clairvoyant search: one part per JSON it wrote (the
    longest horizon first), nothing when there is none (a run into another folder, such as the tiny one)."""
    runs = sorted((json.loads(Path(p).read_text()) for p in paths), key=lambda d: -d["horizon_steps"])
    if not runs:
        return []
    lines = ["", "## A clairvoyant reference: a search that knows the road", "",
             "`studies/front/preview_search.py`: at every 10 ms step the car's whole state is copied into one car of a "
             "batched env per candidate; each candidate plays its first step at one setting and the rest of its "
             "horizon under a base rule, on the true road, and the first step of the candidate with the most "
             "`dt * sum(P_k - lam a_k^2)` is applied (`lam` is the Lagrange multiplier of an episode-level ride "
             "limit: each value gives one point). It sees the road and the model perfectly, which no causal "
             "controller can, but tries a few settings over a short horizon: an achievable point of the hardware, "
             "**not a bound** on what any controller could harvest, and its figures depend on the horizon (both "
             "measured below). Its episodes are real env episodes (`tests/test_preview.py` replays the applied "
             "actions through `gym.make` to 1e-12). *Drawn from the stores*: the energy the accumulator gas, the "
             "shaft and the inductor held at the start less at the end, over the episode's duration (the skyhook "
             "rule, fixed 200 ohm with the bypass closed and residual PPO at limit 1.0, measured on 10 of these "
             "roads, lose 1.9-2.5 W so: the accumulator's charge at rest empties in the first seconds)."]
    for d in runs:
        settings = sorted({(c[0], c[1]) for c in d["candidates"]})
        bases = ", ".join(sorted({c[2] for c in d["candidates"]}))
        some = next(iter(d["classes"].values()))
        lines += ["", f"**Horizon {d['horizon_steps']} steps ({d['horizon_steps'] * 10} ms)**: `{d['command']}`; "
                  f"{len(settings)} first-step settings (loads "
                  f"{', '.join(f'{v:g}' for v in sorted({s[0] for s in settings}))} ohm, bypass openings "
                  f"{', '.join(f'{v:g}' for v in sorted({s[1] for s in settings}))}), base rule {bases} "
                  f"(on/off skyhook on the bypass, hard/soft openings) at {d['base_load_ohm']:g} ohm in both "
                  f"states, internal energy credited at {d.get('credit', 0):g} per J; the first "
                  f"{len(some['road_seeds'])} held-out roads of the study.", "",
                  "| class | lam | power [W] | ride | share of the road's input [%] | drawn from the stores [W] |",
                  "|---|---|---|---|---|---|"]
        for cls, c in d["classes"].items():
            for pt in c["points"]:
                lines.append(f"| {cls} | {pt['lam']:g} | {pt['mean_power_w']:.2f} ± {pt['ci95_power_w']:.2f} | "
                             f"{pt['accel_vs_passive']:.3f} | {100 * pt['harvest_share']:.1f} | "
                             f"{np.mean(pt['internal_drawdown_w_by_road']):+.2f} |")
        lines += ["", "At ride 1.0 against each family's best on the same roads (picked on these roads, which flatters "
                  "the families; paired road by road, mean difference ± 95 % half-width over roads; for an RL unit "
                  "the road-by-road mean of its seeds, so the interval covers roads, not seeds):", ""]
        for cls, c in d["classes"].items():
            for r in c["comparisons"]:
                if "diff_w" not in r:
                    lines.append(f"- class {cls}: {r['text']}")
                    continue
                lines.append(f"- class {cls}, {r['family']}: the search (lam {r['preview_lam']:g}: "
                             f"{r['preview_power_w']:.2f} W at ride {r['preview_ride']:.3f}) against {r['unit']} "
                             f"({r['power_w']:.2f} W at {r['ride']:.3f}"
                             + (f", mean of {r['seeds']} seeds" if r.get("seeds", 1) > 1 else "")
                             + f"): {r['diff_w']:+.2f} ± {r['ci95_diff_w']:.2f} W")
    return lines


def per_class_checks(comparison: dict) -> list[str]:
    """The acceptance items in words (``checks``) for the learned front with a per-class JSON's units among the
    study's (its ``RL with these`` picks), from a JSON that has the heuristic pick; the finer grid is named
    beside the study's."""
    out = []
    for cls in [c for c in ("B", "C", "mixed") if c in comparison]:
        row = next(r for r in comparison[cls] if r["level"] == 1.0)
        c = row["RL with these"]
        if c is None:
            none = row["fixed"] is None and row["heuristic"] is None
            out.append(f"- class {cls}, ride 1.0: no RL point rides within 1.0 on the selection roads"
                       + (", nor any fixed setting or rule: only the passive damper rides this soft" if none else "")
                       + ": not met.")
            continue
        parts, _, ok = _beats_baselines(c, {b: row[b]["unit"] for b in ("fixed", "heuristic") if row[b]})
        out.append(f"- class {cls}, ride 1.0: {c['unit']} harvests {c['power_w']:.2f} W (ride {c['ride']:.2f}): "
                   f"{'; '.join(parts)}: {'met' if ok else 'not met'}.")
    for cls, rows in comparison.items():
        both = [(r["level"], r["RL with these"]) for r in rows
                if r["RL with these"] is not None and r["RL with these"].get("vs_fixed")]
        worse = [(lv, c["unit"], c["vs_fixed"]) for lv, c in both if c["vs_fixed"]["hi"] < 0]
        finer = [(lv, c["vs_finer"]) for lv, c in both if c.get("vs_finer", {}).get("hi", 0.0) < 0]
        text = _front_text(worse)
        if finer:
            text += "; below the finer grid's pick at ride " + ", ".join(f"{lv:g} ({_diff(d)})" for lv, d in finer)
        out.append(f"- class {cls}: at {len(both)} ride levels with both fronts, the RL front is {text}: "
                   f"{'met' if not worse else 'not met'}.")
    return out


TARGET_LABELS = {"RL": "the learned front", "fixed": "fixed (the study's grid and the finer one)"}


def target_lines(rows: list[dict]) -> list[str]:
    """The target's lines (``benchmarks/front_per_class.target``): each pick at the passive damper's ride on class
    C, its share of the road's input with its interval and each seed's; met when the mean share is at least 10 %
    at a held-out ride no worse than passive, with what the interval and the seeds say beside it."""
    out = []
    for r in rows:
        label = TARGET_LABELS.get(r["family"], r["family"])
        if r["family"] == "RL" and r["unit"] is not None:
            label += f" (its pick, of {r['unit_family']})"
        if r["unit"] is None:
            out.append(f"- class C, ride at most passive, {label}: no unit rides within 1.0 on the selection roads.")
            continue
        seeds = r["per_seed"]
        over = "training seeds and roads" if len(seeds) > 1 else "roads"
        text = (f"- class C, ride at most passive, {label}: {r['unit']} harvests **{100 * r['share']:.1f} %** of the "
                f"road's input ({r['power_w']:.2f} W of {r['road_power_w']:.1f} W; 95 % interval over {over} "
                f"{100 * r['share_lo']:.1f}-{100 * r['share_hi']:.1f} %) at ride {r['ride']:.3f} "
                f"({r['ride_lo']:.3f}-{r['ride_hi']:.3f}) on the held-out roads")
        if len(seeds) > 1:
            text += "; its seeds " + ", ".join(f"{100 * v['share']:.1f} % at {v['ride']:.3f}" for v in seeds.values())
        verdict = "met" if r["met"] else "not met"
        if r["met"]:
            short = [v for v in seeds.values() if v["share"] < 0.10 or v["ride"] > 1.0]
            caveats = ([f"{len(short)} of {len(seeds)} seeds below 10 % or above passive ride"] if short else []) + (
                [f"the interval reaches {100 * r['share_lo']:.1f} %"] if r["share_lo"] < 0.10 else []) + (
                [f"the ride's interval reaches {r['ride_hi']:.3f}"] if r["ride_hi"] > 1.0 else [])
            if caveats:
                verdict += " by the mean (" + "; ".join(caveats) + ")"
        out.append(f"{text}; target 10 %: {verdict}.")
    return out


def _count(n: int, word: str) -> str:
    return f"{n} {word}" + ("" if n == 1 else "s")


def every_unit_section(path: Path) -> list[str]:
    """The section on ``studies/front/per_class.py --combine``'s JSON: the learned front with every unit of
    the per-class runs among the study's, its acceptance items and the target (nothing without that JSON)."""
    if not Path(path).is_file():
        return []
    d = json.loads(Path(path).read_text())
    runs = d["runs"]
    lines = ["", "## Acceptance with every unit", "",
             f"The study's units and every unit of the per-class runs in *The front per road class* below "
             f"({_count(len(runs), 'run')}, {_count(d['units'], 'unit')} of {_count(d['trials'], 'trial')}: "
             + ", ".join(f"`{r['json']}`" for r in runs) + ") as one learned front: each family's pick at a ride "
             "level made on the selection roads, its power and ride and its paired differences on the held-out "
             "roads, as everywhere in this report (95 % intervals over training seeds and roads). "
             f"`{d['command']}` (it trains and plays nothing: it reads `{d['records']}` and those JSONs). Each "
             "cell: held-out power [W] (ride); then the paired differences against the fixed pick of the study's "
             "grid, the finer grid's pick and (H) the heuristic pick.", "",
             "| class | ride | fixed | fixed, finer grid | heuristic | learned front | its unit |",
             "|---|---|---|---|---|---|---|"]
    for cls, rows in d["comparison"].items():
        for row in rows:
            cells = [_pick_cell(row[key]) for key in ("fixed", "fixed finer", "heuristic", "RL with these")]
            best = row["RL with these"]
            cells.append("-" if best is None else best["unit"])
            lines.append(f"| {cls} | {row['level']:g} | " + " | ".join(cells) + " |")
    lines += ["", "The acceptance items over every unit (against the study's fixed grid, as in *Acceptance, in "
              "words*; the finer grid's pick named where the front is below it):", "",
              *per_class_checks(d["comparison"]), *target_lines(d.get("target", []))]
    return lines


def per_class_section(paths) -> list[str]:
    """The section on ``studies/front/per_class.py``: one table per JSON it wrote, nothing when there is
    none (a run into another folder, such as the tiny one)."""
    lines = []
    for path in paths:
        d = json.loads(Path(path).read_text())
        fams = d["families"]
        if not lines:
            lines += ["", "## The front per road class", "",
                      "The study's points hold their ride limit on the training steps of every class pooled; its "
                      "report reads the front per class. A fixed setting's ride differs by class (200 ohm with the "
                      "bypass closed, the fixed front's pick at 1.3 on classes C, D and mixed roads, rides 1.25-1.28 "
                      "times passive there and 1.82 on class A, 1.53 on B), so a pooled limit softens a policy on "
                      "every class. `studies/front/per_class.py` trains the study's residual policy two more "
                      "ways: with one Lagrange multiplier per road class (*per-class limit*, "
                      "`agents.lagrangian.ClassMultipliers`; its best checkpoint is the one with the most power "
                      "whose roughest class rides within the limit), and on one class alone from the fixed pick of "
                      "that class (*class-specialised*: like a fixed setting picked for a class, a controller for "
                      "roads of that class; its base is that class's fixed pick at the limit, or the study's rule at "
                      "ride 1.0; *from skyhook-ADD*: the mixed skyhook-ADD rule of its class, "
                      "`studies.front.study.SHADD_BASES`; *less a shadow's reward*: trained on its reward less that of a "
                      "shadow car driven by its base on the same road, a control variate, `studies/front/shadow.py`). "
                      "`D:1.08` is a limit inside a level (1.1: the D units at 1.1 rode 1.105 on the "
                      "selection roads and were not picked there), `@1` a multiplier started at 1 instead of 0.05, "
                      "and a limit on mixed roads is in the env's ride, about 1.07-1.085 times the ride over the "
                      "passive damper's own runs there (`studies.front.study.CLASS_BASES`). Picks are made on the selection "
                      "roads as above; differences against "
                      "the fixed pick are paired on the held-out roads (95 % interval over training seeds and "
                      "roads; the first against the study's grid, the second against a finer grid of fixed settings "
                      "whose loads lie between the study's, `--fixed-loads` x `--fixed-bypass`: a policy that lowers "
                      "the load a little rides just rougher and harvests more than the grid's pick without being "
                      "better than a fixed load between). *RL with these*: the learned front's pick with these "
                      "families among the study's."]
        res = d["trials"]
        grid = d.get("finer_grid", {})
        heur = any("heuristic" in row for rows in d["comparison"].values() for row in rows)  # JSONs since 2026-12-17
        lines += ["", f"**{', '.join(fams)}** (`--points {' '.join(d['points'])}`, bypass curve exponent "
                  f"{d.get('opening_exponent', 3):g}): `{d['command']}`; {d['algo'].upper()}, {d['seeds']} seeds of "
                  f"{d['timesteps']:,} steps (training {d['train_s']:.0f} s, evaluation {d['eval_s']:.0f} s on "
                  f"{d['cpus']} CPUs; a trial trained by an earlier run is read from its run folder). Each trial's "
                  "best periodic evaluation (on its checkpoint roads; the mean ride over them): "
                  + "; ".join(f"{r['trial'].get('train_class') or 'all'}:{r['trial']['limit']:g}"
                              + (f"@{r['trial']['multiplier_start']:g}" if r['trial'].get('multiplier_start') else "")
                              + " seed "
                              f"{r['trial']['seed']}: {r['power_w']:.2f} W, mean ride {r['ride_vs_passive']:.2f}"
                              + (f" ({r['ride_vs_passive_runs']:.3f} over the passive runs)"
                                 if "ride_vs_passive_runs" in r else "")
                              for r in res) + ". Finer fixed grid: loads "
                  + ", ".join(f"{x:g}" for x in grid.get("loads_ohm", [])) + " ohm x bypass "
                  + ", ".join(f"{x:g}" for x in grid.get("bypass", [])) + ", with the study's grid."
                  + (" Played beside the study's heuristics (its records predate them): the mixed skyhook-ADD rule "
                     "(`rhes_gym.baselines.SkyhookADDRule`) at crossovers " + ", ".join(f"{x:g}" for x in d["rule_hz"])
                     + " Hz, each with the skyhook grid's hard / soft openings."
                     if d.get("rule_hz") else "")
                  + (" Each cell: held-out power [W] (ride), then its paired differences against the fixed pick, "
                     "the finer grid's pick and (H) the heuristic pick." if heur else ""), "",
                  "| class | ride | fixed | fixed, finer grid | " + ("heuristic | " if heur else "")
                  + "study's best RL | " + " | ".join(fams) + " | RL with these |",
                  "|---|---|---|---|" + "---|" * (len(fams) + 2 + heur)]
        lines += _per_class_rows(d["comparison"], fams, heur)
        if heur:
            lines += ["", "The acceptance items with these units in the learned front (picked among the study's as "
                      "above, this run's units pooled with the study's alone, not with the other runs' of this "
                      "section; against the study's fixed grid, as in *Acceptance, in words*):", "",
                      *per_class_checks(d["comparison"])]
        lines += _own_ride_table(d.get("at_own_ride", {}))
    return lines


def _per_class_rows(comparison: dict, fams, heur: bool) -> list[str]:
    """The per-class table's rows: each pick's held-out power (ride) and its paired differences."""
    lines = []
    for cls, rows in comparison.items():
        for row in rows:
            cells = [_pick_cell(row[key]) for key in
                     ("fixed", "fixed finer", *(("heuristic",) if heur else ()), "study RL", *fams, "RL with these")]
            lines.append(f"| {cls} | {row['level']:g} | " + " | ".join(cells) + " |")
    return lines


def _pick_cell(c: dict | None) -> str:
    """A per-class table's cell: a pick's held-out power [W] (ride), then its paired differences against the
    fixed pick, the finer grid's pick and (H) the heuristic pick; ``-`` for no pick."""
    if c is None:
        return "-"
    txt = f"{c['power_w']:.2f} ({c['ride']:.2f})"
    for tag, mark in (("vs_fixed", ""), ("vs_finer", ""), ("vs_heuristic", "H ")):
        if tag in c:
            v = c[tag]
            txt += f"; {mark}{v['mean']:+.2f} [{v['lo']:+.2f}, {v['hi']:+.2f}]"
    return txt


def _own_ride_table(own: dict) -> list[str]:
    """Each unit at its own ride against the fixed setting riding no rougher (nothing without such rows)."""
    if not any(own.values()):
        return []
    lines = ["", "Each of these units at its own ride, against the fixed setting (finer grid with the "
             "study's) with the most power among those riding at or below that ride on the selection "
             "roads; paired on the held-out roads, 95 % interval over training seeds and roads:", "",
             "| class | unit | power [W] (ride) | per seed [W] | fixed at that ride | difference [W] |",
             "|---|---|---|---|---|---|"]
    for cls, rows in own.items():
        for r in rows:
            f, v = r["fixed"], r.get("vs_fixed")
            seeds = ", ".join(f"{x['power_w']:.2f}" for x in r["per_seed"].values())
            ref = "-" if f is None else f"{f['unit']}: {f['power_w']:.2f} ({f['ride']:.2f})"
            diff = "-" if v is None else f"{v['mean']:+.2f} [{v['lo']:+.2f}, {v['hi']:+.2f}]"
            lines.append(f"| {cls} | {r['unit']} | {r['power_w']:.2f} ({r['ride']:.2f}) | {seeds} | {ref} | {diff} |")
    return lines


# The headings of the sections appended from the benchmarks' JSONs, in the order they come
EXTRA_HEADINGS = ("## Acceptance with every unit", "## A clairvoyant reference: a search that knows the road",
                  "## The front per road class", "## How noisy the ride a policy trains on is")


def extra_sections(out: Path) -> list[str]:
    """The report's sections from the JSONs in ``out`` of ``studies/front/preview_search.py``,
    ``studies/front/per_class.py``, ``benchmarks/ride_noise.py`` and ``benchmarks/ride_by_segment.py``."""
    return (every_unit_section(out / "every_unit.json") + preview_section(sorted(out.glob("preview_search*.json")))
            + per_class_section(sorted(out.glob("per_class*.json"))) + ride_noise_section(out / "ride_noise.json")
            + ride_by_segment_section(out / "ride_by_segment.json"))


def ride_noise_section(path: Path) -> list[str]:
    """The section on ``benchmarks/ride_noise.py`` (nothing without its JSON): per class, how far the episode
    ride the training reward weighs spreads over roads, and how many episodes tell two nearby rules apart."""
    path = Path(path)
    if not path.is_file():
        return []
    d = json.loads(path.read_text())
    lines = ["", EXTRA_HEADINGS[3], "",
             f"`{d['command']}`: the skyhook rule the residual policies start from (bypass 25 % open when hard) and "
             f"a neighbour (hard {d['neighbour_hard']:g}) on the same random roads at 10 m/s (seeds {d['seed']}+k, "
             "none of the study's), each episode's ride as the training reward weighs it: RMS body acceleration over "
             "the env's passive normaliser (on a mixed road one pair from its segments' mean roughness; *per "
             "segment*: each step over its own segment class's, `--ride segment`). Episodes to resolve the "
             "neighbour's difference at two standard errors: 8 s^2 / d^2 on independent roads, 4 s_d^2 / d^2 on the "
             "same roads.", "",
             *ride_noise_table(d["classes"])]
    lines += ["", "A PPO update of the study's recipe is 4,096 steps, about four episodes. Trained on class D roads, "
              "the class-specialised units get softer (1.018-1.019 times passive on the held-out D roads, the rule "
              "1.035); trained on mixed roads, where the ride spreads about six times as far, they ride rougher as "
              "they train, held to any of the rides tried (`--ride passive`, `pooled`, `segment` in the section "
              "above). That the spread is why is a hypothesis these figures allow, not one they prove: per segment "
              "the ride spreads further still (a smooth segment's steps carry the body's response to the rough one "
              "before it), and those units drifted as before."]
    return lines


def ride_noise_table(classes: dict) -> list[str]:
    """``benchmarks/ride_noise.py``'s figures per class (its ``measure``) as a markdown table."""
    lines = ["| class | roads | ride | sd of ride^2 | cv | neighbour - rule (ride^2) | its sd | episodes, "
             "independent roads | episodes, same roads |", "|---|---|---|---|---|---|---|---|---|"]
    for c, f in classes.items():
        lines.append(f"| {c} | {f['roads']} | {f['ride']:.3f} | {f['ride2_sd']:.4f} | {f['ride2_cv']:.3f} | "
                     f"{f['difference_mean']:+.4f} | {f['difference_sd']:.4f} | {f['episodes_unpaired']:.0f} | "
                     f"{f['episodes_paired']:.1f} |")
    return lines


def ride_by_segment_table(controllers: dict) -> list[str]:
    """``benchmarks/ride_by_segment.py``'s figures per controller (its ``measure``) as a markdown table."""
    lines = ["| controller | pooled | A | B | C | D |", "|---|---|---|---|---|---|"]
    for name, r in controllers.items():
        cells = [f"{r['by_class'][c]['ride']:.3f} ({100 * r['by_class'][c]['share']:.0f} %)" if c in r["by_class"]
                 else "-" for c in "ABCD"]
        lines.append(f"| {name} | {r['pooled']:.3f} | " + " | ".join(cells) + " |")
    return lines


def ride_by_segment_section(path: Path) -> list[str]:
    """The subsection on ``benchmarks/ride_by_segment.py`` (nothing without its JSON): per controller, the ride
    over the passive damper's on each segment class of mixed roads and that class's share of the acceleration
    energy."""
    path = Path(path)
    if not path.is_file():
        return []
    d = json.loads(path.read_text())
    lines = ["", "### Where on a mixed road the units ride rough", "",
             f"`{d['command']}`: {d['roads']} mixed roads at 10 m/s (seeds {d['seed']}+k, none of the study's), "
             "played step by step; per segment class the RMS body acceleration over the passive damper's on the "
             "same segments, with that class's share of the controller's acceleration energy, and pooled over the "
             "roads as the study measures ride. `best_model.zip` is a trial's kept checkpoint, "
             "`RHESSemiActive-v0.zip` its last.", "", *ride_by_segment_table(d["controllers"])]
    (base_name, base), *others = d["controllers"].items()
    d_share = base["by_class"].get("D", {}).get("share")

    def softer_on(r: dict) -> str:
        ok = [c for c in "ABCD" if c in r["by_class"] and c in base["by_class"]
              and r["by_class"][c]["ride"] < base["by_class"][c]["ride"]]
        return ", ".join(ok) or "none"

    softer = [f"{name}: {softer_on(r)}" for name, r in others]
    share = (f"Under the first row's {base_name}, class D segments carry {100 * d_share:.0f} % of the acceleration "
             "energy. " if d_share is not None else "")
    lines += ["", share + "The segment classes on which each controller rides softer than the rule: "
              + ("; ".join(softer) if softer else "none played") + "."]
    return lines


def rewrite_extra_sections(out: Path, report: Path) -> Path:
    """Render the appended sections of an existing report again from the JSONs in ``out``, the study's own part
    kept as it is: for a benchmark JSON added or re-made where the study's episodes (``<runs>/episodes.json``)
    are not at hand."""
    report = Path(report)
    if not report.is_file():
        raise FileNotFoundError(f"{report} does not exist; run the study first")
    text = report.read_text()
    cut = min((k for k in (text.find("\n" + h + "\n") for h in EXTRA_HEADINGS) if k >= 0), default=len(text))
    body = text[:cut].rstrip("\n") + "\n"
    report.write_text(body + "".join(line + "\n" for line in extra_sections(Path(out))))
    return report


def main(argv=None) -> int:
    """``python -m studies.front.report``: render docs/FRONT.md's appended sections again from the records in
    docs/front (the study's own part kept as it is). The study's trial code is gone (its finding is the recipe of
    ``train.py --ride-limit``); its records are data, and this page renders from them alone."""
    import argparse

    root = Path(__file__).resolve().parents[2]
    ap = argparse.ArgumentParser(description=main.__doc__)
    ap.add_argument("--out", default=str(root / "docs" / "front"), help="the records' folder (default docs/front)")
    ap.add_argument("--report", default=str(root / "docs" / "FRONT.md"), help="the page (default docs/FRONT.md)")
    args = ap.parse_args(argv)
    try:
        print(f"front: rewrote the appended sections of {rewrite_extra_sections(Path(args.out), Path(args.report))}")
    except FileNotFoundError as exc:
        ap.error(str(exc))
    return 0


if __name__ == "__main__":
    import sys

    sys.exit(main())
