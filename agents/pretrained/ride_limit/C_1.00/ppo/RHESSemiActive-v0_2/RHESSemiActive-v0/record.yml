road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -913.2838911258743
mean_power_w: 6.356028093772071
rms_body_accel_mps2: 0.8634288597394383
host: x86_64 torch 2.13.0+cpu AVX2
