road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -852.1227508134045
mean_power_w: 2.2832957439345045
rms_body_accel_mps2: 0.7990930562703185
replays:
  x86_64 torch 2.13.0+cpu AVX2: -852.1228627972527
