road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -921.5286364074325
mean_power_w: 1.9575407937615505
rms_body_accel_mps2: 0.8261702930132337
replays:
  x86_64 torch 2.13.0+cpu AVX2: -921.5307379561947
