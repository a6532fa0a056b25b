road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -1499.856646348135
mean_power_w: 19.581163751647484
rms_body_accel_mps2: 1.1693181240833028
replays:
  x86_64 torch 2.13.0+cpu AVX2: -1499.8379815780715
