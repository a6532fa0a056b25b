"""The layout tables (rhes_gym.layout) tie every index to its name: the observation's sensors are the physical
quantities they are named after, each info key reads the column of its name, and a table's constants cannot
drift from its rows."""

import gymnasium as gym
import numpy as np
import pytest

import rhes_gym  # noqa: F401
from rhes_gym import kernels as K
from rhes_gym import layout as L
from rhes_gym import model as M
from rhes_gym.engine import CarConfig


def test_each_sensor_entry_is_the_quantity_it_is_named_after():
    """After a step, each observed sensor times its scale is that quantity computed from the car's state by the
    model itself (``model.outputs``, on the core where it is built): the engine fills the sensors by the layout's
    names, not by position."""
    env = gym.make("RHES-v0", sensors="full").unwrapped
    env.reset(seed=4, options={"road_class": "C"})
    for _ in range(30):
        obs, *_ = env.step(np.array([0.3], dtype=np.float32))
    x, t = env.state
    cmd = env._engine.CMD[0]
    u = np.zeros(M.N_INPUT)
    r = env.road
    u[M.U_W], u[M.U_WD], u[M.U_WDD] = K.road_inputs(t, r.knots, r.z, r.dz, r.x_start, env.speed)
    u[M.U_RL], u[M.U_VALVE], u[M.U_BYPASS] = cmd[L.CMD_LOAD], cmd[L.CMD_VALVE], cmd[L.CMD_BYPASS]
    out, p = np.empty(M.N_OUT), env.params_row
    K.outputs(np.ascontiguousarray(x), u, p, out)
    pr = p[M.P_PR]
    physical = {"travel": out[M.O_TRAVEL], "travel_rate": x[M.V_S] - x[M.V_US], "body_velocity": x[M.V_S],
                "wheel_velocity": x[M.V_US], "body_accel": out[M.O_ACC], "p_a": out[M.O_PA] - pr,
                "p_b": out[M.O_PB] - pr, "p_m": out[M.O_PM] - pr, "p_ac": out[M.O_PAC] - pr,
                "shaft_speed": x[M.OMEGA], "current": x[M.CURRENT]}
    assert set(physical) == set(L.SENSOR_FIELDS.names)
    for k, name in enumerate(env.sensor_names):
        assert env.observation_names[k] == name
        assert float(obs[k]) == pytest.approx(physical[name] / L.SENSOR_SCALE[name], rel=1e-6, abs=1e-6), name
    car = gym.make("RHES-v0", sensors="car").unwrapped
    assert car.observation_names[: len(L.CAR_SENSORS)] == list(L.CAR_SENSORS)


def test_the_info_keys_read_the_columns_of_their_names():
    env = gym.make("RHES-v0", action_mode="load+bypass").unwrapped
    env.reset(seed=1)
    _, reward, _, _, info = env.step(np.array([-1.0, 1.0], dtype=np.float32))
    row = env._engine.INFO[0]
    assert reward == row[L.I_REWARD]
    assert info["load_ohm"] == row[L.I_LOAD] == pytest.approx(2.0) and info["bypass"] == row[L.I_BYPASS] == 1.0
    assert info["rewards"]["power"] == row[L.I_T_POWER] and info["speed_mps"] == row[L.I_SPEED] == 10.0
    assert {k for k, _ in L.INFO_KEYS} <= set(info)


def test_a_table_refuses_constants_that_are_not_its_rows_in_order():
    t = L.Fields(("a", "m"), ("b", "s", "", 3), ("c", "-"))
    assert t.unpack("a", "b", "c") == (0, 1, 4) and t.size == 5
    with pytest.raises(ValueError, match="do not match the table's fields"):
        t.unpack("a", "c", "b")
    with pytest.raises(ValueError, match="declared twice"):
        L.Fields(("a", "m"), ("a", "s"))
    with pytest.raises(KeyError, match="'d' is not a field"):
        t.index("d")


def test_an_engine_configuration_refuses_unknown_names():
    import dataclasses

    base = gym.make("RHES-v0").unwrapped.engine_config()
    assert isinstance(base, CarConfig) and base.n_obs == 13
    with pytest.raises(ValueError, match="unknown inputs or sensors"):
        dataclasses.replace(base, sensors=("travel", "spring_force"), sensor_scales=(1.0, 1.0))
    with pytest.raises(ValueError, match="2 scales for 1 sensors"):
        dataclasses.replace(base, sensors=("travel",), sensor_scales=(1.0, 2.0))


def test_the_road_seed_blocks_never_overlap():
    from agents import seeds

    assert seeds.road_seed("front", 0) == seeds.HELD_OUT_SEED + 50_000
    assert seeds.road_seed("training_eval", 3, held_out=False) == seeds.TRAIN_SEED + 503
    with pytest.raises(ValueError, match="outside its block"):
        seeds.road_seed("training_eval", 500)
    with pytest.raises(ValueError, match="not a road-seed use"):
        seeds.road_seed("tuning", 0)
    spans = sorted(seeds.OFFSETS.values())
    assert all(a + n <= b for (a, n), (b, _) in zip(spans, spans[1:]))


def test_the_episode_mean_cost_is_the_ride_squared_in_both_envs():
    """info["cost"]: the step's (a_rms / a_passive)^2, so its episode mean is the episode's ride squared (the RMS
    body acceleration over the passive damper's), as Safety-Gymnasium's cost; the batched env reports the same."""
    import math

    from rhes_gym.vector import RHESVectorEnv

    env = gym.make("RHESSemiActive-v0", episode_length=20.0).unwrapped
    env.reset(seed=11, options={"road_class": "C"})
    rng = np.random.default_rng(0)
    costs, acc2, actions = [], [], []
    done = False
    while not done:
        a = rng.uniform(-1, 1, 2).astype(np.float32)
        actions.append(a)
        _, _, term, trunc, info = env.step(a)
        costs.append(info["cost"])
        acc2.append(info["body_accel_rms_mps2"] ** 2)
        assert info["cost"] == pytest.approx(-info["rewards"]["comfort"], rel=1e-12)  # unclipped here
        done = term or trunc
    ride = math.sqrt(np.mean(acc2)) / info["passive_accel_rms_mps2"]
    assert np.mean(costs) == pytest.approx(ride**2, rel=1e-12)
    venv = RHESVectorEnv(num_envs=2, precharge=3.0e5, action_mode="load+bypass", comfort_weight=1.0,
                         episode_length=20.0)
    venv.reset(seed=11, options={"road_class": "C"})
    for k, a in enumerate(actions):
        _, _, _, _, infos = venv.step(np.stack([a, a]))
        assert infos["cost"][0] == costs[k]
