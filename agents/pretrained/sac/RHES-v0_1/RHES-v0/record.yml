road_class: C
speed: 10.0
seed: 1000000
episode_reward: 512.2570993170792
mean_power_w: 30.82585383245584
rms_body_accel_mps2: 2.4460431534890477
