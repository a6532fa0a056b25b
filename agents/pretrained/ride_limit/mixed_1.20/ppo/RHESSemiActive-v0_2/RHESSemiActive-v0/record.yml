road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1214.2255904251692
mean_power_w: 12.275515807109215
rms_body_accel_mps2: 1.0251752895519257
host: x86_64 torch 2.13.0+cpu AVX2
