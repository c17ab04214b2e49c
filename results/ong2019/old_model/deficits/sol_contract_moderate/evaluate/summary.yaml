scenario: sol_contract_moderate
scenario_file: results/ong2019/deficits/sol_contract_moderate/inputs/scenarios/ong2019/deficits/sol_contract_moderate.yaml
model: ong2019
parameters: ../best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 38.14876332368129
speed_m_s: 1.2716254441229533
steps: 42
initial_com_height_m: 0.9698343035630647
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 5.083761176329508
  cost_of_transport: {value: 4.960662080717737, weight: 1, unit: J/(kg m)}
  speed: {value: 0.00000000000019162449405030202, weight: 10000}
  ligament_injury: {value: 0.2470990182015563, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.39355676750148194, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 14224.383691606736
  step_speeds_m_s: [1.2241, 1.1787, 1.2445, 1.3003, 1.3131, 1.2707, 1.2685, 1.2903, 1.2753, 1.2641, 1.2768, 1.2620, 1.2675, 1.2904, 1.2910, 1.2529, 1.2788, 1.2897, 1.2744, 1.2772, 1.2872, 1.2729, 1.2688, 1.2821, 1.2714, 1.2639, 1.2655, 1.2834, 1.2686, 1.2635, 1.2792, 1.2791, 1.2624, 1.2707, 1.2793, 1.2746, 1.2705, 1.2712, 1.2717, 1.2842, 1.2616, 1.2631, 1.5267]
