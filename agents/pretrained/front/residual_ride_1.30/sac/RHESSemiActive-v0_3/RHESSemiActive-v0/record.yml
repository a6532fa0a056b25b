road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -1505.9986450160304
mean_power_w: 18.126558180282725
rms_body_accel_mps2: 1.1614226335077527
replays:
  x86_64 torch 2.13.0+cpu AVX2: -1506.6307987476805
