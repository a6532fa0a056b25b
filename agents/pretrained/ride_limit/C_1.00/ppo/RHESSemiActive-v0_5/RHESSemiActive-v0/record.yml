road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -897.1395326880155
mean_power_w: 7.0030390536741844
rms_body_accel_mps2: 0.8626737847922533
host: x86_64 torch 2.13.0+cpu AVX512
