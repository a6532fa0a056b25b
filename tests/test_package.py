"""The files users expect, agreeing with each other: one version, a license, a citation, a changelog."""

import re
from pathlib import Path

import rhes_gym

ROOT = Path(__file__).resolve().parent.parent


def test_one_version_everywhere():
    version = rhes_gym.__version__
    assert re.fullmatch(r"\d+\.\d+\.\d+", version)
    assert f'version: "{version}"' in (ROOT / "CITATION.cff").read_text()
    heads = [ln for ln in (ROOT / "CHANGELOG.md").read_text().splitlines() if ln.startswith("## ")]
    released = [h for h in heads if h != "## Unreleased"]
    assert heads[0] in ("## Unreleased", released[0]) and released[0].startswith(f"## {version} ")
    assert 'dynamic = ["version"]' in (ROOT / "pyproject.toml").read_text()  # read from rhes_gym, not repeated


def test_license_and_citation():
    assert (ROOT / "LICENSE").read_text().startswith("MIT License")
    cff = (ROOT / "CITATION.cff").read_text()
    assert "10.3934/mbe.2019314" in cff and "cff-version: 1.2.0" in cff
