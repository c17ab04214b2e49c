# source: OpenSim gait10dof18musc.osim (OpenSim document version 40000; A. Seth, based on
# Delp et al. 1990, Yamaguchi & Zajac 1989, Anderson & Pandy 1999/2001), CC BY 3.0.
# Regenerate with: python3 tools/make_models.py
# Ong, Geijtenbeek, Hicks & Delp 2019, PLoS Comput Biol 15(10):e1006993 ("Ong 2019"):
# this file applies the paper's stated changes to the geometry above; the choices
# the paper leaves open are marked `# choice:` and explained in docs/models.md.
name: ong2019
source: "Ong et al. 2019 on OpenSim gait10dof18musc.osim"
gravity: [0.0, -9.80665]  # gait10dof18musc.osim <gravity>
muscle_model: thelen2003  # Ong 2019, Methods: Thelen 2003 muscles
rigid_tendon: false
integration:  # choice: see docs/engine.md (step-size study)
  method: semi_implicit_euler
  step: 0.002

bodies:  # gait10dof18musc.osim <BodySet>: mass, mass_center (x, y), inertia Izz about the centre of mass
  - {name: pelvis, mass: 11.777, com: [-0.0707, 0.0], inertia: 0.0579}
  - {name: femur_r, mass: 9.3014, com: [0.0, -0.17], inertia: 0.1412}
  - {name: tibia_r, mass: 3.7075, com: [0.0, -0.1867], inertia: 0.0511}
  - {name: talus_r, mass: 0.1, com: [0.0, 0.0], inertia: 0.001}
  - {name: calcn_r, mass: 1.25, com: [0.1, 0.03], inertia: 0.0041}
  - {name: toes_r, mass: 0.2166, com: [0.0346, 0.006], inertia: 0.0001}
  - {name: femur_l, mass: 9.3014, com: [0.0, -0.17], inertia: 0.1412}
  - {name: tibia_l, mass: 3.7075, com: [0.0, -0.1867], inertia: 0.0511}
  - {name: talus_l, mass: 0.1, com: [0.0, 0.0], inertia: 0.001}
  - {name: calcn_l, mass: 1.25, com: [0.1, 0.03], inertia: 0.0041}
  - {name: toes_l, mass: 0.2166, com: [0.0346, 0.006], inertia: 0.0001}
  - {name: torso, mass: 34.2366, com: [-0.03, 0.32], inertia: 1.4314}

joints:  # gait10dof18musc.osim <JointSet>: frames' translations; coordinates' default_value and range (rad, m)
  - name: ground_pelvis
    type: planar
    parent: ground
    child: pelvis
    coordinates:  # order: rotation, x translation, y translation
      - {name: pelvis_tilt, default: 0.0, range: [-1.57079633, 1.57079633]}
      - {name: pelvis_tx, default: 0.0, range: [-5.0, 5.0]}
      - {name: pelvis_ty, default: 0.95, range: [-1.0, 2.0]}
  - name: hip_r
    type: revolute
    parent: pelvis
    child: femur_r
    parent_offset: [-0.0707, -0.0661, 0.0835]
    child_offset: [0.0, 0.0, 0.0]
    coordinate: {name: hip_flexion_r, default: 0.0, range: [-2.0943951, 2.0943951]}
  - name: knee_r
    type: revolute
    parent: femur_r
    child: tibia_r
    parent_offset: [0.0, 0.0, 0.0]
    child_offset: [0.0, 0.0, 0.0]
    coordinate: {name: knee_angle_r, default: 0.0, range: [-2.0943951, 0.17453293]}
    translation_x: {x: [-2.0944, -1.74533, -1.39626, -1.0472, -0.698132, -0.349066, -0.174533, 0.197344, 0.337395, 0.490178, 1.52146, 2.0944], y: [-0.0032, 0.00179, 0.00411, 0.0041, 0.00212, -0.001, -0.0031, -0.005227, -0.005435, -0.005574, -0.005435, -0.00525]}  # SimmSpline of knee_angle_r
    translation_y: {x: [-2.0944, -1.22173, -0.523599, -0.349066, -0.174533, 0.159149, 2.0944], y: [-0.4226, -0.4082, -0.399, -0.3976, -0.3966, -0.395264, -0.396]}  # SimmSpline of knee_angle_r
  - name: ankle_r
    type: revolute
    parent: tibia_r
    child: talus_r
    parent_offset: [0.0, -0.43, 0.0]
    child_offset: [0.0, 0.0, 0.0]
    coordinate: {name: ankle_angle_r, default: 0.0, range: [-1.57079633, 1.57079633]}
  - name: subtalar_r
    type: weld
    parent: talus_r
    child: calcn_r
    parent_offset: [-0.04877, -0.04195, 0.00792]
    child_offset: [0.0, 0.0, 0.0]
  - name: mtp_r
    type: weld
    parent: calcn_r
    child: toes_r
    parent_offset: [0.1788, -0.002, 0.00108]
    child_offset: [0.0, 0.0, 0.0]
  - name: hip_l
    type: revolute
    parent: pelvis
    child: femur_l
    parent_offset: [-0.0707, -0.0661, -0.0835]
    child_offset: [0.0, 0.0, 0.0]
    coordinate: {name: hip_flexion_l, default: 0.0, range: [-2.0943951, 2.0943951]}
  - name: knee_l
    type: revolute
    parent: femur_l
    child: tibia_l
    parent_offset: [0.0, 0.0, 0.0]
    child_offset: [0.0, 0.0, 0.0]
    coordinate: {name: knee_angle_l, default: 0.0, range: [-2.0943951, 0.17453293]}
    translation_x: {x: [-2.0944, -1.74533, -1.39626, -1.0472, -0.698132, -0.349066, -0.174533, 0.197344, 0.337395, 0.490178, 1.52146, 2.0944], y: [-0.0032, 0.00179, 0.00411, 0.0041, 0.00212, -0.001, -0.0031, -0.005227, -0.005435, -0.005574, -0.005435, -0.00525]}  # SimmSpline of knee_angle_l
    translation_y: {x: [-2.0944, -1.22173, -0.523599, -0.349066, -0.174533, 0.159149, 2.0944], y: [-0.4226, -0.4082, -0.399, -0.3976, -0.3966, -0.395264, -0.396]}  # SimmSpline of knee_angle_l
  - name: ankle_l
    type: revolute
    parent: tibia_l
    child: talus_l
    parent_offset: [0.0, -0.43, 0.0]
    child_offset: [0.0, 0.0, 0.0]
    coordinate: {name: ankle_angle_l, default: 0.0, range: [-1.57079633, 1.57079633]}
  - name: subtalar_l
    type: weld
    parent: talus_l
    child: calcn_l
    parent_offset: [-0.04877, -0.04195, -0.00792]
    child_offset: [0.0, 0.0, 0.0]
  - name: mtp_l
    type: weld
    parent: calcn_l
    child: toes_l
    parent_offset: [0.1788, -0.002, -0.00108]
    child_offset: [0.0, 0.0, 0.0]
  - name: back
    type: weld  # Ong 2019: lumbar joint locked
    parent: pelvis
    child: torso
    parent_offset: [-0.1007, 0.0815, 0.0]
    child_offset: [0.0, 0.0, 0.0]
    angle: -0.0872664626  # Ong 2019: 5 deg lumbar flexion (lumbar_extension = -5 deg)

muscle_defaults:
  max_contraction_velocity: 15.0  # Ong 2019: v_max = 15 l_opt/s
  activation_time_constant: 0.01  # gait10dof18musc.osim (all muscles)
  deactivation_time_constant: 0.04  # gait10dof18musc.osim (all muscles)
  minimum_activation: 0.01  # gait10dof18musc.osim
  tendon_strain_at_max_force: 0.049  # Ong 2019: 4.9 % (GAS and SOL below: 10 %)
  passive_strain_at_max_force: 0.6  # OpenSim 4 Thelen2003Muscle default FmaxMuscleStrain
  passive_shape: 5.0  # OpenSim 4 Thelen2003Muscle default KshapePassive
  active_shape: 0.45  # OpenSim 4 Thelen2003Muscle default KshapeActive
  force_velocity_af: 0.25  # OpenSim 4 Thelen2003Muscle default Af
  force_velocity_flen: 1.8  # OpenSim 4 Thelen2003Muscle default Flen
  force_velocity_extrapolation: 0.95  # OpenSim 4 Thelen2003Muscle default fv_linear_extrap_threshold

muscles:  # gait10dof18musc.osim <ForceSet>: max_isometric_force, optimal_fiber_length, tendon_slack_length,
          # pennation_angle_at_optimal (rad); path points in body frames (m); z is out of plane and
          # only enters path lengths (3-D, as OpenSim measures them)
  - name: hamstrings_r
    max_isometric_force: 2594.0  # Ong 2019 (Rajagopal 2016 set): H0918v3.hfd hamstrings_r
    optimal_fiber_length: 0.109
    tendon_slack_length: 0.326
    pennation_angle: 0.0
    passive_strain_at_max_force: 1.0  # choice: Ong 2019 reduce passive force of HAMS/VAS/RF; see docs/models.md
    path:
      - {body: pelvis, pos: [-0.12596, -0.10257, 0.06944]}
      - {body: tibia_r, pos: [-0.0301, -0.036, 0.02943]}
      - {body: tibia_r, pos: [-0.0234, -0.0563, 0.0343]}
  - name: bifemsh_r
    max_isometric_force: 804.0  # Ong 2019 (Rajagopal 2016 set): H0918v3.hfd bifemsh_r
    optimal_fiber_length: 0.173
    tendon_slack_length: 0.089
    pennation_angle: 0.40142573
    path:
      - {body: femur_r, pos: [0.005, -0.2111, 0.0234]}
      - {body: tibia_r, pos: [-0.0301, -0.036, 0.02943]}
      - {body: tibia_r, pos: [-0.0234, -0.0563, 0.0343]}
  - name: glut_max_r
    max_isometric_force: 1944.0  # Ong 2019 (Rajagopal 2016 set): H0918v3.hfd glut_max_r
    optimal_fiber_length: 0.147
    tendon_slack_length: 0.127
    pennation_angle: 0.0
    path:
      - {body: pelvis, pos: [-0.1349, 0.0176, 0.0563]}
      - {body: pelvis, pos: [-0.1376, -0.052, 0.0914]}
      - {body: femur_r, pos: [-0.0426, -0.053, 0.0293]}
      - {body: femur_r, pos: [-0.0156, -0.1016, 0.0419]}
  - name: iliopsoas_r
    max_isometric_force: 2186.0  # Ong 2019 (Rajagopal 2016 set): H0918v3.hfd iliopsoas_r
    optimal_fiber_length: 0.1
    tendon_slack_length: 0.16
    pennation_angle: 0.13962634
    path:
      - {body: pelvis, pos: [-0.0647, 0.0887, 0.0289]}
      - {body: pelvis, pos: [-0.0238, -0.057, 0.0759]}
      - {body: pelvis, pos: [-0.0288, -0.0805, 0.0816], coordinate: hip_flexion_r, range: [-1.5708, 0.785398]}  # conditional
      - {body: femur_r, pos: [0.0016, -0.0507, 0.0038]}
      - {body: femur_r, pos: [-0.0188, -0.0597, 0.0104]}
  - name: rect_fem_r
    max_isometric_force: 1169.0  # Ong 2019 (Rajagopal 2016 set): H0918v3.hfd rect_fem_r
    optimal_fiber_length: 0.114
    tendon_slack_length: 0.31
    pennation_angle: 0.08726646
    passive_strain_at_max_force: 1.0  # choice: Ong 2019 reduce passive force of HAMS/VAS/RF; see docs/models.md
    path:
      - {body: pelvis, pos: [-0.0295, -0.0311, 0.0968]}
      - {body: femur_r, pos: [0.0334, -0.403, 0.0019], coordinate: knee_angle_r, range: [-2.61799, -1.45997]}  # conditional
      - body: tibia_r  # moving
        coordinate: knee_angle_r
        z: 0.0014  # z_location spline is constant
        x: {x: [-2.0944, -1.99997, -1.5708, -1.45752, -1.39626, -1.0472, -0.698132, -0.526391, -0.349066, -0.174533, 0.0, 0.00017453, 0.00034907, 0.0279253, 0.0872665, 0.174533, 2.0944], y: [0.0155805, 0.0179938, 0.0275081, 0.0296564, 0.0307615, 0.0365695, 0.0422074, 0.0450902, 0.048391, 0.0534299, 0.0617576, 0.0617669, 0.0617762, 0.0633083, 0.066994, 0.0733035, 0.0573481]}
        y: {x: [-2.0944, -1.99997, -1.5708, -1.45752, -1.39626, -1.0472, -0.698132, -0.526391, -0.349066, -0.174533, 0.0, 0.00017453, 0.00034907, 0.0279253, 0.0872665, 0.174533, 2.0944], y: [0.0234116, 0.0237613, 0.0251141, 0.0252795, 0.0253146, 0.0249184, 0.0242373, 0.0238447, 0.0234197, 0.0227644, 0.020984, 0.0209814, 0.0209788, 0.0205225, 0.0191754, 0.0159554, -0.0673774]}
  - name: vasti_r
    max_isometric_force: 4530.0  # Ong 2019 (Rajagopal 2016 set): H0918v3.hfd vasti_r
    optimal_fiber_length: 0.087
    tendon_slack_length: 0.136
    pennation_angle: 0.05235988
    passive_strain_at_max_force: 1.0  # choice: Ong 2019 reduce passive force of HAMS/VAS/RF; see docs/models.md
    path:
      - {body: femur_r, pos: [0.029, -0.1924, 0.031]}
      - {body: femur_r, pos: [0.0335, -0.2084, 0.0285]}
      - {body: femur_r, pos: [0.0343, -0.403, 0.0055], coordinate: knee_angle_r, range: [-2.61799, -1.42]}  # conditional
      - body: tibia_r  # moving
        coordinate: knee_angle_r
        z: 0.0018  # z_location spline is constant
        x: {x: [-2.0944, -1.99997, -1.5708, -1.45752, -1.39626, -1.0472, -0.698132, -0.526391, -0.349066, -0.174533, 0.0, 0.00017453, 0.00034907, 0.0279253, 0.0872665, 0.174533, 2.0944], y: [0.0082733, 0.0106866, 0.0202042, 0.022353, 0.0234583, 0.0292715, 0.0349465, 0.037871, 0.0412569, 0.0465287, 0.0554632, 0.0554735, 0.0554837, 0.0571717, 0.061272, 0.0684368, 0.0648818]}
        y: {x: [-2.0944, -1.99997, -1.5708, -1.45752, -1.39626, -1.0472, -0.698132, -0.526391, -0.349066, -0.174533, 0.0, 0.00017453, 0.00034907, 0.0279253, 0.0872665, 0.174533, 2.0944], y: [0.025599, 0.0259487, 0.0273124, 0.0274796, 0.0275151, 0.0271363, 0.0265737, 0.0263073, 0.0261187, 0.0260129, 0.0252923, 0.0252911, 0.0252898, 0.0250526, 0.0242191, 0.0218288, -0.0685706]}
  - name: gastroc_r
    max_isometric_force: 2241.0  # Ong 2019 (Rajagopal 2016 set): H0918v3.hfd gastroc_r
    optimal_fiber_length: 0.06
    tendon_slack_length: 0.39
    pennation_angle: 0.29670597
    tendon_strain_at_max_force: 0.10  # Ong 2019: 10 % for GAS and SOL
    path:
      - {body: femur_r, pos: [-0.019, -0.3929, -0.0235]}
      - {body: femur_r, pos: [-0.03, -0.4022, -0.0258], coordinate: knee_angle_r, range: [-0.785398, 0.174533]}  # conditional
      - {body: calcn_r, pos: [0.0, 0.031, -0.0053]}
  - name: soleus_r
    max_isometric_force: 3549.0  # Ong 2019 (Rajagopal 2016 set): H0918v3.hfd soleus_r
    optimal_fiber_length: 0.05
    tendon_slack_length: 0.25
    pennation_angle: 0.43633231
    tendon_strain_at_max_force: 0.10  # Ong 2019: 10 % for GAS and SOL
    path:
      - {body: tibia_r, pos: [-0.0024, -0.1533, 0.0071]}
      - {body: calcn_r, pos: [0.0, 0.031, -0.0053]}
  - name: tib_ant_r
    max_isometric_force: 1579.0  # Ong 2019 (Rajagopal 2016 set): H0918v3.hfd tib_ant_r
    optimal_fiber_length: 0.098
    tendon_slack_length: 0.223
    pennation_angle: 0.08726646
    path:
      - {body: tibia_r, pos: [0.0179, -0.1624, 0.0115]}
      - {body: tibia_r, pos: [0.0329, -0.3951, -0.0177]}
      - {body: calcn_r, pos: [0.1166, 0.0178, -0.0305]}
  - name: hamstrings_l
    max_isometric_force: 2594.0  # Ong 2019 (Rajagopal 2016 set): H0918v3.hfd hamstrings_l
    optimal_fiber_length: 0.109
    tendon_slack_length: 0.326
    pennation_angle: 0.0
    passive_strain_at_max_force: 1.0  # choice: Ong 2019 reduce passive force of HAMS/VAS/RF; see docs/models.md
    path:
      - {body: pelvis, pos: [-0.12596, -0.10257, -0.06944]}
      - {body: tibia_l, pos: [-0.0301, -0.036, -0.02943]}
      - {body: tibia_l, pos: [-0.0234, -0.0563, -0.0343]}
  - name: bifemsh_l
    max_isometric_force: 804.0  # Ong 2019 (Rajagopal 2016 set): H0918v3.hfd bifemsh_l
    optimal_fiber_length: 0.173
    tendon_slack_length: 0.089
    pennation_angle: 0.40142573
    path:
      - {body: femur_l, pos: [0.005, -0.2111, -0.0234]}
      - {body: tibia_l, pos: [-0.0301, -0.036, -0.02943]}
      - {body: tibia_l, pos: [-0.0234, -0.0563, -0.0343]}
  - name: glut_max_l
    max_isometric_force: 1944.0  # Ong 2019 (Rajagopal 2016 set): H0918v3.hfd glut_max_l
    optimal_fiber_length: 0.147
    tendon_slack_length: 0.127
    pennation_angle: 0.0
    path:
      - {body: pelvis, pos: [-0.1349, 0.0176, -0.0563]}
      - {body: pelvis, pos: [-0.1376, -0.052, -0.0914]}
      - {body: femur_l, pos: [-0.0426, -0.053, -0.0293]}
      - {body: femur_l, pos: [-0.0156, -0.1016, -0.0419]}
  - name: iliopsoas_l
    max_isometric_force: 2186.0  # Ong 2019 (Rajagopal 2016 set): H0918v3.hfd iliopsoas_l
    optimal_fiber_length: 0.1
    tendon_slack_length: 0.16
    pennation_angle: 0.13962634
    path:
      - {body: pelvis, pos: [-0.0647, 0.0887, -0.0289]}
      - {body: pelvis, pos: [-0.0238, -0.057, -0.0759]}
      - {body: pelvis, pos: [-0.0288, -0.0805, -0.0816], coordinate: hip_flexion_l, range: [-1.5708, 0.785398]}  # conditional
      - {body: femur_l, pos: [0.0016, -0.0507, -0.0038]}
      - {body: femur_l, pos: [-0.0188, -0.0597, -0.0104]}
  - name: rect_fem_l
    max_isometric_force: 1169.0  # Ong 2019 (Rajagopal 2016 set): H0918v3.hfd rect_fem_l
    optimal_fiber_length: 0.114
    tendon_slack_length: 0.31
    pennation_angle: 0.08726646
    passive_strain_at_max_force: 1.0  # choice: Ong 2019 reduce passive force of HAMS/VAS/RF; see docs/models.md
    path:
      - {body: pelvis, pos: [-0.0295, -0.0311, -0.0968]}
      - {body: femur_l, pos: [0.0334, -0.403, -0.0019], coordinate: knee_angle_l, range: [-2.61799, -1.45997]}  # conditional
      - body: tibia_l  # moving
        coordinate: knee_angle_l
        z: -0.0014  # z_location spline is constant
        x: {x: [-2.0944, -1.99997, -1.5708, -1.45752, -1.39626, -1.0472, -0.698132, -0.526391, -0.349066, -0.174533, 0.0, 0.00017453, 0.00034907, 0.0279253, 0.0872665, 0.174533, 2.0944], y: [0.0155805, 0.0179938, 0.0275081, 0.0296564, 0.0307615, 0.0365695, 0.0422074, 0.0450902, 0.048391, 0.0534299, 0.0617576, 0.0617669, 0.0617762, 0.0633083, 0.066994, 0.0733035, 0.0573481]}
        y: {x: [-2.0944, -1.99997, -1.5708, -1.45752, -1.39626, -1.0472, -0.698132, -0.526391, -0.349066, -0.174533, 0.0, 0.00017453, 0.00034907, 0.0279253, 0.0872665, 0.174533, 2.0944], y: [0.0234116, 0.0237613, 0.0251141, 0.0252795, 0.0253146, 0.0249184, 0.0242373, 0.0238447, 0.0234197, 0.0227644, 0.020984, 0.0209814, 0.0209788, 0.0205225, 0.0191754, 0.0159554, -0.0673774]}
  - name: vasti_l
    max_isometric_force: 4530.0  # Ong 2019 (Rajagopal 2016 set): H0918v3.hfd vasti_l
    optimal_fiber_length: 0.087
    tendon_slack_length: 0.136
    pennation_angle: 0.05235988
    passive_strain_at_max_force: 1.0  # choice: Ong 2019 reduce passive force of HAMS/VAS/RF; see docs/models.md
    path:
      - {body: femur_l, pos: [0.029, -0.1924, -0.031]}
      - {body: femur_l, pos: [0.0335, -0.2084, -0.0285]}
      - {body: femur_l, pos: [0.0343, -0.403, -0.0055], coordinate: knee_angle_l, range: [-2.61799, -1.42]}  # conditional
      - body: tibia_l  # moving
        coordinate: knee_angle_l
        z: -0.0018  # z_location spline is constant
        x: {x: [-2.0944, -1.99997, -1.5708, -1.45752, -1.39626, -1.0472, -0.698132, -0.526391, -0.349066, -0.174533, 0.0, 0.00017453, 0.00034907, 0.0279253, 0.0872665, 0.174533, 2.0944], y: [0.0082733, 0.0106866, 0.0202042, 0.022353, 0.0234583, 0.0292715, 0.0349465, 0.037871, 0.0412569, 0.0465287, 0.0554632, 0.0554735, 0.0554837, 0.0571717, 0.061272, 0.0684368, 0.0648818]}
        y: {x: [-2.0944, -1.99997, -1.5708, -1.45752, -1.39626, -1.0472, -0.698132, -0.526391, -0.349066, -0.174533, 0.0, 0.00017453, 0.00034907, 0.0279253, 0.0872665, 0.174533, 2.0944], y: [0.025599, 0.0259487, 0.0273124, 0.0274796, 0.0275151, 0.0271363, 0.0265737, 0.0263073, 0.0261187, 0.0260129, 0.0252923, 0.0252911, 0.0252898, 0.0250526, 0.0242191, 0.0218288, -0.0685706]}
  - name: gastroc_l
    max_isometric_force: 2241.0  # Ong 2019 (Rajagopal 2016 set): H0918v3.hfd gastroc_l
    optimal_fiber_length: 0.06
    tendon_slack_length: 0.39
    pennation_angle: 0.29670597
    tendon_strain_at_max_force: 0.10  # Ong 2019: 10 % for GAS and SOL
    path:
      - {body: femur_l, pos: [-0.019, -0.3929, 0.0235]}
      - {body: femur_l, pos: [-0.03, -0.4022, 0.0258], coordinate: knee_angle_l, range: [-0.785398, 0.174533]}  # conditional
      - {body: calcn_l, pos: [0.0, 0.031, 0.0053]}
  - name: soleus_l
    max_isometric_force: 3549.0  # Ong 2019 (Rajagopal 2016 set): H0918v3.hfd soleus_l
    optimal_fiber_length: 0.05
    tendon_slack_length: 0.25
    pennation_angle: 0.43633231
    tendon_strain_at_max_force: 0.10  # Ong 2019: 10 % for GAS and SOL
    path:
      - {body: tibia_l, pos: [-0.0024, -0.1533, -0.0071]}
      - {body: calcn_l, pos: [0.0, 0.031, 0.0053]}
  - name: tib_ant_l
    max_isometric_force: 1579.0  # Ong 2019 (Rajagopal 2016 set): H0918v3.hfd tib_ant_l
    optimal_fiber_length: 0.098
    tendon_slack_length: 0.223
    pennation_angle: 0.08726646
    path:
      - {body: tibia_l, pos: [0.0179, -0.1624, -0.0115]}
      - {body: tibia_l, pos: [0.0329, -0.3951, 0.0177]}
      - {body: calcn_l, pos: [0.1166, 0.0178, 0.0305]}

contact:  # Ong 2019, Methods (3 spheres per foot, Hunt-Crossley)
  ground_height: 0.0
  material:
    stiffness: 500000.0  # Ong 2019: 500,000 N/m^1.5, used as F = k d^1.5 per sphere
    dissipation: 1.0  # Ong 2019: 1.0 s/m
    static_friction: 0.8  # Ong 2019
    dynamic_friction: 0.8  # Ong 2019
    viscous_friction: 0.0  # Ong 2019
    transition_velocity: 0.1  # Ong 2019: 0.1 m/s
  spheres:  # choice of positions (paper gives radii only): see docs/models.md
    - {name: heel_r, body: calcn_r, pos: [0.031, 0.010], radius: 0.05}  # Ong 2019 r = 5 cm
    - {name: toe_lateral_r, body: toes_r, pos: [0.060, -0.010], radius: 0.025}  # Ong 2019 r = 2.5 cm
    - {name: toe_medial_r, body: toes_r, pos: [0.010, -0.010], radius: 0.025}  # Ong 2019 r = 2.5 cm
    - {name: heel_l, body: calcn_l, pos: [0.031, 0.010], radius: 0.05}  # Ong 2019 r = 5 cm
    - {name: toe_lateral_l, body: toes_l, pos: [0.060, -0.010], radius: 0.025}  # Ong 2019 r = 2.5 cm
    - {name: toe_medial_l, body: toes_l, pos: [0.010, -0.010], radius: 0.025}  # Ong 2019 r = 2.5 cm

ligaments:  # Ong 2019: torques beyond hip -30..120 deg, knee -140..0 deg, ankle -40..20 deg
            # choice: stiffness 500 N m/rad (H0918v3.hfd joint_limit_stiffness), damping 2.86479 N m s/rad (H0918v3.hfd knee limit_damping)
  - {coordinate: hip_flexion_r, range: [-0.5235987756, 2.0943951024], stiffness: 500.0, damping: 2.86479}  # range in rad = [-30, 120] deg
  - {coordinate: knee_angle_r, range: [-2.4434609528, 0.0], stiffness: 500.0, damping: 2.86479}  # range in rad = [-140, 0] deg
  - {coordinate: ankle_angle_r, range: [-0.6981317008, 0.3490658504], stiffness: 500.0, damping: 2.86479}  # range in rad = [-40, 20] deg
  - {coordinate: hip_flexion_l, range: [-0.5235987756, 2.0943951024], stiffness: 500.0, damping: 2.86479}  # range in rad = [-30, 120] deg
  - {coordinate: knee_angle_l, range: [-2.4434609528, 0.0], stiffness: 500.0, damping: 2.86479}  # range in rad = [-140, 0] deg
  - {coordinate: ankle_angle_l, range: [-0.6981317008, 0.3490658504], stiffness: 500.0, damping: 2.86479}  # range in rad = [-40, 20] deg

head_point: {body: torso, pos: [0.0, 0.55]}  # choice: near the head centre (torso frame at the lumbar joint)
