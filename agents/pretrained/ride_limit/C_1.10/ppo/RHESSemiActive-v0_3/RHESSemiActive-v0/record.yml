road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -988.4359678679981
mean_power_w: 9.587126106590224
rms_body_accel_mps2: 0.9215233999882321
host: x86_64 torch 2.13.0+cpu AVX2
