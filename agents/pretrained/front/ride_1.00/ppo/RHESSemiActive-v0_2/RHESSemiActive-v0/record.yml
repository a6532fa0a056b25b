road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -906.8797632577548
mean_power_w: 3.883017552105798
rms_body_accel_mps2: 0.8380364229158284
replays:
  x86_64 torch 2.13.0+cpu AVX2: -906.8673108920814
