scenario: sol_weak_mild
scenario_file: scenarios/ong2019/deficits/sol_weak_mild.yaml
model: ong2019
parameters: best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 38.11224417314557
speed_m_s: 1.2704081391050956
steps: 44
initial_com_height_m: 0.9808006931855561
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 6.371682205420748
  cost_of_transport: {value: 6.100538763650395, weight: 1, unit: J/(kg m)}
  speed: {value: 0.00000000000019173551635276453, weight: 10000}
  ligament_injury: {value: 0, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 1.0845737594119913, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 17476.16208079599
  step_speeds_m_s: [1.2684, 1.2020, 1.2246, 1.2627, 1.2864, 1.2864, 1.2752, 1.2723, 1.2756, 1.2713, 1.2726, 1.2740, 1.2760, 1.2730, 1.2728, 1.2748, 1.2747, 1.2749, 1.2752, 1.2770, 1.2795, 1.2754, 1.2758, 1.2784, 1.2798, 1.2640, 1.2679, 1.2732, 1.2758, 1.2713, 1.2749, 1.2603, 1.2677, 1.2765, 1.2707, 1.2710, 1.2683, 1.2744, 1.2765, 1.2763, 1.2762, 1.2627, 1.2676, 1.2725, 1.2611]
