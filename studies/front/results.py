"""The results page (docs/RESULTS.md) and the README's results table, rendered from the front study's pooled
records alone (docs/front/every_unit.json, which pools every round's units, and docs/front/records.json), so
the two pages cannot disagree with the records or with each other.

    python -m studies.front.results            # rewrites docs/RESULTS.md and the README's table

Every number here is read from those files; ``tests/test_docs.py`` fails when a page differs from what this
renders.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
POOLED = ROOT / "docs" / "front" / "every_unit.json"
RECORDS = ROOT / "docs" / "front" / "records.json"
RESULTS = ROOT / "docs" / "RESULTS.md"
FIGURE = ROOT / "docs" / "figures" / "results_power_ride.png"
README = ROOT / "README.md"
BEGIN, END = "<!-- results table: python -m studies.front.results -->", "<!-- end of results table -->"
IDS_BEGIN, IDS_END = "<!-- ids table: python -m studies.front.results -->", "<!-- end of ids table -->"
CLASSES = ("B", "C", "D", "mixed")
LEVELS = (1.0, 1.2)
# the records predate version stamps: the release whose changelog reports them (docs/front's last round)
RECORDS_VERSION = "0.5.0"
# learned units whose models ship (rl-zoo3 layout, every training seed): unit -> folder under agents/pretrained
SHIPPED = {
    "residual PPO class-specialised on C ride<=1.00 over the passive runs from lambda 1 dual on evaluations from "
    "skyhook-ADD lr 0.0001": "front/residual_ride_1.00_on_C_lam1_evaldual_passiveride_shadd_lr0.0001",
    "residual PPO class-specialised on mixed ride<=0.97 over the passive runs from lambda 1 dual on evaluations "
    "from skyhook-ADD 4 Hz lr 0.0001": "front/residual_ride_0.97_on_mixed_lam1_evaldual_passiveride_shadd4hz_lr0.0001",
    "residual PPO ride<=1.00": "front/residual_ride_1.00",
    "PPO ride<=1.20": "front/ride_1.20",
    "SAC ride<=1.20": "front/ride_1.20",
    "PPO ride<=1.30": "front/ride_1.30",
    "SAC ride<=1.30": "front/ride_1.30",
}


def _cell(p: dict | None) -> str:
    return "none rides so softly" if p is None else f"{p['power_w']:.2f} W ({p['ride']:.3f})"


def _diff(d: dict | None) -> str:
    return "" if d is None else f"{d['mean']:+.2f} W [{d['lo']:+.2f}, {d['hi']:+.2f}]"


def verdict(row: dict) -> str:
    """One verdict of a class and ride level: the best learned unit against the best fixed setting and the best
    rule riding at or below the level (paired on the held-out roads, 95 % interval over roads and seeds):
    above, level with (the interval holds 0) or below each."""
    rl = row.get("RL with these")
    against = [(name, key) for name, key, fam in (("fixed", "vs_fixed", "fixed"), ("rule", "vs_heuristic", "heuristic"))
               if row.get(fam) is not None]
    if rl is None:
        return "no learned unit rides so softly" if against else "nothing but the passive damper rides so softly"
    if not against:
        return "nothing but the passive damper rides so softly"
    words = []
    for name, key in against:
        d = rl[key]
        words.append(("above" if d["lo"] > 0 else "below" if d["hi"] < 0 else "level with") + f" the best {name}")
    text = ", ".join(words)
    if rl["ride"] > row["level"]:
        text += f"; rides {rl['ride']:.3f} held out, above the level"
    return text


def load() -> tuple[dict, dict, list]:
    pooled = json.loads(POOLED.read_text())
    records = json.loads(RECORDS.read_text())
    passive = {r["road_class"]: r for r in records if r["family"] == "passive" and r["set"] == "held_out"}
    return pooled, passive, records


def _roads(records: list) -> dict:
    """Per road set: its first seed and the roads a class (from the passive damper's records)."""
    out = {}
    for r in records:
        if r["family"] == "passive":
            d = out.setdefault(r["set"], {"first": min(r["road_seeds"]), "roads": {}})
            d["first"] = min(d["first"], min(r["road_seeds"]))
            d["roads"][r["road_class"]] = len(r["road_seeds"])
    return out


def rows(pooled: dict) -> list[dict]:
    out = []
    for cls in CLASSES:
        for row in pooled["comparison"][cls]:
            if row["level"] in LEVELS:
                out.append({"class": cls, **row})
    return out


def readme_table(pooled: dict, passive: dict) -> str:
    lines = [BEGIN, "",
             f"Power [W] (ride) on the held-out roads at {passive['C']['speed']:g} m/s, `RHESSemiActive-v0`; each "
             "family's best unit riding at or below the level on the selection roads; learned - best rule: paired, "
             f"95 % interval over roads and training seeds. Records of rhes-gym {RECORDS_VERSION}; all of it in "
             "[docs/RESULTS.md](docs/RESULTS.md).",
             "", "| class | ride <= | passive | best fixed | best rule | best learned | learned - best rule | verdict |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rows(pooled):
        rl = r.get("RL with these")
        p = passive[r["class"]]
        lines.append(f"| {r['class']} | {r['level']:.1f} | {p['mean_power_w']:.2f} W ({p['accel_vs_passive']:.2f}) | "
                     f"{_cell(r.get('fixed'))} | {_cell(r.get('heuristic'))} | {_cell(rl)} | "
                     f"{_diff(rl.get('vs_heuristic')) if rl else ''} | {verdict(r)} |")
    return "\n".join(lines + ["", END])


def results_page(pooled: dict, passive: dict, records: list) -> str:
    """docs/RESULTS.md: the protocol, one verdict per class and ride level with its interval, the units, the
    configuration, the version, the commands and the shipped models."""
    from rhes_gym.manual import _defaults

    env, sets = _defaults(), _roads(records)
    held, sel = sets["held_out"], sets["selection"]
    per_class = ", ".join(f"{n} {c}" for c, n in held["roads"].items())
    lines = ["# Results: power at a chosen ride", "",
             "How much power each kind of controller harvests on `RHESSemiActive-v0` (3 bar pre-charge, load and "
             "bypass) when its ride may be no rougher than a level: the RMS body acceleration at most that many "
             "times the passive damper's on the same roads. Generated from the records by "
             "`python -m studies.front.results`; the study behind them is the [front study report](FRONT.md).", "",
             "## Protocol", "",
             f"- **Roads**: ISO 8608 classes {', '.join(c for c in held['roads'] if c != 'mixed')} and mixed roads "
             f"({env['mixed_segment']:g} m segments of random classes), {env['speed']:g} m/s, "
             f"{env['episode_length']:g} m scored after a {env['warmup_distance']:g} m warm-up. Selection roads "
             f"(seeds {sel['first']:,} + k) pick each family's unit; held-out roads (seeds {held['first']:,} + k: "
             f"{per_class}) score it. No unit is trained or picked on a held-out road.",
             "- **Ride**: a unit's mean RMS body acceleration over the passive damper's on the same held-out "
             "roads.",
             "- **Families**: the passive damper; the fixed settings (a grid of loads and bypass openings); the "
             "rules (on/off skyhook and groundhook, the pressure rule, the mixed skyhook-ADD rule of Savaresi & "
             "Spelta 2007, each over a grid of hard and soft settings); learned units (SAC, PPO and residual "
             "policies on a rule, trained at ride limits with an episode-level Lagrange multiplier; each unit the "
             "seed mean of its training seeds).",
             "- **Intervals**: paired power differences on the same held-out roads, 95 % intervals of a two-level "
             "bootstrap over training seeds and roads.", "",
             "## Verdicts", "",
             "| class | ride <= | best fixed | best rule | best learned (seeds) | learned - best fixed | "
             "learned - best rule | verdict |", "|---|---|---|---|---|---|---|---|"]
    for r in rows(pooled):
        rl = r.get("RL with these")
        seeds = f" ({rl['seeds']})" if rl else ""
        lines.append(f"| {r['class']} | {r['level']:.1f} | {_cell(r.get('fixed'))} | {_cell(r.get('heuristic'))} | "
                     f"{_cell(rl)}{seeds} | {_diff(rl.get('vs_fixed')) if rl else ''} | "
                     f"{_diff(rl.get('vs_heuristic')) if rl else ''} | {verdict(r)} |")
    lines += ["", "The passive damper harvests nothing (it has no generator) and rides 1 by definition. Where no "
              "fixed setting or rule rides at or below a level, the verdict says so.", "", "## The units", "",
              "| class | ride <= | family | unit | shipped model |", "|---|---|---|---|---|"]
    for r in rows(pooled):
        for fam in ("fixed", "heuristic", "RL with these"):
            u = r.get(fam)
            if u is None:
                continue
            ship = SHIPPED.get(u["unit"], "")
            shipped = f"`agents/pretrained/{ship}`" if ship and (ROOT / "agents" / "pretrained" / ship).is_dir() else (
                "not shipped" if fam == "RL with these" else "")
            name = {"heuristic": "best rule", "RL with these": "best learned"}.get(fam, "best fixed")
            lines.append(f"| {r['class']} | {r['level']:.1f} | {name} | {u['unit']} | {shipped} |")
    lines += ["", "## Configuration, version and commands", "",
              f"- Records: `docs/front/every_unit.json` ({pooled['units']} learned units of {pooled['trials']} "
              "trials pooled with the study's own) and `docs/front/records.json`, made with rhes-gym "
              f"{RECORDS_VERSION} (these records predate the version stamp that records now carry).",
              "- Environment: `RHESSemiActive-v0` with `opening_exponent=3` (half of the bypass action covers "
              "openings 0-12.5 %) and `load_jump=\"resolve\"`, as the units were trained.",
              "- The pooled comparison (each round's command in its JSON, `docs/front/per_class*.json`):", "",
              "```bash", _today(pooled["command"]), "```", "",
              "- Play a shipped unit: `python -m rl_zoo3.enjoy --algo ppo --env RHESSemiActive-v0 -f "
              "agents/pretrained/front/<folder>` (the `[zoo]` extra), or score it with `python evaluate.py "
              "--model agents/pretrained/front/<folder>/ppo/RHESSemiActive-v0_1`.", ""]
    return "\n".join(lines)


def figure(pooled: dict, path: Path = FIGURE) -> Path:
    """Power against ride per class: at every ride level of the records, the best fixed setting, the best rule
    and the best learned unit riding at or below it (held-out power and ride)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    style = {"fixed": ("0.45", "s", "best fixed setting"), "heuristic": ("tab:red", "^", "best rule"),
             "RL with these": ("tab:blue", "o", "best learned unit")}
    fig, axes = plt.subplots(1, len(CLASSES), figsize=(3.3 * len(CLASSES), 3.2), squeeze=False)
    for ax, cls in zip(axes[0], CLASSES):
        for fam, (color, marker, label) in style.items():
            pts = sorted({(r[fam]["ride"], r[fam]["power_w"]) for r in pooled["comparison"][cls] if r.get(fam)})
            if pts:
                ax.plot(*zip(*pts), marker=marker, color=color, lw=1, ms=5, label=label)
        ax.axvline(1.0, color="k", lw=0.6, ls=":")
        ax.set_title(f"class {cls}" if cls != "mixed" else "mixed roads", fontsize=10)
        ax.set_xlabel("ride (RMS body accel. / passive)")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("power [W]")
    axes[0][0].legend(fontsize=7)
    fig.suptitle("RHESSemiActive-v0, held-out roads at 10 m/s: the most power at each ride", fontsize=10)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _today(command: str) -> str:
    """A record's command in today's spelling (the per-class benchmark became a study module)."""
    return command.replace("python benchmarks/front_per_class.py", "python -m studies.front.per_class")


def _fill(text: str, begin: str, end: str, block: str) -> str:
    if begin not in text or end not in text:
        raise ValueError(f"README.md has no block between {begin!r} and {end!r}")
    head, rest = text.split(begin, 1)
    return head + block + rest.split(end, 1)[1]


def render() -> tuple[str, str]:
    """(the results page, the README with its tables rendered: the ids, from the code, and the results)."""
    from rhes_gym.manual import ids_table

    pooled, passive, records = load()
    readme = _fill(README.read_text(), BEGIN, END, readme_table(pooled, passive))
    readme = _fill(readme, IDS_BEGIN, IDS_END, "\n".join([IDS_BEGIN, ids_table(), IDS_END]))
    return results_page(pooled, passive, records), readme


def main(argv=None) -> int:
    page, readme = render()
    RESULTS.write_text(page)
    README.write_text(readme)
    figure(load()[0])
    print(f"wrote {RESULTS}, {FIGURE} and the tables of {README}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
