road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -925.2348710480352
mean_power_w: 6.1674899278604665
rms_body_accel_mps2: 0.8666116896023284
host: x86_64 torch 2.13.0+cpu AVX2
