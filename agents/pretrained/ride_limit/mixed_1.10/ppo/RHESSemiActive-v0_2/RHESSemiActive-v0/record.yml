road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -990.974758771603
mean_power_w: 8.691953808434466
rms_body_accel_mps2: 0.9148784048087122
host: x86_64 torch 2.13.0+cpu AVX2
