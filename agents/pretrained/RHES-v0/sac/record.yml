road_class: C
speed: 10.0
seed: 1000000
episode_reward: 513.0546749531217
mean_power_w: 30.829647526825944
rms_body_accel_mps2: 2.440877057264171
