# Ong et al. 2019: healthy model, self-selected speed, 30 s, minimum speed 0.75 m/s.
# 90 design variables: 74 controller parameters (controller.yaml) and 16 initial-state
# offsets. Optimized result: results/ong2019/healthy_self_selected/ (see its README).
name: healthy_self_selected
model: ../../models/ong2019.yaml
initial_state:
  # SCONE's gait initial state (same coordinate names and conventions as gait10dof18musc)
  file: ../scone/init/InitStateH0918Gait10ActA.yaml
  # 7 angle offsets (pelvis tilt, hips, knees, ankles) ...
  offset: "0~0.02<-0.5,0.5>"
  # ... and 9 speed offsets (7 angular, pelvis forward and vertical)
  speed_offset: "0~0.1<-2,2>"
  offset_exclude: "pelvis_tx;pelvis_ty"
  ground_load: 0.5   # Ong 2019: pelvis height such that the ground carries half the body weight
simulation:
  duration: 30
  fall_height: 0.8
controller:
  include: controller.yaml
objective:  # Ong 2019 eq. 6-12 (docs/objective.md)
  cost_of_transport: {weight: 1}
  speed: {weight: 10000, min: 0.75}          # self-selected: v_min 0.75 m/s, no upper limit
  ligament_injury: {weight: 0.1}
  head_acceleration: {weight: 0.25, limit_x: 0.25, limit_y: 0.5}   # limits in g
optimizer:  # Ong 2019: 10 runs x 1500 generations, lambda 16, mu 8
  lambda: 16
  mu: 8
  runs: 10
  max_generations: 1500
  max_sets: 3
  min_improvement: 0.05
  seed: 1
