road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -994.3563049275339
mean_power_w: 10.945087944998457
rms_body_accel_mps2: 0.935216550209024
host: x86_64 torch 2.13.0+cpu AVX512
