road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -919.0757232949691
mean_power_w: 5.296502636790835
rms_body_accel_mps2: 0.8561762127701791
host: x86_64 torch 2.13.0+cpu AVX2
