road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -939.9525847676566
mean_power_w: 6.661027604393482
rms_body_accel_mps2: 0.877009752966156
host: x86_64 torch 2.13.0+cpu AVX2
