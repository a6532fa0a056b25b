road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1123.2603235553665
mean_power_w: 6.727859896827753
rms_body_accel_mps2: 0.9486169728843797
host: x86_64 torch 2.13.0+cpu AVX512
