road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -988.628286634463
mean_power_w: 8.575053449895414
rms_body_accel_mps2: 0.9129700636439009
host: x86_64 torch 2.13.0+cpu AVX512
