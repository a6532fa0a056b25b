road_class: C
speed: 10.0
seed: 1000000
episode_reward: -962.9738507978345
mean_power_w: 0.2236193734795713
rms_body_accel_mps2: 0.8275038382651084
