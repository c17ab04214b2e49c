scenario: gas_weak_severe
scenario_file: results/ong2019/deficits/gas_weak_severe/inputs/scenarios/ong2019/deficits/gas_weak_severe.yaml
model: ong2019
parameters: ../best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 37.95803655588894
speed_m_s: 1.2652678851965404
steps: 47
initial_com_height_m: 0.9700649492389252
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 6.772127074475506
  cost_of_transport: {value: 6.551172675481009, weight: 1, unit: J/(kg m)}
  speed: {value: 0.00000000000019162449405030202, weight: 10000}
  ligament_injury: {value: 0, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.8838175883130065, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 18691.15491719138
  step_speeds_m_s: [1.3436, 1.2353, 1.1996, 1.2201, 1.2454, 1.2597, 1.2703, 1.2672, 1.2650, 1.2657, 1.2664, 1.2664, 1.2644, 1.2651, 1.2658, 1.2673, 1.2719, 1.2706, 1.2683, 1.2733, 1.2680, 1.2648, 1.2695, 1.2676, 1.2706, 1.2690, 1.2698, 1.2719, 1.2675, 1.2678, 1.2674, 1.2624, 1.2664, 1.2729, 1.2747, 1.2658, 1.2696, 1.2714, 1.2654, 1.2685, 1.2670, 1.2674, 1.2695, 1.2684, 1.2654, 1.2706, 1.2744, 1.2484]
