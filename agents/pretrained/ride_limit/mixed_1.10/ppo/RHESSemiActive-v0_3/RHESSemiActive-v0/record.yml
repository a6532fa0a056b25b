road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1006.5451014347626
mean_power_w: 8.406098805881868
rms_body_accel_mps2: 0.9184484770448055
host: x86_64 torch 2.13.0+cpu AVX512
