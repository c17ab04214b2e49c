#!/usr/bin/env python3
"""Reference numbers from OpenSim 4.6 for gaitsim's tests.

Loads an OpenSim model (meant for the published Ong et al. 2019 model
gait9dof18musc_Thelen_20170320.osim, an OpenSim 3.x document that 4.6 upgrades on load) and
writes CSV tables into OUTDIR:

  mass.csv         total mass and each body's mass
  geometry.csv     per pose: coordinate values, each muscle's path length and its moment arm
                   about every coordinate it crosses
  points.csv       per pose (pelvis at tilt 0.1, tx 0.2, ty 0.9): ground-frame positions of the
                   contact sphere centres and of each body origin (head included)
  limits.csv       CoordinateLimitForce generalized force, potential energy and dissipated power
                   for hip/knee/ankle over angles crossing each limit and its transition band
  contact.csv      HuntCrossleyForce on one sphere (R 0.05 and 0.025) against the ground
                   half-space, from a tiny model built here, beside the closed-form prediction
                   (pred_*). Forces and torque are those on the sphere's body (torque about its
                   centre); vx, vy are the sphere's velocity (penetration rate = -vy). The
                   implied lever arm is R - depth/2: the force acts mid-way into the overlap.
                   When 1 + 1.5 c ddot <= 0 both normal force and friction are zero.
  moment_arm_check.csv  computeMomentArm beside -dL/dq by central difference, per pose,
                   muscle and crossed coordinate
  spline.csv       MovingPathPoint x/y locations of rect_fem_r and vasti_r (tibia frame) and the
                   knee_r joint translations (tibia origin in the femur frame): a SimmSpline
                   with the file's knots evaluated at the angle (.spline) and the model's value
                   (.model). MovingPathPoint::getLocation clamps the coordinate to its range
                   before evaluating, so outside [-2.0944, 0.1745] the .model path-point
                   columns hold the value at the range end; the joint splines are not clamped.
  equilibrium.csv  muscle fiber/tendon state after model.equilibrateMuscles at activation
                   0.05 and 0.5, with coordinate speeds zero and non-zero

Needs OpenSim's Python package (python3 -m venv venv && venv/bin/pip install opensim).
Not part of CI.

Usage: venv/bin/python tools/opensim_reference.py MODEL.osim OUTDIR [--scaled]
       --scaled: a model written by OpenSim's Scale tool (tools/scale_model.py): only mass.csv,
       geometry.csv, points.csv and equilibrium.csv, the tables that scaling changes
e.g.   venv/bin/python tools/opensim_reference.py \
           ../shared/reference/ong2019/import/models/gait9dof18musc_Thelen_20170320.osim /tmp/osim_ref

All angles are in radians unless a column says _deg; lengths in m, forces in N, torques in N m.
Coordinates are set with clamped=False (coord.setValue(state, v, False)), so values beyond a
coordinate's range (e.g. knee 0.3 rad > 0.1745) are used as given.
"""
import csv
import math
import os
import sys

import opensim as osim

# ---------------------------------------------------------------------------------------------
# Poses: one per row, right and left legs set differently. Row 0 is the model's default pose.
# Each leg tuple is (hip_flexion, knee_angle, ankle_angle).
# ---------------------------------------------------------------------------------------------
LEG_POSES = [
    None,                                   # default pose (all default_value)
    ((0.0, 0.0, 0.0), (-0.5, -1.2, 0.3)),
    ((0.6, -1.2, -0.4), (0.0, -0.5, 0.0)),
    ((-0.5, -0.5, 0.3), (0.6, 0.0, -0.4)),
    ((0.0, 0.3, 0.0), (-0.5, 0.1, 0.3)),    # knee 0.3 rad: beyond the range limit 0.1745
    ((0.6, 0.1, 0.3), (0.0, 0.3, -0.4)),
    ((-0.5, -1.2, 0.0), (0.6, -0.5, 0.3)),
    ((0.0, -0.5, -0.4), (-0.5, 0.0, 0.0)),
    ((0.6, 0.0, 0.0), (0.0, -1.2, -0.4)),
    ((-0.5, 0.3, -0.4), (0.6, 0.3, 0.0)),
    ((0.0, 0.1, 0.3), (-0.5, -0.5, -0.4)),
    ((0.6, -0.5, 0.0), (0.0, 0.1, 0.3)),
]
PELVIS_FOR_POINTS = {"pelvis_tilt": 0.1, "pelvis_tx": 0.2, "pelvis_ty": 0.9}


def pose_dict(entry):
    """Coordinate name -> value overrides for one LEG_POSES entry ({} = default pose)."""
    if entry is None:
        return {}
    out = {}
    for side, (hip, knee, ankle) in zip(("r", "l"), entry):
        out["hip_flexion_" + side] = hip
        out["knee_angle_" + side] = knee
        out["ankle_angle_" + side] = ankle
    return out


def coord_names(model):
    cs = model.getCoordinateSet()
    return [cs.get(i).getName() for i in range(cs.getSize())]


def set_state(model, state, q=None, u=None):
    """Reset every coordinate to its default value and speed, then apply overrides.
    clamped=False: OpenSim would otherwise clamp a clamped coordinate to its range."""
    cs = model.getCoordinateSet()
    for i in range(cs.getSize()):
        c = cs.get(i)
        c.setValue(state, c.getDefaultValue(), False)
        c.setSpeedValue(state, c.getDefaultSpeedValue())
    for name, v in (q or {}).items():
        cs.get(name).setValue(state, v, False)
    for name, v in (u or {}).items():
        cs.get(name).setSpeedValue(state, v)
    model.realizePosition(state)


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for r in rows:
            w.writerow([fmt(x) for x in r])
    print(f"wrote {path} ({len(rows)} rows)")


def fmt(x):
    return repr(float(x)) if isinstance(x, float) else x


def vec3(v):
    return [v.get(0), v.get(1), v.get(2)]


# ---------------------------------------------------------------------------------------------
# Topology helpers: which coordinates a muscle crosses.
# ---------------------------------------------------------------------------------------------
def joint_chain(model, body_name):
    """Joints from a body down to ground (the body's own joint first)."""
    parent_of = {}
    js = model.getJointSet()
    for i in range(js.getSize()):
        j = js.get(i)
        child = j.getChildFrame().findBaseFrame().getName()
        parent = j.getParentFrame().findBaseFrame().getName()
        parent_of[child] = (j, parent)
    chain = []
    b = body_name
    while b in parent_of:
        j, b = parent_of[b]
        chain.append(j)
    return chain


def crossed_coordinates(model, muscle):
    """Coordinates of the joints between the bodies that the muscle's path points sit on: the
    union of their chains to ground minus the joints common to all of them. Includes the
    coordinates that drive MovingPathPoints (they sit on those joints anyway)."""
    pps = muscle.getGeometryPath().getPathPointSet()
    bodies = {pps.get(i).getParentFrame().findBaseFrame().getName() for i in range(pps.getSize())}
    chains = [{j.getName(): j for j in joint_chain(model, b)} for b in bodies]
    common = set.intersection(*(set(c) for c in chains))
    joints = {}
    for c in chains:
        for name, j in c.items():
            if name not in common:
                joints[name] = j
    names = set()
    for j in joints.values():
        for k in range(j.numCoordinates()):
            names.add(j.get_coordinates(k).getName())
    # keep the model's coordinate order
    return [c for c in coord_names(model) if c in names]


# ---------------------------------------------------------------------------------------------
# a. mass
# ---------------------------------------------------------------------------------------------
def write_mass(model, state, outdir):
    bs = model.getBodySet()
    rows = [["total", model.getTotalMass(state)]]
    for i in range(bs.getSize()):
        rows.append([bs.get(i).getName(), bs.get(i).getMass()])
    write_csv(os.path.join(outdir, "mass.csv"), ["body", "mass"], rows)
    return rows[0][1]


# ---------------------------------------------------------------------------------------------
# b. geometry: muscle lengths and moment arms
# ---------------------------------------------------------------------------------------------
def write_geometry(model, state, outdir):
    cnames = coord_names(model)
    cs = model.getCoordinateSet()
    muscles = model.getMuscles()
    crossing = []
    for i in range(muscles.getSize()):
        m = muscles.get(i)
        crossing.append((m, crossed_coordinates(model, m)))
    header = ["pose"] + cnames
    for m, cc in crossing:
        header.append(m.getName() + ".length")
        header += [f"{m.getName()}.moment_arm.{c}" for c in cc]
    rows = []
    for k, entry in enumerate(LEG_POSES):
        set_state(model, state, pose_dict(entry))
        row = [k] + [cs.get(c).getValue(state) for c in cnames]
        for m, cc in crossing:
            row.append(m.getGeometryPath().getLength(state))
            row += [m.computeMomentArm(state, cs.get(c)) for c in cc]
        rows.append(row)
    write_csv(os.path.join(outdir, "geometry.csv"), header, rows)

    # OpenSim's moment arm against a central difference of the path length. They differ where
    # a MovingPathPoint's coordinate is outside its range: MovingPathPoint::getLocation clamps
    # the coordinate to [range_min, range_max] but the dPoint/dq used by computeMomentArm does
    # not (e.g. vasti_r and rect_fem_r at knee 0.3 rad).
    h = 1e-6
    check = []
    for k, entry in enumerate(LEG_POSES):
        q0 = pose_dict(entry)
        for m, cc in crossing:
            for c in cc:
                set_state(model, state, q0)
                q = cs.get(c).getValue(state)
                ma = m.computeMomentArm(state, cs.get(c))
                lengths = []
                for dq in (h, -h):
                    set_state(model, state, dict(q0, **{c: q + dq}))
                    lengths.append(m.getGeometryPath().getLength(state))
                fd = -(lengths[0] - lengths[1]) / (2 * h)
                check.append([k, m.getName(), c, q, ma, fd, ma - fd])
    write_csv(os.path.join(outdir, "moment_arm_check.csv"),
              ["pose", "muscle", "coordinate", "q", "moment_arm", "neg_dL_dq_central_1e-6",
               "difference"], check)
    return header, rows


# ---------------------------------------------------------------------------------------------
# c. points: contact sphere centres and body origins in ground
# ---------------------------------------------------------------------------------------------
def write_points(model, state, outdir):
    cnames = coord_names(model)
    cs = model.getCoordinateSet()
    spheres = []
    cg = model.getContactGeometrySet()
    for i in range(cg.getSize()):
        g = cg.get(i)
        if g.getConcreteClassName() == "ContactSphere":
            spheres.append(g)
    bs = model.getBodySet()
    bodies = [bs.get(i) for i in range(bs.getSize())]
    header = ["pose"] + cnames
    for g in spheres:
        header += [f"{g.getName()}.{a}" for a in "xyz"]
    for b in bodies:
        header += [f"{b.getName()}.origin.{a}" for a in "xyz"]
    rows = []
    for k, entry in enumerate(LEG_POSES):
        q = dict(pose_dict(entry))
        q.update(PELVIS_FOR_POINTS)
        set_state(model, state, q)
        row = [k] + [cs.get(c).getValue(state) for c in cnames]
        for g in spheres:
            # sphere centre = the geometry's location in its frame, mapped to ground
            row += vec3(g.getFrame().findStationLocationInGround(state, g.get_location()))
        for b in bodies:
            row += vec3(b.getPositionInGround(state))
        rows.append(row)
    write_csv(os.path.join(outdir, "points.csv"), header, rows)


# ---------------------------------------------------------------------------------------------
# d. coordinate limit forces
# ---------------------------------------------------------------------------------------------
def write_limits(model, state, outdir):
    fs = model.getForceSet()
    rows = []
    offsets_deg = [-15.0, -10.0, -8.0, -5.0, -2.5, -1.0, 0.0, 1.0, 2.5, 5.0, 8.0, 10.0, 15.0]
    for name in ("HipLimit_r", "KneeLimit_r", "AnkleLimit_r"):
        clf = osim.CoordinateLimitForce.safeDownCast(fs.get(name))
        coord = clf.get_coordinate()
        lo, hi = clf.get_lower_limit(), clf.get_upper_limit()
        angles = sorted({round(L + o, 6) for L in (lo, hi) for o in offsets_deg}
                        | {round(0.5 * (lo + hi), 6)})
        for a_deg in angles:
            for speed in (-2.0, 0.0, 1.0):
                set_state(model, state, {coord: math.radians(a_deg)}, {coord: speed})
                model.realizeDynamics(state)
                rows.append([name, coord, lo, hi, clf.get_upper_stiffness(),
                             clf.get_lower_stiffness(), clf.get_damping(), clf.get_transition(),
                             a_deg, math.radians(a_deg), speed,
                             clf.calcLimitForce(state),
                             clf.getRecordValues(state).get(0),
                             clf.computePotentialEnergy(state),
                             clf.getPowerDissipation(state)])
    header = ["force", "coordinate", "lower_limit_deg", "upper_limit_deg",
              "upper_stiffness_Nm_per_deg", "lower_stiffness_Nm_per_deg",
              "damping_Nm_per_deg_per_s", "transition_deg", "q_deg", "q", "u",
              "generalized_force", "record_value", "potential_energy", "power_dissipation"]
    write_csv(os.path.join(outdir, "limits.csv"), header, rows)


# ---------------------------------------------------------------------------------------------
# e. contact: one sphere on a planar joint against the ground half-space
# ---------------------------------------------------------------------------------------------
K, C, MU_S, MU_D, MU_V, V_T = 500000.0, 1.0, 0.8, 0.8, 0.0, 0.1


def contact_model(radius):
    m = osim.Model()
    m.setName("sphere_on_ground")
    m.setGravity(osim.Vec3(0, -9.81, 0))
    ball = osim.Body("ball", 1.0, osim.Vec3(0), osim.Inertia(0.01, 0.01, 0.01))
    m.addBody(ball)
    joint = osim.PlanarJoint("planar", m.getGround(), osim.Vec3(0), osim.Vec3(0),
                             ball, osim.Vec3(0), osim.Vec3(0))
    m.addJoint(joint)
    # Half-space as in the published model: orientation (0, 0, -pi/2) turns its -x normal
    # into ground +y.
    plane = osim.ContactHalfSpace(osim.Vec3(0), osim.Vec3(0, 0, -math.pi / 2), m.getGround(),
                                  "platform")
    sphere = osim.ContactSphere(radius, osim.Vec3(0), ball, "ball_sphere")
    m.addContactGeometry(plane)
    m.addContactGeometry(sphere)
    hc = osim.HuntCrossleyForce()
    hc.setName("contact")
    # The ContactParameters class is not wrapped in Python; the force's convenience setters
    # create and fill its first ContactParameters entry.
    hc.addGeometry("platform")
    hc.addGeometry("ball_sphere")
    hc.setStiffness(K)
    hc.setDissipation(C)
    hc.setStaticFriction(MU_S)
    hc.setDynamicFriction(MU_D)
    hc.setViscousFriction(MU_V)
    hc.setTransitionVelocity(V_T)
    m.addForce(hc)
    state = m.initSystem()
    return m, state, hc


def hunt_crossley_prediction(radius, depth, vx, vy):
    """Closed form of Simbody's HuntCrossleyForce for a sphere on a plane, both surfaces with
    the same parameters. Simbody stores k^(2/3) per surface and combines them in series, so
    k_eff = (k1^(-2/3) + k2^(-2/3))^(-3/2) = (2 k^(-2/3))^(-3/2).
    Returns (normal force on sphere, tangential force on sphere)."""
    if depth <= 0:
        return 0.0, 0.0
    k_eff = (2.0 * K ** (-2.0 / 3.0)) ** (-1.5)
    ddot = -vy                                         # penetration rate
    f_hertz = 4.0 / 3.0 * math.sqrt(radius) * k_eff * depth ** 1.5
    f = f_hertz * (1.0 + 1.5 * C * ddot)               # may be negative
    if f <= 0:
        # Pulling (sphere leaving faster than 1/(1.5 c)): no normal force and, as OpenSim 4.6
        # reports it, no friction either.
        return 0.0, 0.0
    vslip = abs(vx)
    if vslip == 0:
        return f, 0.0
    vrel = vslip / V_T
    # Stribeck-like law: rises linearly to the transition velocity, peaks with us, decays to ud.
    ff = f * (min(vrel, 1.0) * (MU_D + 2 * (MU_S - MU_D) / (1 + vrel * vrel)) + MU_V * vslip)
    return f, -math.copysign(ff, vx)


def write_contact(outdir):
    rows = []
    worst = 0.0
    for radius in (0.05, 0.025):
        m, state, hc = contact_model(radius)
        labels = hc.getRecordLabels()
        labels = [labels.get(i) for i in range(labels.getSize())]
        base = "contact.ball."
        ix = {a: labels.index(base + a) for a in ("force.X", "force.Y", "torque.Z")}
        cs = m.getCoordinateSet()
        for depth in (-0.001, 0.0005, 0.001, 0.002, 0.003, 0.005, 0.0075, 0.01):
            for vy in (-0.5, -0.1, 0.0, 0.1, 0.5, 1.0):
                for vx in (0.0, 0.02, 0.05, 0.1, 0.3, 1.0):
                    for i in range(cs.getSize()):
                        cs.get(i).setValue(state, 0.0, False)
                        cs.get(i).setSpeedValue(state, 0.0)
                    cs.get("planar_coord_2").setValue(state, radius - depth, False)
                    cs.get("planar_coord_1").setSpeedValue(state, vx)
                    cs.get("planar_coord_2").setSpeedValue(state, vy)
                    m.realizeDynamics(state)
                    rec = hc.getRecordValues(state)
                    fx, fy, tz = (rec.get(ix[a]) for a in ("force.X", "force.Y", "torque.Z"))
                    pn, pt = hunt_crossley_prediction(radius, depth, vx, vy)
                    for got, want in ((fy, pn), (fx, pt)):
                        if abs(want) > 1e-9:
                            worst = max(worst, abs(got - want) / abs(want))
                        else:
                            worst = max(worst, abs(got))
                    # torque on the ball about its centre = r x F; with only Fx acting at the
                    # contact point below the centre, lever = torque_z / Fx
                    lever = tz / fx if abs(fx) > 1e-12 else float("nan")
                    rows.append([radius, depth, vx, vy, fy, fx, tz, lever, pn, pt])
    header = ["radius", "depth", "vx", "vy", "force_y", "force_x", "torque_z",
              "lever_arm_below_centre", "pred_force_y", "pred_force_x"]
    write_csv(os.path.join(outdir, "contact.csv"), header, rows)
    print(f"  contact: worst relative difference OpenSim vs closed form {worst:.3e}")
    return rows, worst


# ---------------------------------------------------------------------------------------------
# f. splines: MovingPathPoints and knee joint translations
# ---------------------------------------------------------------------------------------------
KNEE_ANGLES = [-2.1, -2.0944, -2.0, -1.5, -1.2, -1.0, -0.5, -0.3, -0.1, 0.0, 0.05, 0.1,
               0.17453293, 0.2, 0.3, 0.5, 1.0, 1.5, 2.0, 2.0944, 2.1]


def copy_simm_spline(func):
    """A fresh SimmSpline with the same knots as `func` (a SimmSpline from the file)."""
    src = osim.SimmSpline.safeDownCast(func)
    sp = osim.SimmSpline()
    for i in range(src.getSize()):
        sp.addPoint(src.getX(i), src.getY(i))
    return sp


def eval1(func, x):
    return func.calcValue(osim.Vector(1, x))


def write_spline(model, state, outdir):
    cs = model.getCoordinateSet()
    items = []   # (label, direct-spline, via-model callable)
    for mname in ("rect_fem_r", "vasti_r"):
        pps = model.getMuscles().get(mname).getGeometryPath().getPathPointSet()
        for i in range(pps.getSize()):
            mpp = osim.MovingPathPoint.safeDownCast(pps.get(i))
            if mpp is None:
                continue
            for axis, getter, k in (("x", mpp.get_x_location, 0), ("y", mpp.get_y_location, 1)):
                items.append((f"{mname}.{mpp.getName()}.{axis}", copy_simm_spline(getter()),
                              lambda s, p=mpp, k=k: p.getLocation(s).get(k)))
    # knee_r joint: tibia origin in the femur frame (translation1 = x, translation2 = y)
    knee = osim.CustomJoint.safeDownCast(model.getJointSet().get("knee_r"))
    tibia = model.getBodySet().get("tibia_r")
    femur = model.getBodySet().get("femur_r")
    st = knee.getSpatialTransform()
    for axis, k in (("x", 3), ("y", 4)):
        items.append((f"knee_r.translation.{axis}", copy_simm_spline(st.getTransformAxis(k).get_function()),
                      lambda s, k=k - 3: tibia.findStationLocationInAnotherFrame(
                          s, osim.Vec3(0), femur).get(k)))
    knee_coord = cs.get("knee_angle_r")
    lo, hi = knee_coord.getRangeMin(), knee_coord.getRangeMax()
    rows = []
    worst = 0.0
    for q in KNEE_ANGLES:
        set_state(model, state, {"knee_angle_r": q})
        row = [q, min(max(q, lo), hi)]
        for label, sp, via in items:
            a, b = eval1(sp, q), via(state)
            # the model evaluates path-point splines at the clamped angle, joint ones as given
            if not label.startswith("knee_r."):
                worst = max(worst, abs(eval1(sp, row[1]) - b))
            else:
                worst = max(worst, abs(a - b))
            row += [a, b]
        rows.append(row)
    header = ["knee_angle_r", "knee_angle_r_clamped_to_range"]
    for label, _, _ in items:
        header += [label + ".spline", label + ".model"]
    write_csv(os.path.join(outdir, "spline.csv"), header, rows)
    print(f"  spline: worst |spline (path points at the clamped angle) - model| {worst:.3e}")


# ---------------------------------------------------------------------------------------------
# g. muscle equilibrium
# ---------------------------------------------------------------------------------------------
EQ_POSE = {"hip_flexion_r": 0.3, "knee_angle_r": -0.8, "ankle_angle_r": 0.1,
           "hip_flexion_l": -0.2, "knee_angle_l": -0.3, "ankle_angle_l": -0.1}
EQ_SPEEDS = {"hip_flexion_r": 1.0, "knee_angle_r": -2.0, "ankle_angle_r": 3.0,
             "hip_flexion_l": -1.0, "knee_angle_l": 2.0, "ankle_angle_l": -3.0}


def write_equilibrium(model, state, outdir):
    cnames = coord_names(model)
    muscles = model.getMuscles()
    rows = []
    for act in (0.05, 0.5):
        for label, speeds in (("zero", {}), ("moving", EQ_SPEEDS)):
            set_state(model, state, EQ_POSE, speeds)
            for i in range(muscles.getSize()):
                muscles.get(i).setActivation(state, act)
            model.realizeVelocity(state)
            model.equilibrateMuscles(state)
            model.realizeDynamics(state)
            q = [model.getCoordinateSet().get(c).getValue(state) for c in cnames]
            u = [model.getCoordinateSet().get(c).getSpeedValue(state) for c in cnames]
            for i in range(muscles.getSize()):
                m = muscles.get(i)
                rows.append([act, label, m.getName(), m.getActivation(state),
                             m.getLength(state), m.getLengtheningSpeed(state),
                             m.getFiberLength(state), m.getNormalizedFiberLength(state),
                             m.getPennationAngle(state), m.getTendonLength(state),
                             m.getTendonForce(state), m.getActiveFiberForce(state),
                             m.getPassiveFiberForce(state), m.getFiberVelocity(state),
                             m.getTendonVelocity(state) if hasattr(m, "getTendonVelocity") else "",
                             ] + q + u)
    header = ["activation_set", "speeds", "muscle", "activation", "mtu_length",
              "mtu_lengthening_speed", "fiber_length", "normalized_fiber_length",
              "pennation_angle", "tendon_length", "tendon_force", "active_fiber_force",
              "passive_fiber_force", "fiber_velocity", "tendon_velocity"]
    header += [c for c in cnames] + [c + ".u" for c in cnames]
    write_csv(os.path.join(outdir, "equilibrium.csv"), header, rows)
    return rows


def main():
    args = [a for a in sys.argv[1:] if a != "--scaled"]
    if len(args) != 2:
        sys.exit(__doc__)
    model_path, outdir = args
    os.makedirs(outdir, exist_ok=True)
    print(osim.GetVersionAndDate())
    model = osim.Model(model_path)
    state = model.initSystem()
    total = write_mass(model, state, outdir)
    print(f"  total mass {total}")
    write_geometry(model, state, outdir)
    write_points(model, state, outdir)
    if "--scaled" in sys.argv:
        # what scaling changes; the splines are MultiplierFunctions there (spline.csv copies
        # SimmSplines), and the limit forces and the contact law do not scale
        write_equilibrium(model, state, outdir)
        return
    write_limits(model, state, outdir)
    write_spline(model, state, outdir)
    write_equilibrium(model, state, outdir)
    write_contact(outdir)


if __name__ == "__main__":
    main()
