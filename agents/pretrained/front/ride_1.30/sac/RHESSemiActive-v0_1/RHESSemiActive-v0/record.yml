road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -1075.4580911372009
mean_power_w: 3.7778912329842544
rms_body_accel_mps2: 0.9054962669482195
replays:
  x86_64 torch 2.13.0+cpu AVX2: -1075.5357721045439
