road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -870.6227154057284
mean_power_w: 4.097105115658174
rms_body_accel_mps2: 0.8246227000204835
host: x86_64 torch 2.13.0+cpu AVX2
