road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -1214.6538272575367
mean_power_w: 13.055236385158603
rms_body_accel_mps2: 1.0312520741119762
replays:
  x86_64 torch 2.13.0+cpu AVX2: -1214.506975108394
