gaitsim: 0.1.0 (git c691e19217)
scenario: healthy_self_selected
scenario_file: >-
  results/ong2019/paper_budget/self_selected_from_2.00/inputs/scenarios/ong2019/healthy_self_selected.yaml
model: ong2019
parameters: best.par
duration_s: 30.0
fell: false
fall_time_s: null
diverged: false
distance_m: 44.707724122115096
speed_m_s: 1.4902574707371699
steps: 51
initial_com_height_m: 0.9635091970622697
integration_step_s: 0.002
control_step_s: 0.002
measure_step_s: 0.01
integration_steps: 15000
integrator: semi_implicit_euler
objective:
  J: 5.324310371894215
  cost_of_transport:
    value: 5.20598584923841
    weight: 1.0
    unit: J/(kg m)
  speed:
    value: 1.1102230246251565e-16
    weight: 10000.0
    unit: "1"
  ligament_injury:
    value: 0.0
    weight: 0.1
    unit: N^2 m^2 s
  head_acceleration:
    value: 0.47329809061877776
    weight: 0.25
    unit: g^2 s
  metabolic_energy_J: 17494.39371929897
  step_speeds_m_s:
  - 1.40483070968611
  - 1.4892752014022912
  - 1.506618641588092
  - 1.4645627454116892
  - 1.4417584584441634
  - 1.45663122088958
  - 1.4757303665618775
  - 1.4812284986588966
  - 1.4851361153582112
  - 1.4840565491591882
  - 1.4845666328426277
  - 1.4918629290038876
  - 1.4884150413864303
  - 1.497919671852729
  - 1.494838378476312
  - 1.4951758413432097
  - 1.4828335097402041
  - 1.4875862167135294
  - 1.48454771761705
  - 1.4957015991715301
  - 1.4958136234618034
  - 1.50050061198668
  - 1.4997530279850002
  - 1.4980341752822737
  - 1.497890124071643
  - 1.5045365670923674
  - 1.5023190769125367
  - 1.489015099288275
  - 1.4738649110036248
  - 1.4728528041543332
  - 1.4881801637678882
  - 1.4980596624113447
  - 1.5099967153946816
  - 1.5057219201065732
  - 1.4939966898740022
  - 1.4906408014531312
  - 1.4957244336773035
  - 1.5085453262118207
  - 1.5228653664308125
  - 1.5132450670528494
  - 1.4927451637210793
  - 1.4696627309578876
  - 1.4718464191702303
  - 1.4830473320562598
  - 1.5003131180610165
  - 1.501093261308964
  - 1.5035036166127618
  - 1.4881163993000057
  - 1.4828907264042566
  - 1.4899481096494036
  - 1.5028088455453206
  - 1.5242797818815306
convergence:
- set: 1
  run: 0
  best: 5.6641084389229235
  generations: 500
  within_1_percent_at: 471
- set: 1
  run: 1
  best: 5.699930163047273
  generations: 500
  within_1_percent_at: 464
- set: 1
  run: 2
  best: 5.4525425619163626
  generations: 500
  within_1_percent_at: 459
- set: 1
  run: 3
  best: 5.663017297753317
  generations: 500
  within_1_percent_at: 468
- set: 1
  run: 4
  best: 5.413143643297865
  generations: 500
  within_1_percent_at: 404
- set: 1
  run: 5
  best: 6.005130458376677
  generations: 500
  within_1_percent_at: 428
- set: 1
  run: 6
  best: 5.605834138002654
  generations: 500
  within_1_percent_at: 484
- set: 1
  run: 7
  best: 5.324310371894215
  generations: 500
  within_1_percent_at: 463
- set: 1
  run: 8
  best: 5.387303203691066
  generations: 500
  within_1_percent_at: 473
- set: 1
  run: 9
  best: 5.713036178981907
  generations: 500
  within_1_percent_at: 421
spread:
  set: 1
  runs: 10
  analysed: 10
  J:
    "n": 10
    mean: 5.592835645588427
    sd: 0.203415126997726
    min: 5.324310371894215
    max: 6.005130458376677
  measures:
  - measure: speed
    unit: m/s
    best: 1.4903805559572707
    runs:
      "n": 10
      mean: 1.550544881826667
      sd: 0.05816289604818019
      min: 1.4676035232559994
      max: 1.6279373673012192
  - measure: stance
    unit: "% cycle"
    best: 59.23904246958094
    runs:
      "n": 10
      mean: 58.948260326225615
      sd: 0.7050060867101633
      min: 57.928006606131575
      max: 59.98504726547758
  - measure: step_length
    unit: m
    best: 0.8671890865020006
    runs:
      "n": 10
      mean: 0.8749181547040763
      sd: 0.020777278640589956
      min: 0.8472840590917196
      max: 0.9073062540992708
  - measure: peak_ankle_plantarflexion_moment
    unit: N m/kg
    best: 1.4168352034753213
    runs:
      "n": 10
      mean: 1.4548704282118452
      sd: 0.04701720476554349
      min: 1.379071227875146
      max: 1.5105619707700164
  - measure: ankle_dorsiflexion_at_contact
    unit: deg
    best: -1.7356626366679468
    runs:
      "n": 10
      mean: 3.0311714426829206
      sd: 3.230040681741628
      min: -1.7356626366679468
      max: 8.849666412949869
  - measure: peak_knee_flexion_stance
    unit: deg
    best: 29.682141548475713
    runs:
      "n": 10
      mean: 32.40917295022591
      sd: 3.680330628006555
      min: 26.572827716071426
      max: 37.5322073516739
