gaitsim: 0.1.0 (git 0b97101827)
scenario: pf_contract_mild_right
scenario_file: scenarios/ong2019/unilateral/pf_contract_mild_right.yaml
model: ong2019
parameters: best.par
duration_s: 30.0
fell: false
fall_time_s: null
diverged: false
distance_m: 38.48123237369259
speed_m_s: 1.282707745789753
steps: 47
initial_com_height_m: 0.960108449476796
integration_step_s: 0.002
control_step_s: 0.002
measure_step_s: 0.01
integration_steps: 15000
integrator: semi_implicit_euler
objective:
  J: 5.118024179073176
  cost_of_transport:
    value: 5.06468492824178
    weight: 1.0
    unit: J/(kg m)
  speed:
    value: 0.0
    weight: 10000.0
    unit: "1"
  ligament_injury:
    value: 0.0
    weight: 0.1
    unit: N^2 m^2 s
  head_acceleration:
    value: 0.21335700332558424
    weight: 0.25
    unit: g^2 s
  metabolic_energy_J: 14649.228591021567
  step_speeds_m_s:
  - 1.2112607920815703
  - 1.1866643218653836
  - 1.2655955985593854
  - 1.2860546096148515
  - 1.3157583128192678
  - 1.2626134466494954
  - 1.3460107384107847
  - 1.3213664568822812
  - 1.326338351664624
  - 1.288066379625027
  - 1.2959343671797838
  - 1.2557710294239814
  - 1.2784413575185463
  - 1.2671210809255036
  - 1.3132209030354753
  - 1.2854574717421678
  - 1.2862595818358131
  - 1.2603481297247636
  - 1.3029222837450827
  - 1.280814704728339
  - 1.2874483799404752
  - 1.2605706007541229
  - 1.3036371460733849
  - 1.277217748704745
  - 1.3036121808025716
  - 1.2550141424996235
  - 1.3232924879503631
  - 1.2853051768285308
  - 1.3057254149553164
  - 1.2658305923031674
  - 1.284595130438127
  - 1.2558087660865205
  - 1.2857703139987922
  - 1.268703267514272
  - 1.2904105001972315
  - 1.2580722110772435
  - 1.2838040175994792
  - 1.2683504717426024
  - 1.3013717999003263
  - 1.2749795072181078
  - 1.2923400910253608
  - 1.2619169868323221
  - 1.2923032697167471
  - 1.2643708610800264
  - 1.2731761114674365
  - 1.255804930469143
  - 1.3381918249071774
  - 1.3156279559209516
convergence:
- set: 1
  run: 0
  best: 5.143152737185514
  generations: 300
  within_1_percent_at: 271
- set: 1
  run: 1
  best: 5.118024179073176
  generations: 300
  within_1_percent_at: 241
- set: 1
  run: 2
  best: 5.141880216495139
  generations: 300
  within_1_percent_at: 239
spread:
  set: 1
  runs: 3
  analysed: 3
  J:
    "n": 3
    mean: 5.13435237758461
    sd: 0.01415494179424437
    min: 5.118024179073176
    max: 5.143152737185514
  measures:
  - measure: speed
    unit: m/s
    best: 1.2853094230926179
    runs:
      "n": 3
      mean: 1.2636939884041112
      sd: 0.019228042398017953
      min: 1.2484933959330016
      max: 1.2853094230926179
  - measure: stance
    unit: "% cycle"
    best: 57.47272624756188
    runs:
      "n": 3
      mean: 57.88750395209914
      sd: 0.4482472060506594
      min: 57.47272624756188
      max: 58.36302551329438
  - measure: step_length
    unit: m
    best: 0.803014210756557
    runs:
      "n": 3
      mean: 0.8010805463721069
      sd: 0.003837173227796762
      min: 0.7966612360964827
      max: 0.8035661922632812
  - measure: peak_ankle_plantarflexion_moment
    unit: N m/kg
    best: 1.2397790840108274
    runs:
      "n": 3
      mean: 1.2644654067065748
      sd: 0.03182548217398627
      min: 1.2397790840108274
      max: 1.3003839878689034
  - measure: ankle_dorsiflexion_at_contact
    unit: deg
    best: 3.7542861484461754
    runs:
      "n": 3
      mean: 3.7934912355716484
      sd: 0.21933562418988853
      min: 3.5964019774980955
      max: 4.029785580770675
  - measure: peak_knee_flexion_stance
    unit: deg
    best: 21.122221686685098
    runs:
      "n": 3
      mean: 22.79043303960265
      sd: 1.604741176164061
      min: 21.122221686685098
      max: 24.32310682582178
