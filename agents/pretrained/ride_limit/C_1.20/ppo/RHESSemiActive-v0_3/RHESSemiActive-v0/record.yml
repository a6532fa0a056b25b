road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1222.7365851785041
mean_power_w: 14.027256003279309
rms_body_accel_mps2: 1.0413451901481423
host: x86_64 torch 2.13.0+cpu AVX2
