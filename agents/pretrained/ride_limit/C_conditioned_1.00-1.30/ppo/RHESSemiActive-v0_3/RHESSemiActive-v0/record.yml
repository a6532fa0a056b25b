road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -895.5575068158878
mean_power_w: 3.5802891950139015
rms_body_accel_mps2: 0.8303980034420035
host: x86_64 torch 2.13.0+cpu AVX512
