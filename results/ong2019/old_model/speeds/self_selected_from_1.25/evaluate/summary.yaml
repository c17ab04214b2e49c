gaitsim: 0.1.0 (git 989463af9c)
scenario: healthy_self_selected
scenario_file: results/ong2019/speeds/self_selected_from_1.25/inputs/scenarios/ong2019/healthy_self_selected.yaml
model: ong2019
parameters: ../best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 37.09971484750753
speed_m_s: 1.236657161583821
steps: 42
initial_com_height_m: 0.9884390370541859
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 5.651725194572491
  cost_of_transport: {value: 5.481942530031656, weight: 1, unit: J/(kg m)}
  speed: {value: 0.00000000000019173551635276453, weight: 10000}
  ligament_injury: {value: 0, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.6791306504939192, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 15286.863952464317
  step_speeds_m_s: [0.9886, 1.0539, 1.1216, 1.1650, 1.1930, 1.2112, 1.2266, 1.2374, 1.2466, 1.2536, 1.2607, 1.2659, 1.2607, 1.2579, 1.2408, 1.2477, 1.2669, 1.2689, 1.2596, 1.2560, 1.2627, 1.2633, 1.2637, 1.2575, 1.2411, 1.2264, 1.2346, 1.2467, 1.2551, 1.2520, 1.2535, 1.2577, 1.2579, 1.2638, 1.2684, 1.2594, 1.2542, 1.2617, 1.2570, 1.2539, 1.2629, 1.2643, 1.2555]
