road_class: C
speed: 10.0
seed: 1000000
episode_reward: -1093.2200414728559
mean_power_w: 0.36406898210823113
rms_body_accel_mps2: 0.8826681021439104
replays:
  x86_64 torch 2.13.0+cpu AVX2: -1093.220375651536
