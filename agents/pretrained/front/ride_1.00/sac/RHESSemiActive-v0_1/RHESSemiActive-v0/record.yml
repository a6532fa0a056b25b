road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -963.9802227246729
mean_power_w: 0.4436408022676871
rms_body_accel_mps2: 0.8300092359682387
replays:
  x86_64 torch 2.13.0+cpu AVX2: -963.9798132773417
