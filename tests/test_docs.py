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
