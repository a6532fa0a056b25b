road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1192.061949458492
mean_power_w: 11.9096566585084
rms_body_accel_mps2: 1.014683727559487
host: x86_64 torch 2.13.0+cpu AVX2
