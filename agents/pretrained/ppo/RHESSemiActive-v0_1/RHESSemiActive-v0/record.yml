road_class: C
speed: 10.0
seed: 1000000
episode_reward: -962.7181960545662
mean_power_w: 1.4321642139775503
rms_body_accel_mps2: 0.8387379361599172
replays:
  x86_64 torch 2.13.0+cpu AVX2: -962.718162730473
