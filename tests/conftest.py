"""Shared fixtures: the default parameters and a few roads."""

import numpy as np
import pytest

from rhes_gym import RHESParams
from rhes_gym.road import Road


@pytest.fixture(scope="session")
def params():
    return RHESParams()


@pytest.fixture(scope="session")
def road_c():
    return Road.iso8608("C", 100.0, seed=0)


@pytest.fixture
def rng():
    return np.random.default_rng(12345)
