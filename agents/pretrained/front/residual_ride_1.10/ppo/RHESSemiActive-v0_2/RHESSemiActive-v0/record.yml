road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -923.0182520464251
mean_power_w: 4.119357258964678
rms_body_accel_mps2: 0.8470055103831542
replays:
  x86_64 torch 2.13.0+cpu AVX2: -923.0183360686397
