gaitsim: 0.1.0 (git 989463af9c)
scenario: healthy_self_selected
scenario_file: scenarios/ong2019/healthy_self_selected.yaml
model: ong2019
parameters: best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 38.49248017200512
speed_m_s: 1.2830826724004167
steps: 44
initial_com_height_m: 0.9807258834477914
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 6.024444580878824
  cost_of_transport: {value: 5.6736695631559595, weight: 1, unit: J/(kg m)}
  speed: {value: 0.00000000000019173551635276453, weight: 10000}
  ligament_injury: {value: 0, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 1.4031000632220376, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 16415.46857589824
  step_speeds_m_s: [1.2057, 1.2639, 1.2234, 1.2761, 1.3194, 1.3201, 1.2420, 1.2509, 1.2944, 1.3019, 1.2989, 1.2875, 1.2878, 1.2833, 1.2875, 1.2814, 1.2826, 1.2917, 1.2846, 1.2775, 1.2914, 1.2974, 1.2861, 1.2779, 1.2859, 1.2941, 1.2973, 1.2778, 1.2852, 1.2930, 1.2769, 1.2792, 1.2948, 1.3012, 1.2769, 1.2801, 1.2957, 1.2856, 1.2732, 1.2836, 1.2937, 1.2798, 1.2847, 1.2975, 1.2477]
