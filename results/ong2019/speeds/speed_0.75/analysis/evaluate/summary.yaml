gaitsim: 0.1.0 (git 46417f923f)
scenario: speed_0.75
scenario_file: results/ong2019/speeds/speed_0.75/inputs/scenarios/ong2019/speed_0.75.yaml
model: ong2019
parameters: /work/main/results/ong2019/speeds/speed_0.75/best.par
inputs_digest: 6e2bb174c07da079
duration_s: 10.0
fell: false
fall_time_s: null
diverged: false
distance_m: 7.460752441597994
speed_m_s: 0.7460752441597994
steps: 11
initial_com_height_m: 0.9495857277573869
integration_step_s: 0.002
integration_steps: 5000
objective:
  J: 57.70490818358188
  cost_of_transport:
    value: 9.87942825847663
    weight: 1.0
    unit: J/(kg m)
  speed:
    value: 0.004781987977308
    weight: 10000.0
    unit: "1"
  ligament_injury:
    value: 0.0
    weight: 0.1
    unit: N^2 m^2 s
  head_acceleration:
    value: 0.022400608100998698
    weight: 0.25
    unit: g^2 s
  metabolic_energy_J: 5540.229969191897
  step_speeds_m_s:
  - 0.8677335407550678
  - 0.7736350694102453
  - 0.7336712303287052
  - 0.7344139733663583
  - 0.732435911303211
  - 0.7334531801886641
  - 0.7334294920683587
  - 0.7298561307701276
  - 0.7318817454622751
  - 0.7315515117121243
  - 0.7327534397852533
  - 0.7393764719449641
