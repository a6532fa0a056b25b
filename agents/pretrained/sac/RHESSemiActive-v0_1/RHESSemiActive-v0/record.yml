road_class: C
speed: 10.0
seed: 1000000
episode_reward: -964.8311385229193
mean_power_w: 0.23100602366416007
rms_body_accel_mps2: 0.8283671130384088
