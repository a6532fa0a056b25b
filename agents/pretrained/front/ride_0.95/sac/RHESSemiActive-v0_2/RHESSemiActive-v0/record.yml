road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -937.7534428542815
mean_power_w: 0.5710173734994717
rms_body_accel_mps2: 0.8199712706969161
replays:
  x86_64 torch 2.13.0+cpu AVX2: -937.7530820933937
