road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1005.8846207019585
mean_power_w: 8.923764897171266
rms_body_accel_mps2: 0.9225918705999633
host: x86_64 torch 2.13.0+cpu AVX512
