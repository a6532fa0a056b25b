road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -988.8838742541557
mean_power_w: 8.561506916138098
rms_body_accel_mps2: 0.9129530712866116
host: x86_64 torch 2.13.0+cpu AVX512
