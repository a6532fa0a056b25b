road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -1021.8215156001929
mean_power_w: 4.578333390324815
rms_body_accel_mps2: 0.8913446630478762
replays:
  x86_64 torch 2.13.0+cpu AVX2: -1021.8214931275483
