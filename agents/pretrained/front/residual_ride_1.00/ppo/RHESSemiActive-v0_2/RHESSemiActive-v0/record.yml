road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -913.7356838162802
mean_power_w: 4.143114966722407
rms_body_accel_mps2: 0.8433402742587112
replays:
  x86_64 torch 2.13.0+cpu AVX2: -913.7374628353061
