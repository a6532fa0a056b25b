road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -934.8862008127387
mean_power_w: 6.657547315138992
rms_body_accel_mps2: 0.8749328068451665
host: x86_64 torch 2.13.0+cpu AVX2
