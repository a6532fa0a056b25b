"""ISO 2631-1 W_k weighting: the standard's table of gains, the discretisation, the weighted RMS."""

import numpy as np
import pytest
from scipy import signal

from rhes_gym.comfort import wk_gain, wk_sos, wk_weighted_rms

# ISO 2631-1 Table 3 (W_k) at these one-third-octave centre frequencies
TABLE = {0.5: 0.418, 1.0: 0.482, 2.0: 0.531, 4.0: 0.967, 8.0: 1.036, 16.0: 0.768, 31.5: 0.405}


def test_analog_gains_match_the_standard():
    f = np.array(list(TABLE))
    np.testing.assert_allclose(wk_gain(f), list(TABLE.values()), rtol=0.01)


def test_discrete_sections_match_the_analog_weighting():
    f = np.array(list(TABLE))
    _, h = signal.sosfreqz(wk_sos(1000.0), worN=f, fs=1000.0)
    np.testing.assert_allclose(np.abs(h), wk_gain(f), rtol=0.01)
    assert wk_sos(1000.0).shape == (4, 6)  # second-order sections, not one high-order polynomial


def test_weighted_rms_of_a_sine_is_its_rms_times_the_gain():
    fs = 1000.0
    t = np.arange(0, 60.0, 1 / fs)
    a = 2.0 * np.sin(2 * np.pi * 4.0 * t)
    assert wk_weighted_rms(a[10_000:], fs) == pytest.approx(2.0 / np.sqrt(2) * 0.967, rel=0.02)


def test_bad_input():
    with pytest.raises(ValueError, match="fs = 100.0 Hz"):
        wk_sos(100.0)
    with pytest.raises(ValueError, match="finite 1-D"):
        wk_weighted_rms([np.nan, 1.0], 1000.0)
