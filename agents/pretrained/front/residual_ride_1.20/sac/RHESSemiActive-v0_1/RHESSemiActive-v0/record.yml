road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -1268.634576042867
mean_power_w: 6.173654552259504
rms_body_accel_mps2: 0.9970224740988549
replays:
  x86_64 torch 2.13.0+cpu AVX2: -1270.6240229630694
