road_class: C
speed: 10.0
seed: 1000000
episode_reward: 533.0184667323183
mean_power_w: 30.699832455831732
rms_body_accel_mps2: 2.269404578782022
