env_id: RHESSemiActive-v0
algo: ppo
seed: 2
conf_file: agents/hyperparams/ride_limit/ppo.yml
timesteps: 4000000
n_envs: 64
env_kwargs:
  opening_exponent: 3.0
  road_classes: C
hyperparams:
  policy: MlpPolicy
  n_envs: 64
  n_timesteps: 4000000
  normalize:
    norm_obs: true
    norm_reward: false
  n_steps: 64
  batch_size: 1024
  n_epochs: 10
  gamma: 0.995
  gae_lambda: 0.95
  learning_rate: 0.0003
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs:
    net_arch:
    - 64
    - 64
    log_std_init: -1.0
  env_kwargs:
    opening_exponent: 3.0
  vec_env: batched
  eval_freq: 80000
  eval_roads: 16
  eval_roads_by_seed: false
  eval_classes: null
  critic_warmup: 800000
  ride_limit:
    kp: 20.0
    ki: 1.0
    kd: 10.0
    initial: 1.0
    base_roads: 12
    base_slack: 0.01
    margin_se: 0.0
    scale: 1.0
    balance_limits: true
  env_wrapper:
  - agents.conditioned.LimitConditioned:
      limits:
      - 1.0
      - 1.1
      - 1.2
      - 1.3
      bases:
      - rule: SkyhookADDRule
        crossover_hz: 2.5
        hard_bypass: 0.0
        hard_load: 200.0
        soft_bypass: 0.5
        soft_load: 500.0
      - rule: SkyhookRule
        hard_bypass: 0.0
        hard_load: 200.0
        soft_bypass: 0.5
        soft_load: 500.0
      - rule: FixedSetting
        bypass: 0.02
        load: 500.0
      - rule: FixedSetting
        bypass: 0.0
        load: 200.0
      scale: 1.0
eval_roads:
- - C
  - 2000500
- - C
  - 2000501
- - C
  - 2000502
- - C
  - 2000503
- - C
  - 2000504
- - C
  - 2000505
- - C
  - 2000506
- - C
  - 2000507
- - C
  - 2000508
- - C
  - 2000509
- - C
  - 2000510
- - C
  - 2000511
- - C
  - 2000512
- - C
  - 2000513
- - C
  - 2000514
- - C
  - 2000515
eval_freq: 80000
ride_limit:
  limits:
  - 1.0
  - 1.1
  - 1.2
  - 1.3
  settings:
    initial: 1.0
    base_roads: 12
    scale: 1.0
    base_slack: 0.01
    margin_se: 0.0
    balance_limits: true
    kp: 20.0
    ki: 1.0
    kd: 10.0
  bases:
  - skyhook-ADD 2.5 Hz bypass 0/0.5 load 200
  - skyhook bypass 0/0.5 load 200
  - fixed load=500 bypass=0.02
  - fixed load=200 bypass=0
  base_candidates:
  - rule: skyhook-ADD 1.5 Hz bypass 0/0.5 load 200
    power_w: 4.650219798193773
    ride: 0.9886511839681347
  - rule: skyhook-ADD 1.5 Hz bypass 0/1 load 200
    power_w: 2.562294275982839
    ride: 0.9127259617910835
  - rule: skyhook-ADD 1.5 Hz bypass 0.1/0.5 load 200
    power_w: 3.983385659541882
    ride: 0.9859030286972762
  - rule: skyhook-ADD 1.5 Hz bypass 0.1/1 load 200
    power_w: 2.1443363040351486
    ride: 0.9131892397761633
  - rule: skyhook-ADD 1.5 Hz bypass 0.25/0.5 load 200
    power_w: 3.1797158622006427
    ride: 1.0010781029362974
  - rule: skyhook-ADD 1.5 Hz bypass 0.25/1 load 200
    power_w: 1.6217647343768167
    ride: 0.9223499924874372
  - rule: skyhook-ADD 2.5 Hz bypass 0/0.5 load 200
    power_w: 5.474698736679122
    ride: 1.0033376866299828
  - rule: skyhook-ADD 2.5 Hz bypass 0/1 load 200
    power_w: 3.2344024085118366
    ride: 0.9225144613040274
  - rule: skyhook-ADD 2.5 Hz bypass 0.1/0.5 load 200
    power_w: 4.563758259806106
    ride: 0.9949895722156603
  - rule: skyhook-ADD 2.5 Hz bypass 0.1/1 load 200
    power_w: 2.6649361346675193
    ride: 0.9171232937547041
  - rule: skyhook-ADD 2.5 Hz bypass 0.25/0.5 load 200
    power_w: 3.4664367364678887
    ride: 1.0012962828487526
  - rule: skyhook-ADD 2.5 Hz bypass 0.25/1 load 200
    power_w: 1.9389361982253541
    ride: 0.9205331619745905
  - rule: skyhook-ADD 4 Hz bypass 0/0.5 load 200
    power_w: 6.401178122978706
    ride: 1.0228144086212676
  - rule: skyhook-ADD 4 Hz bypass 0/1 load 200
    power_w: 3.9671087416442323
    ride: 0.9409949320832878
  - rule: skyhook-ADD 4 Hz bypass 0.1/0.5 load 200
    power_w: 5.215111705225553
    ride: 1.0115515095337542
  - rule: skyhook-ADD 4 Hz bypass 0.1/1 load 200
    power_w: 3.2076243910218483
    ride: 0.9311756966624852
  - rule: skyhook-ADD 4 Hz bypass 0.25/0.5 load 200
    power_w: 3.7376396687541167
    ride: 1.0069623420737723
  - rule: skyhook-ADD 4 Hz bypass 0.25/1 load 200
    power_w: 2.2897544456772523
    ride: 0.9297508416867791
  - rule: skyhook bypass 0/1 load 20
    power_w: 3.279318515640179
    ride: 1.0699133997491244
  - rule: skyhook bypass 0.25/1 load 20
    power_w: 1.598644140992161
    ride: 0.9947043810903243
  - rule: skyhook bypass 0/0.5 load 20
    power_w: 5.483207898406046
    ride: 1.1920345081080894
  - rule: skyhook bypass 0.25/0.5 load 20
    power_w: 2.3185094062735234
    ride: 1.0630506268475928
  - rule: skyhook bypass 0/1 load 200
    power_w: 7.203112221051723
    ride: 1.0328147741519553
  - rule: skyhook bypass 0.25/1 load 200
    power_w: 3.47100238181374
    ride: 0.985734874825988
  - rule: skyhook bypass 0/0.5 load 200
    power_w: 9.66822914381895
    ride: 1.094255837827329
  - rule: skyhook bypass 0.25/0.5 load 200
    power_w: 4.513965887206067
    ride: 1.0350740154234224
  - rule: skyhook bypass 0/1 load 500
    power_w: 6.39306201022537
    ride: 1.025280111065928
  - rule: skyhook bypass 0.25/1 load 500
    power_w: 3.117121371977632
    ride: 0.9856859527526189
  - rule: skyhook bypass 0/0.5 load 500
    power_w: 8.064873650304728
    ride: 1.0743379531332446
  - rule: skyhook bypass 0.25/0.5 load 500
    power_w: 3.913372912903578
    ride: 1.0293392486362118
  - rule: groundhook bypass 0/1 load 20
    power_w: 6.004100275513061
    ride: 1.3566186843725179
  - rule: groundhook bypass 0.25/1 load 20
    power_w: 2.1754026126399495
    ride: 1.1746628483159474
  - rule: groundhook bypass 0/0.5 load 20
    power_w: 8.966741932750045
    ride: 1.4351519681131935
  - rule: groundhook bypass 0.25/0.5 load 20
    power_w: 2.41873203265547
    ride: 1.1702142285080657
  - rule: groundhook bypass 0/1 load 200
    power_w: 14.882575752624694
    ride: 1.265307453695738
  - rule: groundhook bypass 0.25/1 load 200
    power_w: 5.421002334625168
    ride: 1.120504426774952
  - rule: groundhook bypass 0/0.5 load 200
    power_w: 16.470693796251986
    ride: 1.2626056823531515
  - rule: groundhook bypass 0.25/0.5 load 200
    power_w: 5.74999818087807
    ride: 1.1132240554889854
  - rule: groundhook bypass 0/1 load 500
    power_w: 11.384100576352127
    ride: 1.2246731780728033
  - rule: groundhook bypass 0.25/1 load 500
    power_w: 4.557748367835521
    ride: 1.1023092619391672
  - rule: groundhook bypass 0/0.5 load 500
    power_w: 12.176611089371363
    ride: 1.2177027561233797
  - rule: groundhook bypass 0.25/0.5 load 500
    power_w: 4.781624917991859
    ride: 1.0964633785341844
  - rule: fixed load=50 bypass=0
    power_w: 28.68512307302174
    ride: 1.6818935023928332
  - rule: fixed load=50 bypass=0.02
    power_w: 23.294794079405893
    ride: 1.5773894954918812
  - rule: fixed load=50 bypass=0.05
    power_w: 17.56871209771329
    ride: 1.4527876806980569
  - rule: fixed load=50 bypass=0.1
    power_w: 11.61634639412461
    ride: 1.3183144709895152
  - rule: fixed load=50 bypass=0.15
    power_w: 8.023484501729689
    ride: 1.2428436353435248
  - rule: fixed load=50 bypass=0.25
    power_w: 4.312270821275239
    ride: 1.1490078568951603
  - rule: fixed load=50 bypass=0.5
    power_w: 1.3985720997036095
    ride: 1.0462268626396969
  - rule: fixed load=50 bypass=1
    power_w: 0.3278134103617821
    ride: 1.0102016133704055
  - rule: fixed load=200 bypass=0
    power_w: 22.30189291058519
    ride: 1.2854008421737795
  - rule: fixed load=200 bypass=0.02
    power_w: 19.856125882435006
    ride: 1.2669827517473888
  - rule: fixed load=200 bypass=0.05
    power_w: 16.704295858044258
    ride: 1.2396605076493277
  - rule: fixed load=200 bypass=0.1
    power_w: 12.708375792342446
    ride: 1.203400859862012
  - rule: fixed load=200 bypass=0.15
    power_w: 9.79360210795411
    ride: 1.1690392011940829
  - rule: fixed load=200 bypass=0.25
    power_w: 6.106824460272311
    ride: 1.1105086526177852
  - rule: fixed load=200 bypass=0.5
    power_w: 2.2825679796111316
    ride: 1.0431872991098323
  - rule: fixed load=200 bypass=1
    power_w: 0.5385873366081181
    ride: 1.010764601600413
  - rule: fixed load=500 bypass=0
    power_w: 14.224793074880388
    ride: 1.2202555668246187
  - rule: fixed load=500 bypass=0.02
    power_w: 13.043541343944632
    ride: 1.2109651104660912
  - rule: fixed load=500 bypass=0.05
    power_w: 11.392843725501828
    ride: 1.193006898590233
  - rule: fixed load=500 bypass=0.1
    power_w: 9.166047440493289
    ride: 1.1628536371179599
  - rule: fixed load=500 bypass=0.15
    power_w: 7.440980332774418
    ride: 1.137088931016535
  - rule: fixed load=500 bypass=0.25
    power_w: 4.997436893579846
    ride: 1.0930566079218653
  - rule: fixed load=500 bypass=0.5
    power_w: 2.0889730171798004
    ride: 1.041503063638306
  - rule: fixed load=500 bypass=1
    power_w: 0.5313370570762876
    ride: 1.0115046626121562
  passive_accel_mps2: 0.8386628132076059
  reward_reference:
    road_power_w: 45.23893421169302
    passive_accel_mps2: 0.8411064726216786
  best_ride:
  - 0.9886546982517265
  - 1.087356894558559
  - 1.1950341865762655
  - 1.2962712057600263
  best_within_limit: true
versions:
  rhes_gym: 0.5.0
  python: 3.11.7
  torch: 2.13.0+cpu
  stable_baselines3: 2.9.2
wall_time_s: 1050.1
trained_timesteps: 4001792
best_eval_reward: -1026.629397111204
best_eval_score: 12.809226779525531
shipped_from:
  run: runs/ride_limit/ppo/C_conditioned_1.00-1.30_s2
  model: best_model.zip
