#!/usr/bin/env python3
"""Cross-check gaitsim's path geometry against OpenSim on gait10dof18musc (default) or on
SCONE's H0918v3 (argument `h0918v3`: models/h0918v3.yaml against scone/H0918v3.osim).

Needs OpenSim's Python package (python3 -m venv venv && venv/bin/pip install opensim) and a
release build of gaitsim. Not part of CI.

Usage: venv/bin/python tools/opensim_check.py [h0918v3] [REFERENCE_DIR]
Compares muscle-tendon lengths and moment arms at a set of poses and prints the worst
differences per muscle.
"""
import csv
import os
import subprocess
import sys
import tempfile

import opensim as osim

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ARGS = sys.argv[1:]
H0918 = bool(ARGS) and ARGS[0] == "h0918v3"
if H0918:
    ARGS = ARGS[1:]
REF = ARGS[0] if ARGS else os.path.join(ROOT, "..", "shared", "reference")
OSIM = os.path.join(REF, "scone", "H0918v3.osim") if H0918 else os.path.join(REF, "opensim", "gait10dof18musc.osim")
MODEL = os.path.join(ROOT, "models", "h0918v3.yaml" if H0918 else "gait10dof18musc.yaml")
GAITSIM = os.path.join(ROOT, "target", "release", "gaitsim")

POSES = []
for hip in (-0.4, 0.0, 0.5, 1.0):
    for knee in (-1.8, -1.0, -0.5, -0.1, 0.05):
        for ankle in (-0.5, 0.0, 0.3):
            POSES.append({"hip_flexion_r": hip, "knee_angle_r": knee, "ankle_angle_r": ankle,
                          "hip_flexion_l": hip, "knee_angle_l": knee, "ankle_angle_l": ankle})


def forward_dynamics_check(tmp):
    """Passive skeleton (muscles off, no contact) from a moving start: OpenSim's integrator
    at tight accuracy against gaitsim's RK4 at 0.1 ms."""
    start_q = {"pelvis_ty": 1.2, "hip_flexion_r": 0.4, "knee_angle_r": -0.7, "knee_angle_l": -0.3,
               "ankle_angle_l": 0.2, "lumbar_extension": -0.1}
    start_u = {"pelvis_tx": 1.2, "hip_flexion_r": -2.0, "knee_angle_r": 3.0, "hip_flexion_l": 1.5,
               "ankle_angle_r": -2.0, "lumbar_extension": 0.5, "pelvis_tilt": 0.3}
    duration = 0.3
    model = osim.Model(OSIM)
    fs = model.getForceSet()
    for i in range(fs.getSize()):
        fs.get(i).set_appliesForce(False)
    state = model.initSystem()
    cs = model.getCoordinateSet()
    for n, v in start_q.items():
        cs.get(n).setValue(state, v, False)
    for n, v in start_u.items():
        cs.get(n).setSpeedValue(state, v)
    manager = osim.Manager(model)
    manager.setIntegratorAccuracy(1e-10)
    state.setTime(0.0)
    manager.initialize(state)
    state = manager.integrate(duration)
    ref = {cs.get(i).getName(): cs.get(i).getValue(state) for i in range(cs.getSize())}

    text = open(os.path.join(ROOT, "models", "gait10dof18musc.yaml")).read()
    text = text.split("\nmuscle_defaults:")[0] + "\nmuscles: []\n"
    text = text.replace("method: semi_implicit_euler", "method: rk4")
    model_file = os.path.join(tmp, "passive.yaml")
    open(model_file, "w").write(text)
    init = os.path.join(tmp, "init.yaml")
    with open(init, "w") as f:
        f.write("coordinates:\n" + "".join("  %s: %r\n" % kv for kv in start_q.items()))
        f.write("speeds:\n" + "".join("  %s: %r\n" % kv for kv in start_u.items()))
    out = os.path.join(tmp, "fd.csv")
    subprocess.run([GAITSIM, "simulate", "--model", model_file, "--init", init, "--duration", str(duration),
                    "--step", "0.0001", "--output-interval", "0.01", "--out", out, "--force"], check=True)
    last = list(csv.DictReader(open(out)))[-1]
    print("forward dynamics, passive skeleton, %.1f s:" % duration)
    print("%-18s %14s %14s %12s" % ("coordinate", "OpenSim", "gaitsim", "diff"))
    for n, v in ref.items():
        print("%-18s %14.8f %14.8f %12.2e" % (n, v, float(last[n]), float(last[n]) - v))


def main():
    model = osim.Model(OSIM)
    state = model.initSystem()
    coords = model.getCoordinateSet()
    muscles = model.getMuscles()
    tmp = tempfile.mkdtemp()
    poses_csv = os.path.join(tmp, "poses.csv")
    out_csv = os.path.join(tmp, "geometry.csv")
    names = list(POSES[0].keys())
    with open(poses_csv, "w") as f:
        f.write(",".join(names) + "\n")
        for p in POSES:
            f.write(",".join(str(p[n]) for n in names) + "\n")
    subprocess.run([GAITSIM, "geometry", "--model", MODEL,
                    "--poses", poses_csv, "--out", out_csv, "--force"], check=True)
    ours = list(csv.DictReader(open(out_csv)))
    worst = {}
    for p, row in zip(POSES, ours):
        for n, v in p.items():
            coords.get(n).setValue(state, v, False)
        model.realizePosition(state)
        for i in range(muscles.getSize()):
            m = muscles.get(i)
            name = m.getName()
            l_os = m.getLength(state)
            dl = abs(l_os - float(row[name + ".length"]))
            w = worst.setdefault(name, [0.0, 0.0])
            w[0] = max(w[0], dl)
            for key, v in row.items():
                if key.startswith(name + ".moment_arm."):
                    c = key.split(".")[-1]
                    ma = m.computeMomentArm(state, coords.get(c))
                    w[1] = max(w[1], abs(ma - float(v)))
    print("%-14s %14s %18s" % ("muscle", "max |dL| (um)", "max |d r| (um)"))
    for name, (dl, dr) in worst.items():
        print("%-14s %14.4f %18.4f" % (name, dl * 1e6, dr * 1e6))
    print("poses: %d" % len(POSES))
    if not H0918:
        forward_dynamics_check(tmp)


if __name__ == "__main__":
    main()
