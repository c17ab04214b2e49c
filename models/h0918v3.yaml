# source: SCONE H0918v3.hfd (scone-core, scenarios/Tutorials3/models, Apache-2.0), T. Geijtenbeek.
# Hyfydy places every body frame at the body's centre of mass, so com is [0, 0] and every
# offset and path point below is relative to a centre of mass, exactly as in the .hfd file.
# Regenerate with: python3 tools/make_models.py
name: h0918v3
source: "SCONE H0918v3.hfd"
gravity: [0.0, -9.81]  # choice: Hyfydy default gravity (the .hfd file does not set it)
muscle_model: m2012fast  # Hyfydy default muscle model for point_path_muscle in SCONE tutorials
rigid_tendon: false
integration:
  method: semi_implicit_euler
  step: 0.002

bodies:  # H0918v3.hfd body: mass, inertia z (about the centre of mass)
  - {name: pelvis, mass: 11.777, com: [0.0, 0.0], inertia: 0.0579}
  - {name: femur_r, mass: 9.3014, com: [0.0, 0.0], inertia: 0.1412}
  - {name: tibia_r, mass: 3.7075, com: [0.0, 0.0], inertia: 0.0511}
  - {name: calcn_r, mass: 1.25, com: [0.0, 0.0], inertia: 0.0041}
  - {name: femur_l, mass: 9.3014, com: [0.0, 0.0], inertia: 0.1412}
  - {name: tibia_l, mass: 3.7075, com: [0.0, 0.0], inertia: 0.0511}
  - {name: calcn_l, mass: 1.25, com: [0.0, 0.0], inertia: 0.0041}
  - {name: torso, mass: 34.2366, com: [0.0, 0.0], inertia: 1.4314}

joints:  # H0918v3.hfd joint: pos_in_parent / pos_in_child (centre-of-mass frames)
  - name: ground_pelvis
    type: planar
    parent: ground
    child: pelvis
    coordinates:  # H0918v3.hfd dof pelvis_tilt, pelvis_tx, pelvis_ty (ranges)
      - {name: pelvis_tilt, default: 0.0, range: [-1.5707963268, 1.5707963268]}
      - {name: pelvis_tx, default: 0.0, range: [-5.0, 5.0]}
      - {name: pelvis_ty, default: 1.0, range: [-1.0, 2.0]}
  - name: hip_r
    type: revolute
    parent: pelvis
    child: femur_r
    parent_offset: [0.0, -0.0661, 0.0835]
    child_offset: [0.0, 0.17, 0.0]
    coordinate: {name: hip_flexion_r, default: 0.0, range: [-0.5235987756, 2.0943951024]}
  - name: knee_r
    type: revolute
    parent: femur_r
    child: tibia_r
    parent_offset: [0.0, -0.226, 0.0]
    child_offset: [0.0, 0.1867, 0.0]
    coordinate: {name: knee_angle_r, default: 0.0, range: [-2.0943951024, 0.1745329252]}
  - name: ankle_r
    type: revolute
    parent: tibia_r
    child: calcn_r
    parent_offset: [0.0, -0.2433, 0.0]
    child_offset: [-0.05123, 0.01195, -0.00792]
    coordinate: {name: ankle_angle_r, default: 0.0, range: [-1.0471975512, 0.436332313]}
  - name: hip_l
    type: revolute
    parent: pelvis
    child: femur_l
    parent_offset: [0.0, -0.0661, -0.0835]
    child_offset: [0.0, 0.17, 0.0]
    coordinate: {name: hip_flexion_l, default: 0.0, range: [-0.5235987756, 2.0943951024]}
  - name: knee_l
    type: revolute
    parent: femur_l
    child: tibia_l
    parent_offset: [0.0, -0.226, 0.0]
    child_offset: [0.0, 0.1867, 0.0]
    coordinate: {name: knee_angle_l, default: 0.0, range: [-2.0943951024, 0.1745329252]}
  - name: ankle_l
    type: revolute
    parent: tibia_l
    child: calcn_l
    parent_offset: [0.0, -0.2433, 0.0]
    child_offset: [-0.05123, 0.01195, 0.00792]
    coordinate: {name: ankle_angle_l, default: 0.0, range: [-1.0471975512, 0.436332313]}
  - name: back
    type: weld  # H0918v3.hfd: back limits 0..0
    parent: pelvis
    child: torso
    parent_offset: [-0.03, 0.0815, 0.0]
    child_offset: [0.03, -0.32, 0.0]

muscle_defaults:  # Hyfydy m2012fast defaults (see ../shared/reference/README.md)
  max_contraction_velocity: 10.0  # Hyfydy default, l_opt/s
  activation_time_constant: 0.01  # choice: Hyfydy default activation rate 100 /s
  deactivation_time_constant: 0.04  # choice: Hyfydy default deactivation rate 25 /s
  minimum_activation: 0.01  # SCONE reflex controller minimum (H0918RS2v3)
  tendon_strain_at_max_force: 0.049  # m2012fast tendon curve: F = 1 at strain 0.049
  fiber_damping: 0.1  # Hyfydy m2012fast default

muscles:  # H0918v3.hfd point_path_muscle: max_isometric_force, optimal_fiber_length, tendon_slack_length, pennation_angle
  - name: hamstrings_r
    max_isometric_force: 2594.0
    optimal_fiber_length: 0.0976
    tendon_slack_length: 0.319
    pennation_angle: 0.2025
    path:
      - {body: pelvis, pos: [-0.05526, -0.10257, 0.06944]}
      - {body: tibia_r, pos: [-0.028, 0.1667, 0.02943]}
      - {body: tibia_r, pos: [-0.021, 0.1467, 0.0343]}
  - name: bifemsh_r
    max_isometric_force: 804.0
    optimal_fiber_length: 0.1103
    tendon_slack_length: 0.095
    pennation_angle: 0.2147
    path:
      - {body: femur_r, pos: [0.005, -0.0411, 0.0234]}
      - {body: tibia_r, pos: [-0.028, 0.1667, 0.02943]}
      - {body: tibia_r, pos: [-0.021, 0.1467, 0.0343]}
  - name: glut_max_r
    max_isometric_force: 1944.0
    optimal_fiber_length: 0.1569
    tendon_slack_length: 0.111
    pennation_angle: 0.3822
    path:
      - {body: pelvis, pos: [-0.0642, 0.0176, 0.0563]}
      - {body: pelvis, pos: [-0.0669, -0.052, 0.0914]}
      - {body: femur_r, pos: [-0.0426, 0.117, 0.0293]}
      - {body: femur_r, pos: [-0.0156, 0.0684, 0.0419]}
  - name: iliopsoas_r
    max_isometric_force: 2186.0
    optimal_fiber_length: 0.1066
    tendon_slack_length: 0.152
    pennation_angle: 0.2496
    path:
      - {body: pelvis, pos: [0.006, 0.0887, 0.0289]}
      - {body: pelvis, pos: [0.0407, -0.01, 0.076]}
      - {body: femur_r, pos: [0.033, 0.135, 0.0038]}
      - {body: femur_r, pos: [-0.0188, 0.1103, 0.0104]}
  - name: rect_fem_r
    max_isometric_force: 1169.0
    optimal_fiber_length: 0.0759
    tendon_slack_length: 0.3449
    pennation_angle: 0.2426
    path:
      - {body: pelvis, pos: [0.0412, -0.0311, 0.0968]}
      - {body: femur_r, pos: [0.038, -0.17, 0.004]}
      - {body: tibia_r, pos: [0.038, 0.2117, 0.0018]}
  - name: vasti_r
    max_isometric_force: 4530.0
    optimal_fiber_length: 0.0993
    tendon_slack_length: 0.1231
    pennation_angle: 0.0785
    path:
      - {body: femur_r, pos: [0.029, -0.0224, 0.031]}
      - {body: femur_r, pos: [0.038, -0.17, 0.007]}
      - {body: tibia_r, pos: [0.038, 0.2117, 0.0018]}
  - name: gastroc_r
    max_isometric_force: 2241.0
    optimal_fiber_length: 0.051
    tendon_slack_length: 0.384
    pennation_angle: 0.1728
    path:
      - {body: femur_r, pos: [-0.02, -0.218, -0.024]}
      - {body: calcn_r, pos: [-0.095, 0.001, -0.0053]}
  - name: soleus_r
    max_isometric_force: 3549.0
    optimal_fiber_length: 0.044
    tendon_slack_length: 0.248
    pennation_angle: 0.4939
    path:
      - {body: tibia_r, pos: [-0.0024, 0.0334, 0.0071]}
      - {body: calcn_r, pos: [-0.095, 0.001, -0.0053]}
  - name: tib_ant_r
    max_isometric_force: 1579.0
    optimal_fiber_length: 0.0683
    tendon_slack_length: 0.243
    pennation_angle: 0.1676
    path:
      - {body: tibia_r, pos: [0.0179, 0.0243, 0.0115]}
      - {body: tibia_r, pos: [0.0329, -0.2084, -0.0177]}
      - {body: calcn_r, pos: [0.0166, -0.0122, -0.0305]}
  - name: hamstrings_l
    max_isometric_force: 2594.0
    optimal_fiber_length: 0.0976
    tendon_slack_length: 0.319
    pennation_angle: 0.2025
    path:
      - {body: pelvis, pos: [-0.05526, -0.10257, -0.06944]}
      - {body: tibia_l, pos: [-0.028, 0.1667, -0.02943]}
      - {body: tibia_l, pos: [-0.021, 0.1467, -0.0343]}
  - name: bifemsh_l
    max_isometric_force: 804.0
    optimal_fiber_length: 0.1103
    tendon_slack_length: 0.095
    pennation_angle: 0.2147
    path:
      - {body: femur_l, pos: [0.005, -0.0411, -0.0234]}
      - {body: tibia_l, pos: [-0.028, 0.1667, -0.02943]}
      - {body: tibia_l, pos: [-0.021, 0.1467, -0.0343]}
  - name: glut_max_l
    max_isometric_force: 1944.0
    optimal_fiber_length: 0.1569
    tendon_slack_length: 0.111
    pennation_angle: 0.3822
    path:
      - {body: pelvis, pos: [-0.0642, 0.0176, -0.0563]}
      - {body: pelvis, pos: [-0.0669, -0.052, -0.0914]}
      - {body: femur_l, pos: [-0.0426, 0.117, -0.0293]}
      - {body: femur_l, pos: [-0.0156, 0.0684, -0.0419]}
  - name: iliopsoas_l
    max_isometric_force: 2186.0
    optimal_fiber_length: 0.1066
    tendon_slack_length: 0.152
    pennation_angle: 0.2496
    path:
      - {body: pelvis, pos: [0.006, 0.0887, -0.0289]}
      - {body: pelvis, pos: [0.0407, -0.01, -0.076]}
      - {body: femur_l, pos: [0.033, 0.135, -0.0038]}
      - {body: femur_l, pos: [-0.0188, 0.1103, -0.0104]}
  - name: rect_fem_l
    max_isometric_force: 1169.0
    optimal_fiber_length: 0.0759
    tendon_slack_length: 0.3449
    pennation_angle: 0.2426
    path:
      - {body: pelvis, pos: [0.0412, -0.0311, -0.0968]}
      - {body: femur_l, pos: [0.038, -0.17, -0.004]}
      - {body: tibia_l, pos: [0.038, 0.2117, -0.0018]}
  - name: vasti_l
    max_isometric_force: 4530.0
    optimal_fiber_length: 0.0993
    tendon_slack_length: 0.1231
    pennation_angle: 0.0785
    path:
      - {body: femur_l, pos: [0.029, -0.0224, -0.031]}
      - {body: femur_l, pos: [0.038, -0.17, -0.007]}
      - {body: tibia_l, pos: [0.038, 0.2117, -0.0018]}
  - name: gastroc_l
    max_isometric_force: 2241.0
    optimal_fiber_length: 0.051
    tendon_slack_length: 0.384
    pennation_angle: 0.1728
    path:
      - {body: femur_l, pos: [-0.02, -0.218, 0.024]}
      - {body: calcn_l, pos: [-0.095, 0.001, 0.0053]}
  - name: soleus_l
    max_isometric_force: 3549.0
    optimal_fiber_length: 0.044
    tendon_slack_length: 0.248
    pennation_angle: 0.4939
    path:
      - {body: tibia_l, pos: [-0.0024, 0.0334, -0.0071]}
      - {body: calcn_l, pos: [-0.095, 0.001, 0.0053]}
  - name: tib_ant_l
    max_isometric_force: 1579.0
    optimal_fiber_length: 0.0683
    tendon_slack_length: 0.243
    pennation_angle: 0.1676
    path:
      - {body: tibia_l, pos: [0.0179, 0.0243, -0.0115]}
      - {body: tibia_l, pos: [0.0329, -0.2084, 0.0177]}
      - {body: calcn_l, pos: [0.0166, -0.0122, 0.0305]}

contact:  # H0918v3.hfd material default_material and geometry (spheres r = 0.03 m)
  ground_height: 0.0
  material:
    stiffness: 408246.9460911716  # H0918v3.hfd stiffness 11006.4, ground and sphere combined as k1 k2/(k1+k2) = 5503.2, force coefficient (Hyfydy manual) k^1.5
    dissipation: 1.0  # H0918v3.hfd damping
    static_friction: 0.9  # H0918v3.hfd
    dynamic_friction: 0.6  # H0918v3.hfd
    viscous_friction: 0.0  # H0918v3.hfd sets none
    transition_velocity: 0.15  # H0918v3.osim HuntCrossleyForce transition_velocity (the .hfd sets none)
  spheres:
    - {name: heel_r, body: calcn_r, pos: [-0.085, -0.015], radius: 0.03}
    - {name: toe_r, body: calcn_r, pos: [0.085, -0.015], radius: 0.03}
    - {name: heel_l, body: calcn_l, pos: [-0.085, -0.015], radius: 0.03}
    - {name: toe_l, body: calcn_l, pos: [0.085, -0.015], radius: 0.03}

ligaments:  # H0918v3.hfd joint limits; stiffness model_options.joint_limit_stiffness (N m/rad) unless the joint sets its own
  - {coordinate: hip_flexion_r, range: [-0.5235987756, 2.0943951024], stiffness: 500.0, damping: 0.0, damping_model: proportional}  # limits z = -30..120 deg; choice: no damping given
  - {coordinate: knee_angle_r, range: [-2.0943951024, -0.0872664626], stiffness: 114.592, damping: 2.86479, damping_model: proportional}  # limits z = -120..-5 deg; Hyfydy joint_force_pnld: -k x (1 + c x_dot)
  - {coordinate: ankle_angle_r, range: [-1.0471975512, 0.436332313], stiffness: 500.0, damping: 0.0, damping_model: proportional}  # limits z = -60..25 deg; choice: no damping given
  - {coordinate: hip_flexion_l, range: [-0.5235987756, 2.0943951024], stiffness: 500.0, damping: 0.0, damping_model: proportional}  # limits z = -30..120 deg; choice: no damping given
  - {coordinate: knee_angle_l, range: [-2.0943951024, -0.0872664626], stiffness: 114.592, damping: 2.86479, damping_model: proportional}  # limits z = -120..-5 deg; Hyfydy joint_force_pnld: -k x (1 + c x_dot)
  - {coordinate: ankle_angle_l, range: [-1.0471975512, 0.436332313], stiffness: 500.0, damping: 0.0, damping_model: proportional}  # limits z = -60..25 deg; choice: no damping given

head_point: {body: torso, pos: [0.0, 0.3]}  # choice: near the head centre (torso centre-of-mass frame)
