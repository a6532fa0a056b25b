"""The clairvoyant preview reference (studies/front/preview_search.py): its episodes are real env episodes.

The search copies a car's whole state into the cars of a batched env; if any part of the state were missed
(solver step size, ledger, held commands), its episode would not be one the env can play. These tests replay
what it applied through a plain ``gym.make`` env and compare step by step.
"""

import json
import sys
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]

from studies.front import preview_search as pb  # noqa: E402

STEPS = 150  # a 1.5 s prefix of a held-out class C road: enough for valve switching and the ledger


def _short(ctrl, steps=STEPS):
    """Truncate the batched env's cars' episodes after ``steps`` control steps (their end position)."""
    from rhes_gym import layout as E

    cars = ctrl.env.cars
    orig = cars.step
    start = []

    def step(which, actions):
        if not start:
            start.append(cars.SC[which[0], E.SC_T])
        orig(which, actions)
        late = cars.SC[which, E.SC_T] - start[0] >= steps * ctrl.env.proto.dt - 1e-9
        cars.INFO[which[late], E.I_TRUNC] = 1.0
        cars.SC[which[late], E.SC_DONE] = 1.0

    cars.step = step


def _replay(seed, actions):
    env = gym.make(pb.ENV_ID, **pb.ENV_KWARGS)
    env.reset(seed=seed, options={"road_class": "C", "speed": 10.0})
    power, acc = [], []
    for a in actions:
        _, _, term, _, info = env.step(a.astype(np.float32))
        assert not term
        power.append(info["power_w"])
        acc.append(info["body_accel_rms_mps2"])
    return np.array(power), np.array(acc)


@pytest.mark.parametrize("credit", [0.0, 1.0])
def test_a_searched_episode_is_the_plain_envs_episode_of_the_actions_it_applied(credit):
    seed = 1_050_000
    ctrl = pb.PreviewController([(50.0, 0.0), (200.0, 1.0), (500.0, 0.02)], ["sky:0.25/1", "hold"], 4, 1)
    _short(ctrl)
    ep = ctrl.play("C", seed, lam=3.0, credit=credit)
    assert ep["power"].size == STEPS
    used = set(ep["chosen"].tolist())
    assert len(used) > 1, "the search never switched: the test would not see a state copy go wrong"
    power, acc = _replay(seed, ep["actions"])
    np.testing.assert_allclose(ep["power"], power, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(ep["acc"], acc, rtol=1e-12, atol=1e-12)


def test_one_held_candidate_is_the_fixed_setting_of_the_front_records():
    records = json.loads((ROOT / "docs" / "front" / "records.json").read_text())
    recs = pb.held_out(records, "C")
    seed = recs["fixed load=200 bypass=0.1"]["road_seeds"][0]
    assert pb.check_machinery("C", seed, recs, 1) <= 1e-12  # the larger relative difference, power or ride


@pytest.mark.parametrize("text", ["sky:0.25", "sky:2/1", "ground:0/1", "hold:0/1"])
def test_a_bad_base_names_itself_and_the_valid_forms(text):
    with pytest.raises(ValueError, match=r"base = .*'hold' or 'sky:HARD/SOFT'"):
        pb.parse_base(text)


def test_the_multiplier_and_the_credit_are_checked_before_the_episode_starts():
    ctrl = pb.PreviewController([(200.0, 0.1)], ["hold"], 1, 1)
    with pytest.raises(ValueError, match=r"credit = 2.0 must be in \[0, 1\]"):
        ctrl.play("C", 1_050_000, lam=1.0, credit=2.0)
    with pytest.raises(ValueError, match=r"lam = -1.0 must be finite and >= 0"):
        ctrl.play("C", 1_050_000, lam=-1.0)


def _run_json(horizon, lam, power, ride):
    point = {"lam": lam, "mean_power_w": power, "ci95_power_w": 0.1, "accel_vs_passive": ride, "harvest_share": 0.1,
             "internal_drawdown_w_by_road": [2.0, 3.0]}
    return {"command": f"python -m studies.front.preview_search --horizon {horizon}", "horizon_steps": horizon,
            "base_load_ohm": 200.0, "credit": 0.0,
            "candidates": [[50.0, 0.0, "sky:0.25/1"], [200.0, 1.0, "sky:0.25/1"]],
            "classes": {"C": {"road_seeds": [1, 2], "points": [point],
                              "comparisons": [{"family": "fixed", "text": "fixed: no point at ride <= 1"},
                                              {"family": "heuristic", "unit": "the rule", "seeds": 1, "power_w": 3.46,
                                               "ride": 0.986, "preview_lam": lam, "preview_power_w": power,
                                               "preview_ride": ride, "diff_w": power - 3.46, "ci95_diff_w": 0.2,
                                               "text": "unused"}]}}}


def test_the_front_report_gives_each_search_run_longest_horizon_first_and_nothing_without_one(tmp_path):
    from studies.front.report import preview_section

    assert preview_section([]) == []
    paths = []
    for h, lam, power, ride in ((10, 3.25, 4.45, 0.977), (30, 8.0, 6.21, 0.988)):
        paths.append(tmp_path / f"preview_search_h{h}.json")
        paths[-1].write_text(json.dumps(_run_json(h, lam, power, ride)))
    text = "\n".join(preview_section(paths))
    assert "**not a bound**" in text
    assert text.index("**Horizon 30 steps") < text.index("**Horizon 10 steps")
    assert "| C | 8 | 6.21 ± 0.10 | 0.988 | 10.0 | +2.50 |" in text
    assert "- class C: fixed: no point at ride <= 1" in text
    assert ("- class C, heuristic: the search (lam 8: 6.21 W at ride 0.988) against the rule (3.46 W at 0.986): "
            "+2.75 ± 0.20 W") in text
