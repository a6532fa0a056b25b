road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -935.6197548905295
mean_power_w: 5.300511760455918
rms_body_accel_mps2: 0.8630206517907015
host: x86_64 torch 2.13.0+cpu AVX2
