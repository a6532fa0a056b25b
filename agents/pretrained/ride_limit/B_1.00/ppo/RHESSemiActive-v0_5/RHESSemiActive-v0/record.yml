road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -973.5820295553447
mean_power_w: 6.8574275933760065
rms_body_accel_mps2: 0.8921933419270395
host: x86_64 torch 2.13.0+cpu AVX512
