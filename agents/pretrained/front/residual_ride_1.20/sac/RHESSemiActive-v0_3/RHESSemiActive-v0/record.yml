road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -1521.7077420437347
mean_power_w: 11.727522239187195
rms_body_accel_mps2: 1.1224731795507488
replays:
  x86_64 torch 2.13.0+cpu AVX2: -1521.728136258184
