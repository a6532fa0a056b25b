"""Ride comfort: the ISO 2631-1 frequency weighting W_k for vertical whole-body vibration.

W_k is the product of a band limit (high pass at 0.4 Hz and low pass at 100 Hz, both Q = 1/sqrt(2)), an
acceleration-velocity transition (f3 = f4 = 12.5 Hz, Q4 = 0.63) and an upward step (f5 = 2.37 Hz,
Q5 = 0.91; f6 = 3.35 Hz, Q6 = 0.91). It is built from its poles and zeros and discretised by the bilinear
transform into second-order sections (one high-order polynomial would lose accuracy).
"""

from __future__ import annotations

import math

import numpy as np
from scipy import signal

F1, F2, F3, F4, F5, F6 = 0.4, 100.0, 12.5, 12.5, 2.37, 3.35  # [Hz]
Q1, Q4, Q5, Q6 = 1.0 / math.sqrt(2.0), 0.63, 0.91, 0.91


def _quadratic_roots(w: float, q: float) -> np.ndarray:
    """Roots of s^2 + (w/q) s + w^2."""
    return np.roots([1.0, w / q, w * w])


def wk_zpk():
    """Analog W_k as (zeros, poles, gain) in rad/s."""
    w1, w2, w3, w4, w5, w6 = (2 * math.pi * f for f in (F1, F2, F3, F4, F5, F6))
    zeros = [0.0, 0.0]  # high pass: s^2 / (s^2 + w1 s / Q1 + w1^2)
    poles = list(_quadratic_roots(w1, Q1))
    poles += list(_quadratic_roots(w2, Q1))  # low pass: w2^2 / (s^2 + w2 s / Q1 + w2^2)
    gain = w2 * w2
    zeros.append(-w3)  # transition: (1 + s / w3) / (1 + s / (Q4 w4) + s^2 / w4^2)
    poles += list(_quadratic_roots(w4, Q4))
    gain *= w4 * w4 / w3
    zeros += list(_quadratic_roots(w5, Q5))  # upward step: (s^2 + w5 s/Q5 + w5^2) / (s^2 + w6 s/Q6 + w6^2)
    poles += list(_quadratic_roots(w6, Q6))  # (gain (f5/f6)^2 = 0.5 at low frequency, 1 at high)
    return np.array(zeros, dtype=complex), np.array(poles, dtype=complex), gain


def wk_gain(freq_hz) -> np.ndarray:
    """|W_k| of the analog weighting at ``freq_hz``."""
    z, p, k = wk_zpk()
    _, h = signal.freqs_zpk(z, p, k, worN=2 * np.pi * np.asarray(freq_hz, dtype=float))
    return np.abs(h)


def wk_sos(fs: float) -> np.ndarray:
    """W_k discretised at sample rate ``fs`` [Hz] (bilinear transform) as second-order sections."""
    if not (math.isfinite(fs) and fs > 2 * F2):
        raise ValueError(f"fs = {fs!r} Hz is outside its valid range ({2 * F2:g}, inf): W_k reaches 100 Hz")
    z, p, k = wk_zpk()
    zd, pd, kd = signal.bilinear_zpk(z, p, k, fs)
    return signal.zpk2sos(zd, pd, kd)


def wk_weighted_rms(accel, fs: float) -> float:
    """W_k-weighted RMS [m/s^2] of a vertical acceleration signal sampled at ``fs`` [Hz]."""
    a = np.asarray(accel, dtype=float)
    if a.ndim != 1 or a.size < 2 or not np.all(np.isfinite(a)):
        raise ValueError("accel must be a finite 1-D signal of at least two samples")
    y = signal.sosfilt(wk_sos(fs), a)
    return float(np.sqrt(np.mean(y * y)))
