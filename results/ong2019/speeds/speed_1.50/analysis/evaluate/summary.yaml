gaitsim: 0.1.0 (git 46417f923f)
scenario: speed_1.50
scenario_file: results/ong2019/speeds/speed_1.50/inputs/scenarios/ong2019/speed_1.50.yaml
model: ong2019
parameters: /work/main/results/ong2019/speeds/speed_1.50/best.par
inputs_digest: 440d6b6c82ece6e0
duration_s: 10.0
fell: false
fall_time_s: null
diverged: false
distance_m: 15.093669100995324
speed_m_s: 1.5093669100995324
steps: 16
initial_com_height_m: 0.9631947360381075
integration_step_s: 0.002
integration_steps: 5000
objective:
  J: 7.399648984038563
  cost_of_transport:
    value: 7.268074456700263
    weight: 1.0
    unit: J/(kg m)
  speed:
    value: 0.0
    weight: 10000.0
    unit: "1"
  ligament_injury:
    value: 0.14536645594933192
    weight: 0.1
    unit: N^2 m^2 s
  head_acceleration:
    value: 0.46815152697346635
    weight: 0.25
    unit: g^2 s
  metabolic_energy_J: 8245.700248338306
  step_speeds_m_s:
  - 1.4509963044287892
  - 1.473519242394922
  - 1.5043300217402216
  - 1.5200642778368663
  - 1.5163006755577337
  - 1.5175059325562175
  - 1.5175929880521808
  - 1.516234585320265
  - 1.5146111158098967
  - 1.516426795434688
  - 1.515013391777108
  - 1.5146567368930868
  - 1.5152144899651403
  - 1.514992712865882
  - 1.5142807774195959
  - 1.5157387304288943
  - 1.4952912771684432
