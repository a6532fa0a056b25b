"""Road profiles: ISO 8608 random roads (Zheng & Gao 2019, Section 3.1, eqs. 1-2, Table 1) and measured ones.

Knows nothing of the car. A road is a height profile z(x) in metres over a distance in metres; the
simulator drives it at a constant speed, w(t) = z(x_start + v t).

ISO roads are harmonic superpositions with harmonics at multiples of 2 pi / length (so a road never repeats
itself within its length) over the paper's band [0.02 pi, 6 pi] rad/m, uniform random phases, and amplitudes
a_k = sqrt(2 * integral of Phi over the harmonic's bin); to second order in the bin width this is the
sqrt(2 Phi(Omega_k) dOmega) of docs/MODEL.md, and it makes the profile's variance equal the band's analytic
variance exactly. ``height`` sums the harmonics exactly; the simulator evaluates a cubic Hermite table of
values and exact slopes on a fine grid (a few millimetres), built once by FFT, within about 1e-6 of the sum.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from . import native
from . import validation as V

ISO_CLASSES = "ABCDEFGH"
COMMON_CLASSES = "ABCD"  # the ISO classes of ordinary roads: the env's default and a mixed road's segments
OMEGA_0 = 1.0  # [rad/m] reference angular spatial frequency (eq. 1)
OMEGA_MIN = 0.02 * math.pi  # [rad/m] lower band limit (Section 3.1)
OMEGA_MAX = 6.0 * math.pi  # [rad/m] upper band limit (Section 3.1)
N_0 = 0.1  # [cycles/m] reference spatial frequency of ISO 8608's G_d(n)
DEFAULT_DX = 0.004  # [m] target spacing of the simulator's Hermite table
MAX_TABLE_POINTS = 2**23  # the work limit of a road's tables: about 33 km at DEFAULT_DX (200 MiB)


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def iso_phi0(road_class: str) -> float:
    """Phi(Omega_0) [m^3] of an ISO 8608 class: the geometric mean of Table 1 (4^i x 1e-6 m^3)."""
    if not isinstance(road_class, str) or len(road_class) != 1 or road_class.upper() not in ISO_CLASSES:
        raise ValueError(f"road_class = {road_class!r} is not valid; choose one of {', '.join(ISO_CLASSES)}")
    return 4.0 ** ISO_CLASSES.index(road_class.upper()) * 1e-6


def iso_psd(road_class: str, omega, waviness: float = 2.0):
    """Target displacement PSD Phi(Omega) [m^3 = m^2/(rad/m)] of eq. (2) inside the band, zero outside."""
    omega = np.asarray(omega, dtype=float)
    phi = iso_phi0(road_class) * (np.maximum(omega, 1e-300) / OMEGA_0) ** (-waviness)
    return np.where((omega >= OMEGA_MIN) & (omega <= OMEGA_MAX), phi, 0.0)


def iso_band_variance(road_class: str, waviness: float = 2.0, band=(OMEGA_MIN, OMEGA_MAX)) -> float:
    """Analytic variance [m^2] of an ISO road over a band: the integral of Phi(Omega)."""
    return _psd_integral(iso_phi0(road_class), waviness, band[0], band[1])


def iso_input_power(road_class: str, speed: float, k_t: float) -> float:
    """Mean power [W] a w = 2 road puts into a quarter car through an undamped tyre: pi^2 k_t n0^2 G_d(n0) v.

    With G_d(n) = 2 pi Phi(2 pi n) this is (pi / 2) k_t Phi(Omega_0) v, whatever the suspension
    (docs/MODEL.md): the bound no controller can regenerate more than on average.
    """
    g_d = 2.0 * math.pi * float(iso_psd(road_class, 2.0 * math.pi * N_0))
    return math.pi**2 * k_t * N_0**2 * g_d * speed


def _psd_integral(phi0: float, waviness: float, lo: float, hi: float) -> float:
    if hi <= lo:
        return 0.0
    if abs(waviness - 1.0) < 1e-12:
        return phi0 * OMEGA_0 * math.log(hi / lo)
    e = 1.0 - waviness
    return phi0 * OMEGA_0**waviness * (hi**e - lo**e) / e


def _check_positive(name: str, value, unit: str) -> float:
    return V.number(name, value, 0.0, math.inf, unit, lo_open=True)


def _generator(seed, rng) -> np.random.Generator:
    """The generator a road draws from: a fresh one from ``seed``, or ``rng`` itself (not both)."""
    if seed is not None and rng is not None:
        raise ValueError("give either seed or rng, not both")
    if rng is None:
        return np.random.default_rng(V.seed(seed))
    if not isinstance(rng, np.random.Generator):
        raise ValueError(f"rng = {rng!r} must be a numpy.random.Generator")
    return rng


def table_points(length: float, dx: float = DEFAULT_DX) -> int:
    """Knots of an ISO road's Hermite table: a power of two of at least length / dx, and enough to hold its
    highest harmonic (the FFT that builds it)."""
    k_hi = math.ceil(OMEGA_MAX * length / (2.0 * math.pi) + 0.5) - 1
    return max(1 << max(10, math.ceil(math.log2(max(length / dx, 1.0)))), 4 * int(k_hi) + 4)


def check_table_work(name: str, value, unit: str, length: float, dx: float, copies: int = 1) -> None:
    """Refuse, before allocating, a road whose tables would hold more than MAX_TABLE_POINTS knots."""
    points = copies * table_points(length, dx)
    if points > MAX_TABLE_POINTS:
        raise V.work_limit_error(name, value, unit, f"{points:.3g} table knots ({24 * points / 2**20:,.0f} MiB)",
                                 f"{MAX_TABLE_POINTS:,} knots (about {MAX_TABLE_POINTS * DEFAULT_DX / 1e3:.0f} km of "
                                 f"road at dx = {DEFAULT_DX * 1e3:g} mm)", "drive a shorter road or a coarser dx")


@dataclass(frozen=True, eq=False)
class Road:
    """A road profile from ``x_start`` to ``x_start + length`` [m].

    Build one with ``Road.iso8608``, ``Road.from_profile``, ``Road.flat`` or ``Road.mixed``. ``knots``,
    ``z`` and ``dz`` are the cubic Hermite table (positions [m], heights [m], slopes [-]) the simulator uses.
    """

    knots: np.ndarray
    z: np.ndarray
    dz: np.ndarray
    kind: str
    road_class: str | None = None
    waviness: float = 2.0
    omegas: np.ndarray | None = None  # [rad/m] harmonics of an ISO road
    amplitudes: np.ndarray | None = None  # [m]
    phases: np.ndarray | None = None  # [rad]
    segments: tuple = ()  # ((x_from, x_to, class), ...) of a mixed road

    @property
    def x_start(self) -> float:
        """First position [m]."""
        return float(self.knots[0])

    @property
    def length(self) -> float:
        """Length [m]."""
        return float(self.knots[-1] - self.knots[0])

    @property
    def is_standard_iso(self) -> bool:
        """An ISO 8608 road of its class's definition (waviness 2): its input power and passive ride are the
        class's analytic values."""
        return self.kind == "iso8608" and abs(self.waviness - 2.0) < 1e-12

    # ----------------------------------------------------------------------------------------------- builders
    @classmethod
    def iso8608(
        cls,
        road_class: str,
        length: float = 100.0,
        seed: int | None = None,
        rng: np.random.Generator | None = None,
        waviness: float = 2.0,
        dx: float = DEFAULT_DX,
    ) -> "Road":
        """A random ISO 8608 road of class A-H (geometric-mean roughness of Table 1).

        Args:
            road_class: "A" to "H".
            length: road length [m], > 0; the harmonics are spaced 2 pi / length, so it does not repeat.
            seed: seed of a fresh ``numpy.random.default_rng``; or give ``rng`` (not both).
            rng: a ``numpy.random.Generator`` to draw the phases from (an env's ``np_random``).
            waviness: exponent w of eq. (1); 2 defines the ISO classes (the paper's eq. 2 mentions 1.5).
            dx: target spacing [m] of the simulator's table.
        """
        phi0 = iso_phi0(road_class)
        length = _check_positive("length", length, "m")
        dx = _check_positive("dx", dx, "m")
        waviness = V.number("waviness", waviness, 0.5, 4.0)
        long = table_points(length) > MAX_TABLE_POINTS  # too long at any dx, or too fine a dx
        check_table_work("length" if long else "dx", length if long else dx, "m", length, dx)
        rng = _generator(seed, rng)
        d_omega = 2.0 * math.pi / length
        # every harmonic whose bin [(k - 1/2), (k + 1/2)] d_omega overlaps the band carries that overlap's power
        k_lo = max(1, math.floor(OMEGA_MIN / d_omega - 0.5) + 1)
        k_hi = math.ceil(OMEGA_MAX / d_omega + 0.5) - 1
        k = np.arange(k_lo, k_hi + 1)
        if k.size == 0:
            raise ValueError(f"length = {length!r} m is too short for the band [{OMEGA_MIN:.4g}, {OMEGA_MAX:.4g}] rad/m")
        omegas = k * d_omega
        lo = np.maximum((k - 0.5) * d_omega, OMEGA_MIN)
        hi = np.minimum((k + 0.5) * d_omega, OMEGA_MAX)
        power = np.array([_psd_integral(phi0, float(waviness), a, b) for a, b in zip(lo, hi)])
        amplitudes = np.sqrt(2.0 * power)
        phases = rng.uniform(0.0, 2.0 * math.pi, size=k.size)
        # Hermite table by FFT: the harmonics are exact multiples of the grid's fundamental.
        n = 1 << max(10, math.ceil(math.log2(length / dx)))
        n = max(n, 4 * int(k_hi) + 4)
        spec = np.zeros(n, dtype=complex)
        spec[k] = amplitudes * np.exp(1j * phases)
        z = (np.fft.ifft(spec) * n).real
        dz = (np.fft.ifft(spec * 1j * (np.arange(n) * d_omega)) * n).real
        knots = np.linspace(0.0, length, n + 1)
        z = np.append(z, z[0])
        dz = np.append(dz, dz[0])
        return cls(knots, z, dz, "iso8608", road_class.upper(), float(waviness), omegas, amplitudes, phases)

    @classmethod
    def from_profile(cls, x, z) -> "Road":
        """A measured profile: samples ``z`` [m] at strictly increasing positions ``x`` [m].

        Interpolated by a monotone cubic (PCHIP, no overshoot between samples), which passes through every
        sample; the simulator uses the same piecewise cubic.
        """
        from scipy.interpolate import PchipInterpolator

        x = np.asarray(x, dtype=float)
        z = np.asarray(z, dtype=float)
        if x.ndim != 1 or z.ndim != 1 or x.shape != z.shape:
            raise ValueError(f"x and z must be 1-D arrays of one length, got shapes {x.shape} and {z.shape}")
        if x.size < 2:
            raise ValueError(f"a profile needs at least 2 samples, got {x.size}")
        if not np.all(np.isfinite(x)) or not np.all(np.isfinite(z)):
            raise ValueError("x and z must be finite (no NaN or inf)")
        if np.any(np.diff(x) <= 0.0):
            i = int(np.argmax(np.diff(x) <= 0.0))
            raise ValueError(f"x must be strictly increasing; x[{i}] = {x[i]!r} >= x[{i + 1}] = {x[i + 1]!r}")
        if np.any(np.abs(z) > 1.0):
            raise ValueError(f"z must lie within [-1, 1] m, got {np.abs(z).max()!r} m")
        slope = PchipInterpolator(x, z).derivative()(x)
        return cls(x.copy(), z.copy(), np.asarray(slope, dtype=float), "profile")

    @classmethod
    def from_csv(cls, path, x_column: int = 0, z_column: int = 1, unit: float = 1.0) -> "Road":
        """A measured profile from a CSV file: position and height columns (in metres, or in ``unit`` metres:
        1e-3 for millimetres), comma- or whitespace-separated, one header line allowed, ``#`` comments."""
        import os

        if not os.path.isfile(path):
            raise ValueError(f"profile = {str(path)!r} does not exist")
        with open(path) as f:
            lines = [ln.split("#", 1)[0].strip() for ln in f]
        rows = [ln.replace(",", " ").split() for ln in lines if ln]
        if rows and not _is_number(rows[0][0]):
            rows = rows[1:]  # a header
        x, z = [], []
        for k, row in enumerate(rows):
            try:
                x.append(float(row[x_column]) * unit)
                z.append(float(row[z_column]) * unit)
            except (IndexError, ValueError):
                raise ValueError(f"profile {str(path)!r}: data row {k + 1} = {' '.join(row)!r} does not hold numbers "
                                 f"in columns {x_column} and {z_column}") from None
        try:
            return cls.from_profile(x, z)
        except ValueError as exc:
            raise ValueError(f"profile {str(path)!r}: {exc}") from None

    @classmethod
    def flat(cls, length: float = 100.0) -> "Road":
        """A flat road of ``length`` [m]."""
        length = _check_positive("length", length, "m")
        return cls(np.array([0.0, length]), np.zeros(2), np.zeros(2), "flat")

    @classmethod
    def mixed(
        cls,
        classes,
        segment_length: float = 50.0,
        seed: int | None = None,
        rng: np.random.Generator | None = None,
        blend: float = 2.0,
        dx: float = DEFAULT_DX,
    ) -> "Road":
        """Segments of different ISO classes in a row, each ``segment_length`` [m], cross-faded over
        ``blend`` [m] (a raised-cosine fade) so the profile stays smooth at the joints."""
        classes = [c.upper() if isinstance(c, str) else c for c in classes]
        if len(classes) == 0:
            raise ValueError("classes must name at least one ISO class")
        for c in classes:
            iso_phi0(c)
        seg = _check_positive("segment_length", segment_length, "m")
        V.number("blend", blend, 0.0, seg, "m", hi_open=True, hint="shorter than a segment")
        total = seg * len(classes)
        # one road of each class over the whole length, each faded in where its segments lie: the tables grow
        # with the number of classes (at most 8), not of segments, and neighbouring segments of one class join
        # without a fade
        distinct = list(dict.fromkeys(classes))
        check_table_work("segment_length", seg, "m", total, _check_positive("dx", dx, "m"), copies=len(distinct))
        rng = _generator(seed, rng)
        parts = {c: cls.iso8608(c, total, rng=rng, dx=dx) for c in distinct}
        knots = parts[distinct[0]].knots
        z = np.zeros_like(knots)
        dz = np.zeros_like(knots)
        weights = _crossfade(knots, [i * seg for i in range(1, len(classes))], float(blend))
        for c, (wgt, dwgt) in zip(classes, weights):
            z += wgt * parts[c].z
            dz += wgt * parts[c].dz + dwgt * parts[c].z
        segments = tuple((i * seg, (i + 1) * seg, c) for i, c in enumerate(classes))
        return cls(knots, z, dz, "mixed", None, 2.0, segments=segments)

    # --------------------------------------------------------------------------------------------- evaluation
    def height(self, x) -> np.ndarray:
        """Height [m] at positions ``x`` [m] (array in, array out). ISO roads: the exact harmonic sum."""
        xq = np.asarray(x, dtype=float)
        self._check_inside(xq)
        if self.kind == "iso8608":
            return self._harmonic_sum(xq, np.cos, self.amplitudes)
        return self.table_height(xq)

    def slope(self, x) -> np.ndarray:
        """Slope dz/dx [-] at positions ``x`` [m]."""
        xq = np.asarray(x, dtype=float)
        self._check_inside(xq)
        if self.kind == "iso8608":
            return self._harmonic_sum(xq, np.sin, -self.amplitudes * self.omegas)
        return _hermite_many(xq, self.knots, self.z, self.dz)[1]

    def _harmonic_sum(self, xq, wave, weights, chunk: int = 2048) -> np.ndarray:
        """sum_k weights_k wave(Omega_k x + phi_k) at ``xq``, in chunks to bound the memory."""
        flat = xq.ravel() - self.x_start
        out = np.empty(flat.size)
        for i in range(0, flat.size, chunk):
            out[i : i + chunk] = wave(np.outer(flat[i : i + chunk], self.omegas) + self.phases) @ weights
        return out.reshape(xq.shape)

    def table_height(self, x) -> np.ndarray:
        """Height [m] from the simulator's Hermite table (what the solvers see)."""
        xq = np.asarray(x, dtype=float)
        self._check_inside(xq)
        return _hermite_many(xq, self.knots, self.z, self.dz)[0]

    def in_time(self, t, speed: float):
        """Height w [m] and its rate dw/dt [m/s] at times ``t`` [s] driving at ``speed`` [m/s]."""
        speed = _check_positive("speed", speed, "m/s")
        xq = self.x_start + speed * np.asarray(t, dtype=float)
        self._check_inside(xq)
        z, dz = _hermite_many(xq, self.knots, self.z, self.dz)
        return z, speed * dz

    def input_power(self, speed: float, k_t: float) -> float:
        """Estimated mean road input power [W] at ``speed`` for a tyre of stiffness ``k_t`` [N/m].

        ISO roads: ``iso_input_power`` of their class. Other roads: (pi/2) k_t v S, where S is the
        one-sided slope PSD [rad/m]^-1 of the profile if its slope were white over the band, its mean squared
        slope (integrated exactly over the piecewise cubic) divided by the band's width. The env scores a
        measured profile against a passive run over it instead (``rewards.passive_run``).
        """
        speed = _check_positive("speed", speed, "m/s")
        if self.is_standard_iso:
            return iso_input_power(self.road_class, speed, k_t)
        band = OMEGA_MAX - OMEGA_MIN
        return 0.5 * math.pi * k_t * speed * self.mean_squared_slope() / band

    def mean_squared_slope(self) -> float:
        """Mean of (dz/dx)^2 [-] over the road, exact for its piecewise-cubic table (3-point Gauss-Legendre
        on each interval integrates the quartic d(z)^2 exactly)."""
        h = np.diff(self.knots)
        total = 0.0
        for node, weight in zip((-math.sqrt(0.6), 0.0, math.sqrt(0.6)), (5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0)):
            xq = self.knots[:-1] + 0.5 * (1.0 + node) * h
            slope = _hermite_many(xq, self.knots, self.z, self.dz)[1]
            total += weight * float(np.sum(0.5 * h * slope * slope))
        return total / self.length

    def class_at(self, x: float) -> str | None:
        """ISO class at position ``x`` [m] (mixed roads: the segment's)."""
        if self.kind == "mixed":
            for a, b, c in self.segments:
                if a <= x - self.x_start < b:
                    return c
            return self.segments[-1][2]
        return self.road_class

    def _check_inside(self, xq: np.ndarray) -> None:
        if xq.size == 0:
            return
        if not np.all(np.isfinite(xq)):
            raise ValueError("positions must be finite (no NaN or inf)")
        lo, hi = self.knots[0], self.knots[-1]
        tol = 1e-9 * max(1.0, abs(hi))
        if xq.min() < lo - tol or xq.max() > hi + tol:
            raise ValueError(
                f"position {float(xq.min() if xq.min() < lo - tol else xq.max())!r} m is outside the road "
                f"[{lo:g}, {hi:g}] m"
            )


def _smooth_step(x, at, blend):
    """Raised-cosine step from 0 to 1 centred at ``at`` over ``blend`` metres, and its slope."""
    if blend <= 0.0:
        return (x >= at).astype(float), np.zeros_like(x)
    s = np.clip((x - at) / blend + 0.5, 0.0, 1.0)
    inside = (s > 0.0) & (s < 1.0)
    return 0.5 - 0.5 * np.cos(math.pi * s), np.where(inside, 0.5 * math.pi * np.sin(math.pi * s) / blend, 0.0)


def _crossfade(x, joints, blend):
    """Weights (and slopes) of the segments between ``joints``: they sum to one everywhere."""
    steps = [(np.ones_like(x), np.zeros_like(x))] + [_smooth_step(x, j, blend) for j in joints]
    steps.append((np.zeros_like(x), np.zeros_like(x)))
    return [(steps[i][0] - steps[i + 1][0], steps[i][1] - steps[i + 1][1]) for i in range(len(joints) + 1)]


@njit(cache=True, error_model="numpy", inline="always")
def hermite(xq, knots, z, dz):
    """Cubic Hermite value, first and second derivative at ``xq`` on the table (knots, z, dz).

    Uniform tables (ISO and mixed roads) are indexed directly; others by binary search.
    """
    n = knots.size
    x0 = knots[0]
    step = (knots[n - 1] - x0) / (n - 1)
    i = int((xq - x0) / step)
    if i < 0:
        i = 0
    if i > n - 2:
        i = n - 2
    if not (knots[i] <= xq <= knots[i + 1]):
        if xq <= x0:
            i = 0
        elif xq >= knots[n - 1]:
            i = n - 2
        else:
            i = np.searchsorted(knots, xq) - 1
            if i < 0:
                i = 0
            if i > n - 2:
                i = n - 2
    h = knots[i + 1] - knots[i]
    s = (xq - knots[i]) / h
    y0, y1 = z[i], z[i + 1]
    m0, m1 = dz[i] * h, dz[i + 1] * h
    s2 = s * s
    s3 = s2 * s
    val = (2 * s3 - 3 * s2 + 1) * y0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * y1 + (s3 - s2) * m1
    d1 = ((6 * s2 - 6 * s) * y0 + (3 * s2 - 4 * s + 1) * m0 + (-6 * s2 + 6 * s) * y1 + (3 * s2 - 2 * s) * m1) / h
    d2 = ((12 * s - 6) * y0 + (6 * s - 4) * m0 + (-12 * s + 6) * y1 + (6 * s - 2) * m1) / (h * h)
    return val, d1, d2


@njit(cache=True, error_model="numpy", inline="always")
def road_inputs(t, knots, z, dz, x_start, speed):
    """The road as a car driving it at ``speed`` [m/s] from ``x_start`` [m] meets it at time ``t`` [s]:
    height w [m], its rate dw/dt [m/s] and its second rate [m/s^2] (compiled; ``Road.in_time`` for arrays)."""
    val, d1, d2 = hermite(x_start + speed * t, knots, z, dz)
    return val, speed * d1, speed * speed * d2


@njit(cache=True, error_model="numpy")
def _hermite_arrays(xq, knots, z, dz, out_z, out_dz):
    for j in range(xq.size):
        v, d1, _ = hermite(xq[j], knots, z, dz)
        out_z[j] = v
        out_dz[j] = d1


def _hermite_many(xq, knots, z, dz):
    flat = np.ascontiguousarray(np.asarray(xq, dtype=float).ravel())
    oz = np.empty(flat.size)
    odz = np.empty(flat.size)
    (native.hermite_many if native.ENGINE == "c" else _hermite_arrays)(flat, knots, z, dz, oz, odz)
    return oz.reshape(np.shape(xq)), odz.reshape(np.shape(xq))
