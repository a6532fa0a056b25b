road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1202.5101787214448
mean_power_w: 13.721862112314868
rms_body_accel_mps2: 1.0321407790432426
host: x86_64 torch 2.13.0+cpu AVX2
