"""A clairvoyant reference for the learned front: how much a controller that knows the road and the model
ahead could harvest at the passive damper's ride.

    python -m studies.front.preview_search [--classes C] [--roads 20] [--horizon 30] [--lams 8 9 10]
                                        [--loads 50 200 500] [--bypass 0 0.005 0.02 0.05 0.1 0.3 1]
                                        [--bases sky:0.25/1] [--base-load 200] [--credit 0] [--threads 2]
                                        [--check] [--json docs/front/preview_search.json]

Issue 13's target asks for 10 % of the road's input power at a ride no worse than the passive damper's on
class C, or a bound with numbers where the physics does not allow it. This script plays a receding-horizon
search with **perfect preview** on ``RHESSemiActive-v0``'s physical system: at every 10 ms control step it
copies the car's whole state (the model's, the solver's step size, the ledger's, the held commands) into one
car of a batched env per candidate, and each candidate plays its first step at one setting (``--loads`` x
``--bypass``, and the base rule's own two settings) and the rest of ``--horizon`` steps under a base rule
(``--bases``: on/off skyhook on the bypass, or ``hold`` the first setting), on the true road. It applies the
first step of the candidate with the most

    dt * sum over the horizon of (P_k - lam * a_k^2)  +  credit * (change of the RHES's internal energy)

(P_k the step's regenerated power [W], a_k its RMS body acceleration [m/s^2], the internal energy the
accumulator gas, the shaft and the inductor hold [J]). The episode's mean of ``a_k^2`` is the square of its
RMS acceleration, so ``lam`` [W s^4/m^2] is the Lagrange multiplier of an episode-level ride limit: each
``--lams`` value gives one point of the search's power/comfort front, read off as the front study reads
every family's. The default ``credit`` 0 scores the search by the same mean regenerated power as every
family of the study; the energy each episode draws from the RHES's stores is reported beside it.

What it is, and what it is not: the search sees the road and the model perfectly (no causal controller can),
but it tries a finite set of settings over a short horizon, so it is an achievable point of the hardware, not
a proof that nothing harvests more: a reference, not a strict upper bound. Its result depends on the horizon
(docs/FRONT.md gives both figures measured).

The roads are the front study's held-out roads (``agents.harness.HELD_OUT_SEED`` series, read from
docs/front/records.json), so every figure pairs with the study's records road by road. ``--check`` first
replays one fixed setting through the state-copying machinery and compares it with that setting's record.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]  # the repository (run as python -m studies.front.<name> from it)


from agents.stats import ci95, paired  # noqa: E402

ENV_ID = "RHESSemiActive-v0"
# the front study's env, whose records this search is held against: every episode integrated a load jump's
# electrical transient (load_jump="resolve"), as rhes-gym did by default before 0.5.0
ENV_KWARGS = {"load_jump": "resolve"}
RECORDS = ROOT / "docs" / "front" / "records.json"
ROW_ARRAYS = ("X", "Q", "LQ", "L0", "CMD", "LAST", "US", "SC", "ST", "ES", "OBS", "INFO")


class PreviewController:
    """The receding-horizon search, on the cars of one batched env: one car per candidate (a first-step
    setting, then a base rule or the setting held for the rest of the horizon)."""

    def __init__(self, settings: list[tuple[float, float]], bases: list[str], horizon: int, threads: int,
                 base_load: float = 200.0):
        import gymnasium as gym

        import rhes_gym  # noqa: F401  (registers the ids)
        from rhes_gym.baselines import SkyhookRule, action_for

        if horizon < 1:
            raise ValueError(f"horizon = {horizon!r} must be at least 1 control step")
        if not settings:
            raise ValueError("settings is empty; give at least one (load [ohm], bypass opening [0-1])")
        rules = {}
        for b in bases:
            if b != "hold":
                rules[b] = parse_base(b)
        # a candidate: its first step's setting, then its base plays the rest of the horizon
        self.candidates = [(lo, bp, b) for b in bases for lo, bp in settings]
        self.horizon = int(horizon)
        n = len(self.candidates)
        self.venv = gym.make_vec(ENV_ID, num_envs=n, vectorization_mode="vector_entry_point", num_threads=threads,
                                 **ENV_KWARGS)
        self.env = self.venv.unwrapped
        proto = self.env.proto
        self.actions = np.array([action_for(proto, load=lo, bypass=bp) for lo, bp, _ in self.candidates],
                                dtype=np.float64)
        self.groups = []  # (cars of a rule base, the rule)
        for b, (hard, soft) in rules.items():
            cars = np.array([i for i, c in enumerate(self.candidates) if c[2] == b], dtype=np.int64)
            rule = SkyhookRule(proto, hard_load=base_load, soft_load=base_load, hard_bypass=hard, soft_bypass=soft)
            self.groups.append((cars, rule))
        from rhes_gym import model as M

        self._stored = np.zeros(M.N_STORED)

    def _rollout_actions(self) -> np.ndarray:
        """The actions after a candidate's first step, one row per car (``Cars.step`` reads car i's row i): its
        base rule's on the car's observation, or held."""
        acts = self.actions.copy()
        obs = self.env.cars.OBS
        for cars, rule in self.groups:
            acts[cars] = rule.predict(obs[cars])[0]
        return acts

    def _rows(self, i: int) -> dict:
        cars = self.env.cars
        return {name: getattr(cars, name)[i].copy() for name in ROW_ARRAYS}

    def _broadcast(self, rows: dict) -> None:
        cars = self.env.cars
        for name, row in rows.items():
            getattr(cars, name)[:] = row

    def internal_energy(self, x: np.ndarray) -> np.ndarray:
        """The energy [J] held inside the RHES (accumulator gas, shaft, inductor: model.stored_energy) of each
        state row of ``x``: what a controller can turn into power later without the road."""
        from rhes_gym import model as M

        p, out = self.env.cars.P[0], self._stored  # every car has the one env's parameters
        x = np.atleast_2d(x)
        e = np.empty(x.shape[0])
        for k in range(x.shape[0]):
            M.stored_energy(x[k], 0.0, p, out)
            e[k] = out[M.S_GAS] + out[M.S_SHAFT] + out[M.S_INDUCTOR]
        return e

    def play(self, road_class: str, seed: int, lam: float, speed: float = 10.0, credit: float = 0.0) -> dict:
        """One episode on the road of (class, seed) at ``speed`` [m/s]: per-step power [W], RMS body
        acceleration [m/s^2], road input power [W], the index of the candidate applied and its action (the
        episode is a plain env's: these actions replayed from ``reset(seed)`` give it again), and the RHES's
        internal energy [J] at the start and the end. Each rollout's score is its energy
        ``dt * sum(P_k - lam a_k^2)`` plus ``credit`` times the change of the internal energy over the horizon:
        without it a short horizon can reward draining the accumulator and the shaft (power now, paid for
        later). A rollout that ends the episode early (an impact, a solver failure) is never chosen."""
        from rhes_gym import layout as E

        if not (math.isfinite(lam) and lam >= 0.0):
            raise ValueError(f"lam = {lam!r} must be finite and >= 0 [W s^4/m^2] (the ride multiplier)")
        if not (math.isfinite(credit) and 0.0 <= credit <= 1.0):
            raise ValueError(f"credit = {credit!r} must be in [0, 1] (the value of 1 J stored inside the RHES)")
        n = len(self.candidates)
        self.venv.reset(seed=[seed] * n, options={"road_class": road_class, "speed": speed})
        cars = self.env.cars
        every = cars.all_cars
        power, acc, road, chosen = [], [], [], []
        state = self._rows(0)
        dt = self.env.proto.dt
        e_start = float(self.internal_energy(state["X"])[0])
        while True:
            self._broadcast(state)
            e0 = float(self.internal_energy(state["X"])[0]) if credit else 0.0
            cars.step(every, self.actions)
            first = {name: getattr(cars, name).copy() for name in ROW_ARRAYS}
            score = cars.INFO[:, E.I_POWER] - lam * cars.INFO[:, E.I_ACC_RMS] ** 2
            alive = cars.SC[:, E.SC_DONE] == 0.0
            for _ in range(1, self.horizon):
                if not alive.any():
                    break
                live = np.flatnonzero(alive)
                cars.step(live, self._rollout_actions())
                score[live] += cars.INFO[live, E.I_POWER] - lam * cars.INFO[live, E.I_ACC_RMS] ** 2
                alive[live] = cars.SC[live, E.SC_DONE] == 0.0
            score *= dt
            if credit:
                score += credit * (self.internal_energy(cars.X) - e0)
            if not np.isfinite(score).all():
                raise FloatingPointError(f"non-finite score on road {road_class} {seed} at step {len(power)}")
            score[cars.INFO[:, E.I_CODE] != E.T_NONE] = -np.inf  # a rollout that ended the episode early
            if not np.isfinite(score).any():
                raise RuntimeError(f"every candidate's rollout ended the episode on road {road_class} {seed} at "
                                   f"step {len(power)}")
            j = int(np.argmax(score))
            row = first["INFO"][j]
            if row[E.I_CODE] != E.T_NONE:
                raise RuntimeError(f"candidate {self.candidates[j]} terminated the episode on road {road_class} "
                                   f"{seed} (code {int(row[E.I_CODE])})")
            power.append(row[E.I_POWER])
            acc.append(row[E.I_ACC_RMS])
            road.append(row[E.I_PROAD])
            chosen.append(j)
            state = {name: first[name][j].copy() for name in ROW_ARRAYS}
            if row[E.I_TRUNC] > 0.0:
                break
        chosen = np.array(chosen, dtype=np.int64)
        e_end = float(self.internal_energy(state["X"])[0])
        return {"power": np.array(power), "acc": np.array(acc), "road": np.array(road), "chosen": chosen,
                "actions": self.actions[chosen], "internal_energy_j": (e_start, e_end)}


def parse_base(text: str) -> tuple[float, float]:
    """``"sky:H/S"``: on/off skyhook on the bypass, opening H when hard and S when soft."""
    try:
        kind, rest = text.split(":")
        hard, soft = (float(v) for v in rest.split("/"))
    except ValueError:
        raise ValueError(f"base = {text!r}: expected 'hold' or 'sky:HARD/SOFT' (bypass openings in [0, 1])") from None
    if kind != "sky" or not (0.0 <= hard <= 1.0 and 0.0 <= soft <= 1.0):
        raise ValueError(f"base = {text!r}: expected 'hold' or 'sky:HARD/SOFT' (bypass openings in [0, 1])")
    return hard, soft


def episode_figures(ep: dict) -> tuple[float, float, float]:
    """Mean power [W], RMS body acceleration [m/s^2] (the harness's: root of the mean of the steps' squared
    RMS values) and mean road input power [W] of one played episode."""
    return float(ep["power"].mean()), math.sqrt(float((ep["acc"] ** 2).mean())), float(ep["road"].mean())


def held_out(records: list[dict], road_class: str) -> dict[str, dict]:
    """The study's held-out records of one class, by controller name."""
    return {r["controller"]: r for r in records if r["set"] == "held_out" and r["road_class"] == road_class
            and r["speed"] == 10.0}


def best_at(records: dict[str, dict], family_test, passive_rms: np.ndarray, k: int, level: float):
    """The record of a family (``family_test(record)``) with the most power over the first ``k`` roads at
    mean ride (over those roads) at or below ``level``; seeds of an RL unit are averaged road by road."""
    units: dict[str, list[dict]] = {}
    for r in records.values():
        if family_test(r):
            units.setdefault(r.get("unit") or r["controller"], []).append(r)
    best = None
    for unit, rs in units.items():
        power = np.mean([r["power_w_by_road"][:k] for r in rs], axis=0)
        rms = np.mean([r["rms_accel_by_road"][:k] for r in rs], axis=0)
        ride = float(rms.mean() / passive_rms.mean())
        if ride <= level and (best is None or power.mean() > best[1].mean()):
            best = (unit, power, ride, len(rs))
    return best


def check_machinery(road_class: str, seed: int, records: dict[str, dict], threads: int) -> float:
    """Replay a fixed setting (one candidate, horizon 1) through the state copies; its largest relative
    difference from the study's record of that setting on that road."""
    name = "fixed load=200 bypass=0.1"
    rec = records[name]
    k = rec["road_seeds"].index(seed)
    ctrl = PreviewController([(200.0, 0.1)], ["hold"], 1, threads)
    p, a, _ = episode_figures(ctrl.play(road_class, seed, 0.0))
    return max(abs(p / rec["power_w_by_road"][k] - 1.0), abs(a / rec["rms_accel_by_road"][k] - 1.0))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--classes", nargs="+", default=["C"], help="road classes (the front's held-out roads)")
    ap.add_argument("--roads", type=int, default=20, help="held-out roads a class, the first ones of the study's")
    ap.add_argument("--horizon", type=int, default=30, help="preview horizon [control steps of 10 ms]")
    ap.add_argument("--lams", type=float, nargs="+", default=[8.0, 9.0, 10.0],
                    help="ride multipliers lam [W s^4/m^2]")
    ap.add_argument("--loads", type=float, nargs="+", default=[50.0, 200.0, 500.0], help="candidate loads [ohm]")
    ap.add_argument("--bypass", type=float, nargs="+", default=[0.0, 0.005, 0.02, 0.05, 0.1, 0.3, 1.0],
                    help="candidate bypass openings [0-1]")
    ap.add_argument("--bases", nargs="+", default=["sky:0.25/1"],
                    help="what plays each rollout on after its first step: 'sky:HARD/SOFT' (on/off skyhook on the "
                         "bypass at --base-load) or 'hold' (the first step's setting held)")
    ap.add_argument("--base-load", type=float, default=200.0, help="the skyhook bases' load [ohm]")
    ap.add_argument("--credit", type=float, default=0.0,
                    help="value of 1 J left inside the RHES at a rollout's end (gas, shaft, inductor), in [0, 1]")
    ap.add_argument("--threads", type=int, default=2, help="threads of the batched env")
    ap.add_argument("--check", action="store_true", help="first replay a fixed setting against its record")
    ap.add_argument("--json", type=Path, default=None, help="write the results here")
    args = ap.parse_args(argv)
    if args.roads < 1:
        ap.error(f"--roads = {args.roads}: give at least 1 held-out road a class")
    if not RECORDS.exists():
        ap.error(f"{RECORDS} is missing: the roads and the comparisons come from the front study's records")
    records = json.loads(RECORDS.read_text())
    settings = [(lo, bp) for lo in args.loads for bp in args.bypass]
    for base in args.bases:  # a rule's own two settings are first steps: the search can always do what it does
        if base != "hold":
            for bp in parse_base(base):
                if (args.base_load, bp) not in settings:
                    settings.append((args.base_load, bp))
    ctrl = PreviewController(settings, args.bases, args.horizon, args.threads, args.base_load)
    dt = ctrl.env.proto.dt
    out = {"command": "python -m studies.front.preview_search " + " ".join(sys.argv[1:] if argv is None else argv),
           "env_id": ENV_ID, "env_kwargs": ENV_KWARGS, "horizon_steps": args.horizon, "base_load_ohm": args.base_load,
           "credit": args.credit,
           "candidates": [list(c) for c in ctrl.candidates], "classes": {}}
    for c in args.classes:
        recs = held_out(records, c)
        passive = recs["passive damper"]
        seeds = passive["road_seeds"][: args.roads]
        if len(seeds) < args.roads:
            ap.error(f"--roads = {args.roads}: class {c} has only {len(passive['road_seeds'])} held-out roads")
        p_rms = np.array(passive["rms_accel_by_road"][: args.roads])
        if args.check:
            d = check_machinery(c, seeds[0], recs, args.threads)
            print(f"check: fixed 200 ohm, bypass 0.1 on road {c} {seeds[0]} through the state copies: "
                  f"largest relative difference from its record {d:.2e}", flush=True)
            out.setdefault("check_rel_diff", {})[c] = d
        points = []
        for lam in args.lams:
            t0 = time.perf_counter()
            eps = [ctrl.play(c, s, lam, credit=args.credit) for s in seeds]
            drawdown = [(e["internal_energy_j"][0] - e["internal_energy_j"][1]) / (e["power"].size * dt)
                        for e in eps]
            figs = np.array([episode_figures(e) for e in eps])
            ride = float(figs[:, 1].mean() / p_rms.mean())
            share = float(figs[:, 0].mean() / figs[:, 2].mean())
            used = np.bincount(np.concatenate([e["chosen"] for e in eps]), minlength=len(ctrl.candidates))
            points.append({"lam": lam, "power_w_by_road": figs[:, 0].tolist(), "rms_accel_by_road": figs[:, 1].tolist(),
                           "road_power_w_by_road": figs[:, 2].tolist(), "mean_power_w": float(figs[:, 0].mean()),
                           "ci95_power_w": ci95(figs[:, 0]), "accel_vs_passive": ride, "harvest_share": share,
                           "candidate_use": (used / used.sum()).tolist(),
                           "internal_drawdown_w_by_road": drawdown, "seconds": time.perf_counter() - t0})
            print(f"class {c}, lam {lam:g}: {figs[:, 0].mean():.2f} W (+- {ci95(figs[:, 0]):.2f}), ride "
                  f"{ride:.3f} x passive, {100 * share:.1f} % of the road's input, drawn from the RHES's stores "
                  f"{np.mean(drawdown):+.3f} W, "
                  f"{time.perf_counter() - t0:.0f} s", flush=True)
        out["classes"][c] = {"road_seeds": seeds, "passive_rms_accel_by_road": p_rms.tolist(), "points": points,
                             "comparisons": compare(recs, points, p_rms, args.roads)}
        for cmp in out["classes"][c]["comparisons"]:
            print("  ", cmp["text"], flush=True)
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(out, indent=1) + "\n")
        print(f"wrote {args.json}")
    return 0


def compare(recs: dict[str, dict], points: list[dict], p_rms: np.ndarray, k: int, level: float = 1.0) -> list:
    """At ride ``level``: the preview controller's best point against the study's best fixed setting, best
    rule and best RL unit on the same roads (paired: the mean and 95 % CI of the road-by-road difference)."""
    ok = [pt for pt in points if pt["accel_vs_passive"] <= level]
    if not ok:
        return [{"text": f"no preview point at ride <= {level:g}", "family": None}]
    best = max(ok, key=lambda pt: pt["mean_power_w"])
    mine = np.array(best["power_w_by_road"])
    rows = []
    tests = {"fixed": lambda r: r["family"] == "fixed", "heuristic": lambda r: r["family"] == "heuristic",
             "RL": lambda r: r["algo"] is not None}
    for fam, test in tests.items():
        other = best_at(recs, test, p_rms, k, level)
        if other is None:
            rows.append({"family": fam, "text": f"{fam}: no point at ride <= {level:g}"})
            continue
        unit, power, ride, n_seeds = other
        d = paired(mine, power)
        rows.append({"family": fam, "unit": unit, "seeds": n_seeds, "power_w": float(power.mean()), "ride": ride,
                     "preview_lam": best["lam"], "preview_power_w": float(mine.mean()),
                     "preview_ride": best["accel_vs_passive"], "diff_w": d.mean, "ci95_diff_w": d.ci95,
                     "text": f"preview (lam {best['lam']:g}: {mine.mean():.2f} W at {best['accel_vs_passive']:.3f}) "
                             f"- {unit} ({power.mean():.2f} W at {ride:.3f}): {d.mean:+.2f} +- {d.ci95:.2f} W"})
    return rows


if __name__ == "__main__":
    raise SystemExit(main())
