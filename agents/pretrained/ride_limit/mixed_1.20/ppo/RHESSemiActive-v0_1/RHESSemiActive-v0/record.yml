road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1209.9959228007247
mean_power_w: 13.707561648518002
rms_body_accel_mps2: 1.0345950019403078
host: x86_64 torch 2.13.0+cpu AVX512
