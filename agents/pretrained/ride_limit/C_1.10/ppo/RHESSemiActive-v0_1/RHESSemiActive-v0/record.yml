road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -990.2898495093201
mean_power_w: 9.728495643559793
rms_body_accel_mps2: 0.9234325657423104
host: x86_64 torch 2.13.0+cpu AVX2
