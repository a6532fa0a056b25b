"""The layout of the env's arrays, declared once: sensors, action inputs, per-car scalars, step results (info
fields), termination codes and the compiled engine's shared settings, each a table of names, units and order.

The engine (``engine``), the envs (``env``, ``vector``), their read-out (``readout``) and the tools above them
take every index from here. Each table's index constants are unpacked right below it by ``Fields.unpack``,
which refuses a list that is not the table's names in the table's order: adding a row means adding its
constant in the same place, and a mismatch fails at import, never as a wrong column.
"""

from __future__ import annotations

from typing import NamedTuple

from .params import BAR
from .rewards import N_SPEC


class Field(NamedTuple):
    """One named field: its unit, how many slots it takes, what it is, and (info fields) its info key."""

    name: str
    unit: str
    doc: str = ""
    width: int = 1
    key: str | None = None


class Fields(tuple):
    """An ordered table of ``Field`` rows; a field's index is its first slot, the sum of the widths before it."""

    def __new__(cls, *rows):
        fields = tuple(Field(*r) if not isinstance(r, Field) else r for r in rows)
        names = [f.name for f in fields]
        if len(set(names)) != len(names):
            raise ValueError(f"a field name is declared twice in {names}")
        return super().__new__(cls, fields)

    @property
    def names(self) -> tuple:
        return tuple(f.name for f in self)

    @property
    def size(self) -> int:
        """The slots of the whole table."""
        return sum(f.width for f in self)

    def index(self, name: str) -> int:  # type: ignore[override]
        """The first slot of field ``name``."""
        k = 0
        for f in self:
            if f.name == name:
                return k
            k += f.width
        raise KeyError(f"{name!r} is not a field; the fields are {', '.join(self.names)}")

    def unpack(self, *names: str) -> tuple:
        """Every field's first slot, in order, for unpacking into constants: ``names`` must be the table's names
        in the table's order (so the constants and the table cannot drift apart)."""
        if tuple(names) != self.names:
            raise ValueError(f"the constants {names} do not match the table's fields {self.names} in order")
        return tuple(self.index(n) for n in names)

    def keyed(self) -> tuple:
        """``(info key, index)`` of every field that has an info key, in order."""
        return tuple((f.key, self.index(f.name)) for f in self if f.key)


# ------------------------------------------------------------------------------------------------ action
# The commanded inputs, in the order of the engine's CMD columns and of an action's entries (``action_mode``)
ACTIONS = Fields(
    ("load", "ohm", "electrical load R_L, on a log scale over load_range"),
    ("valve", "-", "accumulator-port valve opening in [0, 1]"),
    ("bypass", "-", "bypass valve opening in [0, 1] (an extension beyond the paper)"),
)
CMD_LOAD, CMD_VALVE, CMD_BYPASS = ACTIONS.unpack("load", "valve", "bypass")
ACTION_INPUTS = ACTIONS.names


def commands(load: float, valve: float, bypass: float) -> tuple:
    """The held commands, load [ohm] and openings [0-1], in the CMD columns' order."""
    cmd = [0.0] * ACTIONS.size
    cmd[CMD_LOAD], cmd[CMD_VALVE], cmd[CMD_BYPASS] = load, valve, bypass
    return tuple(cmd)

# ------------------------------------------------------------------------------------------------ sensors
# Observation entries: the sensors (value / scale, clipped to +-OBS_CLIP), then the last action, the speed and
# the road preview. ``scale`` is the value that maps to 1. The unit of the pressures is Pa gauge.
SENSORS = (
    ("travel", 0.05, "m", "suspension travel X = x_s - x_us"),
    ("travel_rate", 0.5, "m/s", "travel rate dX/dt"),
    ("body_velocity", 0.5, "m/s", "sprung-mass velocity"),
    ("wheel_velocity", 1.0, "m/s", "unsprung-mass velocity"),
    ("body_accel", 5.0, "m/s^2", "sprung-mass acceleration"),
    ("p_a", 20 * BAR, "Pa gauge", "cylinder chamber A pressure"),
    ("p_b", 20 * BAR, "Pa gauge", "cylinder chamber B pressure"),
    ("p_m", 20 * BAR, "Pa gauge", "motor inlet line pressure"),
    ("p_ac", 20 * BAR, "Pa gauge", "accumulator gas pressure"),
    ("shaft_speed", 300.0, "rad/s", "motor and generator shaft speed"),
    ("current", 5.0, "A", "armature current"),
)
FULL_SENSORS = tuple((name, scale, unit) for name, scale, unit, _ in SENSORS)  # sensors="full"
SENSOR_FIELDS = Fields(*((name, unit, doc) for name, _, unit, doc in SENSORS))
(S_TRAVEL, S_TRAVEL_RATE, S_BODY_VEL, S_WHEEL_VEL, S_BODY_ACC, S_PA, S_PB, S_PM, S_PAC, S_OMEGA,
 S_CURRENT) = SENSOR_FIELDS.unpack("travel", "travel_rate", "body_velocity", "wheel_velocity", "body_accel", "p_a",
                                   "p_b", "p_m", "p_ac", "shaft_speed", "current")
N_SENSORS = SENSOR_FIELDS.size
SENSOR_SCALE = {name: scale for name, scale, _ in FULL_SENSORS}
CAR_SENSORS = ("travel", "travel_rate", "body_accel", "p_m", "current")  # sensors="car": what a car can measure
SENSOR_SETS = {"full": SENSOR_FIELDS.names, "car": CAR_SENSORS}
SPEED_SCALE = 20.0  # [m/s] the observation's speed entry is the speed over this
OBS_CLIP = 10.0  # observations saturate at +-10 scale units (far outside any valid state)
PREVIEW_SCALE = 0.01  # [m] the preview's heights are observed in centimetres


def observation_names(sensors: str, action_inputs: tuple, preview: tuple = (0.0, 0)) -> list:
    """The observation's entries by name, in order: the sensors of the set ``sensors``, ``last_<input>`` per
    action input, ``speed``, then ``preview_<d>m`` per preview point."""
    dist, points = preview
    return (list(SENSOR_SETS[sensors]) + [f"last_{a}" for a in action_inputs] + ["speed"]
            + [f"preview_{dist * (k + 1) / points:g}m" for k in range(points)])


# ------------------------------------------------------------------------------------- per-car scalars (SC)
CAR_SCALARS = Fields(
    ("t", "s", "time since the car's rest start"),
    ("h", "s", "the solver's next step size, carried across intervals"),
    ("speed", "m/s", "driving speed"),
    ("x_start", "m", "road position at t = 0"),
    ("x_end", "m", "road position where the episode truncates"),
    ("road_power", "W", "the road's input power, the power term's normaliser"),
    ("passive_accel", "m/s^2", "the passive damper's RMS body acceleration, the comfort term's normaliser"),
    ("done", "-", "1 once the episode has terminated or truncated"),
)
SC_T, SC_H, SC_SPEED, SC_XSTART, SC_XEND, SC_PROAD, SC_APASS, SC_DONE = CAR_SCALARS.unpack(
    "t", "h", "speed", "x_start", "x_end", "road_power", "passive_accel", "done")
N_SC = CAR_SCALARS.size

# --------------------------------------------------------------------------- step results (INFO columns)
# ``key``: the info key the envs report the column under (the reward terms under info["rewards"], the ledger at
# an episode's end only); columns without a key are read by the envs themselves.
STEP_RESULTS = Fields(
    ("reward", "-", "the step's reward"),
    ("t_power", "-", "reward term: power over the road's input power", 1, "power"),
    ("t_comfort", "-", "reward term: -(a_rms / a_passive)^2", 1, "comfort"),
    ("t_travel", "-", "reward term: -(travel / 5 cm)^2", 1, "travel"),
    ("t_end", "-", "reward term: -end_stop_penalty on a hard impact", 1, "end_stop"),
    ("excess", "-", "constrained mode: -max(0, (a_rms / a_passive)^2 - comfort_limit^2)", 1, "comfort_excess"),
    ("power", "W", "regenerated power net of valve actuation", 1, "power_w"),
    ("regen", "W", "regenerated power I^2 R_L (eq. 33)", 1, "regenerated_power_w"),
    ("acc_rms", "m/s^2", "the step's RMS body acceleration", 1, "body_accel_rms_mps2"),
    ("force", "N", "damping force beyond its static value", 1, "damping_force_n"),
    ("tyre", "N", "dynamic tyre load", 1, "dynamic_tyre_load_n"),
    ("travel", "m", "suspension travel", 1, "travel_m"),
    ("pen", "m", "the step's largest end-stop penetration", 1, "penetration_m"),
    ("load", "ohm", "load held in the step", 1, "load_ohm"),
    ("valve", "-", "accumulator-port valve command", 1, "valve"),
    ("bypass", "-", "bypass valve command", 1, "bypass"),
    ("road_power", "W", "the power term's normaliser", 1, "road_power_w"),
    ("passive_accel", "m/s^2", "the comfort term's normaliser", 1, "passive_accel_rms_mps2"),
    ("speed", "m/s", "driving speed", 1, "speed_mps"),
    ("x_pos", "m", "the wheel's road position"),
    ("time", "s", "time at the step's end"),
    ("code", "-", "termination code (T_*)"),
    ("trunc", "-", "1 when the road ended"),
    ("led_road", "J", "ledger: road work over the episode", 1, "ledger_road_work_j"),
    ("led_regen", "J", "ledger: regenerated energy", 1, "ledger_regenerated_j"),
    ("led_res", "J", "ledger: residual of road work = regenerated + losses + stored", 1, "ledger_residual_j"),
    ("led_rel", "-", "ledger: residual over the episode's energy scale", 1, "ledger_residual_rel"),
    ("acc", "m/s^2", "body acceleration at the step's end"),
    ("cost", "-", "the ride cost (a_rms / a_passive)^2, unclipped: its episode mean is the episode's ride squared "
     "(Safety-Gymnasium's cost)", 1, "cost"),
)
(I_REWARD, I_T_POWER, I_T_COMFORT, I_T_TRAVEL, I_T_END, I_EXCESS, I_POWER, I_REGEN, I_ACC_RMS, I_FORCE, I_TYRE,
 I_TRAVEL, I_PEN, I_LOAD, I_VALVE, I_BYPASS, I_PROAD, I_APASS, I_SPEED, I_XPOS, I_TIME, I_CODE, I_TRUNC,
 I_LED_ROAD, I_LED_REGEN, I_LED_RES, I_LED_REL, I_ACC, I_COST) = STEP_RESULTS.unpack(
    "reward", "t_power", "t_comfort", "t_travel", "t_end", "excess", "power", "regen", "acc_rms", "force", "tyre",
    "travel", "pen", "load", "valve", "bypass", "road_power", "passive_accel", "speed", "x_pos", "time", "code",
    "trunc", "led_road", "led_regen", "led_res", "led_rel", "acc", "cost")
N_INFO = STEP_RESULTS.size
_TERM_COLUMNS = ("t_power", "t_comfort", "t_travel", "t_end")
_LEDGER_COLUMNS = ("led_road", "led_regen", "led_res", "led_rel")
# (info key, column) of the step's reward terms, of the values every step reports, and of the ledger
TERM_KEYS = tuple((f.key, STEP_RESULTS.index(f.name)) for f in STEP_RESULTS if f.name in _TERM_COLUMNS)
LEDGER_KEYS = tuple((f.key, STEP_RESULTS.index(f.name)) for f in STEP_RESULTS if f.name in _LEDGER_COLUMNS)
INFO_KEYS = tuple((f.key, STEP_RESULTS.index(f.name)) for f in STEP_RESULTS
                  if f.key and f.name not in _TERM_COLUMNS + _LEDGER_COLUMNS + ("excess",))

# ------------------------------------------------------------------------------------ termination codes
TERMINATION_CODES = Fields(
    ("none", "-", "the episode goes on"),
    ("solver", "-", "solver failure: fast solver: step size collapsed"),
    ("nonfinite", "-", "non-finite state"),
    ("pressure", "-", "pressure above 400 bar (outside the model's validity)"),
    ("impact", "-", "hard end-stop impact"),
)
T_NONE, T_SOLVER, T_NONFINITE, T_PRESSURE, T_IMPACT = TERMINATION_CODES.unpack(
    "none", "solver", "nonfinite", "pressure", "impact")
TERMINATIONS = {TERMINATION_CODES.index(f.name): f.doc for f in TERMINATION_CODES if f.name != "none"}

# ------------------------------------------------------------------ the engine's shared settings (CFG, ICFG)
CONFIG_FLOATS = Fields(
    ("dt", "s", "control interval"),
    ("rtol", "-", "the fast solver's relative tolerance"),
    ("hmax", "s", "the fast solver's largest step"),
    ("load_lo", "ohm", "the action's lowest load"),
    ("load_hi", "ohm", "the action's highest load"),
    ("act_power", "W", "valve actuation power at full opening"),
    ("p_max", "Pa", "pressure above which the episode ends (the model's validity)"),
    ("clip", "-", "observations saturate at +-clip scale units"),
    ("speed_scale", "m/s", "the speed entry's scale"),
    ("spec", "-", "the reward spec (rewards.RewardSpec.as_vector)", N_SPEC),
    ("scale", "sensor unit", "the scale of the k-th observed sensor", N_SENSORS),
    ("prev_dist", "m", "how far the road preview reaches ahead of the wheel"),
    ("prev_scale", "m", "the preview heights' scale"),
    ("open_exp", "-", "the openings' curve: opening = ((a + 1) / 2) ** open_exp"),
    ("settle", "-", "1: a load jump's electrical transient as a closed-form layer (fast.settle_current)"),
)
(CF_DT, CF_RTOL, CF_HMAX, CF_LO, CF_HI, CF_ACT_POWER, CF_PMAX, CF_CLIP, CF_SPEED_SCALE, CF_SPEC, CF_SCALE,
 CF_PREV_DIST, CF_PREV_SCALE, CF_OPEN_EXP, CF_SETTLE) = CONFIG_FLOATS.unpack(
    "dt", "rtol", "hmax", "load_lo", "load_hi", "act_power", "p_max", "clip", "speed_scale", "spec", "scale",
    "prev_dist", "prev_scale", "open_exp", "settle")
N_CFG = CONFIG_FLOATS.size
CONFIG_INTS = Fields(
    ("n_act", "-", "entries of the action"),
    ("n_sens", "-", "observed sensors"),
    ("valve_act", "-", "1 if the valve is an action input (its actuation power is charged)"),
    ("bypass_act", "-", "1 if the bypass is an action input"),
    ("act", "-", "the action's j-th entry drives CMD column act[j]", len(ACTIONS)),
    ("sens", "-", "the k-th observed sensor is SENSORS[sens[k]]", N_SENSORS),
    ("n_prev", "-", "points of the road preview (0: none)"),
)
IC_NACT, IC_NSENS, IC_VALVE_ACT, IC_BYPASS_ACT, IC_ACT, IC_SENS, IC_NPREV = CONFIG_INTS.unpack(
    "n_act", "n_sens", "valve_act", "bypass_act", "act", "sens", "n_prev")
N_ICFG = CONFIG_INTS.size
