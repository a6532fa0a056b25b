road_class: C
speed: 10.0
seed: 1000000
episode_reward: -914.949825988192
mean_power_w: 3.008149958797415
rms_body_accel_mps2: 0.8332663740977659
host: x86_64 torch 2.13.0+cpu AVX2
