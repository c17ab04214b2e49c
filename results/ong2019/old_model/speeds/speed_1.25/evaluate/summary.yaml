gaitsim: 0.1.0 (git 989463af9c)
scenario: speed_1.25
scenario_file: results/ong2019/speeds/speed_1.25/inputs/scenarios/ong2019/speed_1.25.yaml
model: ong2019
parameters: ../best.par
duration_s: 10.000000000000009
fell: false
fall_time_s: null
diverged: false
distance_m: 12.218621727496064
speed_m_s: 1.2218621727496053
steps: 13
initial_com_height_m: 0.9801797013460616
integration_step_s: 0.002
integration_steps: 5000
objective:
  J: 5.982132035455007
  cost_of_transport: {value: 5.602677934956626, weight: 1, unit: J/(kg m)}
  speed: {value: 0, weight: 10000}
  ligament_injury: {value: 3.279762584569992, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.20591136816552563, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 5145.5431987033035
  step_speeds_m_s: [1.2639, 1.2002, 1.2456, 1.2345, 1.2097, 1.2124, 1.2073, 1.2283, 1.2261, 1.2202, 1.2269, 1.2202, 1.2194, 1.2065]
