road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -906.3253335647685
mean_power_w: 5.870491291524935
rms_body_accel_mps2: 0.8561504091293993
host: x86_64 torch 2.13.0+cpu AVX512
