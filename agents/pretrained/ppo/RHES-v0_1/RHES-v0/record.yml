road_class: C
speed: 10.0
seed: 1000000
episode_reward: 533.002556983917
mean_power_w: 30.698513264016757
rms_body_accel_mps2: 2.2693013069731713
