road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -991.247639220658
mean_power_w: 9.908269254437014
rms_body_accel_mps2: 0.9253197584767238
host: x86_64 torch 2.13.0+cpu AVX2
