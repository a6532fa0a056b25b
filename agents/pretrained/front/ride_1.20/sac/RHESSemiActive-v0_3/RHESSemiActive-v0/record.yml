road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -2278.232555651489
mean_power_w: 20.375282897769015
rms_body_accel_mps2: 1.3893859965251818
replays:
  x86_64 torch 2.13.0+cpu AVX2: -2278.0709042056305
