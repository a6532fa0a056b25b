road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -1202.194716816363
mean_power_w: 14.988329427728324
rms_body_accel_mps2: 1.0415837983221423
replays:
  x86_64 torch 2.13.0+cpu AVX2: -1202.228625780495
