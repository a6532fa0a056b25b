road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -975.7792628695029
mean_power_w: 8.805349463991673
rms_body_accel_mps2: 0.9099591221726502
host: x86_64 torch 2.13.0+cpu AVX2
