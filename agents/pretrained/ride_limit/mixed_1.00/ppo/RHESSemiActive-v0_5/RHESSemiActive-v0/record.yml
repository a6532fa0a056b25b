road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -886.3180959619955
mean_power_w: 4.070910378496284
rms_body_accel_mps2: 0.8310817117825324
host: x86_64 torch 2.13.0+cpu AVX512
