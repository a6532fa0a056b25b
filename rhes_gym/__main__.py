"""Command line: ``python -m rhes_gym simulate ...`` (more subcommands: ``--help``)."""

from __future__ import annotations

import argparse
import json
import math
import sys
import time

from . import validation as V
from .params import BAR, CC, LITRE


def _load(value: str) -> float:
    if value.lower() in ("inf", "open"):
        return math.inf
    return float(value)


def _table(rows, headers) -> str:
    widths = [max(len(str(h)), *(len(str(r[i])) for r in rows)) for i, h in enumerate(headers)]
    line = "  ".join(str(h).ljust(w) for h, w in zip(headers, widths))
    sep = "  ".join("-" * w for w in widths)
    body = "\n".join("  ".join(str(c).ljust(w) for c, w in zip(r, widths)) for r in rows)
    return f"{line}\n{sep}\n{body}"


def ledger_table(energy: dict) -> str:
    """The energy ledger as a text table: road work, regenerated, each loss, each stored change, residual."""
    road = energy["road_work"]
    rows = []
    for k, v in energy.items():
        share = f"{100 * v / road:8.3f} %" if road else ""
        rows.append((k, f"{v:14.6f}", share))
    return _table(rows, ("ledger term", "energy [J]", "of road work"))


def cmd_simulate(args) -> int:
    from .params import RHESParams
    from .road import Road
    from .simulate import simulate

    for name in ("plot", "json"):  # before the run, not after it
        if getattr(args, name):
            V.output_path(f"--{name}", getattr(args, name))
    params = RHESParams().replace(
        motor__displacement=args.displacement * CC,
        accumulator__v0=args.accumulator * LITRE,
        accumulator__p_precharge=args.precharge * BAR,
    )
    road = Road.from_csv(args.profile) if args.profile else Road.iso8608(args.road, args.length, seed=args.seed)
    tr = simulate(
        params, road, speed=args.speed, load=args.load, duration=args.duration, damper=args.damper,
        solver=args.solver, bypass=args.bypass, progress=not args.quiet,
    )
    summary = tr.summary()
    where = f"profile {args.profile} ({road.length:g} m)" if args.profile else f"ISO class {args.road}, {args.length:g} m"
    print(f"RHES {args.damper} on {where} at {args.speed:g} m/s, "
          f"load {args.load:g} ohm, {args.solver} solver ({tr.wall_time_s:.2f} s wall)")
    print(_table([(k, f"{v:.6g}") for k, v in summary.items()], ("summary", "value")))
    print()
    print(ledger_table(tr.energy))
    if args.plot:
        from .render import four_panel

        four_panel(tr, title=f"{where}, {args.speed:g} m/s, {args.load:g} ohm", path=args.plot)
        print(f"\nfigure written to {args.plot}")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump({"summary": summary, "energy": tr.energy, "stats": tr.stats}, fh, indent=2)
    return 0


def _check_duration(args):
    if args.duration is not None:
        V.number("--duration", args.duration, 0.0, 1e4, "s", lo_open=True)
    if getattr(args, "json", None):
        V.output_path("--json", args.json)


def cmd_paper(args) -> int:
    from pathlib import Path

    from . import paper

    _check_duration(args)
    records = paper.main_section4(Path(args.out), Path(args.json) if args.json else None, args.jobs, args.duration)
    by = {(r["study"], r["value"]): r for r in records}
    classes = [by[("road", c)]["mean_power_w"] for c in "ABCD"]
    print("\ntrends: power ratio between consecutive road classes "
          + ", ".join(f"{b / a:.2f}" for a, b in zip(classes, classes[1:])))
    motor = {cc: by[("motor", cc)]["mean_power_w"] for cc in (5.0, 8.0, 10.0, 12.0)}
    print(f"  motor sweep peaks at {max(motor, key=motor.get):g} cc (paper: 10 cc)")
    if args.seeds:
        t0 = time.perf_counter()
        rob = paper.peak_displacement_robustness(range(args.seeds), args.duration, args.jobs)
        peaks = {seed: max(v, key=v.get) for seed, v in rob.items()}
        print(f"  over {args.seeds} other road seeds (fast solver) the motor sweep peaks at: "
              + ", ".join(f"{p:g} cc" for p in peaks.values()) + f" ({time.perf_counter() - t0:.0f} s)")
    return 0


def cmd_sensitivity(args) -> int:
    from . import paper

    _check_duration(args)
    t0 = time.perf_counter()
    results = paper.run_cases(paper.sensitivity_cases(), args.duration, "reference", args.jobs,
                              desc="sensitivity (reference solver)")
    base = results[0][0]
    print(f"{'reading':14s} {'':28s} {'mean P [W]':>10s} {'vs base':>8s} {'|F| [N]':>8s} {'P_road [W]':>10s}")
    for r, _ in results:
        print(f"{r['study']:14s} {str(r['value']):28s} {r['mean_power_w']:10.2f} "
              f"{100 * (r['mean_power_w'] / base['mean_power_w'] - 1):+7.1f}% {r['mean_abs_damping_force_n']:8.0f} "
              f"{r['road_power_w']:10.2f}")
    print(f"run time {time.perf_counter() - t0:.0f} s")
    return 0


def cmd_precharge(args) -> int:
    from . import paper

    _check_duration(args)
    t0 = time.perf_counter()
    cases = paper.precharge_cases()
    results = paper.run_cases(cases, args.duration, args.solver, args.jobs, desc=f"pre-charge ({args.solver} solver)")
    passive = {c: paper.passive_accel(c, args.duration) for c in "BC"}
    print(f"{'class':5s} {'load':>5s} {'P_pc bar':>8s} {'mean P [W]':>10s} {'share':>6s} {'a/a_passive':>11s} "
          f"{'max P_m bar':>11s} {'max V_acf cc':>12s}")
    for r, tr in results:
        print(f"{r['road_class']:5s} {r['load_ohm']:5.0f} {r['precharge_bar']:8.1f} {r['mean_power_w']:10.2f} "
              f"{r['harvest_share']:6.3f} {r['rms_body_accel_mps2'] / passive[r['road_class']]:11.2f} "
              f"{tr.p_m.max() / BAR:11.1f} {tr.v_acf.max() / CC:12.1f}")
    print("passive damper RMS body acceleration: " + ", ".join(f"class {c} {a:.3f} m/s^2" for c, a in passive.items()))
    print(f"run time {time.perf_counter() - t0:.0f} s")
    return 0


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m rhes_gym", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)

    s = sub.add_parser("simulate", help="simulate one road and print the summary and the energy ledger")
    s.add_argument("--road", default="C", help="ISO 8608 class A-H (default C)")
    s.add_argument("--length", type=float, default=100.0, help="road length [m] (default 100)")
    s.add_argument("--seed", type=int, default=0, help="road seed (default 0)")
    s.add_argument("--profile", default=None, metavar="CSV",
                   help="a measured road instead: a CSV of position [m] and height [m] columns (Road.from_csv)")
    s.add_argument("--speed", type=float, default=10.0, help="vehicle speed [m/s] (default 10)")
    s.add_argument("--load", type=_load, default=20.0, help="electrical load [ohm], or 'inf' (default 20)")
    s.add_argument("--duration", type=float, default=None, help="simulated time [s] (default: the whole road)")
    s.add_argument("--damper", choices=("rhes", "passive"), default="rhes")
    s.add_argument("--solver", choices=("reference", "fast"), default="fast",
                   help="fast: compiled RODAS4 within its accuracy budget (default); reference: scipy Radau, rtol 1e-9")
    s.add_argument("--displacement", type=float, default=5.7, help="motor displacement [cc/rev] (default 5.7)")
    s.add_argument("--accumulator", type=float, default=0.63, help="accumulator capacity [L] (default 0.63)")
    s.add_argument("--precharge", type=float, default=20.0, help="accumulator pre-charge [bar abs] (default 20)")
    s.add_argument("--bypass", type=float, default=0.0, help="bypass opening 0-1 (default 0, the paper's system)")
    s.add_argument("--plot", default=None, help="save the four-panel figure (Figure 6 layout) here")
    s.add_argument("--json", default=None, help="write summary, ledger and solver statistics here")
    s.add_argument("--quiet", action="store_true", help="no progress bar")
    s.set_defaults(func=cmd_simulate)

    pa = sub.add_parser("paper", help="reproduce the four studies of Section 4 (reference solver, both cores)")
    pa.add_argument("--json", default=None, help="write one record per case here")
    pa.add_argument("--out", default="paper_out", help="folder for the figures (default paper_out)")
    pa.add_argument("--jobs", type=int, default=2, help="worker processes (default 2)")
    pa.add_argument("--duration", type=float, default=None, help="shorten every run to this many seconds")
    pa.add_argument("--seeds", type=int, default=0, help="also check the 10 cc peak on this many other road seeds")
    pa.set_defaults(func=cmd_paper)

    se = sub.add_parser("sensitivity", help="the paper's literal readings: eq. 24 as printed, eq. 2 with w2 = 1.5")
    se.add_argument("--jobs", type=int, default=2)
    se.add_argument("--duration", type=float, default=None)
    se.set_defaults(func=cmd_sensitivity)

    pc = sub.add_parser("precharge", help="beyond the paper: pre-charge 1.5-20 bar against ride and harvest")
    pc.add_argument("--jobs", type=int, default=2)
    pc.add_argument("--duration", type=float, default=None)
    pc.add_argument("--solver", choices=("reference", "fast"), default="fast", help="(default fast)")
    pc.set_defaults(func=cmd_precharge)

    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
