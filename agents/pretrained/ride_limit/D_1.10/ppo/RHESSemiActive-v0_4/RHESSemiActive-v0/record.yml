road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -992.7328422023302
mean_power_w: 7.635732040137134
rms_body_accel_mps2: 0.906492556433351
host: x86_64 torch 2.13.0+cpu AVX2
