road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -1137.771839563545
mean_power_w: 10.512605352961149
rms_body_accel_mps2: 0.9845442960036995
replays:
  x86_64 torch 2.13.0+cpu AVX2: -1137.7684221982215
