"""The per-class ride-limit study (studies/front/per_class.py): its picks and paired comparisons against
the front study's records, and the report section built from its JSON. Training itself is the front study's
trial code (tests/test_front.py covers the per-class multipliers and hooks)."""

import json
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]

from studies.front import per_class as fpc  # noqa: E402

FAM = "residual PPO class-specialised"


def _rec(set_name, unit, family, power, accel, seed=None, roads=(1, 2, 3)):
    return {"set": set_name, "road_class": "C", "unit": unit, "family": family, "training_seed": seed,
            "road_seeds": list(roads), "power_w_by_road": list(power), "rms_accel_by_road": list(accel)}


def _records():
    out = []
    for s in ("selection", "held_out"):
        out += [_rec(s, "passive damper", "passive", [0, 0, 0], [1.0, 1.0, 1.0]),
                _rec(s, "fixed load=200 bypass=0", "fixed", [20, 22, 24], [1.25, 1.28, 1.27]),
                _rec(s, "fixed load=200 bypass=0.1", "fixed", [12, 13, 14], [1.2, 1.2, 1.2]),
                _rec(s, "fixed load=50 bypass=0", "fixed", [28, 28, 28], [1.6, 1.7, 1.7]),
                _rec(s, "fixed load=175 bypass=0", fpc.FINER, [23, 23, 23], [1.29, 1.29, 1.29]),
                _rec(s, "skyhook bypass 0.1/0.5 load 200", "heuristic", [18, 18, 18], [1.22, 1.22, 1.22])]
        for seed, extra in ((0, 0.0), (1, 2.0)):  # two training seeds of each RL unit
            out.append(_rec(s, "PPO ride<=1.30", "PPO", [15 + extra] * 3, [1.2] * 3, seed))
            out.append(_rec(s, f"{FAM} ride<=1.30", FAM, [21 + extra, 23 + extra, 25 + extra], [1.26] * 3, seed))
    return out


def test_picks_are_the_studys_and_differences_are_paired_against_the_fixed_pick():
    cmp = fpc.compare(fpc.study_units(_records()), ["C"], [FAM])
    row = next(r for r in cmp["C"] if r["level"] == 1.3)
    assert row["fixed"]["unit"] == "fixed load=200 bypass=0"  # 50 ohm rides 1.67: not at 1.3
    assert row["study RL"]["unit"] == "PPO ride<=1.30" and row["study RL"]["seeds"] == 2
    assert row[FAM]["power_w"] == pytest.approx(24.0)  # seed means 23 and 25 W
    assert row[FAM]["vs_fixed"]["mean"] == pytest.approx(2.0)  # 24 - 22 W, road by road
    lo, hi = row[FAM]["vs_fixed"]["lo"], row[FAM]["vs_fixed"]["hi"]
    assert 1.0 <= lo < 2.0 < hi <= 3.0  # the seed spread (+-1 W) is in the interval, not only the roads (0 W)
    assert row["RL with these"]["unit"] == f"{FAM} ride<=1.30"
    # the finer grid's pick at 1.3 is 175 ohm (23 W at 1.29), so against it the policy gains only 1 W
    assert row[fpc.FINER]["unit"] == "fixed load=175 bypass=0" and "vs_fixed" not in row[fpc.FINER]
    assert row[FAM]["vs_finer"]["mean"] == pytest.approx(1.0)
    # and against the heuristic pick (the rule riding 1.22, 18 W): +6 W, and none at 1.2
    assert row["heuristic"]["unit"] == "skyhook bypass 0.1/0.5 load 200" and "vs_heuristic" not in row["fixed"]
    assert row[FAM]["vs_heuristic"]["mean"] == pytest.approx(6.0)
    low = next(r for r in cmp["C"] if r["level"] == 1.2)
    assert low[FAM] is None and low["fixed"]["unit"] == "fixed load=200 bypass=0.1" and low["heuristic"] is None
    assert low["study RL"]["vs_fixed"]["mean"] == pytest.approx(16.0 - 13.0) and "vs_heuristic" not in low["study RL"]


def test_records_on_other_roads_are_refused():
    recs = _records()
    recs.append(_rec("held_out", "PPO ride<=1.30", "PPO", [1, 1], [1, 1], 2, roads=(1, 2)))
    with pytest.raises(ValueError, match="on different roads"):
        fpc.study_units(recs)


def test_the_report_section_shows_every_level_and_the_command(tmp_path):
    from studies.front.report import per_class_section

    cmp = fpc.compare(fpc.study_units(_records()), ["C"], [FAM])
    d = {"command": "python -m studies.front.per_class --seeds 2", "families": [FAM], "points": ["C:1.3"],
         "algo": "ppo", "timesteps": 1000, "seeds": 2, "train_s": 1.0, "eval_s": 2.0, "cpus": 2,
         "trials": [{"trial": {"seed": 0, "limit": 1.3, "train_class": "C"}, "power_w": 21.0,
                     "ride_vs_passive": 1.25}],
         "comparison": cmp, "at_own_ride": fpc.at_own_ride(fpc.study_units(_records()), ["C"], [FAM])}
    path = tmp_path / "per_class.json"
    path.write_text(json.dumps(d))
    text = "\n".join(per_class_section([path]))
    assert "## The front per road class" in text and d["command"] in text and "C:1.3 seed 0: 21.00 W" in text
    assert "| C | 1.3 | 22.00 (1.27) | 23.00 (1.29) | 18.00 (1.22) | 16.00 (1.20); -6.00" in text
    assert "; -7.00 [" in text and "; H -2.00 [" in text and "(H) the heuristic pick" in text
    # the acceptance items with these units: nothing rides within 1.0; above the fixed pick at 1.2 and 1.3
    assert ("- class C, ride 1.0: no RL point rides within 1.0 on the selection roads, nor any fixed setting or "
            "rule: only the passive damper rides this soft: not met.") in text
    assert ("- class C: at 2 ride levels with both fronts, the RL front is nowhere measurably below the fixed "
            "front: met.") in text
    assert text.count("| C |") == 5 + 1 and "| C | 0.95 | - | - | - | - | - | - |" in text
    assert (f"| C | {FAM} ride<=1.30 | 24.00 (1.26) | 23.00, 25.00 | fixed load=200 bypass=0.1: 13.00 (1.20) | "
            "+11.00 [") in text
    assert per_class_section([]) == []
    assert "Played beside the study's heuristics" not in text  # a JSON from before the rule was played
    d["rule_hz"] = [1.5, 2.5]
    path.write_text(json.dumps(d))
    assert ("the mixed skyhook-ADD rule (`rhes_gym.baselines.SkyhookADDRule`) at crossovers 1.5, 2.5 Hz, each with "
            "the skyhook grid's hard / soft openings.") in "\n".join(per_class_section([path]))
    for rows in d["comparison"].values():  # a JSON from before the heuristic pick: no heuristic column
        for row in rows:
            row.pop("heuristic")
            for cell in row.values():
                if isinstance(cell, dict):
                    cell.pop("vs_heuristic", None)
    path.write_text(json.dumps(d))
    old = "\n".join(per_class_section([path]))
    assert "| C | 1.3 | 22.00 (1.27) | 23.00 (1.29) | 16.00 (1.20); -6.00" in old and "; H " not in old
    assert "- class C:" not in old  # the acceptance items need the heuristic pick
    np.testing.assert_equal(len(cmp["C"]), 5)


def test_points_name_a_class_with_a_base_or_all():
    assert fpc.parse_point("all:1.3") == (None, 1.3, None, None) and fpc.parse_point("D:1.1") == ("D", 1.1, None, None)
    assert fpc.parse_point("D:1.08@1") == ("D", 1.08, 1.0, None)  # the multiplier's start
    assert fpc.parse_point("C:1@0.05~-3") == ("C", 1.0, 0.05, -3.0) == fpc.parse_point("C:1.0@0.05~-3.0")
    assert fpc.parse_point("C:1.02~-2.5") == ("C", 1.02, None, -2.5)  # PPO's initial log std
    for bad, msg in (("C1.3", "not CLASS:LIMIT"), ("E:1.3", "must be all or one of"), ("B:1.3", "no base for class B"),
                     ("all:9", "outside its valid range"), ("D:1.1@x", "not CLASS:LIMIT"),
                     ("D:1.1@1e4", "start 10000 is outside its valid range"), ("C:1~x", "not CLASS:LIMIT"),
                     ("C:1~-9", "log std -9 is outside its valid range")):
        with pytest.raises(ValueError, match=msg):
            fpc.parse_point(bad)
    assert fpc.parse_point("B:1.3", "skyhook-ADD") == ("B", 1.3, None, None)  # that base has no table of limits


def test_a_class_specialised_trial_can_start_from_the_skyhook_add_rule():
    from studies.front.study import SHADD_BASES, Trial

    t = Trial("ppo", 0.97, 1, None, residual=True, train_class="mixed", multiplier_start=10.0, dual="evaluation",
              ride="passive", base="skyhook-ADD")
    assert t.hyperparams["env_wrapper"] == [SHADD_BASES["mixed"]]
    base = SHADD_BASES["mixed"]["agents.residual.ResidualRule"]
    assert (base["rule"], base["crossover_hz"], base["hard_bypass"], base["soft_bypass"]) == (
        "SkyhookADDRule", 2.5, 0.0, 1.0)
    assert t.folder == "residual_ride_0.97_on_mixed_lam10_evaldual_passiveride_shadd"  # its own run folder
    assert fpc.unit_of(t) == f"{FAM} on mixed ride<=0.97 over the passive runs from lambda 10 dual on evaluations " \
                             "from skyhook-ADD"
    t4 = Trial("ppo", 0.96, 0, 1000, residual=True, train_class="mixed", base="skyhook-ADD", base_hz=4.0)
    rule = t4.hyperparams["env_wrapper"][0]["agents.residual.ResidualRule"]
    assert rule == {**SHADD_BASES["mixed"]["agents.residual.ResidualRule"], "crossover_hz": 4.0}
    assert t4.folder == "residual_ride_0.96_on_mixed_shadd4hz"
    assert fpc.unit_of(t4).endswith("from skyhook-ADD 4 Hz 1,000 steps")
    for kw, msg in ((dict(base="class", limit=1.0, train_class="C"), "only the skyhook-ADD base has a crossover"),
                    (dict(base_hz=-1.0), r"base_hz = -1.0 is outside its valid range \[0, 50\] \[Hz\]")):
        kw = {"limit": 0.96, "residual": True, "train_class": "mixed", "base": "skyhook-ADD", "base_hz": 4.0, **kw}
        with pytest.raises(ValueError, match=msg):
            Trial("ppo", kw.pop("limit"), 0, 1000, **kw)
    with pytest.raises(ValueError, match=r"limit = 0.985 has more than two decimals.*\(ride_0.98\)"):
        Trial("ppo", 0.985, 0, 1000, residual=True, train_class="mixed", base="skyhook-ADD")
    for kw, msg in ((dict(train_class=None), "only a class-specialised trial"), (dict(base="ADD"), "not valid")):
        with pytest.raises(ValueError, match=f"base = .*{msg}"):
            Trial("ppo", 0.97, 0, 1000, **{"residual": True, "train_class": "C", "base": "skyhook-ADD", **kw})


def test_a_residual_ppo_trial_can_start_with_less_action_noise():
    from studies.front.study import Trial
    from agents.training import load_hyperparams

    t = Trial("ppo", 1.0, 1, None, residual=True, train_class="C", log_std_init=-3.0)
    policy = load_hyperparams("ppo", "RHESSemiActive-v0")["policy_kwargs"]
    assert t.hyperparams["policy_kwargs"] == {**policy, "log_std_init": -3.0} and policy["log_std_init"] == -1.0
    assert t.run_dir(Path("r")) == Path("r/ppo/residual_ride_1.00_on_C_logstd-3_s1")  # its own run folder
    assert "policy_kwargs" not in Trial("ppo", 1.0, 1, 1000, residual=True, train_class="C").hyperparams
    assert fpc.unit_of(t).endswith("on C ride<=1.00 log std -3")
    for bad in (dict(algo="sac"), dict(residual=False, train_class=None), dict(log_std_init=2.0)):
        kw = {"algo": "ppo", "residual": True, "train_class": "C", "log_std_init": -3.0, **bad}
        with pytest.raises(ValueError, match="log_std_init"):
            Trial(kw.pop("algo"), 1.0, 0, 1000, **kw)


def test_a_residual_ppo_trial_can_take_its_own_learning_rate_and_a_critic_warm_up():
    from studies.front.study import Trial

    t = Trial("ppo", 0.96, 0, None, residual=True, train_class="mixed", base="skyhook-ADD", learning_rate=1e-4,
              critic_warmup=100_000)
    assert (t.hyperparams["learning_rate"], t.hyperparams["critic_warmup"]) == (1e-4, 100_000)
    assert t.folder == "residual_ride_0.96_on_mixed_shadd_lr0.0001_warm100000"  # its own run folder
    assert fpc.unit_of(t).endswith("from skyhook-ADD lr 0.0001 critic warm-up 100,000 steps")
    plain = Trial("ppo", 0.96, 0, None, residual=True, train_class="mixed", base="skyhook-ADD").hyperparams
    assert "learning_rate" not in plain and "critic_warmup" not in plain
    for bad, msg in ((dict(algo="sac"), "only a residual PPO"), (dict(residual=False, train_class=None, base="class"),
                                                                  "only a residual PPO"),
                     (dict(learning_rate=0.5), r"learning_rate = 0.5 is outside its valid range \[1e-06, 0.01\]"),
                     (dict(critic_warmup=1000), r"critic_warmup = 1000 is outside its valid range \[0, 1000\)"),
                     (dict(critic_warmup=-1), "critic_warmup = -1 is outside")):
        kw = {"algo": "ppo", "residual": True, "train_class": "C", "base": "skyhook-ADD", "learning_rate": 1e-4,
              **bad}
        with pytest.raises(ValueError, match=msg):
            Trial(kw.pop("algo"), 1.0, 0, 1000, **kw)


def test_a_class_specialised_trial_trains_on_its_class_from_its_fixed_pick():
    from studies.front.study import Trial

    t = Trial("ppo", 1.1, 2, None, residual=True, train_class="D")
    assert t.train_env_kwargs["road_classes"] == "D" and "road_classes" not in t.env_kwargs  # evaluated on every class
    assert t.hyperparams["eval_classes"] == ["D"] and t.hyperparams["eval_freq"] == 20_000  # early checkpoints
    base = t.hyperparams["env_wrapper"][0]["agents.residual.ResidualRule"]
    assert (base["rule"], base["load"], base["bypass"]) == ("FixedSetting", 500.0, 0.25)
    assert fpc.unit_of(t) == "residual PPO class-specialised on D ride<=1.10" and t.folder == "residual_ride_1.10_on_D"
    with pytest.raises(ValueError, match="only a residual policy"):
        Trial("ppo", 1.1, 0, 1000, train_class="D")
    # started at another multiplier: its own folder and unit, and the multiplier starts there
    from studies.front.study import DUAL, trial_hooks

    t1 = Trial("ppo", 1.08, 2, None, residual=True, train_class="D", multiplier_start=1.0)
    assert t1.folder == "residual_ride_1.08_on_D_lam1" and fpc.unit_of(t1).endswith("ride<=1.08 from lambda 1")
    t2 = Trial("ppo", 0.98, 0, 1_000_000, opening_exponent=1.0, residual=True, train_class="mixed", dual="evaluation",
               ride="passive")
    assert fpc.unit_of(t2) == (f"{FAM} on mixed ride<=0.98 over the passive runs dual on evaluations bypass "
                               "exponent 1")
    t4 = Trial("ppo", 0.96, 0, None, residual=True, train_class="mixed", dual="evaluation", ride="segment")
    assert fpc.unit_of(t4) == (f"{FAM} on mixed ride<=0.96 over the passive runs, per segment in training dual "
                               "on evaluations")
    # trained for another length than the study's 1 M steps: the unit says so (its records pool with others)
    t3 = Trial("ppo", 0.96, 0, 3_000_000, residual=True, train_class="D", multiplier_start=10.0)
    assert fpc.unit_of(t3) == f"{FAM} on D ride<=0.96 from lambda 10 3 M steps"
    assert fpc.unit_of(Trial("ppo", 1.1, 0, 2000, residual=True, train_class="D")).endswith("ride<=1.10 2,000 steps")
    m = trial_hooks(t1, 1.0).multiplier
    assert (m.value, m.limit) == (1.0, 1.08) and trial_hooks(t, 1.0).multiplier.value == DUAL["initial"]
    with pytest.raises(ValueError, match=r"multiplier_start = 0.0 is outside its valid range \[0.001, 1000\]"):
        Trial("ppo", 1.08, 0, 1000, residual=True, train_class="D", multiplier_start=0.0)


def test_each_unit_is_compared_with_the_fixed_setting_at_its_own_ride():
    own = fpc.at_own_ride(fpc.study_units(_records()), ["C"], [FAM])["C"]
    (r,) = own
    # at its selection ride 1.26 the best fixed setting riding no rougher is 200 ohm at 1.2 (13 W): 175 and
    # 200 ohm closed ride 1.29 and 1.27
    assert r["selection_ride"] == pytest.approx(1.26) and r["fixed"]["unit"] == "fixed load=200 bypass=0.1"
    assert r["vs_fixed"]["mean"] == pytest.approx(24.0 - 13.0) and r["per_seed"] == {"0": {"power_w": 23.0},
                                                                                   "1": {"power_w": 25.0}}


def test_the_script_refuses_bad_input_before_training(tmp_path, capsys):
    for args, msg in ((["--episodes", "5"], "are not the records'"), (["--points", "B:1.3"], "no base for class B"),
                      (["--records", str(tmp_path / "none.json")], "does not exist"),
                      (["--fixed-bypass", "2"], "--fixed-bypass 2 is outside its valid range"),
                      (["--rule-hz", "1.5", "-1"], "--rule-hz -1 is outside its valid range [0, 50] Hz"),
                      (["--points", "all:1.3", "--base", "skyhook-ADD"], "only a class-specialised trial"),
                      (["--points", "all:1.3", "--dual", "evaluation"], "not per_class"),
                      (["--points", "C:1.0~-3", "--algo", "sac"], "only a residual PPO policy takes it"),
                      (["--points", "all:1.3", "--ride", "passive"], "only a class-specialised trial"),
                      (["--combine", str(tmp_path / "none.json")], "--combine"),
                      (["--combine", str(ROOT / "docs" / "front" / "per_class.json"), "--json",
                        str(ROOT / "docs" / "front" / "per_class.json")], "is also the output")):
        with pytest.raises(SystemExit) as stop:  # in this process: a subprocess a case cost 5 s of imports
            fpc.main(["--runs", str(tmp_path / "runs"), *args])
        err = capsys.readouterr().err
        assert stop.value.code == 2 and msg in err, (args, err[-400:])
    assert not (tmp_path / "runs").exists()  # nothing trained, nothing written


def _run_json(path, records, families=(FAM,), points=("C:0.99",), **top):
    path.write_text(json.dumps({"command": f"python -m studies.front.per_class --json {path.name}",
                                "families": list(families), "points": list(points), "records": records, **top}))
    return path


def _soft_unit(unit, seed, power, accel=(0.98, 0.98, 0.98), env_kwargs=None):
    return [dict(_rec(s, unit, FAM, power, accel, seed), controller=f"{unit} s{seed}",
                 env_kwargs=env_kwargs or {"opening_exponent": 3.0}) for s in ("selection", "held_out")]


def test_every_runs_units_are_pooled_with_the_studys_into_one_front(tmp_path):
    """--combine: the units of several per-class JSONs and the study's as one learned front; a record two runs
    both played is kept once, two that differ are refused, and a unit of another bypass curve keeps its own name."""
    unit = f"{FAM} on C ride<=0.99"
    finer = [dict(_rec(s, "fixed load=150 bypass=0", fpc.FINER, [9, 9, 9], [1.1] * 3), controller="fixed load=150 "
                  "bypass=0") for s in ("selection", "held_out")]
    a = _run_json(tmp_path / "a.json", _soft_unit(unit, 0, [4.4] * 3) + finer)
    b = _run_json(tmp_path / "b.json", _soft_unit(unit, 1, [5.6] * 3) + finer
                  + _soft_unit(f"{FAM} ride<=1.30", 0, [30] * 3, [1.25] * 3, {"opening_exponent": 1.0}))
    out = fpc.combine([a, b], _records(), ["C"])
    assert out["units"] == 2 and out["trials"] == 3 and [r["json"] for r in out["runs"]] == [str(a), str(b)]
    row = next(r for r in out["comparison"]["C"] if r["level"] == 1.0)
    assert row["RL with these"]["unit"] == unit and row["RL with these"]["seeds"] == 2  # one seed from each run
    assert row["RL with these"]["power_w"] == pytest.approx(5.0)
    # the linear-curve unit was written with the cubic one's name (per_class_linear.json): named apart now
    top = next(r for r in out["comparison"]["C"] if r["level"] == 1.3)
    assert top["RL with these"]["unit"] == f"{FAM} ride<=1.30 bypass exponent 1"
    # the target: 5.0 W of the road's 45.2 W on C is 11.1 %, at ride 0.98; one seed (4.4 W, 9.7 %) is short of it
    best = out["target"][0]
    assert best["family"] == "RL" and best["unit"] == unit and best["met"]
    assert best["road_power_w"] == pytest.approx(45.239, abs=1e-3)
    assert best["share"] == pytest.approx(5.0 / best["road_power_w"]) and best["ride"] == pytest.approx(0.98)
    assert best["share_lo"] == pytest.approx(4.4 / best["road_power_w"])  # a seed resampled twice: its share
    assert best["per_seed"]["0"]["share"] == pytest.approx(4.4 / best["road_power_w"])
    assert [r["family"] for r in out["target"] if r["unit"] == unit] == ["RL"]  # its family's pick, said once
    assert next(r for r in out["target"] if r["family"] == "fixed")["unit"] is None
    clash = _run_json(tmp_path / "c.json", _soft_unit(unit, 1, [5.7] * 3))
    with pytest.raises(ValueError, match=f"{unit} s1 on the selection roads of class C: .*c.json and .*b.json"):
        fpc.combine([a, b, clash], _records(), ["C"])
    # a run of another length than the study's, written before the length was in the name: named apart now
    long = _run_json(tmp_path / "long.json", _soft_unit(f"{FAM} on C ride<=0.98", 0, [3.0] * 3), algo="ppo",
                     timesteps=3_000_000)
    recs, _ = fpc.pooled_records([long, a])
    assert {r["unit"] for r in recs if r["family"] == FAM} == {f"{FAM} on C ride<=0.98 3 M steps", unit}
    assert {r["controller"] for r in recs if "3 M" in r["unit"]} == {f"{FAM} on C ride<=0.98 3 M steps s0"}
    (tmp_path / "bad.json").write_text("{}")
    with pytest.raises(ValueError, match="not a JSON of studies/front/per_class.py"):
        fpc.pooled_records([tmp_path / "bad.json"])


def test_the_ride_1_item_names_the_heuristic_pick_it_is_held_against():
    from studies.front.report import per_class_checks

    rule = "skyhook-ADD 2.5 Hz bypass 0/0.5 load 200"
    cell = {"unit": f"{FAM} on C ride<=0.99", "power_w": 4.97, "ride": 0.996, "seeds": 3,
            "vs_heuristic": {"mean": -0.5, "lo": -1.03, "hi": 0.07}}
    row = {"level": 1.0, "fixed": None, "heuristic": {"unit": rule, "power_w": 5.47, "ride": 1.006, "seeds": 1},
           "RL with these": cell}
    (line,) = [x for x in per_class_checks({"C": [row]}) if "ride 1.0" in x]
    assert line.endswith(f"no fixed point; -0.50 W [-1.03, +0.07] vs the heuristic pick ({rule}): not met."), line


def test_the_pooled_section_gives_the_acceptance_items_and_the_target(tmp_path):
    from studies.front.report import every_unit_section

    assert every_unit_section(tmp_path / "every_unit.json") == []
    unit = f"{FAM} on C ride<=0.99"
    a = _run_json(tmp_path / "a.json", _soft_unit(unit, 0, [4.4] * 3) + _soft_unit(unit, 1, [5.6] * 3))
    d = {"command": "python -m studies.front.per_class --combine a.json", "records": "records.json",
         **fpc.combine([a], _records(), ["C"])}
    (tmp_path / "every_unit.json").write_text(json.dumps(d))
    text = "\n".join(every_unit_section(tmp_path / "every_unit.json"))
    assert "## Acceptance with every unit" in text and d["command"] in text and "1 run, 1 unit of 2 trials" in text
    assert f"| C | 1 | - | - | - | 5.00 (0.98) | {unit} |" in text
    # no fixed setting or rule rides this soft: held against the passive damper, which harvests nothing
    assert (f"- class C, ride 1.0: {unit} harvests 5.00 W (ride 0.98): no fixed point; no heuristic point; +5.00 W "
            "[+4.40, +5.60] vs the passive damper, the only baseline riding this soft: met.") in text
    line = next(x for x in text.splitlines() if x.startswith("- class C, ride at most passive, the learned front"))
    assert f"(its pick, of {FAM}): {unit} harvests **11.1 %** of the road's input (5.00 W of 45.2 W" in line
    assert "its seeds 9.7 % at 0.980, 12.4 % at 0.980" in line
    assert line.endswith("target 10 %: met by the mean (1 of 2 seeds below 10 % or above passive ride; the "
                         "interval reaches 9.7 %).")


@pytest.mark.ray
def test_a_tiny_run_ships_its_units_in_the_zoo_layout_without_evaluating(tmp_path, capsys):
    """--ship trains what is missing (here a residual PPO from the 4 Hz skyhook-ADD rule with its own learning
    rate and critic warm-up), ships each seed as rl-zoo3's layout and writes no JSON."""
    pytest.importorskip("ray.tune", reason="the [ray] extra is not installed: pip install -e '.[ray]'")
    import yaml

    ship, out = tmp_path / "ship", tmp_path / "unit.json"
    assert fpc.main(["--points", "C:1.0@1", "--base", "skyhook-ADD", "--base-hz", "4", "--learning-rate", "1e-4",
                     "--critic-warmup", "1000", "--timesteps", "2000", "--seeds", "1", "--cpus", "1",
                     "--runs", str(tmp_path / "runs"), "--json", str(out), "--ship", str(ship),
                     "--no-progress"]) == 0
    folder = ship / "residual_ride_1.00_on_C_lam1_shadd4hz_lr0.0001_warm1000" / "ppo" / "RHESSemiActive-v0_1"
    assert (folder / "RHESSemiActive-v0.zip").is_file() and not out.exists()
    params = folder / "RHESSemiActive-v0"
    config = yaml.safe_load((params / "config.yml").read_text())
    assert config["env_wrapper"][0]["agents.residual.ResidualRule"]["crossover_hz"] == 4.0
    assert config["learning_rate"] == 1e-4 and "critic_warmup" not in config  # the zoo's keys only
    assert yaml.safe_load((params / "run.yml").read_text())["hyperparams"]["critic_warmup"] == 1000
    assert (params / "record.yml").is_file()  # the replay test's record
    assert f"shipped {folder}" in capsys.readouterr().out
