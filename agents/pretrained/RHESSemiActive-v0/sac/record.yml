road_class: C
speed: 10.0
seed: 1000000
episode_reward: -961.1438741958777
mean_power_w: 0.24199189171104343
rms_body_accel_mps2: 0.826894964247864
