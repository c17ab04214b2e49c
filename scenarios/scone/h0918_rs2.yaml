# SCONE's gait tutorial (Tutorial4a_Gait_Hyfydy.scone, scone-core scenarios/Tutorials3,
# snapshot 2026-05) in gaitsim terms: the H0918v3 model, the H0918RS2v3 reflex controller,
# the InitStateH0918Gait10ActA initial state with optimised offsets on every coordinate
# except pelvis tx/ty (speeds excluded), full body weight on the ground at the start, 20 s.
# Replay SCONE's published solution with
#   gaitsim evaluate scenarios/scone/h0918_rs2.yaml --par ../shared/reference/scone/H0918GaitRS2Hfd4.par
name: h0918_rs2
model: ../../models/h0918v3.yaml
initial_state:
  file: init/InitStateH0918Gait10ActA.yaml
  offset: 0~0.01<-0.5,0.5>          # SCONE initial_state_offset
  offset_exclude: "*_tx;*_ty;*_u"   # SCONE initial_state_offset_exclude
  ground_load: 1                    # SCONE initial_load
simulation:
  duration: 20                      # SCONE max_duration
  step: 0.001                       # a divisor of the 5 ms control interval
  control_step: 0.005               # SCONE fixed_control_step_size
  fall_height: 0.8
controller:
  include: controllers/H0918RS2v3.yaml
