road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -986.7656445108313
mean_power_w: 8.8216694605806
rms_body_accel_mps2: 0.9143594739981321
host: x86_64 torch 2.13.0+cpu AVX2
