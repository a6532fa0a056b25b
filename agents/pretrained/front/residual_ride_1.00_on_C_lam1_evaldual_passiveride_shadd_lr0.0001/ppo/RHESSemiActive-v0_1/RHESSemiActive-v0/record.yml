road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
  load_jump: resolve
episode_reward: -896.0310195730277
mean_power_w: 5.66724181783392
rms_body_accel_mps2: 0.8500189586649488
host: x86_64 torch 2.13.0+cpu AVX512
