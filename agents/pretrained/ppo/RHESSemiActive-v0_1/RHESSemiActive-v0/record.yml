road_class: C
speed: 10.0
seed: 1000000
episode_reward: -871.5344545126679
mean_power_w: 1.5310772987319923
rms_body_accel_mps2: 0.800324496347751
host: x86_64 torch 2.13.0+cpu AVX512
