road_class: C
speed: 10.0
seed: 1000000
episode_reward: -909.9935505790962
mean_power_w: 3.2339107411228256
rms_body_accel_mps2: 0.8332808640083718
host: x86_64 torch 2.13.0+cpu AVX2
