road_class: C
speed: 10.0
seed: 1000000
episode_reward: 512.3878360056882
mean_power_w: 30.828523432659598
rms_body_accel_mps2: 2.445524475416654
