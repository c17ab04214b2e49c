gaitsim: 0.1.0 (git 46417f923f)
scenario: speed_2.00
scenario_file: results/ong2019/speeds/speed_2.00/inputs/scenarios/ong2019/speed_2.00.yaml
model: ong2019
parameters: /work/main/results/ong2019/speeds/speed_2.00/best.par
inputs_digest: 805b2eb4c62b145c
duration_s: 10.0
fell: false
fall_time_s: null
diverged: false
distance_m: 18.7391711270533
speed_m_s: 1.87391711270533
steps: 20
initial_com_height_m: 0.9617357699220692
integration_step_s: 0.002
integration_steps: 5000
objective:
  J: 777.1122510840586
  cost_of_transport:
    value: 7.189426678313525
    weight: 1.0
    unit: J/(kg m)
  speed:
    value: 0.07684969481664383
    weight: 10000.0
    unit: "1"
  ligament_injury:
    value: 12.44797332761729
    weight: 0.1
    unit: N^2 m^2 s
  head_acceleration:
    value: 0.72431562617968
    weight: 0.25
    unit: g^2 s
  metabolic_energy_J: 10126.467815692235
  step_speeds_m_s:
  - 1.4090955026103418
  - 1.624798518471122
  - 1.7472242403675111
  - 1.8478913979948397
  - 1.8867199598777809
  - 1.8728980787907756
  - 1.8948776701715537
  - 1.9074983477222434
  - 1.8913127067831104
  - 1.9172179256231736
  - 1.9161642041242182
  - 1.9049945728704316
  - 1.9275028507989567
  - 1.918041624286774
  - 1.9256203164052916
  - 1.928749454514248
  - 1.938950286568646
  - 1.9344589497828064
  - 1.9513663366605856
  - 1.9644059731057089
  - 1.9344061540725637
