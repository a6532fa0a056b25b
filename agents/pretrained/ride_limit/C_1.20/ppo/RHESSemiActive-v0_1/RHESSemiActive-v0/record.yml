road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1125.9895549421237
mean_power_w: 13.907497845795195
rms_body_accel_mps2: 1.0070165476973318
host: x86_64 torch 2.13.0+cpu AVX512
