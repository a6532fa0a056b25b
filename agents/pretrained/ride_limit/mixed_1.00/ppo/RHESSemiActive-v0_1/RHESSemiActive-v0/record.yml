road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -885.575627920626
mean_power_w: 4.4169917018578415
rms_body_accel_mps2: 0.8340165881243188
host: x86_64 torch 2.13.0+cpu AVX2
