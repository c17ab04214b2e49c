gaitsim: 0.1.0 (git 989463af9c)
scenario: speed_1.25
scenario_file: results/ong2019/speeds/speed_0.75/inputs/scenarios/ong2019/speed_1.25.yaml
model: ong2019
parameters: ../best.par
duration_s: 10.000000000000009
fell: false
fall_time_s: null
diverged: false
distance_m: 7.676720891427436
speed_m_s: 0.767672089142743
steps: 11
initial_com_height_m: 0.9887310933629699
integration_step_s: 0.002
integration_steps: 5000
objective:
  J: 4332.404150496545
  cost_of_transport: {value: 8.068053456555308, weight: 1, unit: J/(kg m)}
  speed: {value: 0.4323279108572564, weight: 10000}
  ligament_injury: {value: 10.390881732783102, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.07160117659205338, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 4655.409286850361
  step_speeds_m_s: [0.7424, 0.7538, 0.7723, 0.7649, 0.7860, 0.7754, 0.7687, 0.7665, 0.7715, 0.7685, 0.7714, 0.7460]
