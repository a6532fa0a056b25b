"""ISO 8608 roads: realised PSD and variance against the target, determinism, measured profiles, errors."""

import math

import numpy as np
import pytest
from scipy.signal import welch

from rhes_gym.road import (
    OMEGA_MAX,
    OMEGA_MIN,
    Road,
    iso_band_variance,
    iso_input_power,
    iso_phi0,
    iso_psd,
)


def test_class_roughness_is_geometric_mean_of_table_1():
    assert [iso_phi0(c) * 1e6 for c in "ABCDEFGH"] == [1, 4, 16, 64, 256, 1024, 4096, 16384]
    # in cycles per metre: G_d(n0 = 0.1) = 2 pi Phi(2 pi n0) = 16, 64, 256, 1024 x 1e-6 m^3
    for c, gd in zip("ABCD", (16, 64, 256, 1024)):
        assert 2 * math.pi * float(iso_psd(c, 2 * math.pi * 0.1)) * 1e6 == pytest.approx(gd, rel=0.01)


def test_input_power_bound_matches_model_md():
    # about 2.8, 11, 46 and 182 W for classes A-D at 10 m/s with k_t = 180 kN/m
    got = [iso_input_power(c, 10.0, 180e3) for c in "ABCD"]
    assert got == pytest.approx([2.84, 11.37, 45.5, 182.0], rel=0.01)


@pytest.mark.parametrize("road_class", list("ABCD"))
def test_ensemble_psd_and_variance(road_class):
    """20 seeds of 100 m: Welch PSD within 15 % per octave band in 1-16 rad/m; variance within 10 %."""
    dx = 0.02
    psds, variances = [], []
    for seed in range(20):
        road = Road.iso8608(road_class, 100.0, seed=seed)
        x = np.arange(0.0, 100.0, dx)
        z = road.height(x)
        f, p = welch(z, fs=1.0 / dx, nperseg=2048, noverlap=1536, window="hann", detrend=False)
        psds.append(p)
        variances.append(np.mean(z**2))
    omega = 2 * math.pi * f
    phi = np.mean(psds, axis=0) / (2 * math.pi)  # per (rad/m)
    for lo in (1.0, 2.0, 4.0, 8.0):
        band = (omega >= lo) & (omega < 2 * lo)
        ratio = np.trapezoid(phi[band], omega[band]) / np.trapezoid(iso_psd(road_class, omega[band]), omega[band])
        assert abs(ratio - 1.0) < 0.15, (lo, ratio)
    assert abs(np.mean(variances) / iso_band_variance(road_class) - 1.0) < 0.10


def test_upper_limit_convention_is_not_used():
    """Public generators often use the class upper limit (twice the mean): ours is the geometric mean."""
    z = Road.iso8608("C", 100.0, seed=0).height(np.arange(0, 100, 0.02))
    assert np.mean(z**2) == pytest.approx(iso_band_variance("C"), rel=0.05)
    assert np.mean(z**2) < 0.75 * 2 * iso_band_variance("C")


def test_harmonics_do_not_repeat_within_the_road():
    road = Road.iso8608("B", 250.0, seed=3)
    spacing = np.diff(road.omegas)
    assert np.all(spacing <= 2 * math.pi / 250.0 + 1e-12)
    half_bin = math.pi / 250.0
    assert road.omegas.min() > OMEGA_MIN - half_bin and road.omegas.max() < OMEGA_MAX + half_bin
    assert np.all(road.amplitudes > 0)
    z = road.height(np.linspace(0, 250, 5001))
    half = z.size // 2
    assert np.corrcoef(z[:half], z[half : 2 * half])[0, 1] < 0.9


def test_same_seed_same_road_other_seed_other_road():
    a = Road.iso8608("C", 100.0, seed=7).height(np.linspace(0, 100, 1001))
    b = Road.iso8608("C", 100.0, seed=7).height(np.linspace(0, 100, 1001))
    c = Road.iso8608("C", 100.0, seed=8).height(np.linspace(0, 100, 1001))
    np.testing.assert_array_equal(a, b)
    assert np.max(np.abs(a - c)) > 1e-3
    rng1, rng2 = np.random.default_rng(5), np.random.default_rng(5)
    np.testing.assert_array_equal(Road.iso8608("A", 50, rng=rng1).phases, Road.iso8608("A", 50, rng=rng2).phases)


def test_simulator_table_matches_the_harmonic_sum(road_c):
    x = np.linspace(0, 100, 20001)
    exact = road_c.height(x)
    assert np.max(np.abs(road_c.table_height(x) - exact)) < 1e-6 * np.std(exact)
    _, rate = road_c.in_time(x / 10.0, 10.0)
    np.testing.assert_allclose(rate, 10.0 * road_c.slope(x), atol=1e-5 * np.std(rate))


def test_from_profile_reproduces_its_samples():
    rng = np.random.default_rng(0)
    x = np.cumsum(rng.uniform(0.05, 0.2, 400))
    z = 0.01 * np.sin(x) + 0.002 * rng.standard_normal(400)
    road = Road.from_profile(x, z)
    np.testing.assert_allclose(road.height(x), z, rtol=0, atol=1e-15)
    assert road.x_start == x[0] and road.length == pytest.approx(x[-1] - x[0])
    mid = 0.5 * (x[:-1] + x[1:])
    hi = np.maximum(z[:-1], z[1:])
    lo = np.minimum(z[:-1], z[1:])
    assert np.all(road.height(mid) <= hi + 1e-15) and np.all(road.height(mid) >= lo - 1e-15)  # no overshoot


def test_mixed_road_segments():
    road = Road.mixed("BD", segment_length=50.0, seed=1)
    x = np.arange(0, 100, 0.01)
    z = road.table_height(x)
    assert np.std(z[x < 40]) < np.std(z[x > 60])
    assert road.class_at(10.0) == "B" and road.class_at(90.0) == "D"
    assert np.max(np.abs(np.diff(z))) < 0.01  # continuous through the joint


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(road_class="Z"), "road_class = 'Z'"),
        (dict(road_class="C", length=-1.0), r"length = -1.0 m is outside its valid range \(0, inf\)"),
        (dict(road_class="C", length=math.nan), "length = nan"),
        (dict(road_class="C", length=0.01), "too short"),
        (dict(road_class="C", waviness=7.0), "waviness = 7.0"),
        (dict(road_class="C", seed=1, rng=np.random.default_rng(1)), "either seed or rng"),
        (dict(road_class="C", rng=42), "must be a numpy.random.Generator"),
    ],
)
def test_iso8608_bad_input(kwargs, match):
    with pytest.raises(ValueError, match=match):
        Road.iso8608(**kwargs)


@pytest.mark.parametrize(
    "x, z, match",
    [
        ([0, 1, 1, 2], [0, 0, 0, 0], r"strictly increasing; x\[1\]"),
        ([0, 2, 1], [0, 0, 0], "strictly increasing"),
        ([0, 1, 2], [0, math.nan, 0], "finite"),
        ([0, 1, math.inf], [0, 0, 0], "finite"),
        ([0, 1, 2], [0, 0], "one length"),
        ([0], [0], "at least 2"),
        ([[0, 1]], [[0, 1]], "1-D"),
        ([0, 1, 2], [0, 5.0, 0], r"within \[-1, 1\] m"),
    ],
)
def test_from_profile_bad_input(x, z, match):
    with pytest.raises(ValueError, match=match):
        Road.from_profile(x, z)


def test_outside_the_road_is_an_error(road_c):
    with pytest.raises(ValueError, match="outside the road"):
        road_c.height([101.0])
    with pytest.raises(ValueError, match=r"speed = 0.0 m/s is outside its valid range"):
        road_c.in_time([0.0], 0.0)
