road_class: C
speed: 10.0
seed: 1000000
episode_reward: -887.1536420577305
mean_power_w: 1.6045297631467723
rms_body_accel_mps2: 0.8079096008858286
host: x86_64 torch 2.13.0+cpu AVX512
