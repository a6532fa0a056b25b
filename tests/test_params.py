"""Parameter sets: defaults from the paper, validation of every field, replace()."""

import dataclasses
import math

import pytest

from rhes_gym.params import (
    Accumulator,
    Cylinder,
    Generator,
    Motor,
    QuarterCar,
    RHESParams,
    Valves,
)

SUBSYSTEMS = [QuarterCar, Cylinder, Valves, Accumulator, Motor, Generator]
CROSS_CHECKED = {"bump_length", "hard_penetration", "bore", "rod", "stroke", "x0"}  # bounded by other fields too


def test_paper_values():
    p = RHESParams()
    assert (p.car.m_s, p.car.m_us, p.car.k_s, p.car.k_t, p.car.c) == (360.0, 40.0, 20000.0, 180000.0, 1400.0)
    assert p.cylinder.rho == 872.0 and p.cylinder.nu == 22e-6
    assert p.cylinder.beta_ref == pytest.approx(12670e5) and p.cylinder.p_ref == pytest.approx(1000e5)
    assert p.cylinder.area_a == pytest.approx(math.pi / 4 * 0.05**2)
    assert p.cylinder.area_b == pytest.approx(math.pi / 4 * (0.05**2 - 0.028**2))
    assert p.accumulator.v0 == pytest.approx(0.63e-3) and p.accumulator.p_precharge == pytest.approx(20e5)
    assert p.motor.displacement == pytest.approx(5.7e-6)
    # the inerter the closed line reflects onto the piston (docs/MODEL.md: roughly 900 kg at 5.7 cc)
    assert 850 < p.reflected_inertia < 1000


@pytest.mark.parametrize("cls", SUBSYSTEMS, ids=lambda c: c.__name__)
def test_every_field_rejects_non_physical_values(cls):
    for f in dataclasses.fields(cls):
        if "physical" not in f.metadata:  # the switches (literal_eq24, unusual) are checked below
            continue
        lo, hi, lo_open, hi_open = f.metadata["physical"]
        bad = [math.nan, math.inf, -math.inf, "abc", None]
        bad.append(lo if lo_open else lo - 1.0)
        if math.isfinite(hi):
            bad.append(hi * 1.5 + 1.0 if hi > 0 else hi + 1.0)
        for value in bad:
            for unusual in (False, True):  # physical limits hold even for an unusual subsystem
                with pytest.raises(ValueError) as err:
                    cls(**{f.name: value, "unusual": unusual})
                msg = str(err.value)
                assert f"{cls.__name__}.{f.name}" in msg, msg
                assert repr(value) in msg, msg


@pytest.mark.parametrize("cls", SUBSYSTEMS, ids=lambda c: c.__name__)
def test_every_field_has_a_plausible_range_around_its_default(cls):
    default = cls()
    for f in dataclasses.fields(cls):
        if "plausible" not in f.metadata:
            continue
        lo, hi = f.metadata["plausible"]
        assert lo <= getattr(default, f.name) <= hi, f.name
        assert math.isfinite(lo) and math.isfinite(hi) and lo > 0, f.name
        for value in (lo * 0.5, hi * 2.0):
            if f.metadata["physical"][1] < value or (value == lo * 0.5 and lo * 0.5 <= f.metadata["physical"][0]):
                continue
            with pytest.raises(ValueError, match=rf"{cls.__name__}.{f.name} = .*__unusual=True"):
                cls(**{f.name: value})
            if f.name not in CROSS_CHECKED:
                assert getattr(cls(**{f.name: value, "unusual": True}), f.name) == value  # on purpose: taken


@pytest.mark.parametrize(
    "changes, match",
    [
        (dict(motor__displacement=8.0), r"Motor.displacement = 8.0 m\^3/rev .*did you mean 8e-06 \(8 cc/rev\)"),
        (dict(accumulator__p_precharge=20.0), r"Accumulator.p_precharge = 20.0 Pa .*did you mean 2e\+06 \(20 bar\)"),
        (dict(accumulator__v0=0.63), r"Accumulator.v0 = 0.63 m\^3 .*did you mean 0.00063 \(0.63 L\)"),
        (dict(car__m_s=360000), r"QuarterCar.m_s = 360000 kg .*did you mean 360 "),
        (dict(car__k_s=20.0), r"QuarterCar.k_s = 20.0 N/m .*did you mean 20000 \(20 kN/m\)"),
        (dict(motor__eta_m=85.0), r"Motor.eta_m = 85.0 is outside .*"),
        (dict(motor__omega_nom=3000.0), r"did you mean 314.159 \(3000 rpm\)"),
    ],
)
def test_unit_slips_are_refused_with_the_likely_value(changes, match):
    with pytest.raises(ValueError, match=match):
        RHESParams().replace(**changes)


def test_the_ranges_admit_every_value_the_studies_use():
    from rhes_gym import paper

    for case in paper.section4_cases() + paper.sensitivity_cases() + paper.precharge_cases():
        case.params()  # 5-12 cc, 0.4-1 L, 1.5-20 bar: no error
    p = RHESParams().replace(motor__unusual=True, motor__displacement=2e-4)  # beyond the range, on purpose
    assert p.replace(car__m_s=400.0).motor.displacement == 2e-4  # and it stays so through replace()


def test_error_names_range():
    with pytest.raises(ValueError, match=r"Motor.eta_m = 1.2 is outside its valid range \(0, 1\]"):
        Motor(eta_m=1.2)
    with pytest.raises(ValueError, match=r"QuarterCar.m_s = -1.0 kg is outside its valid range \(0, inf\)"):
        QuarterCar(m_s=-1.0)
    with pytest.raises(ValueError, match="Generator.r_in = 0.0 ohm"):
        Generator(r_in=0.0)


def test_switch_must_be_a_bool():
    with pytest.raises(ValueError, match="Motor.literal_eq24 = 'yes' must be True or False"):
        Motor(literal_eq24="yes")


def test_cross_field_checks():
    with pytest.raises(ValueError, match="Cylinder.rod"):
        Cylinder(rod=0.06)
    with pytest.raises(ValueError, match="Cylinder.x0"):
        Cylinder(x0=0.3)
    with pytest.raises(ValueError, match="hard_penetration"):
        QuarterCar(hard_penetration=0.02)


def test_replace_by_subsystem_field():
    p = RHESParams().replace(motor__displacement=8e-6, accumulator__p_precharge=3e5)
    assert p.motor.displacement == 8e-6 and p.accumulator.p_precharge == 3e5
    assert RHESParams().motor.displacement == pytest.approx(5.7e-6)  # frozen original untouched
    with pytest.raises(ValueError, match="unknown parameter 'motor__displacment'"):
        RHESParams().replace(motor__displacment=8e-6)
    with pytest.raises(ValueError, match="unknown subsystem 'engine'"):
        RHESParams().replace(engine__power=1.0)
    with pytest.raises(ValueError, match="Motor.eta_v"):
        RHESParams().replace(motor__eta_v=0.0)
    with pytest.raises(dataclasses.FrozenInstanceError):
        RHESParams().motor.displacement = 1.0


def test_subsystem_type_checked():
    with pytest.raises(ValueError, match="RHESParams.motor must be a Motor"):
        RHESParams(motor=Generator())
