road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -987.3833516156058
mean_power_w: 9.65705256415456
rms_body_accel_mps2: 0.9217126579163846
host: x86_64 torch 2.13.0+cpu AVX2
