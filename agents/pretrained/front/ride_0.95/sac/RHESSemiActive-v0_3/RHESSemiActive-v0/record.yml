road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -980.6220605739908
mean_power_w: 0.3609324397296493
rms_body_accel_mps2: 0.8362986008077734
replays:
  x86_64 torch 2.13.0+cpu AVX2: -980.6351072632993
