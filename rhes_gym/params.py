"""Parameters of the RHES model: one frozen dataclass per subsystem, a unit on every field.

Values are Zheng & Gao 2019, Tables 2 and 3, and the Section 4 defaults; what the paper leaves unstated
follows ``docs/MODEL.md`` (each such field says why in its comment). Vary a set with
``dataclasses.replace``; every construction validates every field, so a misspelled or non-physical value
fails at once with the field, the value and the valid range in the message.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field, fields

import numpy as np

BAR = 1.0e5  # [Pa]
INCH = 0.0254  # [m]
CC = 1.0e-6  # [m^3] one cubic centimetre
G = 9.81  # [m/s^2] gravity

# Validation kinds: (low, high, low_inclusive, high_inclusive)
_POS = (0.0, math.inf, False, False)
_NONNEG = (0.0, math.inf, True, False)
_EFF = (0.0, 1.0, False, True)
_FRAC = (0.0, 1.0, True, True)


def _range_text(lo: float, hi: float, lo_inc: bool, hi_inc: bool) -> str:
    return f"{'[' if lo_inc else '('}{lo:g}, {hi:g}{']' if hi_inc else ')'}"


def _check(obj: object) -> None:
    """Validate every float field of a parameter dataclass against its declared range."""
    for f in fields(obj):
        kind = f.metadata.get("range")
        if kind is None:
            continue
        value = getattr(obj, f.name)
        name = f"{type(obj).__name__}.{f.name}"
        if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
            raise ValueError(f"{name} must be a number, got {value!r}")
        lo, hi, lo_inc, hi_inc = kind
        v = float(value)
        ok = math.isfinite(v) and (v > lo or (lo_inc and v == lo)) and (v < hi or (hi_inc and v == hi))
        if not ok:
            unit = f.metadata.get("unit", "-")
            unit = "" if unit == "-" else f" {unit}"
            raise ValueError(f"{name} = {value!r}{unit} is outside its valid range {_range_text(*kind)}")


def _p(default: float, unit: str, kind=_POS) -> float:
    return field(default=default, metadata={"unit": unit, "range": kind})


class _Validated:
    def __post_init__(self) -> None:
        _check(self)


@dataclass(frozen=True)
class QuarterCar(_Validated):
    """Quarter-car body, wheel, spring and tyre (Table 2), the passive damper, the end stops."""

    m_s: float = _p(360.0, "kg")  # sprung mass (Table 2)
    m_us: float = _p(40.0, "kg")  # unsprung mass (Table 2)
    k_s: float = _p(20_000.0, "N/m")  # suspension spring (Table 2)
    k_t: float = _p(180_000.0, "N/m")  # tyre stiffness (Table 2); pushes only (lift-off)
    c: float = _p(1400.0, "N s/m")  # passive damper (Table 2), used in damper="passive"
    # End stops: elastomer bump stops at both ends of the stroke (not in the paper, see docs/MODEL.md).
    bump_length: float = _p(0.010, "m")  # free length of each bump stop, inside the stroke
    k_bump: float = _p(5.0e5, "N/m")  # elastomer bump-stop stiffness
    k_end: float = _p(5.0e8, "N/m")  # metal end of stroke, beyond a fully compressed bump stop
    c_bump: float = _p(2000.0, "N s/m")  # bump-stop damping at full compression (scales with penetration)
    hard_penetration: float = _p(0.008, "m")  # penetration that counts as a hard end-stop impact

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.hard_penetration > self.bump_length:
            raise ValueError(
                f"QuarterCar.hard_penetration = {self.hard_penetration!r} m is outside its valid range "
                f"(0, bump_length = {self.bump_length:g}]"
            )


@dataclass(frozen=True)
class Cylinder(_Validated):
    """Hydraulic fluid (Table 3) and the double-acting cylinder (eqs. 5-6, Table 3)."""

    rho: float = _p(872.0, "kg/m^3")  # fluid density (Table 3)
    nu: float = _p(22e-6, "m^2/s")  # kinematic viscosity at working temperature (Table 3)
    beta_ref: float = _p(12670.0 * BAR, "Pa")  # Boes reference bulk modulus (eq. 11, Table 3)
    p_ref: float = _p(1000.0 * BAR, "Pa")  # Boes reference pressure (eq. 11, Table 3)
    bore: float = _p(0.050, "m")  # piston diameter D (Table 3)
    rod: float = _p(0.028, "m")  # rod diameter d (Table 3)
    stroke: float = _p(0.250, "m")  # cylinder stroke S (Table 3)
    x0: float = _p(0.125, "m")  # piston start position X0 = S/2 (eq. 5, docs/MODEL.md)
    dead_volume: float = _p(10.0 * CC, "m^3")  # per chamber (ports, passages): no chamber volume reaches zero

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.rod >= self.bore:
            raise ValueError(f"Cylinder.rod = {self.rod!r} m is outside its valid range (0, bore = {self.bore:g})")
        if self.x0 >= self.stroke:
            raise ValueError(f"Cylinder.x0 = {self.x0!r} m is outside its valid range (0, stroke = {self.stroke:g})")

    @property
    def area_a(self) -> float:
        """Cap-end piston area A_A [m^2] (eq. 6)."""
        return math.pi / 4.0 * self.bore**2

    @property
    def area_b(self) -> float:
        """Rod-end annulus area A_B [m^2] (eq. 6)."""
        return math.pi / 4.0 * (self.bore**2 - self.rod**2)


@dataclass(frozen=True)
class Valves(_Validated):
    """Check valves (eqs. 8-9), the pipeline (eqs. 16-18, 28), the return line, the bypass extension."""

    d_cv: float = _p(0.375 * INCH, "m")  # check-valve port diameter (Table 3)
    c_cv: float = _p(0.7, "-", _EFF)  # check-valve flow coefficient (Table 3)
    p_lam: float = _p(1.0e3, "Pa")  # laminar region of the orifice law (docs/MODEL.md regularisation)
    p_sw: float = _p(100.0, "Pa")  # check-valve opening width (docs/MODEL.md regularisation)
    pipe_length: float = _p(1.0, "m")  # pipeline length L (Table 3)
    d_pipe: float = _p(0.375 * INCH, "m")  # pipeline diameter D_pl (Table 3)
    p_return: float = _p(1.0 * BAR, "Pa")  # return line, absolute (Table 3)
    # Beyond the paper: bypass valve motor line -> return; full area = the check-valve port (docs/MODEL.md).
    d_bypass: float = _p(0.375 * INCH, "m")  # bypass full-open diameter
    tau_valve: float = _p(0.003, "s")  # first-order time constant of the accumulator and bypass valves

    @property
    def area_cv(self) -> float:
        """Check-valve port area A_cv [m^2]."""
        return math.pi / 4.0 * self.d_cv**2

    @property
    def area_bypass(self) -> float:
        """Bypass full-open area [m^2]."""
        return math.pi / 4.0 * self.d_bypass**2

    def pipe_resistance(self, rho: float, nu: float) -> float:
        """Laminar pipe resistance R_pl [Pa s/m^3] of eq. 18: dP = 128 nu rho L Q / (pi D^4)."""
        return 128.0 * nu * rho * self.pipe_length / (math.pi * self.d_pipe**4)

    @property
    def pipe_volume(self) -> float:
        """Pipeline volume V_pl [m^3] (eq. 28)."""
        return math.pi / 4.0 * self.d_pipe**2 * self.pipe_length


@dataclass(frozen=True)
class Accumulator(_Validated):
    """Gas-charged accumulator (eqs. 12-15, Table 3)."""

    v0: float = _p(0.63e-3, "m^3")  # accumulator capacity V_ac0 (Table 3)
    d_port: float = _p(0.0127, "m")  # port diameter D_ac (Table 3)
    p_precharge: float = _p(20.0 * BAR, "Pa")  # pre-charge, absolute (Table 3)
    kappa: float = field(default=1.4, metadata={"unit": "-", "range": (1.0, 2.0, False, True)})  # k_ac (Table 3)
    c_ac: float = _p(0.7, "-", _EFF)  # port flow coefficient (unstated: sharp-edged, as the check valves)
    v_empty: float = _p(1.0e-7, "m^3")  # fluid volume over which discharge fades out (empty cannot discharge)

    @property
    def area_port(self) -> float:
        """Port area A_ac [m^2]."""
        return math.pi / 4.0 * self.d_port**2


@dataclass(frozen=True)
class Motor(_Validated):
    """Hydraulic gear motor (eqs. 19-25); efficiencies and ratings are unstated in the paper."""

    displacement: float = _p(5.7 * CC, "m^3/rev")  # D_m, Section 4 default 5.7 cc/rev
    eta_m: float = _p(0.85, "-", _EFF)  # mechanical efficiency (unstated: small gear motor 0.80-0.90)
    eta_v: float = _p(0.90, "-", _EFF)  # volumetric efficiency at the rating (unstated: 0.85-0.93)
    nu_nom: float = _p(30e-6, "m^2/s")  # rating viscosity (unstated: catalogue, about ISO VG32)
    omega_nom: float = _p(314.16, "rad/s")  # rated speed, 3000 rpm (unstated: catalogue)
    p_nom: float = _p(100.0 * BAR, "Pa")  # rated pressure for eta_v (unstated: catalogue)
    inertia: float = _p(2e-4, "kg m^2")  # J: motor, coupling and generator rotor (unstated)
    c_visc: float = _p(1e-4, "N m s/rad")  # C_v viscous shaft friction (eq. 19; unstated, ~10 W at 3000 rpm)
    p_mech_blend: float = _p(0.1, "W")  # hydraulic power over which eta_m turns into 1/eta_m (back-driving)
    # eq. (24) as printed divides the displacement flow by eta_v on top of the leakage of eq. (25), counting
    # the volumetric loss twice; False (default) is the corrected reading of docs/MODEL.md.
    literal_eq24: bool = field(default=False, metadata={"unit": "-"})

    def __post_init__(self) -> None:
        super().__post_init__()
        if not isinstance(self.literal_eq24, bool):
            raise ValueError(f"Motor.literal_eq24 = {self.literal_eq24!r} must be True or False")

    @property
    def d_rad(self) -> float:
        """Displacement per radian D_m / (2 pi) [m^3/rad]."""
        return self.displacement / (2.0 * math.pi)

    def leakage_coefficient(self, nu: float) -> float:
        """K_lk [m^3/(s Pa)] of eq. 23 with D_m per radian (docs/MODEL.md)."""
        return self.d_rad * self.nu_nom * self.omega_nom * (1.0 - self.eta_v) / (self.p_nom * nu)


@dataclass(frozen=True)
class Generator(_Validated):
    """Permanent-magnet DC generator (eqs. 29-33), K_T = K_V = K_g in SI units."""

    k_g: float = _p(0.3, "V s/rad")  # torque and EMF constant (unstated; 94 V at 3000 rpm)
    r_in: float = _p(0.5, "ohm")  # armature resistance (unstated)
    l_in: float = _p(1e-3, "H")  # armature inductance (unstated)


@dataclass(frozen=True)
class RHESParams:
    """The whole RHES parameter set, composed of its subsystems."""

    car: QuarterCar = field(default_factory=QuarterCar)
    cylinder: Cylinder = field(default_factory=Cylinder)
    valves: Valves = field(default_factory=Valves)
    accumulator: Accumulator = field(default_factory=Accumulator)
    motor: Motor = field(default_factory=Motor)
    generator: Generator = field(default_factory=Generator)

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if not isinstance(value, f.type if isinstance(f.type, type) else _SUBSYSTEMS[f.name]):
                raise ValueError(f"RHESParams.{f.name} must be a {_SUBSYSTEMS[f.name].__name__}, got {value!r}")
        cyl, car = self.cylinder, self.car
        if car.bump_length >= cyl.x0 or car.bump_length >= cyl.stroke - cyl.x0:
            raise ValueError(
                f"QuarterCar.bump_length = {car.bump_length!r} m is outside its valid range "
                f"(0, min(x0, stroke - x0) = {min(cyl.x0, cyl.stroke - cyl.x0):g})"
            )

    def replace(self, **changes) -> "RHESParams":
        """Return a copy with fields changed, either whole subsystems or ``subsystem__field`` names.

        Example: ``p.replace(motor__displacement=8e-6, accumulator__p_precharge=3e5)``.
        """
        groups: dict[str, dict] = {}
        direct = {}
        for key, value in changes.items():
            if "__" in key:
                sub, name = key.split("__", 1)
                if sub not in _SUBSYSTEMS:
                    raise ValueError(f"unknown subsystem {sub!r} in {key!r}; valid: {sorted(_SUBSYSTEMS)}")
                valid = {f.name for f in fields(_SUBSYSTEMS[sub])}
                if name not in valid:
                    raise ValueError(f"unknown parameter {key!r}; {sub} has {sorted(valid)}")
                groups.setdefault(sub, {})[name] = value
            else:
                if key not in _SUBSYSTEMS:
                    raise ValueError(f"unknown parameter {key!r}; use a subsystem name or subsystem__field")
                direct[key] = value
        for sub, kw in groups.items():
            direct[sub] = dataclasses.replace(direct.get(sub, getattr(self, sub)), **kw)
        return dataclasses.replace(self, **direct)

    @property
    def static_tyre_deflection(self) -> float:
        """Static tyre compression (m_s + m_us) g / k_t [m]."""
        return (self.car.m_s + self.car.m_us) * G / self.car.k_t

    @property
    def reflected_inertia(self) -> float:
        """Shaft inertia seen at the piston with a closed line, (A_A / D_rad)^2 J [kg] (docs/MODEL.md)."""
        return (self.cylinder.area_a / self.motor.d_rad) ** 2 * self.motor.inertia

    def as_dict(self) -> dict:
        """Nested dict of every field, for writing a resolved configuration."""
        return dataclasses.asdict(self)


_SUBSYSTEMS = {
    "car": QuarterCar,
    "cylinder": Cylinder,
    "valves": Valves,
    "accumulator": Accumulator,
    "motor": Motor,
    "generator": Generator,
}
