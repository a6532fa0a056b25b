"""The fast solver holds its accuracy budget against the stored reference results on every case, through
``simulate`` and through the envs' compiled step (the single env's serial call and the batched env's parallel
one, which must agree bitwise).

The reference results come from ``benchmarks/make_reference_data.py`` (scipy Radau at rtol 1e-9); the fast
solver runs here at its default tolerance, the one the env uses, with a load change's electrical transient
integrated (``load_jump="resolve"``, the default) and taken as a closed-form layer (``"settle"``).
"""

import json
from pathlib import Path

import pytest

from rhes_gym.layout import T_IMPACT, T_NONE

from rhes_gym.accuracy import BUDGET, LEDGER_BUDGET, cases, relative_errors, run_case, run_cases_engine

DATA = json.loads((Path(__file__).parent / "data" / "reference_runs.json").read_text())["cases"]
CASES = cases()


def test_stored_reference_covers_every_case():
    assert sorted(DATA) == sorted(name for name, _ in CASES)
    for name, spec in CASES:
        assert DATA[name]["spec"] == json.loads(json.dumps(spec)), name  # same recipe as stored
        assert abs(DATA[name]["summary"]["ledger_residual_rel"]) < 1e-6  # the yardstick itself closes


@pytest.mark.parametrize("load_jump", ["resolve", "settle"])
@pytest.mark.parametrize("name, spec", CASES, ids=[n for n, _ in CASES])
def test_fast_solver_within_budget(name, spec, load_jump):
    fast = run_case(spec, "fast", load_jump=load_jump)
    err = relative_errors(fast, DATA[name]["summary"])
    for key, bound in BUDGET.items():
        assert abs(err[key]) <= bound, (key, err)
    assert abs(err["ledger_residual_rel"]) <= LEDGER_BUDGET, err


@pytest.mark.parametrize("load_jump", ["resolve", "settle"])
def test_the_envs_step_within_budget_on_every_case_single_and_batched(load_jump):
    names, specs = zip(*CASES)
    batched = run_cases_engine(list(specs), batched=True, load_jump=load_jump)
    single = run_cases_engine(list(specs), batched=False, load_jump=load_jump)
    for name, spec, b, s in zip(names, specs, batched, single):
        assert {k: v for k, v in b.items() if k != "wall_time_s"} == {k: v for k, v in s.items() if k != "wall_time_s"}
        assert b["duration_s"] == pytest.approx(spec.get("duration", 10.0))  # the reference's window
        assert b["termination"] == (T_IMPACT if name.endswith("impact") else T_NONE), name  # impacts end those
        err = relative_errors(b, DATA[name]["summary"])
        for key, bound in BUDGET.items():
            assert abs(err[key]) <= bound, (name, key, err)
        assert abs(err["ledger_residual_rel"]) <= LEDGER_BUDGET, (name, err)


def test_the_budget_catches_a_small_model_difference():
    """Anti-test: the comparison is sharp enough to fail a model that differs from the reference's by a
    6 % change of the motor's mechanical efficiency (0.85 -> 0.80)."""
    name, spec = "C-20ohm", dict(CASES)["C-20ohm"]
    err = relative_errors(run_case(spec, "fast", changes={"motor__eta_m": 0.80}), DATA[name]["summary"])
    assert abs(err["mean_power_w"]) > BUDGET["mean_power_w"], err


def _fuzzed_ledgers(steps, seed):
    from rhes_gym.accuracy import fuzz_summary, ledger_fuzz

    episodes = ledger_fuzz(steps, seed=seed)
    summary = fuzz_summary(episodes)
    # the fuzz reaches every way an episode ends, so the bound below is held where it is hardest
    ends = {"truncated", "hard end-stop impact", "pressure above 400 bar (outside the model's validity)"}
    assert ends <= set(summary)
    worst = max(episodes, key=lambda e: abs(e["ledger_residual_rel"]))
    assert abs(worst["ledger_residual_rel"]) <= LEDGER_BUDGET, worst  # every episode, not a mean
    return episodes


def test_every_fuzzed_episode_closes_its_ledger():
    """Seeded fuzzing (classes A-H, 5-40 m/s, extreme, bang-bang and random actions on three action modes): the
    env's own ledger_residual_rel of every episode, each way it ended, within the ledger budget."""
    episodes = _fuzzed_ledgers(40_000, seed=0)
    assert len(episodes) > 300


@pytest.mark.slow
def test_every_episode_of_a_million_fuzzed_steps_closes_its_ledger():
    """The issue-32 scale: 10^6 car-steps, about 11,000 episodes (benchmarks/accuracy.py --fuzz-steps prints it)."""
    episodes = _fuzzed_ledgers(1_000_000, seed=1)
    assert len(episodes) > 5000
