road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -1179.8604215048283
mean_power_w: 2.5969478157875785
rms_body_accel_mps2: 0.935583252844464
replays:
  x86_64 torch 2.13.0+cpu AVX2: -1179.8831675385572
