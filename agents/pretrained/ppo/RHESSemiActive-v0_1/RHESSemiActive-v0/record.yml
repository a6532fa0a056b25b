road_class: C
speed: 10.0
seed: 1000000
episode_reward: -962.7760042975463
mean_power_w: 1.4324308757406583
rms_body_accel_mps2: 0.8387648017866149
host: x86_64 torch 2.13.0+cpu AVX2
