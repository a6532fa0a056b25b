"""Parameters of the RHES model: one frozen dataclass per subsystem, a unit on every field.

Values are Zheng & Gao 2019, Tables 2 and 3, and the Section 4 defaults; what the paper leaves unstated
follows ``docs/MODEL.md`` (each such field says why in its comment). Vary a set with
``RHESParams.replace(motor__displacement=8e-6)``; every construction validates every field, so a misspelled,
non-physical or implausible value fails at once with the field, the value, its unit and the valid range.

Each field has two ranges. Its *physical* range (a mass is positive, an efficiency at most 1) always holds.
Its *plausible* range spans what a road vehicle's suspension can have (a quarter car of 20 kg to 5 t, motor
displacements of 0.5 to 100 cc/rev ...); a value outside it is far more often a unit slip than a design, so
it is refused with the likely intended value: ``Motor.displacement = 8.0 m^3/rev is outside its valid range
[5e-07, 0.0001]; did you mean 8e-06 (8 cc/rev)?``. To model something unusual on purpose, set the
subsystem's ``unusual=True`` (``RHESParams().replace(motor__unusual=True, motor__displacement=2e-4)``):
only the physical ranges are then checked for that subsystem.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field, fields

from . import validation

BAR = 1.0e5  # [Pa]
INCH = 0.0254  # [m]
CC = 1.0e-6  # [m^3] one cubic centimetre
LITRE = 1.0e-3  # [m^3]
G = 9.81  # [m/s^2] gravity

PIPE_LAWS = ("laminar", "churchill")

# Physical ranges: (low, high, low_open, high_open)
_POS = (0.0, math.inf, True, True)
_EFF = (0.0, 1.0, True, False)

# Units a value is often given in by mistake: (factor to SI, that unit's name), for the hint of a refusal
_SLIPS = {
    "m^3/rev": ((CC, "cc/rev"), (1e-3, "L/rev")),
    "m^3": ((CC, "cc"), (1e-3, "L")),
    "Pa": ((BAR, "bar"), (1e6, "MPa"), (1e3, "kPa"), (6894.757, "psi")),
    "kg": ((1e-3, "g"),),
    "m": ((1e-3, "mm"), (1e-2, "cm"), (INCH, "inch")),
    "N/m": ((1e3, "kN/m"),),
    "N s/m": ((1e3, "kN s/m"),),
    "m^2/s": ((1e-6, "cSt, mm^2/s"),),
    "kg/m^3": ((1e3, "g/cm^3"),),
    "rad/s": ((2.0 * math.pi / 60.0, "rpm"),),
    "kg m^2": ((1e-4, "kg cm^2"),),
    "H": ((1e-3, "mH"), (1e-6, "uH")),
    "s": ((1e-3, "ms"),),
    "V s/rad": ((60.0 / (2.0 * math.pi * 1000.0), "V/krpm"),),
    "-": ((1e-2, "%"),),
}


def _hint(value: float, unit: str, lo: float, hi: float) -> str:
    for factor, name in _SLIPS.get(unit, ()):
        if lo <= value * factor <= hi:
            return f"did you mean {value * factor:.6g} ({value:g} {name})?"
    return ""


def check_field(cls, name: str, value, unusual: bool = False, label: str | None = None) -> float:
    """Validate ``value`` for field ``name`` of the parameter class ``cls``; the message names ``label``
    (default ``Class.field``). The one check behind every construction and the env's ``precharge=``."""
    f = next(f for f in fields(cls) if f.name == name)
    label = label or f"{cls.__name__}.{name}"
    unit = f.metadata["unit"]
    lo, hi, lo_open, hi_open = f.metadata["physical"]
    v = validation.number(label, value, lo, hi, unit, lo_open=lo_open, hi_open=hi_open)
    plo, phi = f.metadata["plausible"]
    if not unusual and not plo <= v <= phi:
        hint = _hint(v, unit, plo, phi)
        key = next((k for k, c in _SUBSYSTEMS.items() if c is cls), cls.__name__)
        more = f"to model an unusual one on purpose, set {key}__unusual=True"
        raise validation.range_error(label, value, plo, phi, unit, hint=f"{hint} ({more})" if hint else more)
    return v


def _p(default: float, unit: str, plausible: tuple, physical=_POS) -> float:
    return field(default=default, metadata={"unit": unit, "plausible": plausible, "physical": physical})


class _Validated:
    def __post_init__(self) -> None:
        if not isinstance(self.unusual, bool):
            raise ValueError(f"{type(self).__name__}.unusual = {self.unusual!r} must be True or False")
        for f in fields(self):
            if "physical" in f.metadata:
                check_field(type(self), f.name, getattr(self, f.name), self.unusual)


@dataclass(frozen=True)
class QuarterCar(_Validated):
    """Quarter-car body, wheel, spring and tyre (Table 2), the passive damper, the end stops."""

    m_s: float = _p(360.0, "kg", (20.0, 5000.0))  # sprung mass (Table 2)
    m_us: float = _p(40.0, "kg", (5.0, 1000.0))  # unsprung mass (Table 2)
    k_s: float = _p(20_000.0, "N/m", (1e3, 1e6))  # suspension spring (Table 2)
    k_t: float = _p(180_000.0, "N/m", (2e4, 5e6))  # tyre stiffness (Table 2); pushes only (lift-off)
    c: float = _p(1400.0, "N s/m", (50.0, 1e5))  # passive damper (Table 2), used in damper="passive"
    # End stops: elastomer bump stops at both ends of the stroke (not in the paper, see docs/MODEL.md).
    bump_length: float = _p(0.010, "m", (1e-3, 0.1))  # free length of each bump stop, inside the stroke
    k_bump: float = _p(5.0e5, "N/m", (1e4, 1e8))  # elastomer bump-stop stiffness
    k_end: float = _p(5.0e8, "N/m", (1e6, 1e11))  # metal end of stroke, beyond a fully compressed bump stop
    c_bump: float = _p(2000.0, "N s/m", (1.0, 1e6))  # bump-stop damping at full compression (scales with penetration)
    hard_penetration: float = _p(0.008, "m", (1e-4, 0.1))  # penetration that counts as a hard end-stop impact
    unusual: bool = False  # True: check only the physical ranges (module docstring)

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.hard_penetration > self.bump_length:
            raise validation.range_error("QuarterCar.hard_penetration", self.hard_penetration, 0.0,
                                         self.bump_length, "m", lo_open=True, hint="at most bump_length")


@dataclass(frozen=True)
class Cylinder(_Validated):
    """Hydraulic fluid (Table 3) and the double-acting cylinder (eqs. 5-6, Table 3)."""

    rho: float = _p(872.0, "kg/m^3", (600.0, 1200.0))  # fluid density (Table 3)
    nu: float = _p(22e-6, "m^2/s", (1e-6, 1e-3))  # kinematic viscosity at working temperature (Table 3)
    beta_ref: float = _p(12670.0 * BAR, "Pa", (1e8, 1e10))  # Boes reference bulk modulus (eq. 11, Table 3)
    p_ref: float = _p(1000.0 * BAR, "Pa", (1e6, 1e9))  # Boes reference pressure (eq. 11, Table 3)
    bore: float = _p(0.050, "m", (0.01, 0.2))  # piston diameter D (Table 3)
    rod: float = _p(0.028, "m", (0.003, 0.15))  # rod diameter d (Table 3)
    stroke: float = _p(0.250, "m", (0.02, 1.0))  # cylinder stroke S (Table 3)
    x0: float = _p(0.125, "m", (0.005, 1.0))  # piston start position X0 = S/2 (eq. 5, docs/MODEL.md)
    dead_volume: float = _p(10.0 * CC, "m^3", (0.1 * CC, 1e3 * CC))  # per chamber (ports, passages): no chamber volume reaches zero
    unusual: bool = False  # True: check only the physical ranges (module docstring)

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.rod >= self.bore:
            raise validation.range_error("Cylinder.rod", self.rod, 0.0, self.bore, "m", lo_open=True, hi_open=True,
                                         hint="below the bore")
        if self.x0 >= self.stroke:
            raise validation.range_error("Cylinder.x0", self.x0, 0.0, self.stroke, "m", lo_open=True, hi_open=True,
                                         hint="inside the stroke")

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

    d_cv: float = _p(0.375 * INCH, "m", (1e-3, 0.05))  # check-valve port diameter (Table 3)
    c_cv: float = _p(0.7, "-", (0.3, 1.0), _EFF)  # check-valve flow coefficient (Table 3)
    p_lam: float = _p(1.0e3, "Pa", (1.0, 1e5))  # laminar region of the orifice law (docs/MODEL.md regularisation)
    p_sw: float = _p(100.0, "Pa", (1.0, 1e5))  # check-valve opening width (docs/MODEL.md regularisation)
    pipe_length: float = _p(1.0, "m", (0.05, 20.0))  # pipeline length L (Table 3)
    d_pipe: float = _p(0.375 * INCH, "m", (1e-3, 0.05))  # pipeline diameter D_pl (Table 3)
    p_return: float = _p(1.0 * BAR, "Pa", (0.5 * BAR, 20.0 * BAR))  # return line, absolute (Table 3)
    # Beyond the paper: bypass valve motor line -> return; full area = the check-valve port (docs/MODEL.md).
    d_bypass: float = _p(0.375 * INCH, "m", (1e-3, 0.05))  # bypass full-open diameter
    tau_valve: float = _p(0.003, "s", (1e-4, 1.0))  # first-order time constant of the accumulator and bypass valves
    # Pipe friction: "churchill" (default) is Churchill's (1977) friction factor for a smooth pipe, valid through
    # the laminar-turbulent transition, which is eq. (18) below Re ~ 1500; "laminar" is eq. (18) at any flow, the
    # paper's (benchmarks/pipe_law.py: up to 7 % less power with large motors on rough roads, docs/MODEL.md).
    pipe_law: str = field(default="churchill", metadata={"unit": "-"})
    unusual: bool = False  # True: check only the physical ranges (module docstring)

    def __post_init__(self) -> None:
        super().__post_init__()
        validation.choice("Valves.pipe_law", self.pipe_law, PIPE_LAWS)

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

    def reynolds_per_flow(self, nu: float) -> float:
        """Re / Q [s/m^3] in the pipe: Re = 4 |Q| / (pi D nu)."""
        return 4.0 / (math.pi * self.d_pipe * nu)

    @property
    def pipe_volume(self) -> float:
        """Pipeline volume V_pl [m^3] (eq. 28)."""
        return math.pi / 4.0 * self.d_pipe**2 * self.pipe_length


@dataclass(frozen=True)
class Accumulator(_Validated):
    """Gas-charged accumulator (eqs. 12-15, Table 3)."""

    v0: float = _p(0.63e-3, "m^3", (10.0 * CC, 20e-3))  # accumulator capacity V_ac0 (Table 3)
    d_port: float = _p(0.0127, "m", (1e-3, 0.05))  # port diameter D_ac (Table 3)
    p_precharge: float = _p(20.0 * BAR, "Pa", (1.05 * BAR, 300.0 * BAR))  # pre-charge, absolute (Table 3)
    kappa: float = _p(1.4, "-", (1.0, 1.67), (1.0, 2.0, True, False))  # k_ac (Table 3); > 1 (the gas energy)
    c_ac: float = _p(0.7, "-", (0.3, 1.0), _EFF)  # port flow coefficient (unstated: sharp-edged, as the check valves)
    v_empty: float = _p(1.0e-7, "m^3", (1e-10, 1e-5))  # fluid volume over which discharge fades out (empty cannot discharge)
    unusual: bool = False  # True: check only the physical ranges (module docstring)

    @property
    def area_port(self) -> float:
        """Port area A_ac [m^2]."""
        return math.pi / 4.0 * self.d_port**2


@dataclass(frozen=True)
class Motor(_Validated):
    """Hydraulic gear motor (eqs. 19-25); efficiencies and ratings are unstated in the paper."""

    displacement: float = _p(5.7 * CC, "m^3/rev", (0.5 * CC, 100.0 * CC))  # D_m, Section 4 default 5.7 cc/rev
    eta_m: float = _p(0.85, "-", (0.3, 1.0), _EFF)  # mechanical efficiency (unstated: small gear motor 0.80-0.90)
    eta_v: float = _p(0.90, "-", (0.3, 1.0), _EFF)  # volumetric efficiency at the rating (unstated: 0.85-0.93)
    nu_nom: float = _p(30e-6, "m^2/s", (1e-6, 1e-3))  # rating viscosity (unstated: catalogue, about ISO VG32)
    omega_nom: float = _p(314.16, "rad/s", (10.0, 2000.0))  # rated speed, 3000 rpm (unstated: catalogue)
    p_nom: float = _p(100.0 * BAR, "Pa", (1.0 * BAR, 1000.0 * BAR))  # rated pressure for eta_v (unstated: catalogue)
    inertia: float = _p(2e-4, "kg m^2", (1e-6, 0.1))  # J: motor, coupling and generator rotor (unstated)
    c_visc: float = _p(1e-4, "N m s/rad", (1e-7, 1.0))  # C_v viscous shaft friction (eq. 19; unstated, ~10 W at 3000 rpm)
    p_mech_blend: float = _p(0.1, "W", (1e-4, 100.0))  # hydraulic power over which eta_m turns into 1/eta_m (back-driving)
    # eq. (24) as printed divides the displacement flow by eta_v on top of the leakage of eq. (25), counting
    # the volumetric loss twice; False (default) is the corrected reading of docs/MODEL.md.
    literal_eq24: bool = field(default=False, metadata={"unit": "-"})
    unusual: bool = False  # True: check only the physical ranges (module docstring)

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

    k_g: float = _p(0.3, "V s/rad", (0.01, 10.0))  # torque and EMF constant (unstated; 94 V at 3000 rpm)
    r_in: float = _p(0.5, "ohm", (0.01, 100.0))  # armature resistance (unstated)
    l_in: float = _p(1e-3, "H", (1e-6, 1.0))  # armature inductance (unstated)
    unusual: bool = False  # True: check only the physical ranges (module docstring)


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
            raise validation.range_error("QuarterCar.bump_length", car.bump_length, 0.0,
                                         min(cyl.x0, cyl.stroke - cyl.x0), "m", lo_open=True, hi_open=True,
                                         hint="shorter than the stroke on either side of x0")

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

    def furthest_from_defaults(self, n: int = 3) -> list[str]:
        """The ``n`` fields furthest from their defaults (by the ratio of their values), as ``name = value
        unit (default d)``: the likely suspects when a parameter set cannot be integrated."""
        rows = []
        for key, cls in _SUBSYSTEMS.items():
            mine, default = getattr(self, key), cls()
            for f in fields(cls):
                a, b = getattr(mine, f.name), getattr(default, f.name)
                if "physical" in f.metadata and a != b and a > 0 and b > 0:
                    unit = "" if f.metadata["unit"] == "-" else " " + f.metadata["unit"]
                    rows.append((abs(math.log(a / b)), f"{key}.{f.name} = {a:g}{unit} (default {b:g})"))
        return [text for _, text in sorted(rows, reverse=True)[:n]]

    @property
    def static_tyre_deflection(self) -> float:
        """Static tyre compression (m_s + m_us) g / k_t [m]."""
        return (self.car.m_s + self.car.m_us) * G / self.car.k_t

    @property
    def reflected_inertia(self) -> float:
        """Shaft inertia seen at the piston with a closed line, (A_A / D_rad)^2 J [kg] (docs/MODEL.md)."""
        return (self.cylinder.area_a / self.motor.d_rad) ** 2 * self.motor.inertia


_SUBSYSTEMS = {
    "car": QuarterCar,
    "cylinder": Cylinder,
    "valves": Valves,
    "accumulator": Accumulator,
    "motor": Motor,
    "generator": Generator,
}
