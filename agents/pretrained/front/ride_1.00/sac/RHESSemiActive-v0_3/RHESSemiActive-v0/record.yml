road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -1037.8382538733954
mean_power_w: 0.7083337893745216
rms_body_accel_mps2: 0.8633112361935437
replays:
  x86_64 torch 2.13.0+cpu AVX2: -1037.8367100528194
