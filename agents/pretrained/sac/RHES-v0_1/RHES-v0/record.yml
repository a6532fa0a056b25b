road_class: C
speed: 10.0
seed: 1000000
episode_reward: 539.6837280078939
mean_power_w: 30.742658943110655
rms_body_accel_mps2: 2.2243905903900676
