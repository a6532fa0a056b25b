road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -873.9785059880265
mean_power_w: 4.12497678686749
rms_body_accel_mps2: 0.8263247248662892
host: x86_64 torch 2.13.0+cpu AVX512
