road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1207.6898969158847
mean_power_w: 14.587414665290153
rms_body_accel_mps2: 1.0404397164663306
host: x86_64 torch 2.13.0+cpu AVX512
