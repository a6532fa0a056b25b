road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -999.0359640926736
mean_power_w: 9.666042990189897
rms_body_accel_mps2: 0.926249737989521
host: x86_64 torch 2.13.0+cpu AVX2
