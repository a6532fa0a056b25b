road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -969.7080217567532
mean_power_w: 4.854966618237986
rms_body_accel_mps2: 0.8728992867017089
replays:
  x86_64 torch 2.13.0+cpu AVX2: -969.7086102224873
