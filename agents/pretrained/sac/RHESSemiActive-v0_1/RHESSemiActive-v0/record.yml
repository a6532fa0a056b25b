road_class: C
speed: 10.0
seed: 1000000
episode_reward: -914.886149969424
mean_power_w: 3.0089175743288075
rms_body_accel_mps2: 0.833246545845077
host: x86_64 torch 2.13.0+cpu AVX2
