road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1208.960945755539
mean_power_w: 11.847282465510482
rms_body_accel_mps2: 1.0200799018271525
host: x86_64 torch 2.13.0+cpu AVX2
