"""The documentation that is generated from the code is what the code generates now: the environment pages
(``python -m rhes_gym.manual docs/envs``) cannot fall behind an observation name or a registered setting."""

from pathlib import Path

import pytest

from rhes_gym import manual

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("env_id", manual.IDS)
def test_each_env_page_is_the_one_the_code_generates(env_id):
    committed = (ROOT / "docs" / "envs" / f"{env_id}.md").read_text()
    assert committed == manual.env_page(env_id), (
        f"docs/envs/{env_id}.md is out of date: regenerate it with `python -m rhes_gym.manual docs/envs`")


def test_an_env_page_carries_every_observation_name_and_registered_setting():
    import gymnasium as gym

    page = manual.env_page("RHESSemiActive-v0")
    for name in ("travel", "p_ac", "current", "last_load", "last_bypass", "speed"):
        assert f"| `{name}` |" in page
    for key, value in gym.spec("RHESSemiActive-v0").kwargs.items():
        assert f"`{key}={value!r}`" in page
    assert "`Box(-10, 10, (14,), float32)`" in page and "`Box(-10, 10, (13,), float32)`" in manual.env_page("RHES-v0")


def test_the_readme_is_short_and_its_tables_are_the_records():
    """The README's ids table (from the code) and results table (from the ride-limit sweep's records in
    docs/ride_limit/), and docs/RESULTS.md, are what ``python -m studies.front.results`` renders now; the README
    stays short."""
    from studies.front import results

    page, readme = results.render()
    committed = (ROOT / "README.md").read_text()
    assert committed == readme, "README.md's tables are out of date: run `python -m studies.front.results`"
    assert (ROOT / "docs" / "RESULTS.md").read_text() == page, "docs/RESULTS.md is out of date: run the same"
    assert len(committed.splitlines()) <= 170
    for word in ("sitting", "this machine", "this 2-core"):
        assert word not in committed.lower()


def test_earlier_rounds_stay_as_data_and_say_what_differed(tmp_path):
    """The records of an earlier recipe (docs/ride_limit/earlier/<round>/) are on the results page beside
    today's cells; a round without its ROUND.md is refused by name."""
    import shutil

    from studies.front import results

    rounds = results.earlier_rounds()
    assert rounds and all(note for _, note, _, _ in rounds)
    page = results.results_page(results.load())
    for name, _, data, _ in rounds:
        assert f"### {name}" in page and all(f"`{f}`" in page for f in data["files"])
    first = sorted((results.EARLIER / rounds[0][0]).glob("*.json"))[0]
    (tmp_path / "r1").mkdir()
    shutil.copy(first, tmp_path / "r1" / first.name)
    with pytest.raises(FileNotFoundError, match="no ROUND.md"):
        results.earlier_rounds(tmp_path)


def test_an_earlier_round_is_set_beside_todays_units_on_its_own_held_out_roads():
    """A round scored on 20 held-out roads a class sits beside today's units scored on those 20 roads (the
    ``SAME_UNITS_EARLIER_ROADS`` round), not beside today's records on 100: a power differs by the roads too."""
    from studies.front import results

    rounds = {name: data for name, _, data, _ in results.earlier_rounds()}
    same = rounds[results.SAME_UNITS_EARLIER_ROADS]
    roads = results.cells(same)[0]["result"]["held_out_roads"]
    assert roads != results.cells(results.load())[0]["result"]["held_out_roads"]
    earlier = next(name for name, d in rounds.items() if name != results.SAME_UNITS_EARLIER_ROADS
                   and results.cells(d)[0]["result"]["held_out_roads"] == roads)
    section = "\n".join(results.earlier_section(results.earlier_rounds(), results.load(), []))
    block = section.split(f"### {earlier}\n", 1)[1].split("\n### ", 1)[0]
    theirs = {(c["class"], c["limit"]) for c in results.cells(rounds[earlier])}
    cell = next(c for c in results.cells(same) if (c["class"], c["limit"]) in theirs)
    row = next(line for line in block.splitlines()
               if line.startswith(f"| {cell['class']} | {results._lim(cell['limit'])} |"))
    assert row.split(" | ")[5] == results._unit(cell["unit"])  # today's units on the same 20 roads
    assert f"today's units ({roads} roads a class)" in block


def test_the_results_page_reads_how_each_run_held_its_ride_from_its_training_trace(tmp_path):
    """Every shipped unit carries its run's lagrange.csv (agents.ship), and the results page reads from it how
    the evaluated ride held the limit over the second half of training; an earlier round's traces, kept beside
    its records, are read the same way."""
    from studies.front import results

    data = results.load()
    traces = results.training_traces(data)
    assert len(traces) == sum(len(c["unit"]["per_seed"]) for c in results.cells(data))  # every seed's trace ships
    page = results.results_page(data)
    assert "## How the ride held during training" in page
    for t in traces:
        h = results.holding(t)
        assert f"| {t['class']} | {results._lim(t['limit'])} | {t['seed']} | {h['n']} | {h['mean']:+.4f} |" in page
    # the figures by hand: a run of four evaluations, the second half 1.0 and 1.02 against a limit of 1.0
    h = results.holding({"ride": [0.9, 0.95, 1.0, 1.02], "limit": 1.0, "lambda": [1.0, 0.5, 0.2, 0.3]})
    assert h["n"] == 2 and h["mean"] == pytest.approx(0.01) and h["rms"] == pytest.approx((0.02**2 / 2) ** 0.5)
    assert h["within"] == 0.5 and h["lambda"] == (0.2, 0.3)
    (tmp_path / "lagrange").mkdir()
    trace = "timesteps,lambda,ride_bound\n20000,1.0,0.99\n40000,0.5,1.01\n"
    (tmp_path / "lagrange" / "C_1.00_s0.csv").write_text(trace)
    only = [c for c in data["cells"] if c["classes"] == ["C"] and c["limit"] == 1.0]
    [t] = results.training_traces({**data, "cells": only}, results.round_trace(tmp_path))
    assert t["steps"] == [20000, 40000] and t["ride"] == [0.99, 1.01] and t["seed"] == 0


def test_the_results_page_names_the_host_and_date_its_records_were_scored_on():
    """A user page states its figures with the machine, date and version: every sweep record of today's cells
    carries its scoring host and date (``studies.front.sweep`` writes them), and the page's footer names them."""
    import json

    from studies.front import results

    data = results.load()
    page = results.results_page(data)
    for f in data["files"]:
        d = json.loads((ROOT / f).read_text())
        assert d["machine"] and d["date"], f
        assert f"{d['machine']}, {d['date']}" in page.split("## Configuration, version and commands")[1]


def test_the_citation_cites_the_software_and_lists_the_paper():
    import yaml

    import rhes_gym

    cff = yaml.safe_load((ROOT / "CITATION.cff").read_text())
    assert cff["type"] == "software" and cff["version"] == rhes_gym.__version__ and "preferred-citation" not in cff
    assert [r["doi"] for r in cff["references"]] == ["10.3934/mbe.2019314"]


def test_the_robustness_report_renders_its_committed_page_from_its_records_alone():
    """studies/robustness/report.py is a function of the study's records: from docs/evaluation/robustness.json it
    writes the committed ROBUSTNESS.md again (but the dated line under its title)."""
    import json

    from studies.robustness.report import markdown
    from studies.robustness.study import ENV_ID, RANGES

    d = json.loads((ROOT / "docs" / "evaluation" / "robustness.json").read_text())
    classes = sorted({r["road_class"] for r in d["summary"]})
    text = markdown(d["summary"], classes, 20, 51, "python -m studies.robustness.study --no-progress", ENV_ID, RANGES)
    committed = (ROOT / "docs" / "evaluation" / "ROBUSTNESS.md").read_text()

    def body(t):
        return [line for line in t.splitlines() if not line.startswith("*A dated study report")]

    assert body(text) == body(committed)


@pytest.mark.slow
def test_evaluate_at_ride_reproduces_the_readmes_row_of_a_shipped_unit(tmp_path):
    """``evaluate.py --at-ride 1.0 --model agents/pretrained/ride_limit/C_1.00`` gives the figures of the record
    behind the README's row (bitwise on the host the records were made on; torch's kernels elsewhere move a
    policy's episodes by up to ``agents.models.CROSS_HOST_REL``)."""
    import json
    import subprocess
    import sys

    from agents.models import CROSS_HOST_REL
    from studies.front import results

    cell = next(c for c in results.cells(results.load()) if c["class"] == "C" and c["limit"] == 1.0)
    out = tmp_path / "r.json"
    proc = subprocess.run([sys.executable, "evaluate.py", "--at-ride", "1.0", "--road-classes", "C", "--model",
                           "agents/pretrained/ride_limit/C_1.00", "--json", str(out), "--out", str(tmp_path),
                           "--no-progress"], cwd=ROOT, capture_output=True, text=True, timeout=1800)
    assert proc.returncode == 0, proc.stderr[-2000:]
    model = next(r for r in json.loads(out.read_text())["rows"] if r["kind"] == "model")
    for key in ("power_w", "ride"):
        assert model[key] == pytest.approx(cell["unit"][key], rel=CROSS_HOST_REL)
    assert model["vs"]["best rule"]["against"] == cell["unit"]["vs"]["best rule"]["against"]
    # the README's last column: the rules read at the unit's own ride (a difference of powers: the tolerance is
    # the replay's on the unit's power)
    mine, recorded = model["at_own_ride"]["rules"], cell["unit"]["at_own_ride"]["rules"]
    assert mine["family"] == recorded["family"] and mine["between"] == recorded["between"]
    assert mine["mean"] == pytest.approx(recorded["mean"], abs=CROSS_HOST_REL * cell["unit"]["power_w"])
