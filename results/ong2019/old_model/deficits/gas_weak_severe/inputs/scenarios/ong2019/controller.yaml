# Reflex gait controller of Ong, Geijtenbeek, Hicks & Delp 2019 (PLoS Comput Biol
# 15(10):e1006993, Methods and Fig. 3), built after Geyer & Herr 2010 (IEEE TNSRE 18:263)
# as adapted in SCONE's ControllerGH2010M18v9.scone. Which law acts on which muscle in
# which state is our reading of the paper; the mapping and the choices are written out in
# docs/controller.md. 74 free parameters: 69 gains, offsets and constants, the pelvis-tilt
# target and 4 state-machine thresholds. Initial means are Geyer & Herr 2010's gains where
# the paper gives one (marked GH2010), otherwise small constants.
#
# States: ES early stance, MS mid-stance, PS pre-swing, S swing, LP landing preparation.
# Laws: C constant, L+ length, V+ velocity, F+ force (all clipped at zero, as in the
# paper), PD on pelvis tilt (not clipped). Delays (paper): 5 ms hip muscles, 10 ms knee,
# 20 ms ankle; SOL -> TA 40 ms.
symmetric: true
auto_std_factor: 0.05
minimum_excitation: 0.01
leg_load_sensor_delay: 0
reflex_defaults: {allow_neg_L: false, allow_neg_V: false, allow_neg_F: false, allow_neg_P: true}
parameters:
  hip_delay: 0.005
  knee_delay: 0.010
  ankle_delay: 0.020
  sol_ta_delay: 0.040
  # pelvis tilt target of every PD law (rad; forward lean negative); GH2010 theta_ref 6 deg
  pelvis_tilt_target: "-0.105~0.02<-0.4,0.2>"
# thresholds: load in body weights, positions in leg lengths (foot minus pelvis centre of mass)
stance_load_threshold: "~0.2<0.01,1>"       # LP -> ES
swing_load_threshold: "~0.1<0.001,1>"       # PS -> S
late_stance_threshold: "0.0~0.05<-0.5,0.5>" # ES -> MS
landing_threshold: "0.1~0.05<-0.5,0.5>"     # S -> LP
conditional:
  - states: ES MS PS S LP
    reflexes:
      - {target: tib_ant, delay: $ankle_delay, KL: "~1.1<0,10>", L0: "~0.71<0.4,2>"}   # GH2010 G_TA, l_off
  - states: ES MS PS
    reflexes:
      - {target: tib_ant, source: soleus, delay: $sol_ta_delay, KF: "~-0.3<-10,0>"}   # GH2010 G_SOLTA
  - states: ES
    reflexes:
      - {target: soleus, delay: $ankle_delay, KF: "~1.2<0,10>"}     # GH2010 G_SOL
      - {target: gastroc, delay: $knee_delay, KF: "~1.1<0,10>"}     # GH2010 G_GAS
      - {target: vasti, delay: $knee_delay, KF: "~1.15<0,10>", C0: "~0.09<0,1>"}   # GH2010 G_VAS, S0_VAS
      - {target: tib_ant, delay: $ankle_delay, C0: "~0.05<0,1>"}
  - states: MS
    reflexes:
      - {target: soleus, delay: $ankle_delay, KF: "~1.2<0,10>"}
      - {target: gastroc, delay: $knee_delay, KF: "~1.1<0,10>"}
      - {target: vasti, delay: $knee_delay, KF: "~0.8<0,10>", C0: "~0.05<0,1>"}
      - {target: tib_ant, delay: $ankle_delay, C0: "~0.02<0,1>"}
  - states: PS
    reflexes:
      - {target: soleus, delay: $ankle_delay, KF: "~0.8<0,10>"}
      - {target: gastroc, delay: $knee_delay, KF: "~0.8<0,10>"}
      - {target: vasti, delay: $knee_delay, C0: "~0.02<0,1>"}
      - {target: iliopsoas, delay: $hip_delay, C0: "~0.3<0,1>"}      # GH2010 swing initiation DELTA_S
      - {target: glut_max, delay: $hip_delay, C0: "~0.02<0,1>"}
      - {target: hamstrings, delay: $hip_delay, C0: "~0.02<0,1>"}
      - {target: rect_fem, delay: $hip_delay, C0: "~0.05<0,1>", KL: "~0.5<0,10>", L0: "~1.0<0.4,2>"}
      - {target: bifemsh, delay: $knee_delay, C0: "~0.05<0,1>"}
      - {target: tib_ant, delay: $ankle_delay, C0: "~0.05<0,1>"}
  - states: ES MS
    reflexes:
      # trunk balance, GH2010 k_p 1.91, k_d 0.25, S0_BAL 0.05
      - {target: glut_max, source: pelvis_tilt, delay: $hip_delay, KP: "~1.91<-10,10>", KV: "~0.25<-10,10>", P0: $pelvis_tilt_target, C0: "~0.05<0,1>"}
      - {target: hamstrings, source: pelvis_tilt, delay: $hip_delay, KP: "~1.91<-10,10>", KV: "~0.25<-10,10>", P0: $pelvis_tilt_target, C0: "~0.05<0,1>"}
      - {target: iliopsoas, source: pelvis_tilt, delay: $hip_delay, KP: "~-1.91<-10,10>", KV: "~-0.25<-10,10>", P0: $pelvis_tilt_target, C0: "~0.05<0,1>"}
      - {target: rect_fem, delay: $hip_delay, C0: "~0.02<0,1>"}
      - {target: bifemsh, delay: $knee_delay, C0: "~0.02<0,1>"}
  - states: S
    reflexes:
      - {target: iliopsoas, delay: $hip_delay, KL: "~0.35<0,10>", L0: "~0.6<0.4,2>", C0: "~0.05<0,1>"}   # GH2010 G_HFL, l_off
      - {target: iliopsoas, source: pelvis_tilt, delay: $hip_delay, KP: "~1.15<-10,10>", KV: "~0.25<-10,10>", P0: $pelvis_tilt_target}  # GH2010 k_lean
      - {target: hamstrings, delay: $hip_delay, KL: "~0.5<0,10>", L0: "~0.85<0.4,2>", C0: "~0.02<0,1>"}
      - {target: rect_fem, delay: $hip_delay, KL: "~0.5<0,10>", L0: "~1.0<0.4,2>", C0: "~0.02<0,1>"}
      - {target: bifemsh, delay: $knee_delay, KV: "~0.5<0,10>", C0: "~0.02<0,1>"}
      - {target: glut_max, delay: $hip_delay, C0: "~0.02<0,1>"}
      - {target: vasti, delay: $knee_delay, C0: "~0.02<0,1>"}
      - {target: gastroc, delay: $knee_delay, C0: "~0.02<0,1>"}
      - {target: tib_ant, delay: $ankle_delay, C0: "~0.05<0,1>"}
  - states: LP
    reflexes:
      - {target: iliopsoas, delay: $hip_delay, KL: "~0.35<0,10>", L0: "~0.6<0.4,2>", C0: "~0.02<0,1>"}
      - {target: hamstrings, delay: $hip_delay, KL: "~0.5<0,10>", L0: "~0.85<0.4,2>", KF: "~0.65<0,10>"}   # GH2010 G_HAM (late swing)
      - {target: glut_max, delay: $hip_delay, KF: "~0.4<0,10>", C0: "~0.02<0,1>"}   # GH2010 G_GLU (late swing)
      - {target: rect_fem, delay: $hip_delay, C0: "~0.02<0,1>"}
      - {target: bifemsh, delay: $knee_delay, KV: "~0.5<0,10>", C0: "~0.02<0,1>"}
      - {target: vasti, delay: $knee_delay, KL: "~1.0<0,10>", L0: "~0.8<0.4,2>", C0: "~0.05<0,1>"}
      - {target: soleus, delay: $ankle_delay, C0: "~0.02<0,1>"}
      - {target: gastroc, delay: $knee_delay, C0: "~0.02<0,1>"}
      - {target: tib_ant, delay: $ankle_delay, C0: "~0.05<0,1>"}
