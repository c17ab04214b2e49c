#!/usr/bin/env python3
"""Closed-loop replay of Ong et al.'s published SCONE reflex controller in OpenSim 4.6.

Reads the published files (paths relative to the repository):
  model      scenarios/ong2019/published/import/models/gait9dof18musc_Thelen_20170320.osim
  controller the controller of scenarios/ong2019/published/Unimpaired_model.scone, as written
             by `gaitsim convert` (--yaml to give a converted file instead)
  params     .../initializations/SpecifiedSpeed-125.par (column "best")
  state      .../initializations/f0918_init_walk_20170205.sto

What it does, in SCONE's order (Model_Simbody.cpp @ 8ea2a91c):
  1. q, u from the .sto plus the .par's <coord>.offset / <coord>_u.offset (positions of
     pelvis_tx/ty and lumbar excluded; pelvis_tx_u, pelvis_ty_u offsets applied).
  2. FixTkState(0.5 BW): pelvis_ty up in 0.1 m steps while sum_legs |F_contact| > target, down
     until it exceeds it, then bisection until |F - target|/target <= 0.1 (SCONE's algorithm,
     contact force norm incl. friction, at the current velocities).
  3. initial whole-body COM height (termination at 0.8 of it).
  4. all activations 0.05, equilibrateMuscles, sensor frame at t = 0 (the only frame the
     delayed sensors see until t > delay), leg states Unknown -> initial, controls u from that
     frame, activations = u (raw sum, as SCONE; OpenSim clamps it to [0.01, 1] wherever it is
     used), equilibrateMuscles.
  5. loop every 1 ms: leg states update, controls u = sum of laws clamped to [0.01, 1]
     (OpenSim 3.3, SCONE's backend, clamps excitation inside the activation ODE; 4.6 does
     not, so the clamp is done here; --raw-excitation passes the raw sum),
     Model::setDefaultControls(u) (the model has no controller, so the controls OpenSim uses
     are exactly these defaults; held over the chunk), Manager.integrate(t + 1 ms) on one
     Manager, realizeAcceleration (as SCONE), new sensor frame, termination check.
     By default the derivatives cached at the end of a chunk (with the old controls) are
     reused for the first internal step of the next chunk, exactly as SCONE+Simbody do (SCONE
     realizes Acceleration after stepTo and then changes the controls without invalidating
     the state). --fresh-controls invalidates the state's Velocity-stage cache after setting
     the new controls so every derivative of the chunk sees them.

Needs OpenSim's Python package and PyYAML; without --yaml, also the built gaitsim binary
(target/release/gaitsim, or --gaitsim PATH). Not part of CI.

Usage:
  python3 -m venv venv && venv/bin/pip install opensim pyyaml
  venv/bin/python tools/opensim_closed_loop.py --out DIR/see2.csv [options]
      [--integrator see2|rkm|rk2|rk3|... ] [--accuracy 1e-3] [--fixed-step H]
      [--max-step 0.001] [--duration 3] [--fresh-controls] [--raw-excitation]
      [--clamp-a0] [--gaitsim-init] [--compare DIR/trajectory.csv]
      [--model M.osim] [--par P.par] [--sto S.sto] [--yaml C.yaml] [--gaitsim PATH]
  (--gaitsim-init: take the t = 0 delay sample from the re-equilibrated state and clamp a0,
   as gaitsim's rollout does, instead of SCONE's 0.05-activation frame)
  venv/bin/python tools/opensim_closed_loop.py --compare-only A.csv B.csv

Output CSV columns use gaitsim's names: time, coordinates, coordinate_u speeds,
<muscle>.activation/.fiber_length/.tendon_force/.mtu_length/.excitation, grf_r/l.x/y,
com.x/y, state_r/state_l (0 EarlyStance .. 4 Landing). Row at time t: the state at t and the
leg states / excitations the controller computed at t (applied over [t, t+1 ms]).
A summary (fall time, speed, wall time) is written next to it as <out>.summary.txt.
"""

import argparse
import bisect
import csv
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time as wall

import opensim as osim
import yaml

from opensim_check import read_sto  # the single-row .sto reader

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCONE = os.path.join(ROOT, "scenarios", "ong2019", "published", "Unimpaired_model.scone")
PUB = os.path.join(ROOT, "scenarios", "ong2019", "published", "import")
MODEL = os.path.join(PUB, "models", "gait9dof18musc_Thelen_20170320.osim")
PAR = os.path.join(PUB, "initializations", "SpecifiedSpeed-125.par")
STO = os.path.join(PUB, "initializations", "f0918_init_walk_20170205.sto")
GAITSIM = os.path.join(ROOT, "target", "release", "gaitsim")

STATES = ["EarlyStance", "LateStance", "Liftoff", "Swing", "Landing"]
ES, LS, LO, SW, LA = range(5)
SIDES = ("r", "l")
CONTROL_STEP = 0.001
INITIAL_LOAD = 0.5           # ModelAndIntegrationSettings.scone initial_load
TERMINATION = 0.8            # GaitMeasure termination_height
OFFSET_EXCLUDE = ("pelvis_tx", "pelvis_ty", "lumbar")   # "*_tx;*_ty;lumbar*" on positions


# ------------------------------------------------------------------------------------------
# inputs
# ------------------------------------------------------------------------------------------
def read_par(path):
    par = {}
    for line in open(path):
        f = line.split()
        if len(f) >= 2:
            par[f[0]] = float(f[1])          # "best" column
    return par


def mask_of(states):
    bits = [s in states for s in STATES]
    return "S" + "".join("1" if bits[i] else "0" for i in range(4, -1, -1)), bits


class Law:
    """One SCONE reflex / feed-forward instance definition (side-free)."""

    def __init__(self, kind, target, source, delay, gains, lo, hi, mask, bits):
        self.kind, self.target, self.source, self.delay = kind, target, source, delay
        self.g, self.lo, self.hi, self.mask, self.bits = gains, lo, hi, mask, bits


def build_controller(yaml_path, par, muscles9):
    doc = yaml.safe_load(open(yaml_path))
    c = doc["controller"]
    used = set()

    def value(name, spec, default):
        if spec is None:
            return default
        if isinstance(spec, (int, float)):
            return float(spec)
        if name not in par:
            sys.exit(f"parameter {name} not in .par")
        used.add(name)
        return par[name]

    thr = {}
    for k, d in (("stance_load_threshold", 0.1), ("swing_load_threshold", None),
                 ("landing_threshold", 0.0), ("late_stance_threshold", 0.0),
                 ("liftoff_threshold", -1.0), ("leg_load_sensor_delay", 0.0)):
        thr[k] = value(k, c.get(k), d)
    if thr["swing_load_threshold"] is None:
        thr["swing_load_threshold"] = thr["stance_load_threshold"]
    laws = []
    for grp in c["conditional"]:
        mask, bits = mask_of(grp["states"])
        for r in grp["reflexes"]:
            tgt = r["target"]
            if tgt == "*":       # FeedForwardController, Polynomial degree 0
                for m in muscles9:
                    laws.append(Law("ff", m, None, 0.0,
                                    {"C0": value(f"{mask}.{m}.C0", r.get("C0"), 0.0)},
                                    -math.inf, math.inf, mask, bits))
                continue
            src = r.get("source", tgt)
            base = f"{mask}.{tgt}" + ("" if src == tgt else f"-{src}")
            lo = float(r.get("min_control_value", -math.inf))
            hi = float(r.get("max_control_value", math.inf))
            delay = float(r.get("delay", 0.0))
            for k in r:
                if k.startswith("allow_neg"):
                    sys.exit("allow_neg_* not handled")
            if src == "pelvis_tilt":
                g = {k: value(f"{base}.{k}", r.get(k), 0.0) for k in ("P0", "KP", "KV", "V0", "C0")}
                laws.append(Law("dof", tgt, src, delay, g, lo, hi, mask, bits))
            else:
                defaults = {"KL": 0.0, "L0": 1.0, "KV": 0.0, "V0": 0.0, "KF": 0.0, "F0": 0.0, "C0": 0.0}
                g = {k: value(f"{base}.{k}", r.get(k), d) for k, d in defaults.items()}
                laws.append(Law("mus", tgt, src, delay, g, lo, hi, mask, bits))
    ctrl_names = {n for n in par if not n.endswith(".offset")}
    missing = ctrl_names - used
    if missing:
        sys.exit(f".par parameters not used by the controller: {sorted(missing)}")
    return thr, laws, len(used)


# ------------------------------------------------------------------------------------------
# model access
# ------------------------------------------------------------------------------------------
class Sim:
    def __init__(self, model_path):
        osim.Logger.setLevelString("error")
        self.model = osim.Model(model_path)
        self.state = self.model.initSystem()
        m = self.model
        cs = m.getCoordinateSet()
        self.coords = [cs.get(i) for i in range(cs.getSize()) if not cs.get(i).getLocked(self.state)]
        self.coord_names = [c.getName() for c in self.coords]
        ms = m.getMuscles()
        self.muscles = [ms.get(i) for i in range(ms.getSize())]
        self.muscle_names = [x.getName() for x in self.muscles]
        acts = m.getActuators()
        assert [acts.get(i).getName() for i in range(acts.getSize())] == self.muscle_names
        assert m.getControllerSet().getSize() == 0
        self.mindex = {n: i for i, n in enumerate(self.muscle_names)}
        self.lopt = [x.getOptimalFiberLength() for x in self.muscles]
        self.fmax = [x.getMaxIsometricForce() for x in self.muscles]
        fs = m.getForceSet()
        self.contact = {s: fs.get("foot_" + s) for s in SIDES}
        bs = m.getBodySet()
        self.pelvis = bs.get("pelvis")
        self.talus = {s: bs.get("talus_" + s) for s in SIDES}
        self.pelvis_tilt = cs.get("pelvis_tilt")
        self.bw = m.getTotalMass(self.state) * abs(m.getGravity().get(1))
        # SCONE Leg::MeasureLength at the default pose: talus->tibia->femur origin distances
        m.realizePosition(self.state)
        po = lambda b: bs.get(b).getPositionInGround(self.state)
        d = lambda a, b: math.sqrt(sum((po(a).get(i) - po(b).get(i)) ** 2 for i in range(3)))
        self.leg_length = d("talus_r", "tibia_r") + d("tibia_r", "femur_r")

    def com_x(self, body):
        s = self.state
        return body.findStationLocationInGround(s, body.getMassCenter()).get(0)

    def contact_force(self, side):
        """Force of the ground on the leg (x, y, z) from the HuntCrossleyForce record."""
        rec = self.contact[side].getRecordValues(self.state)
        return (-rec.get(0), -rec.get(1), -rec.get(2))

    def leg_load(self, side):
        fx, fy, fz = self.contact_force(side)
        return math.sqrt(fx * fx + fy * fy + fz * fz) / self.bw

    def total_contact_norm(self):
        self.model.realizeDynamics(self.state)
        return sum(self.leg_load(s) for s in SIDES) * self.bw

    def com(self):
        v = self.model.calcMassCenterPosition(self.state)
        return v.get(0), v.get(1)

    def sensor_frame(self):
        """Channels sampled into the delay storage: per muscle L, V, F; pelvis tilt q, u."""
        s = self.state
        self.model.realizeDynamics(s)
        out = []
        for i, mu in enumerate(self.muscles):
            out.append(mu.getNormalizedFiberLength(s))
            out.append(mu.getFiberVelocity(s) / self.lopt[i])
            out.append(mu.getTendonForce(s) / self.fmax[i])
        out.append(self.pelvis_tilt.getValue(s))
        out.append(self.pelvis_tilt.getSpeedValue(s))
        return out


class Delays:
    """SCONE's Storage::GetInterpolatedValue over frames stored once per control step."""

    def __init__(self):
        self.t, self.v = [], []

    def add(self, t, frame):
        self.t.append(t)
        self.v.append(frame)

    def get(self, ch, tq):
        t = self.t
        i = bisect.bisect_right(t, tq)   # first frame with time > tq (std::upper_bound)
        if i >= len(t):
            return self.v[-1][ch]
        if i == 0:
            return self.v[0][ch]
        lo = i - 1
        w = (tq - t[lo]) / (t[i] - t[lo])
        return self.v[lo][ch] * (1.0 - w) + self.v[i][ch] * w


class Controller:
    def __init__(self, sim, thr, laws):
        self.sim, self.thr, self.laws = sim, thr, laws
        self.state = {s: None for s in SIDES}
        self.inst = []   # (law, side, target index, source index)
        for side in SIDES:
            for law in laws:
                ti = sim.mindex[f"{law.target}_{side}"]
                si = None if law.kind in ("ff", "dof") else sim.mindex[f"{law.source}_{side}"]
                self.inst.append((law, side, ti, si))
        self.ptilt_ch = 3 * len(sim.muscles)

    def update_leg_states(self, delays, t):
        sim, th = self.sim, self.thr
        sim.model.realizeDynamics(sim.state)
        inp = {}
        pcx = sim.com_x(sim.pelvis)
        for s in SIDES:
            load = sim.leg_load(s)     # leg_load_sensor_delay 0 = the newest frame = now
            pos = sim.com_x(sim.talus[s]) - pcx
            L = sim.leg_length
            inp[s] = dict(load=load, stance=load > th["stance_load_threshold"],
                          swing=load <= th["swing_load_threshold"], pos=pos,
                          late=pos < L * th["late_stance_threshold"],
                          liftoff=pos < L * th["liftoff_threshold"],
                          landing=pos > L * th["landing_threshold"])
        new = {}
        for s in SIDES:
            me, mir = inp[s], inp["l" if s == "r" else "r"]
            st = self.state[s]
            ns = st
            if st is None:
                if me["stance"]:
                    if mir["stance"] and me["pos"] < mir["pos"]:
                        ns = LO
                    elif me["late"]:
                        ns = LS
                    else:
                        ns = ES
                else:
                    ns = LA if me["landing"] else SW
            elif st == ES:
                if mir["stance"] and me["pos"] < mir["pos"]:
                    ns = LO
                elif me["late"]:
                    ns = LS
            elif st == LS:
                if mir["stance"] and me["pos"] < mir["pos"]:
                    ns = LO
                elif me["liftoff"]:
                    ns = LO
            elif st == LO:
                if me["swing"]:
                    ns = SW
            elif st == SW:
                if me["stance"] and me["pos"] > mir["pos"]:
                    ns = ES
                if not me["stance"] and me["landing"]:
                    ns = LA
            elif st == LA:
                if me["stance"]:
                    ns = ES
            new[s] = ns
        self.state = new
        return inp

    def controls(self, delays, t):
        u = [0.0] * len(self.sim.muscles)
        pt = self.ptilt_ch
        for law, side, ti, si in self.inst:
            if not law.bits[self.state[side]]:
                continue
            g = law.g
            if law.kind == "ff":
                val = g["C0"]
            elif law.kind == "dof":
                tq = t - law.delay
                q = delays.get(pt, tq)
                qd = delays.get(pt + 1, tq)
                val = g["C0"] + g["KP"] * (g["P0"] - q) + g["KV"] * (g["V0"] - qd)
            else:
                tq = t - law.delay
                val = g["C0"]
                if g["KL"] != 0.0:
                    val += g["KL"] * (delays.get(3 * si, tq) - g["L0"])          # allow_neg_L
                if g["KV"] != 0.0:
                    val += max(0.0, g["KV"] * (delays.get(3 * si + 1, tq) - g["V0"]))  # not V
                if g["KF"] != 0.0:
                    val += g["KF"] * (delays.get(3 * si + 2, tq) - g["F0"])      # allow_neg_F
            val = min(max(val, law.lo), law.hi)
            u[ti] += val
        return u


# ------------------------------------------------------------------------------------------
# initial state (SCONE Model_Simbody constructor)
# ------------------------------------------------------------------------------------------
def set_initial_state(sim, sto, par):
    s = sim.state
    for c in sim.coords:
        n = c.getName()
        q = sto.get(n, c.getDefaultValue())
        if not n.startswith(OFFSET_EXCLUDE):
            q += par.get(n + ".offset", 0.0)
        c.setValue(s, q, False)
        u = sto.get(n + "_u", 0.0) + par.get(n + "_u.offset", 0.0)
        c.setSpeedValue(s, u)


def fix_tk_state(sim, target, accuracy=0.1):
    """SCONE Model_Simbody::FixTkState on pelvis_ty."""
    c = sim.model.getCoordinateSet().get("pelvis_ty")
    s = sim.state
    top = c.getValue(s)
    while sim.total_contact_norm() > target:
        top += 0.1
        c.setValue(s, top, False)
    bottom = top
    while True:
        bottom -= 0.1
        c.setValue(s, bottom, False)
        if sim.total_contact_norm() > target:
            break
    force = None
    for _ in range(100):
        ty = 0.5 * (top + bottom)
        c.setValue(s, ty, False)
        force = sim.total_contact_norm()
        if abs(force - target) / target <= accuracy:
            break
        if force > target:
            bottom = ty
        else:
            top = ty
    return ty, force


def set_activations(sim, acts):
    for mu, a in zip(sim.muscles, acts):
        mu.setActivation(sim.state, a)
    sim.model.equilibrateMuscles(sim.state)


# ------------------------------------------------------------------------------------------
# run
# ------------------------------------------------------------------------------------------
INTEGRATORS = {"see2": "IntegratorMethod_SemiExplicitEuler2", "rkm": "IntegratorMethod_RungeKuttaMerson",
               "rk2": "IntegratorMethod_RungeKutta2", "rk3": "IntegratorMethod_RungeKutta3",
               "rkf": "IntegratorMethod_RungeKuttaFeldberg", "euler": "IntegratorMethod_ExplicitEuler",
               "verlet": "IntegratorMethod_Verlet"}


def header(sim):
    h = ["time"] + sim.coord_names + [n + "_u" for n in sim.coord_names]
    for n in sim.muscle_names:
        h += [f"{n}.activation", f"{n}.fiber_length", f"{n}.tendon_force", f"{n}.mtu_length"]
    h += ["grf_r.x", "grf_r.y", "grf_l.x", "grf_l.y", "com.x", "com.y", "state_r", "state_l"]
    h += [n + ".excitation" for n in sim.muscle_names]
    h += ["load_r", "load_l", "pos_r", "pos_l"]
    return h


def row(sim, ctrl, u, inp):
    s = sim.state
    sim.model.realizeDynamics(s)
    r = [s.getTime()] + [c.getValue(s) for c in sim.coords] + [c.getSpeedValue(s) for c in sim.coords]
    for mu in sim.muscles:
        r += [mu.getActivation(s), mu.getFiberLength(s), mu.getTendonForce(s), mu.getLength(s)]
    fr, fl = sim.contact_force("r"), sim.contact_force("l")
    cx, cy = sim.com()
    r += [fr[0], fr[1], fl[0], fl[1], cx, cy, ctrl.state["r"], ctrl.state["l"]]
    r += list(u)
    r += [inp["r"]["load"], inp["l"]["load"], inp["r"]["pos"], inp["l"]["pos"]]
    return r


def run(args):
    t_wall = wall.time()
    sim = Sim(args.model)
    par = read_par(args.par)
    sto = read_sto(args.sto)
    m9 = [n[:-2] for n in sim.muscle_names if n.endswith("_r")]
    thr, laws, nused = build_controller(args.yaml, par, m9)
    log = []
    P = lambda *a: (print(*a), log.append(" ".join(str(x) for x in a)))
    P(osim.GetVersionAndDate())
    P(f"controller: {len(laws)} laws per leg, {nused} parameters from the .par; thresholds {thr}")
    P(f"leg length {sim.leg_length:.6f} m, BW {sim.bw:.4f} N")

    set_initial_state(sim, sto, par)
    ty, force = fix_tk_state(sim, INITIAL_LOAD * sim.bw)
    P(f"FixTkState: pelvis_ty {ty:.6f}, contact |F| {force:.3f} N ({force / sim.bw:.4f} BW)")
    sim.model.realizePosition(sim.state)
    com0 = sim.com()
    P(f"initial COM ({com0[0]:.6f}, {com0[1]:.6f})")

    # InitializeOpenSimMuscleActivations(0.05); UpdateSensorDelayAdapters(); UpdateControlValues();
    # InitializeOpenSimMuscleActivations()
    set_activations(sim, [0.05] * len(sim.muscles))
    delays = Delays()
    delays.add(sim.state.getTime(), sim.sensor_frame())
    ctrl = Controller(sim, thr, laws)
    ctrl.update_leg_states(delays, 0.0)
    u_init = ctrl.controls(delays, 0.0)
    P("initial leg states r %s l %s" % (STATES[ctrl.state["r"]], STATES[ctrl.state["l"]]))
    outside = {n: round(v, 4) for n, v in zip(sim.muscle_names, u_init) if not 0.01 <= v <= 1.0}
    P(f"initial controls outside [0.01, 1]: {outside or 'none'}")
    a0 = [min(max(v, 0.01), 1.0) for v in u_init] if (args.clamp_a0 or args.gaitsim_init) else u_init
    set_activations(sim, a0)
    if args.gaitsim_init:
        # gaitsim's rollout: a fresh controller state whose first sample is taken from the
        # re-equilibrated state (not SCONE's 0.05 frame), leg states resolved at k = 0
        delays = Delays()
        delays.add(sim.state.getTime(), sim.sensor_frame())
        ctrl.state = {s: None for s in SIDES}

    mgr = osim.Manager(sim.model)
    mgr.setWriteToStorage(False)
    mgr.setPerformAnalyses(False)
    mgr.setRecordStatesTrajectory(False)
    mgr.setIntegratorMethod(getattr(osim.Manager, INTEGRATORS[args.integrator]))
    if args.fixed_step:
        mgr.setIntegratorFixedStepSize(args.fixed_step)
    else:
        mgr.setIntegratorAccuracy(args.accuracy)
        mgr.setIntegratorMaximumStepSize(args.max_step)
    # SCONE's dispatcher already returns the constructor's controls when the time stepper is
    # initialised; give OpenSim the same (the loop's k = 0 update recomputes them)
    u_first = u_init if args.raw_excitation else [min(max(v, 0.01), 1.0) for v in u_init]
    sim.model.setDefaultControls(osim.Vector(u_first))
    sim.state.setTime(0.0)
    mgr.initialize(sim.state)
    state = sim.state
    P(f"integrator {args.integrator} " + (f"fixed step {args.fixed_step}" if args.fixed_step else
      f"accuracy {args.accuracy} max step {args.max_step}") +
      f"; controls at chunk start: {'fresh (cache invalidated)' if args.fresh_controls else 'as SCONE (first internal step reuses cached derivatives)'}"
      f"; excitation {'raw sum' if args.raw_excitation else 'clamped to [0.01, 1]'}; a0 {'clamped' if (args.clamp_a0 or args.gaitsim_init) else 'raw u (SCONE)'}"
      f"; t=0 sensor frame {'re-equilibrated state (gaitsim)' if args.gaitsim_init else '0.05 equilibrium (SCONE)'}")

    out = open(args.out, "w", newline="")
    w = csv.writer(out)
    w.writerow(header(sim))
    fall = None
    vel = osim.Vector(len(sim.muscles), 0.0)
    t = 0.0
    k = 0
    n_steps = int(round(args.duration / CONTROL_STEP))
    while True:
        # UpdateControlValues() at time t
        inp = ctrl.update_leg_states(delays, t)
        u = ctrl.controls(delays, t)
        if not args.raw_excitation:
            u = [min(max(v, 0.01), 1.0) for v in u]
        w.writerow(row(sim, ctrl, u, inp))
        if fall is not None or k >= n_steps:
            break
        for i, v in enumerate(u):
            vel.set(i, v)
        sim.model.setDefaultControls(vel)
        if args.fresh_controls:
            state.invalidateAllCacheAtOrAbove(osim.Stage(osim.Stage.Velocity))
        state = mgr.integrate(state.getTime() + CONTROL_STEP)
        sim.state = state
        sim.model.realizeAcceleration(state)
        t = state.getTime()
        k += 1
        delays.add(t, sim.sensor_frame())
        cy = sim.com()[1]
        if cy < TERMINATION * com0[1]:
            fall = t
        if not all(math.isfinite(x) for x in (cy, t)):
            fall = t
    out.close()
    cx = sim.com()[0]
    dur = sim.state.getTime()
    msg = (f"fell at {fall:.3f} s" if fall is not None else f"walked {dur:.3f} s without falling")
    P(f"RESULT: {msg}; COM x travelled {cx - com0[0]:.4f} m, average COM speed {(cx - com0[0]) / dur:.4f} m/s; "
      f"pelvis_tx {sim.model.getCoordinateSet().get('pelvis_tx').getValue(sim.state):.4f} m")
    P(f"wall time {wall.time() - t_wall:.1f} s")
    with open(args.out + ".summary.txt", "w") as f:
        f.write("\n".join(log) + "\n")
    if args.compare:
        compare(args.out, args.compare)


# ------------------------------------------------------------------------------------------
# comparison with another trajectory (gaitsim's)
# ------------------------------------------------------------------------------------------
def load_csv(path):
    rows = list(csv.DictReader(open(path)))
    return [{k: float(v) for k, v in r.items() if v != ""} for r in rows]


def transitions(rows, side):
    out, prev = [], None
    for r in rows:
        st = int(r[f"state_{side}"])
        if st != prev:
            out.append((r["time"], STATES[st]))
            prev = st
    return out


def compare(a_path, b_path):
    A, B = load_csv(a_path), load_csv(b_path)
    ka = {int(round(r["time"] * 1000)): r for r in A}
    kb = {int(round(r["time"] * 1000)): r for r in B}
    ks = sorted(set(ka) & set(kb))
    angles = [c for c in A[0] if c in B[0] and not c.endswith("_u") and c in
              ("pelvis_tilt", "hip_flexion_r", "knee_angle_r", "ankle_angle_r",
               "hip_flexion_l", "knee_angle_l", "ankle_angle_l")]
    print(f"\n=== {a_path} (A) vs {b_path} (B): {len(ks)} common 1 ms samples, "
          f"A ends {A[-1]['time']:.3f} s, B ends {B[-1]['time']:.3f} s")
    for thr in (1.0, 5.0, 10.0):
        hit = None
        for k in ks:
            d = max((abs(ka[k][c] - kb[k][c]) * 180 / math.pi, c) for c in angles)
            if d[0] > thr:
                hit = (k / 1000.0, d[1], d[0])
                break
        print(f"  first |diff| > {thr:4.1f} deg in any angle: " +
              (f"t = {hit[0]:.3f} s ({hit[1]}, {hit[2]:.2f} deg)" if hit else "never"))
    for c in ("pelvis_tx", "pelvis_ty"):
        for thr in (0.01, 0.05):
            hit = next((k / 1000.0 for k in ks if abs(ka[k][c] - kb[k][c]) > thr), None)
            print(f"  first |d {c}| > {thr} m: " + (f"{hit:.3f} s" if hit is not None else "never"))
    print("  max |diff| (deg) per angle up to t = 0.1/0.3/0.5/0.8/1.0 s:")
    for c in angles:
        cells = []
        for tend in (0.1, 0.3, 0.5, 0.8, 1.0):
            vals = [abs(ka[k][c] - kb[k][c]) * 180 / math.pi for k in ks if k <= tend * 1000]
            cells.append(f"{max(vals):7.2f}" if vals else "      -")
        print(f"    {c:<15}" + "".join(cells))
    for side in SIDES:
        ta, tb = transitions(A, side), transitions(B, side)
        print(f"  leg {side} state transitions   A{'':<22}B")
        for i in range(max(len(ta), len(tb))):
            ca = f"{ta[i][0]:6.3f} {ta[i][1]:<12}" if i < len(ta) else " " * 19
            cb = f"{tb[i][0]:6.3f} {tb[i][1]:<12}" if i < len(tb) else ""
            print(f"    {ca}      {cb}")


def convert_controller(gaitsim, workdir):
    """Write the published .scone in gaitsim's YAML format and return the scenario file,
    which holds the controller definition that build_controller reads."""
    cmd = [gaitsim, "convert", SCONE, "--out", workdir]
    try:
        res = subprocess.run(cmd, capture_output=True, text=True)
    except OSError as e:
        sys.exit(f"cannot run {gaitsim}: {e} (build it, or pass --gaitsim or --yaml)")
    if res.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed:\n{res.stdout}{res.stderr}")
    return os.path.join(workdir, "Unimpaired_model.yaml")


def main():
    ap = argparse.ArgumentParser(description="Closed-loop OpenSim 4.6 replay of the published "
                                             "Ong et al. SCONE controller (see module docstring).")
    ap.add_argument("--model", default=MODEL)
    ap.add_argument("--par", default=PAR)
    ap.add_argument("--sto", default=STO)
    ap.add_argument("--yaml", default=None,
                    help="controller as gaitsim YAML; default: convert the published .scone "
                         "with `gaitsim convert` into a temporary folder")
    ap.add_argument("--gaitsim", default=GAITSIM, help="gaitsim binary used for the conversion")
    ap.add_argument("--out", default=None, help="output CSV (required unless --compare-only)")
    ap.add_argument("--integrator", default="see2", choices=sorted(INTEGRATORS))
    ap.add_argument("--accuracy", type=float, default=1e-3)
    ap.add_argument("--max-step", type=float, default=0.001)
    ap.add_argument("--fixed-step", type=float, default=None)
    ap.add_argument("--duration", type=float, default=3.0)
    ap.add_argument("--fresh-controls", action="store_true")
    ap.add_argument("--clamp-a0", action="store_true",
                    help="set the initial activations to clamp(u, 0.01, 1) instead of raw u")
    ap.add_argument("--raw-excitation", action="store_true",
                    help="give OpenSim 4.6 the raw sums; default clamps them to [0.01, 1] as "
                         "OpenSim 3.3's activation ODE (SCONE's backend) and gaitsim do")
    ap.add_argument("--gaitsim-init", action="store_true",
                    help="initialise the delay history as gaitsim does (first sample from the "
                         "re-equilibrated state, a0 clamped) instead of SCONE's 0.05 frame")
    ap.add_argument("--compare", default=None)
    ap.add_argument("--compare-only", nargs=2, default=None)
    args = ap.parse_args()
    if args.compare_only:
        compare(*args.compare_only)
        return
    if not args.out:
        ap.error("--out is required")
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    workdir = tempfile.mkdtemp() if args.yaml is None else None
    try:
        if workdir:
            args.yaml = convert_controller(args.gaitsim, workdir)
        run(args)
    finally:
        if workdir:
            shutil.rmtree(workdir, ignore_errors=True)


if __name__ == "__main__":
    main()
