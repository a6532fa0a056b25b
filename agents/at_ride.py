"""Score a controller at equal ride: the logic behind ``python evaluate.py --at-ride L``.

A controller that rides rougher harvests more, so power alone ranks nothing: this compares a model with what
each baseline family gives *at the same ride*. Per road class:

1. Every baseline (the fixed settings, the on/off skyhook and groundhook rules, the mixed skyhook-ADD rule,
   the pressure rule; ``agents.ride_limit.base_grid`` and the pressure rules of ``agents.controllers``) and the
   passive damper drive the *selection roads*; each family's pick is its member with the most power whose
   ride (mean RMS body acceleration over the passive damper's on those roads) is at most ``L``, or, where no
   member rides so softly, the one nearest above ``L`` (the table says so).
2. The picks, the passive damper and every model drive the *held-out roads*. A model given as several runs
   (its training seeds) is one unit: its figures are seed means, road by road.
3. Per pick, the paired power difference model - pick on the held-out roads with its 95 % interval (two-level
   bootstrap over the unit's seeds and the roads, ``agents.stats.two_level_difference``), and the model's ride
   with its interval (``two_level_ratio``).
4. At the model's own ride: a pick that rides softer than the model leaves it ride to spend, so each family
   is also read at the model's ride. The members of the family's Pareto front near the limit (found on the
   selection roads) drive the held-out roads too, and the family's power at the model's ride is read
   linearly between its two front members around that ride (``stats.front_difference``, the same
   bootstrap): what a member tuned between them would give, if the front is straight there. Where the two
   ride more than ``FRONT_GAP`` apart, a straight line would stand for members nobody measured, and the
   reading is the softer one's power (the staircase: the most a measured member gives at no rougher a
   ride). ``rules`` is the best rule family at that ride. A model above the rules there harvests more than
   the rules' grid gives at its ride; one level with them has bought its power with ride.

The roads are the front study's (``agents.seeds`` block ``front``: selection ``TRAIN_SEED + 50,000 + k``,
held-out ``HELD_OUT_SEED + 50,000 + k``), so the README's table and this command's are on the same roads. The
report (table, figure) is ``agents.reports.at_ride``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .controllers import RULE_NAMES, ControllerSpec
from .seeds import road_seed

ENV_ID = "RHESSemiActive-v0"
CLASSES = ("B", "C", "D", "mixed")
FAMILY_OF = {"FixedSetting": "fixed", **RULE_NAMES}  # a baseline's family by its factory
FAMILIES = ("fixed", "skyhook", "groundhook", "skyhook-ADD", "pressure")
RULE_FAMILIES = FAMILIES[1:]
SELECTION_ROADS = 8  # per class (mixed roads: twice as many, as on the held-out side)
# per class (mixed roads: twice as many). The acceptance reads "ride at most L, upper 95 % bound at most L + 0.01",
# so the interval's half-width must sit well inside 0.01: on 20 roads a class (40 mixed) it was 0.010-0.016 on C
# and mixed roads (a unit riding at L failed on its bound), on 100 (200) it is 0.003-0.008
# (docs/ride_limit/earlier/held_out_20/ROUND.md)
HELD_OUT_ROADS = 100
MAX_ROADS = 500  # per class, either side
SPEED = 10.0  # [m/s]
FRONT_WINDOW = 0.1  # [-] the rides around the limit whose front members also drive the held-out roads
FRONT_GAP = 0.06  # [-] the widest ride gap between two front members that a family's front is read across
_PLAYED: dict = {}  # the baselines' episodes played in this process (an Episode names its env, road and controller)


def baselines(action_inputs=("load", "bypass")) -> list[ControllerSpec]:
    """Every baseline the comparison picks from: the ride-limit recipe's bases and the pressure rules."""
    from .controllers import heuristic_grid
    from .ride_limit import base_grid

    mode = "+".join(action_inputs)
    return [*base_grid(action_inputs), *[s for s in heuristic_grid(mode) if s.factory == "PressureRule"]]


def roads(cls: str, n: int, held_out: bool) -> list[int]:
    """The seeds of ``n`` roads of class ``cls`` (mixed: ``2 n``) on the held-out or the selection side."""
    return [road_seed("front", k, held_out) for k in range(2 * n if cls == "mixed" else n)]


def model_runs(path) -> list[Path]:
    """The runs of one unit: ``path`` itself if it is a model or a run folder, or every run under it if it is a
    log folder in rl-baselines3-zoo's layout (``<path>/<algo>/<env_id>_<n>/``: its training seeds)."""
    p = Path(path)
    if not p.exists():
        raise FileNotFoundError(f"model path = {str(path)!r} does not exist")
    if p.is_file() or any(p.glob("*.zip")):
        return [p]
    runs = sorted(d for d in p.glob("*/*") if d.is_dir() and any(d.glob("*.zip")))
    if not runs:
        raise FileNotFoundError(f"model path = {str(path)!r} holds no model (.zip), run folder or zoo log folder")
    return runs


def unit_name(paths) -> str:
    """A unit's display name: the folder given (one path), or what the names of its runs share (``C_1.00`` of
    ``C_1.00_s0`` and ``C_1.00_s1``; else the folder they share), with their count."""
    import os
    import re

    if len(paths) == 1:
        return Path(paths[0]).resolve().name
    shared = re.sub(r"(_s|_)$", "", os.path.commonprefix([Path(p).resolve().name for p in paths]))
    if not shared:
        common = Path(os.path.commonpath([str(Path(p).resolve()) for p in paths]))
        shared = common.parent.name if common.name in ("ppo", "sac") else common.name
    return f"{shared} ({len(paths)} runs)"


def run(limit: float, units: list[list], env_id: str = ENV_ID, classes=None, selection_roads: int = SELECTION_ROADS,
        held_out_roads: int = HELD_OUT_ROADS, env_kwargs: dict | None = None, workers: int | None = None,
        progress: bool = True, seed: int = 0, names: list[str] | None = None) -> dict:
    """The comparison at ride ``limit`` (module docstring). ``units``: one list of model paths per unit (each a
    model, a run folder or a zoo log folder). Returns ``{"limit", "env_id", "env_kwargs", "classes", "rows",
    "points"}``: per class, ``rows`` (one per model and family pick, with the paired differences) and ``points``
    (every controller's held-out or selection figures, for the figure). ``env_kwargs`` go over the models' own
    env settings (which must agree) for every controller; ``names``: the units' display names (default
    ``unit_name``'s)."""
    import gymnasium as gym

    from rhes_gym.env import parse_road_classes

    from .harness import Episode, env_kwargs as kw_tuple
    from .multiplier import check_limit

    limit = check_limit(limit)
    check_roads("selection_roads", selection_roads)
    check_roads("held_out_roads", held_out_roads)
    classes = list(parse_road_classes(CLASSES if classes is None else classes))
    specs, kwargs, warmup = _units(units, names, env_id, env_kwargs, limit)
    probe = gym.make(env_id, **kwargs)
    action_inputs = probe.unwrapped.action_inputs
    probe.close()
    kw = kw_tuple(**kwargs)

    def episodes(spec_list, held_out, n):
        return [Episode(env_id, s, c, SPEED, seed, kw) for s in spec_list for c in classes
                for seed in roads(c, n, held_out)]

    def play(eps, desc):  # a baseline's episode is played once a process (a sweep scores several limits)
        from .harness import run_episodes

        todo = [e for e in eps if e not in _PLAYED]
        fresh = dict(zip(todo, run_episodes(todo, workers, progress, desc=desc))) if todo else {}
        _PLAYED.update({e: r for e, r in fresh.items() if e.controller.family != "rl"})
        return [fresh[e] if e in fresh else _PLAYED[e] for e in eps]

    # 1. every baseline on the selection roads
    sel_eps = episodes([ControllerSpec.passive(), *baselines(action_inputs)], False, selection_roads)
    sel = _tables(sel_eps, play(sel_eps, "at ride: selection roads"))
    picks = {c: _picks(sel[c], limit) for c in classes}
    fronts = {c: _front_members(sel[c], limit) for c in classes}
    # 2. the picks, each family's front, the passive damper, the models and their bases on the held-out roads
    bases = {name: b for name, seeds in specs if (b := base_of(seeds[0])) is not None}
    model_specs = [s for _, seeds in specs for s in seeds]
    common = {ControllerSpec.passive(), *bases.values(), *model_specs}
    needed = {c: common | {p["spec"] for p in picks[c].values()} | {m for f in fronts[c].values() for m in f}
              for c in classes}
    ordered = sorted(set().union(*needed.values()) - set(model_specs), key=lambda s: s.name) + model_specs
    held_eps = [e for e in episodes(ordered, True, held_out_roads) if e.controller in needed[e.road_class]]
    held = _tables(held_eps, play(held_eps, "at ride: held-out roads"))
    rng = np.random.default_rng(seed)
    out_rows, points = [], {}
    for c in classes:
        rows, points[c] = _class_rows(c, sel[c], held[c], picks[c], fronts[c], specs, bases, rng, warmup)
        out_rows += rows
    return {"limit": limit, "env_id": env_id, "env_kwargs": kwargs, "classes": classes,
            "selection_roads": selection_roads, "held_out_roads": held_out_roads, "front_window": FRONT_WINDOW,
            "front_gap": FRONT_GAP, "rows": out_rows, "points": points}


def check_roads(name: str, v) -> None:
    """Refuse a road count a class (``name``: the parameter or flag that gave it) outside [2, ``MAX_ROADS``]."""
    if isinstance(v, bool) or not isinstance(v, int) or not 2 <= v <= MAX_ROADS:
        raise ValueError(f"{name} = {v!r} is outside its valid range [2, {MAX_ROADS}]")


def _units(units, names, env_id: str, env_kwargs: dict | None,
           limit: float | None = None) -> tuple[list, dict, dict]:
    """Each unit's (display name, its runs' specs), checked against the env, the env kwargs every controller
    is scored with (the models' own settings, the bypass curve and the reward, which must agree, with the
    caller's over them), and each run's ``best_in_warmup`` from its run.yml (None where it does not say: a
    run of another recipe, or older than the record). A limit-conditioned unit (``agents.conditioned``) is
    asked ``limit``."""
    import gymnasium as gym

    import rhes_gym  # noqa: F401

    from .evaluation import honoured_kwargs
    from .models import check_model

    runs = [[r for p in unit for r in model_runs(p)] for unit in units]
    if names is not None and len(names) != len(units):
        raise ValueError(f"names = {names!r}: one a unit ({len(units)} units)")
    kwargs = dict(env_kwargs or {})
    found: dict = {}
    probe = gym.make(env_id, **kwargs)
    specs, warmup = [], {}
    for k, (given, unit) in enumerate(zip(units, runs)):
        seeds = []
        for r in unit:
            files = check_model(r, probe)
            seeds.append(files.spec(label=str(r), limit=limit))
            warmup[seeds[-1].name] = (files.config.get("ride_limit") or {}).get("best_in_warmup")
            found.setdefault(tuple(sorted(honoured_kwargs(files).items())), []).append(str(r))
        specs.append((names[k] if names else unit_name(given), seeds))
    probe.close()
    shown = [n for n, _ in specs]
    if len(set(shown)) < len(shown):
        raise ValueError(f"two units share a name ({shown}); give each unit's runs from its own folder")
    if len(found) > 1:
        listing = "; ".join(f"{dict(k) or 'the defaults'}: {', '.join(v)}" for k, v in found.items())
        raise ValueError(f"the models were trained with different env settings ({listing}); score them separately")
    return specs, ({**dict(next(iter(found))), **kwargs} if found else kwargs), warmup


def _class_rows(c: str, sel: dict, held: dict, picks: dict, fronts: dict, specs, bases: dict,
                rng, warmup: dict | None = None) -> tuple[list, dict]:
    """One class's rows (each family's pick, each model's base, each model with its paired differences, to the
    picks and to each family's front at the model's own ride) and the figure's points, from its selection and
    held-out tables; ``warmup``: each run's ``best_in_warmup`` by spec name (``_units``), into its seed's row."""
    warmup = warmup or {}
    from .stats import front_difference, front_indices, two_level_difference, two_level_ratio

    passive = held[ControllerSpec.passive().name]["accel"][0]
    points = {"selection": {n: _figures(v, sel[ControllerSpec.passive().name]["accel"][0]) for n, v in sel.items()},
              "held_out": {}, "fronts": {}}
    members = {fam: [(m.name, held[m.name]["accel"][0], held[m.name]["power"][0]) for m in specs_]
               for fam, specs_ in fronts.items()}
    for fam, ms in members.items():
        figs = [(float(a.mean() / passive.mean()), float(p.mean())) for _, a, p in ms]
        points["fronts"][fam] = [{"unit": ms[i][0], "ride": figs[i][0], "power_w": figs[i][1]}
                                 for i in front_indices(figs)]
    rows = []

    def baseline_row(kind, family, spec, within, **extra):
        v = held[spec.name]
        ride, lo, hi = two_level_ratio(v["accel"], passive, rng)
        power = float(np.mean(v["power"]))
        rows.append({"road_class": c, "kind": kind, "family": family, "unit": spec.name,
                     "within_limit_on_selection": within, **extra, "power_w": power, "ride": ride, "ride_lo": lo,
                     "ride_hi": hi, "seeds": 1})
        points["held_out"][spec.name] = {"family": FAMILY_OF[spec.factory], "power_w": power, "ride": ride}

    for fam, p in picks.items():
        if fam != "best rule":  # that one is one of the rule families' rows
            baseline_row("baseline", fam, p["spec"], p["within"], selection_ride=p["ride"])
    for name, seeds in specs:
        base = bases.get(name)
        if base is not None:
            baseline_row("base", f"base of {name}", base, True)
        acc = np.array([held[s.name]["accel"][0] for s in seeds])
        pw = np.array([held[s.name]["power"][0] for s in seeds])
        road_input = np.array([held[s.name]["road_power"][0] for s in seeds])
        ride, lo, hi = two_level_ratio(acc, passive, rng)
        row = {"road_class": c, "kind": "model", "family": "model", "unit": name, "seeds": len(seeds),
               "power_w": float(pw.mean()), "ride": ride, "ride_lo": lo, "ride_hi": hi,
               "harvest_share": float(pw.mean() / road_input.mean()),
               "per_seed": [{"run": s.label, "power_w": float(p_.mean()), "ride": float(a_.mean() / passive.mean()),
                             "best_in_warmup": warmup.get(s.name)} for s, p_, a_ in zip(seeds, pw, acc)], "vs": {}}
        against = {**picks, **({"its base": {"spec": base, "within": True}} if base is not None else {})}
        for fam, p in against.items():
            m, dlo, dhi = two_level_difference(pw, held[p["spec"].name]["power"], rng)
            row["vs"][fam] = {"against": p["spec"].name, "within_limit_on_selection": p["within"],
                              "mean": m, "lo": dlo, "hi": dhi}
        # at the model's own ride: each family's front there, and the rules' (the best rule family's there)
        own = {fam: front_difference(pw, acc, passive, ms, rng, max_gap=FRONT_GAP) for fam, ms in members.items()}
        rules = [(fam, d) for fam, d in own.items() if fam in RULE_FAMILIES and d is not None]
        best = max(rules, key=lambda f: f[1]["front_power_w"]) if rules else None
        own["rules"] = None if best is None else {**best[1], "family": best[0]}
        row["at_own_ride"] = own
        rows.append(row)
        points["held_out"][name] = {"family": "model", "power_w": row["power_w"], "ride": ride, "ride_lo": lo,
                                    "ride_hi": hi}
    points["held_out"]["passive damper"] = {"family": "passive", "power_w": 0.0, "ride": 1.0}
    # with several units, each one's paired power difference to each other (a limit-conditioned policy against
    # the units of one limit, a user's policy against a shipped one): two-level over both units' seeds and roads
    powers = {name: np.array([held[s.name]["power"][0] for s in seeds]) for name, seeds in specs}
    for row in rows:
        if row["kind"] == "model" and len(powers) > 1:
            row["vs_units"] = {}
            for other, pw in powers.items():
                if other != row["unit"]:
                    m, dlo, dhi = two_level_difference(powers[row["unit"]], pw, rng)
                    row["vs_units"][other] = {"mean": m, "lo": dlo, "hi": dhi, "ratio": float(
                        powers[row["unit"]].mean() / pw.mean()) if pw.mean() > 0 else None}
    return rows, points


def base_of(spec: ControllerSpec) -> ControllerSpec | None:
    """The baseline a residual model corrects (its ``config.yml``'s ``agents.residual.ResidualRule`` wrapper, or a
    limit-conditioned unit's base at the limit it is asked), or None for a model that acts alone."""
    from .models import model_files
    from .policies import env_wrappers

    for cls, kw in env_wrappers(model_files(spec.kwargs()["path"]).hyperparams):
        if cls.__name__ == "LimitConditioned":  # the base of the limit the unit is asked
            from .conditioned import base_index

            limit = spec.kwargs().get("limit", kw["limits"][0])
            kw = kw["bases"][base_index(sorted(kw["limits"]), limit)]
        if cls.__name__ in ("ResidualRule", "LimitConditioned"):
            kw = dict(kw)
            rule = kw.pop("rule", "SkyhookRule")
            kw.pop("scale", None)
            return ControllerSpec.fixed(**kw) if rule == "FixedSetting" else ControllerSpec.rule(rule, **kw)
    return None


def _tables(eps, recs) -> dict:
    """{class: {controller name: {"spec", "power", "accel", "road_power": (1 x roads) arrays}}} in road order."""
    out: dict = {}
    for e, r in zip(eps, recs):
        d = out.setdefault(e.road_class, {}).setdefault(e.controller.name, {"spec": e.controller, "power": [], "accel": [],
                                                                            "road_power": []})
        d["power"].append(r.mean_power_w)
        d["accel"].append(r.rms_body_accel_mps2)
        d["road_power"].append(r.road_power_w)
    for cls in out.values():
        for d in cls.values():
            for k in ("power", "accel", "road_power"):
                d[k] = np.array([d[k]])
    return out


def _figures(v: dict, passive_accel) -> dict:
    return {"family": FAMILY_OF.get(v["spec"].factory, "passive"), "power_w": float(v["power"].mean()),
            "ride": float(v["accel"].mean() / np.mean(passive_accel))}


def _family_figures(sel: dict) -> dict:
    """Each family's members on the selection roads with their figures: {family: [(table entry, ride, power)]}."""
    passive = sel[ControllerSpec.passive().name]["accel"][0]
    out = {}
    for fam in FAMILIES:
        members = [v for v in sel.values() if FAMILY_OF.get(v["spec"].factory) == fam]
        if members:
            out[fam] = [(v, float(v["accel"].mean() / passive.mean()), float(v["power"].mean())) for v in members]
    return out


def _front_members(sel: dict, limit: float) -> dict:
    """Each family's Pareto front on the selection roads near the limit: {family: [specs]}, the members whose ride
    is within ``FRONT_WINDOW`` of ``limit`` and the nearest one beyond each side (the members a front at a model's
    ride is read from, on the held-out roads)."""
    from .stats import front_indices

    out = {}
    for fam, fig in _family_figures(sel).items():
        front = front_indices([(ride, power) for _, ride, power in fig])
        near = [k for k, i in enumerate(front) if abs(fig[i][1] - limit) <= FRONT_WINDOW]
        if not near:  # the whole front on one side of the window: its member nearest the limit, and its neighbour
            near = [min(range(len(front)), key=lambda k: abs(fig[front[k]][1] - limit))]
        keep = range(max(near[0] - 1, 0), min(near[-1] + 2, len(front)))
        out[fam] = [fig[front[k]][0]["spec"] for k in keep]
    return out


def _picks(sel: dict, limit: float) -> dict:
    """Each family's pick on the selection roads: {family: {"spec", "ride", "power_w", "within"}}."""
    out = {}
    for fam, fig in _family_figures(sel).items():
        within = [f for f in fig if f[1] <= limit]
        v, ride, power = (max(within, key=lambda f: f[2]) if within
                          else min((f for f in fig), key=lambda f: f[1]))
        out[fam] = {"spec": v["spec"], "ride": ride, "power_w": power, "within": bool(within)}
    rules = [out[f] for f in RULE_FAMILIES if f in out]
    if rules:  # the best of the rules' picks, by the same choice
        within = [p for p in rules if p["within"]]
        out["best rule"] = max(within, key=lambda p: p["power_w"]) if within else min(rules, key=lambda p: p["ride"])
    return out
