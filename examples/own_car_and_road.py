"""Your own car and a measured road: into ``simulate`` and into ``gym.make``.

    python examples/own_car_and_road.py [--profile examples/data/road_profile.csv] [--quick]

1. Parameters: ``RHESParams().replace(subsystem__field=value)`` in SI units (each field checked against its
   valid range, with a hint when the unit looks wrong: ``docs/MODEL.md`` lists them all).
2. A measured profile from a CSV file (position and height columns in metres): ``Road.from_csv``.
3. ``simulate`` on it: summary and energy ledger.
4. The env on the same road: ``reset(options={"road": road, "normalisers": "C"})``. A measured road has no ISO
   class, so the reward's reference pair (the road's input power and the passive damper's RMS acceleration)
   is either computed by a passive run over the road (the default; refused for a road whose roughness sits in
   one event, such as this one's speed hump) or given: an ISO class whose pair to use, or the two numbers.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import gymnasium as gym
import numpy as np

import rhes_gym  # noqa: F401  (registers the env ids)
from rhes_gym import RHESParams, Road, simulate

HERE = Path(__file__).resolve().parent


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--profile", default=str(HERE / "data" / "road_profile.csv"))
    ap.add_argument("--quick", action="store_true", help="30 m of the road only (CI)")
    args = ap.parse_args(argv)

    # 1. a heavier car on softer tyres, a larger motor: SI units (kg, N/m, m^3/rev)
    params = RHESParams().replace(car__m_s=450.0, car__k_t=160e3, motor__displacement=8e-6)
    # 2. the measured road
    road = Road.from_csv(args.profile)
    print(f"road: {road.length:g} m from {args.profile}, heights {road.z.min():+.4f} to {road.z.max():+.4f} m")

    # 3. the bare simulator, with its energy ledger
    duration = 3.0 if args.quick else None
    tr = simulate(params, road, speed=10.0, load=20.0, duration=duration, solver="fast")
    s = tr.summary()
    print(f"simulate: {s['duration_s']:.1f} s, mean power {s['mean_power_w']:.2f} W of {s['road_power_w']:.2f} W "
          f"from the road, RMS body acceleration {s['rms_body_accel_mps2']:.3f} m/s^2, "
          f"ledger residual {s['ledger_residual_rel']:.1e} of the road work")

    # 4. the env: same car, same road, the reward scored against class C's reference pair
    env = gym.make("RHESSemiActive-v0", params=params, episode_length=20.0 if args.quick else 100.0)
    obs, info = env.reset(seed=0, options={"road": road, "normalisers": "C"})
    total, steps = 0.0, 0
    while True:  # a fixed action: load and bypass mid-range
        obs, reward, terminated, truncated, info = env.step(np.zeros(env.action_space.shape, dtype=np.float32))
        total, steps = total + reward, steps + 1
        if terminated or truncated:
            break
    print(f"env: {steps} steps, episode reward {total:.1f}, ledger residual {info['ledger_residual_rel']:.1e}, "
          f"{info.get('termination', 'truncated at the end of the episode')}")
    env.close()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
