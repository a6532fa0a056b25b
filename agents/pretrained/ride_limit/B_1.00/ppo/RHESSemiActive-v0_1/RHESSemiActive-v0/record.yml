road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -967.3324260924019
mean_power_w: 6.595408951954761
rms_body_accel_mps2: 0.8874063825291743
host: x86_64 torch 2.13.0+cpu AVX2
