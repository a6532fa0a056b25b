road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1223.7650420706725
mean_power_w: 11.715406292498196
rms_body_accel_mps2: 1.0241943146568613
host: x86_64 torch 2.13.0+cpu AVX512
