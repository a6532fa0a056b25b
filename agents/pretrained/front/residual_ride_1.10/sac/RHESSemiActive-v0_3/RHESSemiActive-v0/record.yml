road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -990.0536768240178
mean_power_w: 5.423042317629117
rms_body_accel_mps2: 0.8861324071432358
replays:
  x86_64 torch 2.13.0+cpu AVX2: -990.0515541988809
