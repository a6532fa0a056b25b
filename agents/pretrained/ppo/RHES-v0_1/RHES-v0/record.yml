road_class: C
speed: 10.0
seed: 1000000
episode_reward: 536.8547660634532
mean_power_w: 30.500429694492425
rms_body_accel_mps2: 2.204218610028038
host: x86_64 torch 2.13.0+cpu AVX2
