road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1022.792525763571
mean_power_w: 7.9738414888603515
rms_body_accel_mps2: 0.9210223879452292
host: x86_64 torch 2.13.0+cpu AVX2
