road_class: C
speed: 10.0
seed: 1000000
episode_reward: 539.757558730987
mean_power_w: 30.746398636250973
rms_body_accel_mps2: 2.224460835022784
host: x86_64 torch 2.13.0+cpu AVX2
