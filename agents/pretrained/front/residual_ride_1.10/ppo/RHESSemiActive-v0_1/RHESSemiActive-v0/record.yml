road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -994.7234399360225
mean_power_w: 6.084705501489893
rms_body_accel_mps2: 0.8938017691308418
replays:
  x86_64 torch 2.13.0+cpu AVX2: -994.7234637631104
