scenario: pf_weak_moderate
scenario_file: scenarios/ong2019/deficits/pf_weak_moderate.yaml
model: ong2019
parameters: best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 23.78461683156326
speed_m_s: 0.7928205610522605
steps: 48
initial_com_height_m: 0.9621871874906229
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 57.05985982533813
  cost_of_transport: {value: 8.163776689627207, weight: 1, unit: J/(kg m)}
  speed: {value: 0.00023959821293129124, weight: 10000}
  ligament_injury: {value: 462.5779536108782, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.9692225812407583, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 14594.883295248246
  step_speeds_m_s: [1.1103, 0.9285, 0.8839, 0.8524, 0.7649, 0.7824, 0.8087, 0.7862, 0.7791, 0.7887, 0.7956, 0.7874, 0.7928, 0.7872, 0.7715, 0.7945, 0.8056, 0.7822, 0.7875, 0.7887, 0.7845, 0.7838, 0.7780, 0.7865, 0.8054, 0.7761, 0.7823, 0.8055, 0.7983, 0.7845, 0.7957, 0.7967, 0.7757, 0.7806, 0.7849, 0.7864, 0.7782, 0.7870, 0.8010, 0.7739, 0.7683, 0.7891, 0.7941, 0.7856, 0.7845, 0.7892, 0.7973, 0.7908, 0.7328]
