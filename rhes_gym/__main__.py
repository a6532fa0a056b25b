"""Command line: ``python -m rhes_gym simulate ...`` (more subcommands: ``--help``)."""

from __future__ import annotations

import argparse
import json
import math
import sys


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

    params = RHESParams().replace(
        motor__displacement=args.displacement * 1e-6,
        accumulator__v0=args.accumulator * 1e-3,
        accumulator__p_precharge=args.precharge * 1e5,
    )
    road = Road.iso8608(args.road, args.length, seed=args.seed)
    tr = simulate(
        params, road, speed=args.speed, load=args.load, duration=args.duration, damper=args.damper,
        solver=args.solver, bypass=args.bypass, progress=not args.quiet,
    )  # fmt: skip
    summary = tr.summary()
    print(f"RHES {args.damper} on ISO class {args.road}, {args.length:g} m at {args.speed:g} m/s, "
          f"load {args.load:g} ohm, {args.solver} solver ({tr.wall_time_s:.2f} s wall)")
    print(_table([(k, f"{v:.6g}") for k, v in summary.items()], ("summary", "value")))
    print()
    print(ledger_table(tr.energy))
    if args.plot:
        from .render import four_panel

        four_panel(tr, title=f"class {args.road}, {args.speed:g} m/s, {args.load:g} ohm", path=args.plot)
        print(f"\nfigure written to {args.plot}")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump({"summary": summary, "energy": tr.energy, "stats": tr.stats}, fh, indent=2)
    return 0


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m rhes_gym", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)

    s = sub.add_parser("simulate", help="simulate one road and print the summary and the energy ledger")
    s.add_argument("--road", default="C", help="ISO 8608 class A-H (default C)")
    s.add_argument("--length", type=float, default=100.0, help="road length [m] (default 100)")
    s.add_argument("--seed", type=int, default=0, help="road seed (default 0)")
    s.add_argument("--speed", type=float, default=10.0, help="vehicle speed [m/s] (default 10)")
    s.add_argument("--load", type=_load, default=20.0, help="electrical load [ohm], or 'inf' (default 20)")
    s.add_argument("--duration", type=float, default=None, help="simulated time [s] (default: the whole road)")
    s.add_argument("--damper", choices=("rhes", "passive"), default="rhes")
    s.add_argument("--solver", choices=("reference", "fast"), default="fast")
    s.add_argument("--displacement", type=float, default=5.7, help="motor displacement [cc/rev] (default 5.7)")
    s.add_argument("--accumulator", type=float, default=0.63, help="accumulator capacity [L] (default 0.63)")
    s.add_argument("--precharge", type=float, default=20.0, help="accumulator pre-charge [bar abs] (default 20)")
    s.add_argument("--bypass", type=float, default=0.0, help="bypass opening 0-1 (default 0, the paper's system)")
    s.add_argument("--plot", default=None, help="save the four-panel figure (Figure 6 layout) here")
    s.add_argument("--json", default=None, help="write summary, ledger and solver statistics here")
    s.add_argument("--quiet", action="store_true", help="no progress bar")
    s.set_defaults(func=cmd_simulate)

    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
