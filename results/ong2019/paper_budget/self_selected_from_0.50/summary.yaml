gaitsim: 0.1.0 (git c691e19217)
scenario: healthy_self_selected
scenario_file: >-
  results/ong2019/paper_budget/self_selected_from_0.50/inputs/scenarios/ong2019/healthy_self_selected.yaml
model: ong2019
parameters: best.par
duration_s: 30.0
fell: false
fall_time_s: null
diverged: false
distance_m: 37.72241025992153
speed_m_s: 1.2574136753307177
steps: 48
initial_com_height_m: 0.9563247326867872
integration_step_s: 0.002
control_step_s: 0.002
measure_step_s: 0.01
integration_steps: 15000
integrator: semi_implicit_euler
objective:
  J: 5.708844758063696
  cost_of_transport:
    value: 5.623453905549291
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
    value: 0.3415634100576202
    weight: 0.25
    unit: g^2 s
  metabolic_energy_J: 15944.684284447481
  step_speeds_m_s:
  - 0.9967571825598529
  - 0.9786569385183388
  - 1.1208221759224082
  - 1.2348462044916904
  - 1.2755522833027768
  - 1.2911202499796122
  - 1.2936611716646165
  - 1.2921956387725009
  - 1.2916159847661015
  - 1.2930244612535322
  - 1.2902173691736265
  - 1.2891765368401449
  - 1.2879294307179197
  - 1.2816065480641023
  - 1.2820879773090466
  - 1.2824035762272032
  - 1.280863278761205
  - 1.2807313620068577
  - 1.282079980001357
  - 1.2776277561559017
  - 1.2729450201483854
  - 1.2716767260410196
  - 1.2690084450501649
  - 1.2695573364884551
  - 1.2710647631897163
  - 1.271587910110997
  - 1.271295945493806
  - 1.2727325559625178
  - 1.2701303725159443
  - 1.2687652974731292
  - 1.2670110116238966
  - 1.2647431773099784
  - 1.267333051816994
  - 1.2649094094781297
  - 1.261220174800717
  - 1.2639415156576999
  - 1.2607543836777118
  - 1.262381643597884
  - 1.2599790127617234
  - 1.2620308327713223
  - 1.2632733890316006
  - 1.2643065037986188
  - 1.2626491988193973
  - 1.2647989162831799
  - 1.26696189326668
  - 1.2666334729513287
  - 1.2693625316694088
  - 1.2720688581970925
  - 1.2552202039546732
convergence:
- set: 1
  run: 0
  best: 5.844298869104546
  generations: 500
  within_1_percent_at: 476
- set: 1
  run: 1
  best: 6.601222750057424
  generations: 500
  within_1_percent_at: 475
- set: 1
  run: 2
  best: 6.045083214671509
  generations: 500
  within_1_percent_at: 412
- set: 1
  run: 3
  best: 6.374305434836619
  generations: 500
  within_1_percent_at: 494
- set: 1
  run: 4
  best: 5.708844758063696
  generations: 500
  within_1_percent_at: 497
- set: 1
  run: 5
  best: 6.697767106324146
  generations: 500
  within_1_percent_at: 480
- set: 1
  run: 6
  best: 6.156142932928008
  generations: 500
  within_1_percent_at: 485
- set: 1
  run: 7
  best: 6.089370454534982
  generations: 500
  within_1_percent_at: 387
- set: 1
  run: 8
  best: 6.694360545393699
  generations: 500
  within_1_percent_at: 468
- set: 1
  run: 9
  best: 6.360062526851083
  generations: 500
  within_1_percent_at: 487
spread:
  set: 1
  runs: 10
  analysed: 10
  J:
    "n": 10
    mean: 6.25714585927657
    sd: 0.34679618673014917
    min: 5.708844758063696
    max: 6.697767106324146
  measures:
  - measure: speed
    unit: m/s
    best: 1.2732431399587782
    runs:
      "n": 10
      mean: 1.3023686757551989
      sd: 0.0626401008050691
      min: 1.2085794024581944
      max: 1.3832507971310368
  - measure: stance
    unit: "% cycle"
    best: 58.96112517730012
    runs:
      "n": 10
      mean: 58.78037256237046
      sd: 0.6982122486803337
      min: 57.65692188473088
      max: 59.984084178136875
  - measure: step_length
    unit: m
    best: 0.7815260642224132
    runs:
      "n": 10
      mean: 0.7947611128354833
      sd: 0.0314448568025404
      min: 0.7510630284094186
      max: 0.8493732552150434
  - measure: peak_ankle_plantarflexion_moment
    unit: N m/kg
    best: 1.3068792270400735
    runs:
      "n": 10
      mean: 1.2635452256217543
      sd: 0.062545095389534
      min: 1.1476700582404136
      max: 1.333489057795875
  - measure: ankle_dorsiflexion_at_contact
    unit: deg
    best: -0.5385236702709565
    runs:
      "n": 10
      mean: -4.196667177790543
      sd: 2.492980723547431
      min: -6.731930590508158
      max: 0.8613566881284178
  - measure: peak_knee_flexion_stance
    unit: deg
    best: 26.80472641508853
    runs:
      "n": 10
      mean: 27.03262928941485
      sd: 4.112443226946508
      min: 20.941427197761687
      max: 35.13106001231237
