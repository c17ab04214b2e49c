scenario: speed_1.25
scenario_file: scenarios/ong2019/../../results/ong2019/speeds/speed_1.25/inputs/scenarios/ong2019/speed_1.25.yaml
model: ong2019
parameters: ../best.par
duration_s: 10.000000000000009
fell: false
fall_time_s: null
diverged: false
distance_m: 12.615062297910724
speed_m_s: 1.2615062297910713
steps: 13
initial_com_height_m: 0.9856608510729784
integration_step_s: 0.002
integration_steps: 5000
objective:
  J: 8.824162385140102
  cost_of_transport: {value: 8.709468837057218, weight: 1, unit: J/(kg m)}
  speed: {value: 0, weight: 10000}
  ligament_injury: {value: 0, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.45877419233154243, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 8258.371580065976
  step_speeds_m_s: [1.2834, 1.2884, 1.2537, 1.2680, 1.2651, 1.2641, 1.2512, 1.2603, 1.2592, 1.2616, 1.2600, 1.2654, 1.2593, 1.2100]
