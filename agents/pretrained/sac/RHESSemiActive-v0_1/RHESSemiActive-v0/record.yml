road_class: C
speed: 10.0
seed: 1000000
episode_reward: -962.9201524226133
mean_power_w: 0.2235952570415941
rms_body_accel_mps2: 0.8274806558135036
