road_class: C
speed: 10.0
seed: 1000000
episode_reward: -909.9257235488742
mean_power_w: 3.2338153369519587
rms_body_accel_mps2: 0.8332511754842422
host: x86_64 torch 2.13.0+cpu AVX2
