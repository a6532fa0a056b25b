road_class: C
speed: 10.0
seed: 1000000
episode_reward: 534.2438568705493
mean_power_w: 30.751598904028157
rms_body_accel_mps2: 2.268772438424894
