road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1001.4338708729767
mean_power_w: 8.488775690733823
rms_body_accel_mps2: 0.9171829366995704
host: x86_64 torch 2.13.0+cpu AVX512
