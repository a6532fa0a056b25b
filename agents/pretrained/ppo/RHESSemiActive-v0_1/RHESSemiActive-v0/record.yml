road_class: C
speed: 10.0
seed: 1000000
episode_reward: -1014.9288023090888
mean_power_w: 1.1635719035888303
rms_body_accel_mps2: 0.8580314205335577
