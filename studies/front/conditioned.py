"""One limit-conditioned policy against a unit a limit: ``python -m studies.front.conditioned --help``.

Trains, where missing, the units of ``train.py --ride-limit L1 ... Ln --road-classes K`` (one policy that takes
the limit as an input, ``agents.conditioned``; ``--seeds`` training seeds) and the sweep's units of one limit
each (``studies.front.sweep``'s run folders, ``--unit-seeds`` seeds), scores both at every limit with
``evaluate.py --at-ride``'s comparison on the class's held-out roads (``agents.at_ride``), and writes each
limit's comparison, the conditioned unit's paired power difference to that limit's unit, and the hypervolume of
each front against (ride = the largest limit + 0.1, 0 W): the conditioned unit's points at the limits, the
per-limit units', the best rule's at each limit (the same limits: like for like), and every held-out point of
the rules and of the fixed settings (denser: more points than limits, so a front read at the limits alone
covers less of it).

    python -m studies.front.conditioned --road-class C --limits 1.0 1.1 1.2 1.3 --seeds 3 \\
        --json docs/ride_limit/conditioned.json --ship agents/pretrained/ride_limit
    python -m studies.front.conditioned --road-class C --limits 1.0 1.2 --seeds 1 --unit-seeds 1 \\
        --timesteps 4000 --runs /tmp/cond        # a tiny run
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from agents.at_ride import HELD_OUT_ROADS, SELECTION_ROADS

from .sweep import ALGO, ENV_ID, machine, train_cell, unit_folder

WITHIN = 0.05  # the conditioned unit's power may fall this share below the per-limit unit's (the aim)
REF_MARGIN = 0.1  # [-] the hypervolume's reference ride above the largest limit: a unit a little above it counts


def cond_name(cls: str, limits) -> str:
    return f"{cls}_conditioned_{min(limits):.2f}-{max(limits):.2f}"


def train_conditioned(cls: str, limits, seed: int, runs: Path, timesteps: int | None, progress: bool,
                      hyperparams: dict | None = None) -> Path:
    """One training of ``train.py --ride-limit L1 ... Ln`` (skipped where its final model exists)."""
    from agents.training import train

    name = f"{cond_name(cls, limits)}_s{seed}"
    folder = runs / ALGO / name
    if (folder / f"{ENV_ID}.zip").is_file():
        return folder
    return train(ENV_ID, ALGO, timesteps, seed, None, runs, {"road_classes": cls}, hyperparams, progress=progress,
                 run_name=name, ride_limit=list(limits))


def summarise(cls: str, limits, results: list[dict]) -> dict:
    """Each limit's two units (power, ride, the paired difference) and each front's hypervolume."""
    from agents.at_ride import RULE_FAMILIES
    from agents.stats import hypervolume

    cond = cond_name(cls, limits)
    per_limit = []
    points = {"conditioned": [], "per-limit units": [], "best rule at each limit": [], "rules": {},
              "fixed settings": {}}
    for limit, res in zip(limits, results):
        rows = {r["unit"]: r for r in res["rows"] if r["kind"] == "model"}
        c, u = rows[cond], rows[unit_folder(cls, limit)]
        d = c["vs_units"][unit_folder(cls, limit)]
        per_limit.append({"limit": limit, "conditioned": {k: c[k] for k in ("power_w", "ride", "ride_lo", "ride_hi")},
                          "unit": {k: u[k] for k in ("power_w", "ride", "ride_lo", "ride_hi")},
                          "difference": d, "within_share": d["ratio"] is not None and d["ratio"] >= 1.0 - WITHIN,
                          "conditioned_vs_best_rule": c["vs"].get("best rule")})
        points["conditioned"].append((c["ride"], c["power_w"]))
        points["per-limit units"].append((u["ride"], u["power_w"]))
        held = res["points"][cls]["held_out"]
        best = held[c["vs"]["best rule"]["against"]]
        points["best rule at each limit"].append((best["ride"], best["power_w"]))
        for name, p in held.items():
            kind = "rules" if p["family"] in RULE_FAMILIES else "fixed settings" if p["family"] == "fixed" else None
            if kind is not None:
                points[kind][name] = (p["ride"], p["power_w"])
        for fam, members in res["points"][cls]["fronts"].items():
            kind = "rules" if fam in RULE_FAMILIES else "fixed settings" if fam == "fixed" else None
            for m in members if kind is not None else []:
                points[kind][m["unit"]] = (m["ride"], m["power_w"])
    ref = max(limits) + REF_MARGIN
    fronts = {k: (list(v.values()) if isinstance(v, dict) else v) for k, v in points.items()}
    return {"class": cls, "limits": list(limits), "ride_ref": ref, "per_limit": per_limit,
            "hypervolume_w": {k: hypervolume(v, ref) for k, v in fronts.items()},
            "points": {k: sorted(v) for k, v in fronts.items()}}


def markdown(summary: dict) -> str:
    cls = summary["class"]
    out = [f"### One policy for limits {min(summary['limits']):.2f}-{max(summary['limits']):.2f} on class {cls}", "",
           "| ride <= | conditioned: power (ride [95 %]) | one limit's unit: power (ride [95 %]) | conditioned - unit "
           "| conditioned / unit | within 5 % | conditioned - best rule |", "|---|---|---|---|---|---|---|"]
    for r in summary["per_limit"]:
        c, u, d, b = r["conditioned"], r["unit"], r["difference"], r["conditioned_vs_best_rule"]
        ratio = f"{d['ratio']:.3f}" if d["ratio"] is not None else "-"
        rule = f"{b['mean']:+.2f} W [{b['lo']:+.2f}, {b['hi']:+.2f}]" if b else "-"
        out.append(f"| {r['limit']:.2f} | {c['power_w']:.2f} W "
                   f"({c['ride']:.3f} [{c['ride_lo']:.3f}, {c['ride_hi']:.3f}]) "
                   f"| {u['power_w']:.2f} W ({u['ride']:.3f} [{u['ride_lo']:.3f}, {u['ride_hi']:.3f}]) "
                   f"| {d['mean']:+.2f} W [{d['lo']:+.2f}, {d['hi']:+.2f}] | {ratio} | "
                   f"{'yes' if r['within_share'] else 'no'} | {rule} |")
    hv = summary["hypervolume_w"]
    out += ["", f"Hypervolume against (ride {summary['ride_ref']:g}, 0 W), the area of the power/ride plane each front "
            "dominates [W]: " + ", ".join(f"{k} {v:.3f}" for k, v in hv.items()) + "."]
    return "\n".join(out)


def figure(summary: dict, path: Path) -> Path:
    """Power against ride: the conditioned unit at each limit (its ride interval), each limit's own unit, the
    best rule at each limit and every held-out member of the rules and fixed settings, the limits dotted."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5.6, 3.8))
    pts = summary["points"]
    for key, color, marker in (("rules", "tab:red", "."), ("fixed settings", "0.6", ".")):
        if pts[key]:
            ax.plot(*zip(*pts[key]), ls="none", marker=marker, color=color, ms=5, alpha=0.6, label=f"{key} (held-out)")
    ax.plot(*zip(*pts["best rule at each limit"]), marker="^", color="tab:red", ls="--", lw=0.8,
            label="best rule at each limit")
    ax.plot(*zip(*pts["per-limit units"]), marker="s", color="tab:green", ls="--", lw=0.8, label="one unit a limit")
    rows = summary["per_limit"]
    c = [(r["conditioned"]["ride"], r["conditioned"]["power_w"], r["conditioned"]["ride_lo"], r["conditioned"]["ride_hi"])
         for r in rows]
    ax.errorbar([p[0] for p in c], [p[1] for p in c], xerr=[[p[0] - p[2] for p in c], [p[3] - p[0] for p in c]],
                color="tab:blue", marker="o", lw=1.2, capsize=3, label="one conditioned policy")
    for r in rows:
        ax.axvline(r["limit"], color="k", lw=0.5, ls=":")
    lo = min(summary["limits"]) - 0.1
    ax.set_xlim(lo, summary["ride_ref"])
    ax.set_ylim(0, None)
    ax.set_xlabel("ride (RMS body accel. / passive)")
    ax.set_ylabel("power [W]")
    ax.set_title(f"train.py --ride-limit {' '.join(f'{v:g}' for v in summary['limits'])} on class "
                 f"{summary['class']}\nheld-out roads, 10 m/s; limits dotted", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--road-class", default="C", help="the class trained and scored on (default C)")
    ap.add_argument("--limits", type=float, nargs="+", default=[1.0, 1.1, 1.2, 1.3], help="default 1.0 1.1 1.2 1.3")
    ap.add_argument("--seeds", type=int, default=3, help="training seeds of the conditioned unit (default 3)")
    ap.add_argument("--unit-seeds", type=int, default=5, help="training seeds of each limit's unit (default 5)")
    ap.add_argument("--runs", default="runs/ride_limit", help="the run folders (default runs/ride_limit)")
    ap.add_argument("--timesteps", type=int, default=None, help="env steps a run (default: the recipe's)")
    ap.add_argument("--held-out", type=int, default=HELD_OUT_ROADS, help=f"held-out roads (default {HELD_OUT_ROADS})")
    ap.add_argument("--selection", type=int, default=SELECTION_ROADS,
                    help=f"selection roads (default {SELECTION_ROADS})")
    ap.add_argument("--json", default=None, metavar="PATH", help="write the comparison here")
    ap.add_argument("--ship", default=None, metavar="DEST", help="ship the conditioned unit under DEST (zoo layout)")
    ap.add_argument("--no-progress", action="store_true")
    args = ap.parse_args(argv)
    from agents import at_ride
    from agents.conditioned import check_limits

    progress = not args.no_progress
    try:
        limits = check_limits(args.limits)
        for name in ("seeds", "unit_seeds"):
            if not 1 <= getattr(args, name) <= 20:
                raise ValueError(f"{name} = {getattr(args, name)!r} is outside its valid range [1, 20]")
        cls, runs = args.road_class, Path(args.runs)
        t0 = time.time()
        cond_runs = [train_conditioned(cls, limits, s, runs, args.timesteps, progress) for s in range(args.seeds)]
        units = {lim: [train_cell(cls, lim, s, runs, args.timesteps, progress) for s in range(args.unit_seeds)]
                 for lim in limits}
        train_s = time.time() - t0
        results = []
        for lim in limits:
            print(f"conditioned: scoring at ride {lim:g}", flush=True)
            results.append(at_ride.run(lim, [units[lim], cond_runs], ENV_ID, [cls], args.selection, args.held_out,
                                       progress=progress, names=[unit_folder(cls, lim), cond_name(cls, limits)]))
    except (ValueError, FileNotFoundError) as exc:
        print(f"conditioned: error: {exc}", file=sys.stderr)
        return 2
    summary = summarise(cls, limits, results)
    print(markdown(summary))
    if args.json:
        import rhes_gym

        command = "python -m studies.front.conditioned " + " ".join(argv if argv is not None else sys.argv[1:])
        wall = [_wall(r) for r in cond_runs]
        path = Path(args.json)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps({"command": command, "version": rhes_gym.__version__,
                                    "date": time.strftime("%Y-%m-%d"), "machine": machine(), "train_s": wall,
                                    "summary": summary, "cells": results}, indent=1, default=str))
        print(f"wrote {path} (training of what was missing: {train_s:.0f} s)")
    if args.ship:
        from agents.ship import ship

        for s, r in enumerate(cond_runs):
            print(f"shipped {ship(r, dest_root=Path(args.ship) / cond_name(cls, limits), exp_id=s + 1)}")
    return 0


def _wall(run_dir: Path) -> float | None:
    import yaml

    path = run_dir / ENV_ID / "run.yml"
    return yaml.safe_load(path.read_text()).get("wall_time_s") if path.is_file() else None


if __name__ == "__main__":
    sys.exit(main())
