road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -1203.5782193467487
mean_power_w: 11.609491028249455
rms_body_accel_mps2: 1.0163839273317596
replays:
  x86_64 torch 2.13.0+cpu AVX2: -1203.57205189178
