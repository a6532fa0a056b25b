road_class: C
speed: 10.0
seed: 1000000
episode_reward: -1014.9984714060149
mean_power_w: 1.1636155396739403
rms_body_accel_mps2: 0.8580605393113316
