road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1000.8337646838784
mean_power_w: 8.13227824805662
rms_body_accel_mps2: 0.9139064359402801
host: x86_64 torch 2.13.0+cpu AVX512
