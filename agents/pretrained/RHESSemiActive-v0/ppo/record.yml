road_class: C
speed: 10.0
seed: 1000000
episode_reward: -1017.6280952331832
mean_power_w: 1.2435260946097884
rms_body_accel_mps2: 0.8598708672907763
