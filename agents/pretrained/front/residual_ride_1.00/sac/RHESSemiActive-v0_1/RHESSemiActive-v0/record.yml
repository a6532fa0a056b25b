road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -958.5354497739507
mean_power_w: 2.1047836982515276
rms_body_accel_mps2: 0.8432323676373561
replays:
  x86_64 torch 2.13.0+cpu AVX2: -958.5358146901673
