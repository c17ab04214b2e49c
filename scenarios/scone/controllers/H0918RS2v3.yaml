# SCONE's two-level reflex gait controller H0918RS2v3, transcribed from SCONE scone-core
# scenarios/Tutorials3/controllers/H0918RS2v3.scone (snapshot 2026-05): same laws, gains,
# bounds, delays and parameter names, so SCONE's H0918GaitRS2Hfd4.par loads unchanged.
# SCONE's $variables become `parameters:` entries referenced as `$name`.
symmetric: true
auto_std_factor: 0.02
leg_load_sensor_delay: 0
stance_load_threshold: ~0.3<0.001,1>
parameters:
  hip_delay: 0.01
  ham_delay: 0.015
  knee_delay: 0.02
  ankle_delay: 0.035
  ves_delay: 0.05
  theta_ref: -0.105   # pelvis tilt target, not optimised in SCONE
conditional:
  - states: EarlyStance LateStance Liftoff Swing Landing
    reflexes:
      - {target: tib_ant, KL: "~0.63<0,10>", L0: "~0.55<0.5,2>", KF: "~0.5<-10,10>", delay: $ankle_delay}
      - {target: soleus, KL: "~0.66<0,10>", L0: "~0.87<0.5,2>", KF: "~1.0<-10,10>", delay: $ankle_delay}
      - {target: gastroc, KL: "~0.5<0,10>", L0: "~0.68<0.5,2>", KF: "~0.76<-10,10>", delay: $ankle_delay}
      - {target: tib_ant, source: soleus, KL: "~-0.08<-10,0>", KF: "~-1.0<-2,0>", delay: $ankle_delay}
      - {target: tib_ant, source: gastroc, KL: "~-0.05<-10,0>", KF: "~-0.7<-2,0>", delay: $ankle_delay}
      - {target: soleus, source: tib_ant, KF: "~-0.64<-2,0>", delay: $ankle_delay}
      - {target: gastroc, source: tib_ant, KF: "~-0.77<-2,0>", delay: $ankle_delay}
  # stance reflexes
  - states: EarlyStance LateStance
    reflexes:
      - {target: vasti, delay: $knee_delay, KF: "~0.8<0,4>", KL: "~2<0,4>", L0: "~0.6<0,2>"}
      - {target: iliopsoas, delay: $hip_delay, KL: "~2<0,4>", L0: "~0.9<0,2>"}
      - {target: rect_fem, delay: $ham_delay, KL: "~0.2<0,4>", L0: "~0.5<0,2>"}
      - {target: hamstrings, delay: $ham_delay, KL: "~0.8<0,4>", L0: "~0.7<0,2>"}
      - {target: bifemsh, delay: $knee_delay, KF: "~0.2<0,4>"}
      - {target: glut_max, delay: $hip_delay, KL: "~0.5<0,4>", L0: "~1.1<0,2>"}
      # root stability
      - {target: hamstrings, source: pelvis_tilt, delay: $ves_delay, KP: "~1.3<-10,10>", KV: "~0.2<0,10>", P0: $theta_ref}
      - {target: glut_max, source: pelvis_tilt, delay: $ves_delay, KP: "~1.0<-10,10>", P0: $theta_ref}
      - {target: rect_fem, source: pelvis_tilt, delay: $ves_delay, KP: "~-1.1<-10,10>", KV: "~-0.02<-10,10>", P0: $theta_ref}
  # swing reflexes
  - states: Liftoff Swing Landing
    reflexes:
      - {target: iliopsoas, delay: $hip_delay, KL: "~1<0,10>", L0: "~0.7<0,2>"}
      - {target: rect_fem, delay: $ham_delay, KL: "~0.5<0,10>", L0: "~1.2<0,2>"}
      # balance
      - {target: iliopsoas, source: pelvis_tilt, delay: $ves_delay, KP: "~1.7<0,10>", KV: "~0.3<0,10>", P0: $theta_ref}
      # antagonists
      - {target: iliopsoas, source: hamstrings, delay: $ham_delay, KL: "~-3<-10,10>", L0: "~0.7<0,2>"}
      # posterior muscles
      - {target: hamstrings, delay: $ham_delay, KL: "~0.2<-10,10>", L0: "~1.2<0,2>"}
      - {target: bifemsh, delay: $knee_delay, KF: "~0.2<0,4>"}
      - {target: glut_max, delay: $hip_delay, KL: "~1<-10,10>", L0: "~0.85<0,2>"}
