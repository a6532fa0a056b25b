road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1163.6366993591655
mean_power_w: 13.034175740074437
rms_body_accel_mps2: 1.0134391473210433
host: x86_64 torch 2.13.0+cpu AVX2
