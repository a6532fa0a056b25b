road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -874.077349730559
mean_power_w: 4.07696405144656
rms_body_accel_mps2: 0.8259126111707695
host: x86_64 torch 2.13.0+cpu AVX2
