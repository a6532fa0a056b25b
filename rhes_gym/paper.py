"""Section 4 of Zheng & Gao (2019) reproduced: road class, motor displacement, accumulator and load studies,
a sensitivity run with the paper's literal readings, and a pre-charge study beyond the paper.

Each Section 4 study drives one road (as the paper does) at 10 m/s over 100 m with the reference solver. The
paper's figures stand beside ours; where they exceed what the road can put into the car, the table says so.
"""

from __future__ import annotations

import json
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path

from .params import BAR, CC, LITRE, RHESParams
from .road import Road
from .simulate import simulate

SPEED = 10.0  # [m/s] Section 4
LENGTH = 100.0  # [m] Section 4
STUDY_SEED = 2019  # the one road of each study (same seed for every case)

# The paper's figures (Section 4.1-4.4): mean and peak regenerated power [W], mean damping force [kN]
PAPER = {
    ("road", "A"): (127.6, 136.1, None),
    ("road", "B"): (138.8, 157.6, None),
    ("road", "C"): (172.8, 209.9, None),
    ("road", "D"): (379.8, 519.8, None),
    ("motor", 5.0): (104.5, None, 2.84),
    ("motor", 8.0): (None, None, None),
    ("motor", 10.0): (257.6, None, None),
    ("motor", 12.0): (245.0, None, 1.74),
    ("accumulator", 0.40): (207.2, 694.9, 2.43),
    ("accumulator", 0.63): (227.5, 507.7, None),
    ("accumulator", 1.0): (248.2, 420.0, 2.77),
    ("load", 20.0): (227.5, None, 2.63),
    ("load", 35.0): (None, None, None),
    ("load", 50.0): (347.6, None, 2.05),
}
STUDIES = ("road", "motor", "accumulator", "load")
UNITS = {"road": "class", "motor": "cc/rev", "accumulator": "L", "load": "ohm"}


@dataclass(frozen=True)
class Case:
    """One simulation of a study: which study, the varied value, and everything else held."""

    study: str
    value: object
    road_class: str = "C"
    displacement_cc: float = 5.7
    accumulator_l: float = 0.63
    load_ohm: float = 20.0
    precharge_bar: float = 20.0
    literal_eq24: bool = False
    waviness: float = 2.0
    seed: int = STUDY_SEED

    def params(self) -> RHESParams:
        return RHESParams().replace(
            motor__displacement=self.displacement_cc * CC, accumulator__v0=self.accumulator_l * LITRE,
            accumulator__p_precharge=self.precharge_bar * BAR, motor__literal_eq24=self.literal_eq24,
        )

    def road(self, length: float) -> Road:
        return Road.iso8608(self.road_class, length, seed=self.seed, waviness=self.waviness)


def section4_cases() -> list[Case]:
    """The four studies of Section 4 with the paper's settings."""
    out = [Case("road", c, road_class=c) for c in "ABCD"]
    out += [Case("motor", cc, displacement_cc=cc) for cc in (5.0, 8.0, 10.0, 12.0)]
    out += [Case("accumulator", v, displacement_cc=8.0, accumulator_l=v) for v in (0.40, 0.63, 1.0)]
    out += [Case("load", r, displacement_cc=8.0, load_ohm=r) for r in (20.0, 35.0, 50.0)]
    return out


def run_case(case: Case, duration: float | None = None, solver: str = "reference", keep_trajectory=False):
    """Simulate a case; returns its record (and the trajectory if asked)."""
    length = LENGTH if duration is None else SPEED * duration
    road = case.road(length)
    t0 = time.perf_counter()
    tr = simulate(case.params(), road, SPEED, case.load_ohm, solver=solver, sample_interval=2e-3,
                  control_interval=0.01)
    s = tr.summary()
    paper = PAPER.get((case.study, case.value), (None, None, None))
    rec = {
        "study": case.study,
        "value": case.value,
        "road_class": case.road_class,
        "displacement_cc": case.displacement_cc,
        "accumulator_l": case.accumulator_l,
        "load_ohm": case.load_ohm,
        "precharge_bar": case.precharge_bar,
        "mean_power_w": s["mean_power_w"],
        "peak_power_w": s["peak_power_w"],
        "mean_abs_damping_force_n": s["mean_abs_damping_force_n"],
        "road_power_w": s["road_power_w"],
        "road_power_bound_w": s.get("road_power_bound_w"),
        "harvest_share": s["harvest_share"],
        "rms_body_accel_mps2": s["rms_body_accel_mps2"],
        "ledger_residual_rel": s["ledger_residual_rel"],
        "paper_mean_power_w": paper[0],
        "paper_peak_power_w": paper[1],
        "paper_mean_damping_force_n": None if paper[2] is None else 1e3 * paper[2],
        "solver": solver,
        "wall_time_s": time.perf_counter() - t0,
    }
    return (rec, tr) if keep_trajectory else rec


def _run(args):
    case, duration, solver = args
    return run_case(case, duration, solver, keep_trajectory=True)


def run_cases(cases, duration=None, solver="reference", jobs=2, progress=True, desc="cases"):
    """Run cases on ``jobs`` processes with a progress bar; returns [(record, trajectory)] in order."""
    items = [(c, duration, solver) for c in cases]
    if progress:
        from tqdm import tqdm
    else:
        def tqdm(it, **_):  # noqa: E306
            return it
    if jobs <= 1:
        return [r for r in tqdm(map(_run, items), total=len(items), desc=desc)]
    with ProcessPoolExecutor(jobs) as pool:
        return list(tqdm(pool.map(_run, items), total=len(items), desc=desc))


def _fmt(v, spec=".1f"):
    return "-" if v is None else format(v, spec)


def table(records) -> str:
    """The Section 4 table: ours beside the paper's."""
    head = (f"{'study':12s} {'value':>6s} | {'mean P':>8s} {'peak P':>8s} {'|F| N':>7s} {'P_road':>7s} {'bound':>7s} "
            f"{'share':>6s} | {'paper P':>8s} {'paper pk':>8s} {'paper F':>8s} | {'paper P / bound':>15s}")
    lines = [head, "-" * len(head)]
    for r in records:
        bound = r["road_power_bound_w"]
        ratio = None if (r["paper_mean_power_w"] is None or not bound) else r["paper_mean_power_w"] / bound
        lines.append(
            f"{r['study']:12s} {str(r['value']):>6s} | {r['mean_power_w']:8.2f} {r['peak_power_w']:8.1f} "
            f"{r['mean_abs_damping_force_n']:7.0f} {r['road_power_w']:7.2f} {_fmt(bound, '.2f'):>7s} "
            f"{r['harvest_share']:6.3f} | {_fmt(r['paper_mean_power_w']):>8s} {_fmt(r['paper_peak_power_w']):>8s} "
            f"{_fmt(r['paper_mean_damping_force_n'], '.0f'):>8s} | {_fmt(ratio, '.1f'):>15s}"
        )
    return "\n".join(lines)


def study_figure(study: str, pairs, path):
    """One figure per study in the layout of the paper's Figures 6-9 (road, response, force, power)."""
    from .render import four_panel

    if study == "road":
        return road_figure(pairs, path)
    labels = [f"{r['value']} {UNITS[study]}" for r, _ in pairs]
    four_panel([tr for _, tr in pairs], labels=labels, title=f"Section 4 study: {study}", path=path)


def road_figure(pairs, path):
    """The road-class study as the paper's Figure 6: one sub-figure (column) per class, each with the road
    profile, the suspension response, the damping force and the regenerated power against time; the power
    panel carries our mean and peak power beside the paper's, and the bound the road puts in."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n = len(pairs)
    fig, axes = plt.subplots(4, n, figsize=(4.2 * n, 9.0), sharex=True, squeeze=False)
    for col, (r, tr) in enumerate(pairs):
        d, ax = tr.data, axes[:, col]
        ax[0].plot(d["t"], d["w"] * 1e3, lw=0.7, color="0.3")
        ax[1].plot(d["t"], d["x_s"] * 1e3, lw=0.7, color="C0", label="body $x_s$")
        ax[1].plot(d["t"], d["x_us"] * 1e3, lw=0.5, color="C1", alpha=0.8, label="wheel $x_{us}$")
        ax[2].plot(d["t"], d["damping_force"] / 1e3, lw=0.5, color="C2")
        ax[3].plot(d["t"], d["power"], lw=0.5, color="C3")
        ax[3].set_ylim(0.0, 1.6 * float(max(d["power"])))  # room above the trace for the figures' box
        ax[0].set_title(f"({'abcdefgh'[col]}) class {r['value']}, {SPEED:g} m/s", fontsize=10)
        text = (f"mean {r['mean_power_w']:.2f} W, peak {r['peak_power_w']:.1f} W (here)\n"
                f"mean {_fmt(r['paper_mean_power_w'])} W, peak {_fmt(r['paper_peak_power_w'])} W (paper)\n"
                f"road input bound {r['road_power_bound_w']:.2f} W")
        ax[3].text(0.02, 0.97, text, transform=ax[3].transAxes, va="top", fontsize=7,
                   bbox={"facecolor": "white", "alpha": 0.85, "edgecolor": "0.7"})
        ax[3].set_xlabel("time [s]", fontsize=9)
        for a in ax:
            a.grid(alpha=0.3)
            a.tick_params(labelsize=8)
    for a, lab in zip(axes[:, 0], ("road $w$ [mm]", "displacement [mm]", "damping force [kN]", "power [W]")):
        a.set_ylabel(lab, fontsize=9)
    axes[1, 0].legend(fontsize=7, loc="upper right")
    fig.suptitle("Section 4.1: regenerated power on ISO roads A-D (reference solver; the paper's Figure 6 layout)",
                 fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return fig


def main_section4(out_dir: Path, json_path: Path | None, jobs: int = 2, duration: float | None = None):
    t0 = time.perf_counter()
    cases = section4_cases()
    results = run_cases(cases, duration, "reference", jobs, desc="Section 4 (reference solver)")
    records = [r for r, _ in results]
    print(table(records))
    out_dir.mkdir(parents=True, exist_ok=True)
    for study in STUDIES:
        pairs = [(r, tr) for r, tr in results if r["study"] == study]
        path = out_dir / f"section4_{study}.png"
        study_figure(study, pairs, path)
        print(f"figure: {path}")
    if json_path is not None:
        json_path.write_text(json.dumps(records, indent=1))
        print(f"json: {json_path}")
    print(f"run time {time.perf_counter() - t0:.0f} s")
    return records


def sensitivity_cases() -> list[Case]:
    """The paper's literal readings on the class C road: eq. (24) as printed, and eq. (2) with w_2 = 1.5."""
    base = dict(road_class="C", displacement_cc=5.7)
    return [
        Case("baseline", "corrected", **base),
        Case("eq24_literal", "eta_v counted twice", literal_eq24=True, **base),
        Case("waviness", "w2 = 1.5", waviness=1.5, **base),
        Case("both", "literal eq.24, w2 = 1.5", literal_eq24=True, waviness=1.5, **base),
    ]


def precharge_cases(precharges=(1.5, 3.0, 5.0, 10.0, 20.0), classes="BC", loads=(10.0, 20.0, 50.0)):
    """Beyond the paper: the pre-charge's effect on ride and harvest (5.7 cc, 0.63 L)."""
    return [
        Case("precharge", ppc, road_class=c, load_ohm=load, precharge_bar=ppc)
        for c in classes
        for load in loads
        for ppc in precharges
    ]


def passive_accel(road_class: str, duration: float | None = None, seed: int = STUDY_SEED) -> float:
    """RMS body acceleration [m/s^2] of the passive damper on a study road."""
    case = Case("passive", road_class, road_class=road_class, seed=seed)
    length = LENGTH if duration is None else SPEED * duration
    tr = simulate(case.params(), case.road(length), SPEED, 20.0, damper="passive", solver="reference")
    return tr.summary()["rms_body_accel_mps2"]


def peak_displacement_robustness(seeds=range(5), duration: float | None = None, jobs: int = 2, solver="fast"):
    """Does mean power peak at 10 cc (as the paper finds) on other road seeds? Returns {seed: {cc: W}}."""
    cases = [Case("motor", cc, displacement_cc=cc, seed=1000 + s) for s in seeds for cc in (5.0, 8.0, 10.0, 12.0)]
    results = run_cases(cases, duration, solver, jobs, desc="motor sweep over road seeds")
    out: dict = {}
    for (r, _), c in zip(results, cases):
        out.setdefault(c.seed, {})[c.value] = r["mean_power_w"]
    return out

