road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -1241.396096061129
mean_power_w: 16.666431269173977
rms_body_accel_mps2: 1.0671798739156164
replays:
  x86_64 torch 2.13.0+cpu AVX2: -1241.5586528013318
