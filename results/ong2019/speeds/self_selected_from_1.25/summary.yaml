scenario: healthy_self_selected
scenario_file: scenarios/ong2019/healthy_self_selected.yaml
model: ong2019
parameters: best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 44.77545397019189
speed_m_s: 1.4925151323400156
steps: 47
initial_com_height_m: 0.9794458511749825
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 8.161252689442136
  cost_of_transport: {value: 7.702452729938285, weight: 1, unit: J/(kg m)}
  speed: {value: 0.00000000000019173551635276453, weight: 10000}
  ligament_injury: {value: 0.8043099154872521, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 1.5134758641510813, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 25922.828707607765
  step_speeds_m_s: [1.2791, 1.2758, 1.3561, 1.4460, 1.5135, 1.5245, 1.5453, 1.4867, 1.4726, 1.4983, 1.5251, 1.5079, 1.5062, 1.5227, 1.5076, 1.5081, 1.4961, 1.4993, 1.4966, 1.5240, 1.4947, 1.4910, 1.5022, 1.4893, 1.5186, 1.4789, 1.4755, 1.5122, 1.4863, 1.4889, 1.5218, 1.5096, 1.5051, 1.5238, 1.5023, 1.4861, 1.4899, 1.5458, 1.5213, 1.5145, 1.5278, 1.5057, 1.4869, 1.4991, 1.5438, 1.5257, 1.4994, 1.4838]
