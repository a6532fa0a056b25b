road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -857.392521716042
mean_power_w: 3.271895533893215
rms_body_accel_mps2: 0.8110104111042888
host: x86_64 torch 2.13.0+cpu AVX512
