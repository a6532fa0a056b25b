road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -862.6082269163204
mean_power_w: 3.315654414170899
rms_body_accel_mps2: 0.8137027127898825
host: x86_64 torch 2.13.0+cpu AVX2
