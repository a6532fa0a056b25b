road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -979.417497862596
mean_power_w: 1.6674373746792293
rms_body_accel_mps2: 0.847923751231773
replays:
  x86_64 torch 2.13.0+cpu AVX2: -979.4163257402437
