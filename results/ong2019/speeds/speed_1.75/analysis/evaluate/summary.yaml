gaitsim: 0.1.0 (git 46417f923f)
scenario: speed_1.75
scenario_file: results/ong2019/speeds/speed_1.75/inputs/scenarios/ong2019/speed_1.75.yaml
model: ong2019
parameters: /work/main/results/ong2019/speeds/speed_1.75/best.par
inputs_digest: 874ad6fd602f394f
duration_s: 10.0
fell: false
fall_time_s: null
diverged: false
distance_m: 17.307537144569828
speed_m_s: 1.730753714456983
steps: 18
initial_com_height_m: 0.961681805384227
integration_step_s: 0.002
integration_steps: 5000
objective:
  J: 87.10957934388551
  cost_of_transport:
    value: 7.5050727994512
    weight: 1.0
    unit: J/(kg m)
  speed:
    value: 0.007890848275965645
    weight: 10000.0
    unit: "1"
  ligament_injury:
    value: 5.06202337852551
    weight: 0.1
    unit: N^2 m^2 s
  head_acceleration:
    value: 0.7592857877012036
    weight: 0.25
    unit: g^2 s
  metabolic_energy_J: 9763.45507479079
  step_speeds_m_s:
  - 1.4579494393875556
  - 1.7028987015035675
  - 1.7950990214337437
  - 1.782877998106818
  - 1.751798592529697
  - 1.7560939498286239
  - 1.7590926552402737
  - 1.742089288450682
  - 1.73883082641186
  - 1.73952004344536
  - 1.725074195662957
  - 1.7327358259304608
  - 1.7283400935165787
  - 1.7242805712337415
  - 1.7273057348762144
  - 1.7215644564451131
  - 1.7182303668986838
  - 1.7270074407656204
  - 1.7886463676400655
