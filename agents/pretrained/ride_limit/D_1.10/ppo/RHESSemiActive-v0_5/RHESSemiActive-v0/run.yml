env_id: RHESSemiActive-v0
algo: ppo
seed: 4
conf_file: agents/hyperparams/ride_limit/ppo.yml
timesteps: 1000000
n_envs: 64
env_kwargs:
  opening_exponent: 3.0
  road_classes: D
hyperparams:
  policy: MlpPolicy
  n_envs: 64
  n_timesteps: 1000000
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
  eval_freq: 20000
  eval_roads: 16
  eval_roads_by_seed: false
  eval_classes: null
  critic_warmup: 200000
  ride_limit:
    kp: 20.0
    ki: 1.0
    kd: 10.0
    initial: 1.0
    base_roads: 12
    base_slack: 0.01
    margin_se: 0.0
    scale: 1.0
  env_wrapper:
  - agents.residual.ResidualRule:
      rule: SkyhookRule
      scale: 1.0
      hard_bypass: 0.0
      hard_load: 200.0
      soft_bypass: 0.5
      soft_load: 500.0
eval_roads:
- - D
  - 2000500
- - D
  - 2000501
- - D
  - 2000502
- - D
  - 2000503
- - D
  - 2000504
- - D
  - 2000505
- - D
  - 2000506
- - D
  - 2000507
- - D
  - 2000508
- - D
  - 2000509
- - D
  - 2000510
- - D
  - 2000511
- - D
  - 2000512
- - D
  - 2000513
- - D
  - 2000514
- - D
  - 2000515
eval_freq: 20000
ride_limit:
  limit: 1.1
  settings:
    initial: 1.0
    base_roads: 12
    scale: 1.0
    base_slack: 0.01
    margin_se: 0.0
    kp: 20.0
    ki: 1.0
    kd: 10.0
  base: skyhook bypass 0/0.5 load 200
  base_candidates:
  - rule: skyhook-ADD 1.5 Hz bypass 0/0.5 load 200
    power_w: 18.652487662859464
    ride: 1.0585332657542545
  - rule: skyhook-ADD 1.5 Hz bypass 0/1 load 200
    power_w: 9.25646944665966
    ride: 1.0024028808712253
  - rule: skyhook-ADD 1.5 Hz bypass 0.1/0.5 load 200
    power_w: 16.722851264116542
    ride: 1.0564995243358608
  - rule: skyhook-ADD 1.5 Hz bypass 0.1/1 load 200
    power_w: 8.323231176889072
    ride: 1.0014325780703281
  - rule: skyhook-ADD 1.5 Hz bypass 0.25/0.5 load 200
    power_w: 14.226967875558211
    ride: 1.060280918568323
  - rule: skyhook-ADD 1.5 Hz bypass 0.25/1 load 200
    power_w: 7.037027561484925
    ride: 1.0044944903364046
  - rule: skyhook-ADD 2.5 Hz bypass 0/0.5 load 200
    power_w: 21.344220854260143
    ride: 1.0675418409243786
  - rule: skyhook-ADD 2.5 Hz bypass 0/1 load 200
    power_w: 11.280016415727012
    ride: 1.0075618680373797
  - rule: skyhook-ADD 2.5 Hz bypass 0.1/0.5 load 200
    power_w: 18.706001212633005
    ride: 1.0628431548263
  - rule: skyhook-ADD 2.5 Hz bypass 0.1/1 load 200
    power_w: 9.936533399486827
    ride: 1.0056905750861371
  - rule: skyhook-ADD 2.5 Hz bypass 0.25/0.5 load 200
    power_w: 15.304410499122627
    ride: 1.0626159546453438
  - rule: skyhook-ADD 2.5 Hz bypass 0.25/1 load 200
    power_w: 8.203519314461984
    ride: 1.0070048227808859
  - rule: skyhook-ADD 4 Hz bypass 0/0.5 load 200
    power_w: 23.820816350886606
    ride: 1.0775746280753018
  - rule: skyhook-ADD 4 Hz bypass 0/1 load 200
    power_w: 13.479184089269395
    ride: 1.0187466773119431
  - rule: skyhook-ADD 4 Hz bypass 0.1/0.5 load 200
    power_w: 20.436456850492526
    ride: 1.0703346400285758
  - rule: skyhook-ADD 4 Hz bypass 0.1/1 load 200
    power_w: 11.658220706463489
    ride: 1.014803245430114
  - rule: skyhook-ADD 4 Hz bypass 0.25/0.5 load 200
    power_w: 16.2683610978661
    ride: 1.065195163486263
  - rule: skyhook-ADD 4 Hz bypass 0.25/1 load 200
    power_w: 9.324603451282053
    ride: 1.0124297967795126
  - rule: skyhook bypass 0/1 load 20
    power_w: 9.309866313398768
    ride: 1.0945418886514977
  - rule: skyhook bypass 0.25/1 load 20
    power_w: 5.6916490198596
    ride: 1.0529095607130319
  - rule: skyhook bypass 0/0.5 load 20
    power_w: 22.24477553584504
    ride: 1.251614615134178
  - rule: skyhook bypass 0.25/0.5 load 20
    power_w: 10.22870599975822
    ride: 1.1212892295396228
  - rule: skyhook bypass 0/1 load 200
    power_w: 19.84113524134995
    ride: 1.0525041981869856
  - rule: skyhook bypass 0.25/1 load 200
    power_w: 12.67186337777931
    ride: 1.0338825208391853
  - rule: skyhook bypass 0/0.5 load 200
    power_w: 30.707820959104968
    ride: 1.1041571066637799
  - rule: skyhook bypass 0.25/0.5 load 200
    power_w: 18.55083699595783
    ride: 1.0774901345695105
  - rule: skyhook bypass 0/1 load 500
    power_w: 17.35717449684687
    ride: 1.0440869358238967
  - rule: skyhook bypass 0.25/1 load 500
    power_w: 11.250159518805143
    ride: 1.0309369388181164
  - rule: skyhook bypass 0/0.5 load 500
    power_w: 24.273198620372597
    ride: 1.085414770815675
  - rule: skyhook bypass 0.25/0.5 load 500
    power_w: 15.503031155477979
    ride: 1.0705158074328043
  - rule: groundhook bypass 0/1 load 20
    power_w: 22.64220754416063
    ride: 1.3574507531766669
  - rule: groundhook bypass 0.25/1 load 20
    power_w: 8.189965181955353
    ride: 1.1527841958033975
  - rule: groundhook bypass 0/0.5 load 20
    power_w: 38.098071045707435
    ride: 1.5067270988891
  - rule: groundhook bypass 0.25/0.5 load 20
    power_w: 10.948564444222278
    ride: 1.1792711809059122
  - rule: groundhook bypass 0/1 load 200
    power_w: 41.83859316295648
    ride: 1.170811486577191
  - rule: groundhook bypass 0.25/1 load 200
    power_w: 20.82186613545098
    ride: 1.1107370945507982
  - rule: groundhook bypass 0/0.5 load 200
    power_w: 50.80228885679935
    ride: 1.186892032776547
  - rule: groundhook bypass 0.25/0.5 load 200
    power_w: 23.559727831433502
    ride: 1.109107893005979
  - rule: groundhook bypass 0/1 load 500
    power_w: 30.603237264390287
    ride: 1.1424059969764313
  - rule: groundhook bypass 0.25/1 load 500
    power_w: 17.20689347960419
    ride: 1.101646725850661
  - rule: groundhook bypass 0/0.5 load 500
    power_w: 34.1488818282373
    ride: 1.1430608908294846
  - rule: groundhook bypass 0.25/0.5 load 500
    power_w: 18.632769067165828
    ride: 1.098703835627641
  - rule: fixed load=50 bypass=0
    power_w: 107.0688356734027
    ride: 1.7033252706307904
  - rule: fixed load=50 bypass=0.02
    power_w: 90.35368755938661
    ride: 1.6211969175930558
  - rule: fixed load=50 bypass=0.05
    power_w: 71.44870787064406
    ride: 1.5210778558481846
  - rule: fixed load=50 bypass=0.1
    power_w: 50.067316704074464
    ride: 1.392774137114633
  - rule: fixed load=50 bypass=0.15
    power_w: 36.1021538922513
    ride: 1.2953852153267094
  - rule: fixed load=50 bypass=0.25
    power_w: 20.3515712601062
    ride: 1.1727592596140741
  - rule: fixed load=50 bypass=0.5
    power_w: 7.3355738858906605
    ride: 1.0856306287118702
  - rule: fixed load=50 bypass=1
    power_w: 1.9464113925867739
    ride: 1.0452798838072983
  - rule: fixed load=200 bypass=0
    power_w: 72.2824552900513
    ride: 1.2554569681944645
  - rule: fixed load=200 bypass=0.02
    power_w: 66.03367608759994
    ride: 1.2324185364449411
  - rule: fixed load=200 bypass=0.05
    power_w: 57.717392273569686
    ride: 1.203466526921996
  - rule: fixed load=200 bypass=0.1
    power_w: 46.460935743346965
    ride: 1.1665858051479725
  - rule: fixed load=200 bypass=0.15
    power_w: 37.80018507734565
    ride: 1.140268772993206
  - rule: fixed load=200 bypass=0.25
    power_w: 25.963576033193664
    ride: 1.111040310262136
  - rule: fixed load=200 bypass=0.5
    power_w: 11.526111904522175
    ride: 1.07397989497177
  - rule: fixed load=200 bypass=1
    power_w: 3.3116137214131487
    ride: 1.0449832941342376
  - rule: fixed load=500 bypass=0
    power_w: 40.589641670419674
    ride: 1.1575611832110055
  - rule: fixed load=500 bypass=0.02
    power_w: 38.216404157060886
    ride: 1.146880560580396
  - rule: fixed load=500 bypass=0.05
    power_w: 34.972473411055276
    ride: 1.1366017876416208
  - rule: fixed load=500 bypass=0.1
    power_w: 30.29011593960581
    ride: 1.1232925597252725
  - rule: fixed load=500 bypass=0.15
    power_w: 26.28015626951643
    ride: 1.1131811779417844
  - rule: fixed load=500 bypass=0.25
    power_w: 19.678564607088795
    ride: 1.0969234848078366
  - rule: fixed load=500 bypass=0.5
    power_w: 9.930850536040113
    ride: 1.0678827433593698
  - rule: fixed load=500 bypass=1
    power_w: 3.1728100918624285
    ride: 1.0447656717321563
  passive_accel_mps2: 1.67727802965033
  best_ride: 1.099797512255169
  best_within_limit: true
versions:
  rhes_gym: 0.5.0
  python: 3.11.7
  torch: 2.13.0+cpu
  stable_baselines3: 2.9.2
wall_time_s: 248.3
trained_timesteps: 1003520
best_eval_reward: -1036.8759391724898
best_eval_score: 30.0183122448659
shipped_from:
  run: runs/ride_limit/ppo/D_1.10_s4
  model: best_model.zip
