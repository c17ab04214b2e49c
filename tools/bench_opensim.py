#!/usr/bin/env python3
"""Open-loop speed of gaitsim next to OpenSim 4.6 on the same published .osim model.

Both simulators read the same file (by default Ong et al. 2019's
scenarios/ong2019/published/import/models/gait9dof18musc_Thelen_20170320.osim), start from
the same state and get the same muscle excitations:

  start state  gaitsim's grounded default state (`gaitsim bench`, `gaitsim simulate` without
               --init): every coordinate at its default, zero speeds, pelvis_ty lowered until
               the lowest contact sphere touches the ground, activations at their minimum
               (0.01), fibers at static equilibrium. OpenSim is given gaitsim's t = 0
               coordinates and activations and equilibrates its own fibers.
  excitation   gaitsim's built-in demo pattern, reproduced here: muscle i (model order)
               gets 0.05 + 0.25 max(0, sin(2 pi t + 0.7 (i mod 9))), half a period later on
               the left (names ending in _l).

Rows of the printed table:
  gaitsim `bench --model` at the model's default step and at --step 0.001 (one row when the
      default is 1 ms; its own timing: median of --gaitsim-repeats runs of the rollout alone).
  OpenSim SemiExplicitEuler2 at accuracy 1e-3, as Ong et al. ran it (their
      ModelAndIntegrationSettings.scone), with SCONE's default maximum step of 1 ms (which
      that file does not change; --max-step 0 lifts it), in two ways:
    continuous  one Manager.integrate(duration); the excitation is a PrescribedController of
                piecewise-linear functions (knots every 1 ms and at every kink of the
                max(0, sin) pattern, so it equals the pattern to about 1e-6).
    1 ms chunks Manager.integrate in 1 ms chunks with the excitation set at the start of each
                chunk and held over it (Model.setDefaultControls), as SCONE's 1 ms control
                step does; gaitsim at --step 0.001 samples the pattern at the same instants.
  Only the integration is timed (model loading, initSystem and the excitation tables are
  not), median of --repeats runs; OpenSim's internal step count comes from an extra,
  untimed run that records every step.
Then a check that it is the same motion: the largest joint-angle and pelvis differences of
each OpenSim run against gaitsim at 1 ms over the run, and pelvis height at the end.

The open-loop model is not walking: it falls after about a second, so keep --duration near
1 s (the default).

Needs OpenSim's Python package and a release build of gaitsim (cargo build --release).
Not part of CI.

  python3 -m venv venv && venv/bin/pip install opensim
  venv/bin/python tools/bench_opensim.py [--gaitsim target/release/gaitsim] [--model M.osim]
      [--duration 1.0] [--repeats 3] [--gaitsim-repeats 25] [--max-step 0.001] [--work DIR]

Run it on an otherwise idle machine: the timings are single-threaded wall times.
"""
import argparse
import bisect
import csv
import math
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

import opensim as osim

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_MODEL = os.path.join("scenarios", "ong2019", "published", "import", "models",
                             "gait9dof18musc_Thelen_20170320.osim")
DEFAULT_GAITSIM = os.path.join(ROOT, "target", "release", "gaitsim")
SEE2 = "IntegratorMethod_SemiExplicitEuler2"
ACCURACY = 1e-3
MAX_STEP = 1e-3       # SCONE's default max_step_size
CHUNK = 1e-3          # SCONE's control step
PELVIS = ("pelvis_tilt", "pelvis_tx", "pelvis_ty")


# ------------------------------------------------------------------------------------------
# the excitation (gaitsim's Excitation::Demo)
# ------------------------------------------------------------------------------------------
def demo_phase(i, name):
    return 0.7 * (i % 9) + (math.pi if name.endswith("_l") else 0.0)


def demo_excitation(i, name, t):
    return 0.05 + 0.25 * max(0.0, math.sin(2.0 * math.pi * t + demo_phase(i, name)))


def kinks(phase, duration):
    """Times in [0, duration] where sin(2 pi t + phase) crosses zero (the pattern's kinks)."""
    out = []
    n = math.ceil(phase / math.pi)
    while True:
        t = (n * math.pi - phase) / (2.0 * math.pi)
        if t > duration:
            return out
        if t >= 0.0:
            out.append(t)
        n += 1


# ------------------------------------------------------------------------------------------
# gaitsim
# ------------------------------------------------------------------------------------------
def run_bench(gaitsim, model, duration, repeats, step=None):
    cmd = [gaitsim, "bench", "--model", model, "--duration", repr(duration), "--repeats", str(repeats)]
    if step is not None:
        cmd += ["--step", repr(step)]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"failed: {' '.join(cmd)}\n{p.stderr}")
    out = p.stdout

    def grab(pattern):
        m = re.search(pattern, out)
        if not m:
            sys.exit(f"could not find /{pattern}/ in the output of {' '.join(cmd)}:\n{out}")
        return m.groups()

    integrator, h = grab(r"integrator: (\S+), step: (\S+) s")
    sim, steps = grab(r"simulated: (\S+) s in (\d+) steps")
    wall, us = grab(r"wall: (\S+) s, (\S+) us/step")
    return dict(cmd=" ".join(cmd), text=out, integrator=integrator, step=float(h), sim=float(sim),
                steps=int(steps), wall=float(wall), us_step=float(us),
                rtf=float(grab(r"real_time_factor: (\S+)")[0]), rtf_fastest=float(grab(r"real_time_factor_fastest: (\S+)")[0]))


def run_trajectory(gaitsim, model, duration, step, work):
    """gaitsim's rollout with the demo excitation, every 1 ms (start state and comparison)."""
    out = os.path.join(work, f"gaitsim_{step:g}.csv")
    cmd = [gaitsim, "simulate", "--model", model, "--duration", repr(duration), "--step", repr(step),
           "--output-interval", repr(CHUNK), "--out", out, "--force"]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"failed: {' '.join(cmd)}\n{p.stderr}")
    return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(out))]


# ------------------------------------------------------------------------------------------
# OpenSim
# ------------------------------------------------------------------------------------------
def muscle_names(model):
    ms = model.getMuscles()
    return [ms.get(i).getName() for i in range(ms.getSize())]


def add_demo_controller(model, duration, index):
    pc = osim.PrescribedController()
    pc.setName("demo_excitation")
    ms = model.getMuscles()
    grid = [k * CHUNK for k in range(int(round(duration / CHUNK)) + 2)]
    for name in muscle_names(model):
        i = index[name]
        f = osim.PiecewiseLinearFunction()
        for t in sorted(set(grid + kinks(demo_phase(i, name), grid[-1]))):
            f.addPoint(t, demo_excitation(i, name, t))
        pc.addActuator(ms.get(name))
        pc.prescribeControlForActuator(name, f)
    model.addController(pc)


def load_model(path, duration, prescribed, index):
    model = osim.Model(path)
    if prescribed:
        add_demo_controller(model, duration, index)
    return model, model.initSystem()


def set_start(model, state, row0):
    """gaitsim's t = 0 coordinates, zero speeds and its activations; OpenSim's own fiber
    equilibrium (with zero speeds it is the static one gaitsim uses too)."""
    cs = model.getCoordinateSet()
    for i in range(cs.getSize()):
        c = cs.get(i)
        if not c.getLocked(state):
            c.setValue(state, row0[c.getName()], False)
        c.setSpeedValue(state, 0.0)
    model.assemble(state)
    ms = model.getMuscles()
    for name in muscle_names(model):
        ms.get(name).setActivation(state, row0[name + ".activation"])
    model.equilibrateMuscles(state)


def new_manager(model, state, max_step, record=False):
    m = osim.Manager(model)
    m.setWriteToStorage(False)
    m.setPerformAnalyses(False)
    m.setRecordStatesTrajectory(record)
    m.setIntegratorMethod(getattr(osim.Manager, SEE2))
    m.setIntegratorAccuracy(ACCURACY)
    if max_step > 0:
        m.setIntegratorMaximumStepSize(max_step)
    state.setTime(0.0)
    m.initialize(state)
    return m


def chunk_controls(model, duration, index):
    """Excitation at the start of every 1 ms chunk, computed before the timed loop."""
    names = muscle_names(model)
    # the model's controls are its muscles' excitations, in this order
    assert model.getNumControls() == len(names)
    n = int(round(duration / CHUNK))
    return [osim.Vector([demo_excitation(index[m], m, k * CHUNK) for m in names]) for k in range(n)]


def integrate_continuous(model, s0, duration, max_step, record=False):
    state = osim.State(s0)
    m = new_manager(model, state, max_step, record)
    t0 = time.perf_counter()
    state = m.integrate(duration)
    return time.perf_counter() - t0, state, m


def integrate_chunks(model, s0, controls, max_step, record=False):
    state = osim.State(s0)
    model.setDefaultControls(controls[0])
    m = new_manager(model, state, max_step, record)
    t0 = time.perf_counter()
    for k, u in enumerate(controls):
        model.setDefaultControls(u)
        state = m.integrate((k + 1) * CHUNK)
    return time.perf_counter() - t0, state, m


def coordinate_rows(model, manager):
    """Coordinates at every recorded state (every internal step and every chunk end)."""
    cs = model.getCoordinateSet()
    names = [cs.get(i).getName() for i in range(cs.getSize())]
    traj = manager.getStatesTrajectory()
    rows = []
    for k in range(traj.getSize()):
        s = traj.get(k)
        rows.append(dict(time=s.getTime(), **{n: cs.get(n).getValue(s) for n in names}))
    return rows


def time_opensim(name, path, duration, repeats, max_step, gaitsim_row0):
    """Median wall time of the integration alone, plus an untimed recording run."""
    prescribed = name == "continuous"
    # the demo pattern's phase follows gaitsim's muscle order (its output columns)
    order = [k[:-len(".activation")] for k in gaitsim_row0 if k.endswith(".activation")]
    index = {m: i for i, m in enumerate(order)}
    model, state = load_model(path, duration, prescribed, index)
    set_start(model, state, gaitsim_row0)
    s0 = osim.State(state)
    controls = None if prescribed else chunk_controls(model, duration, index)

    def once(record=False):
        if prescribed:
            return integrate_continuous(model, s0, duration, max_step, record)
        return integrate_chunks(model, s0, controls, max_step, record)

    walls = []
    for _ in range(repeats):
        wall, end, _m = once()
        walls.append(wall)
    _w, end_rec, m = once(record=True)
    rows = coordinate_rows(model, m)
    # the recording run must be the same integration as the timed ones
    cs = model.getCoordinateSet()
    same = max(abs(cs.get(i).getValue(end) - cs.get(i).getValue(end_rec)) for i in range(cs.getSize()))
    # one recorded state per internal step (a step cut short at a chunk end included)
    steps = len(rows) - 1
    return dict(wall=statistics.median(walls), walls=walls, sim=end.getTime(), steps=steps,
                rows=rows, record_diff=same, f0=contact_y(model, s0))


def contact_y(model, state):
    """Vertical ground force on both feet (N), from the HuntCrossleyForce records."""
    s = osim.State(state)
    model.realizeDynamics(s)
    total = 0.0
    for side in ("foot_r", "foot_l"):
        f = model.getForceSet().get(side)
        labels = f.getRecordLabels()
        lab = [labels.get(i) for i in range(labels.getSize())]
        total -= f.getRecordValues(s).get(lab.index(f"{side}.ground.force.Y"))
    return total


# ------------------------------------------------------------------------------------------
# comparison
# ------------------------------------------------------------------------------------------
def interp(rows, times, t, key):
    k = min(max(bisect.bisect_right(times, t) - 1, 0), len(rows) - 2)
    a, b = rows[k], rows[k + 1]
    w = (t - a["time"]) / (b["time"] - a["time"])
    return a[key] * (1.0 - w) + b[key] * w


def max_difference(os_rows, ours, joints):
    """Largest |OpenSim - gaitsim| over OpenSim's recorded states (gaitsim interpolated
    between its 1 ms rows): joint angles in degrees, pelvis translation in mm."""
    times = [r["time"] for r in ours]
    ang = max((abs(r[c] - interp(ours, times, r["time"], c)), c) for r in os_rows for c in joints)
    lin = max((abs(r[c] - interp(ours, times, r["time"], c)), c) for r in os_rows for c in ("pelvis_tx", "pelvis_ty"))
    return math.degrees(ang[0]), ang[1], lin[0] * 1e3, lin[1]


# ------------------------------------------------------------------------------------------
def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--gaitsim", default=DEFAULT_GAITSIM)
    ap.add_argument("--model", default=DEFAULT_MODEL, help="relative to the repository root")
    ap.add_argument("--duration", type=float, default=1.0)
    ap.add_argument("--repeats", type=int, default=3, help="timed OpenSim runs")
    ap.add_argument("--gaitsim-repeats", type=int, default=25,
                    help="timed gaitsim runs (a 1 s rollout takes milliseconds, so more are cheap)")
    ap.add_argument("--max-step", type=float, default=MAX_STEP, help="OpenSim's maximum step (s), 0 for none")
    ap.add_argument("--work", default=None, help="where gaitsim's trajectories go (default a temp dir)")
    args = ap.parse_args()
    model = args.model if os.path.isabs(args.model) else os.path.join(ROOT, args.model)
    work = args.work or tempfile.mkdtemp(prefix="bench_opensim_")
    os.makedirs(work, exist_ok=True)
    osim.Logger.setLevelString("error")  # the 3.x -> 4.x upgrade notes and missing .vtp files
    print(f"{osim.GetVersionAndDate()} | gaitsim {args.gaitsim}\nmodel {model}\n"
          f"duration {args.duration} s; medians of {args.gaitsim_repeats} gaitsim and {args.repeats} OpenSim runs, 1 thread each")

    # gaitsim first: its bench timings, and its 1 ms trajectory (start state, comparison)
    benches = [run_bench(args.gaitsim, model, args.duration, args.gaitsim_repeats)]
    benches[0]["label"] = f"fixed {benches[0]['step'] * 1e3:g} ms (model default)"
    if abs(benches[0]["step"] - CHUNK) > 1e-12:
        benches.append(run_bench(args.gaitsim, model, args.duration, args.gaitsim_repeats, step=CHUNK))
        benches[1]["label"] = "fixed 1 ms"
    ours = {h: run_trajectory(args.gaitsim, model, args.duration, h, work) for h in sorted({benches[0]["step"], CHUNK})}
    row0 = ours[CHUNK][0]

    runs = {name: time_opensim(name, model, args.duration, args.repeats, args.max_step, row0)
            for name in ("continuous", "1 ms chunks")}

    print("\n| tool | integrator | step / accuracy | simulated s | steps | wall s | us/step | real-time factor | fastest run |")
    print("|---|---|---|---|---|---|---|---|---|")
    for b in benches:
        # bench prints the wall time to 0.1 ms only; us/step has the precision
        print(f"| gaitsim | {b['integrator']} | {b['label']} | {b['sim']:.3f} | {b['steps']} | "
              f"{b['us_step'] * b['steps'] * 1e-6:.5f} | {b['us_step']:.2f} | {b['rtf']:.1f} | {b['rtf_fastest']:.1f} |")
    for name, r in runs.items():
        print(f"| OpenSim 4.6 | SemiExplicitEuler2, {name} | accuracy {ACCURACY:g} | {r['sim']:.3f} | {r['steps']} | "
              f"{r['wall']:.4f} | {r['wall'] / r['steps'] * 1e6:.2f} | {r['sim'] / r['wall']:.2f} | {r['sim'] / min(r['walls']):.2f} |")
    print(f"(OpenSim: maximum step {f'{args.max_step * 1e3:g} ms' if args.max_step > 0 else 'none'}; "
          "a SemiExplicitEuler2 step is a full step and two half steps, for its error estimate)")
    print()
    for b in benches:
        for name, r in runs.items():
            ratio = b["rtf"] / (r["sim"] / r["wall"])
            print(f"real-time factor gaitsim {b['step'] * 1e3:g} ms / OpenSim SEE2 {name}: {ratio:.0f}")

    print("\nsame motion? (max |OpenSim - gaitsim| over the run, at OpenSim's recorded steps)")
    joints = [c for c in row0 if c + "_u" in row0 and c not in PELVIS and c != "lumbar_extension"]
    for name, r in runs.items():
        for h, traj in ours.items():
            ang, c, lin, p = max_difference(r["rows"], traj, joints + ["pelvis_tilt"])
            print(f"  OpenSim {name} vs gaitsim {h * 1e3:g} ms: {ang:.2f} deg ({c}), pelvis {lin:.1f} mm ({p})")
    print("  pelvis_ty at the end: " + ", ".join(
        [f"gaitsim {h * 1e3:g} ms {t[-1]['pelvis_ty']:.4f} m" for h, t in ours.items()] +
        [f"OpenSim {n} {r['rows'][-1]['pelvis_ty']:.4f} m" for n, r in runs.items()]))
    print(f"  start: pelvis_ty {row0['pelvis_ty']:.5f} m; vertical ground force at t = 0: gaitsim "
          f"{row0['grf_r.y'] + row0['grf_l.y']:.2f} N, OpenSim {runs['continuous']['f0']:.2f} N")
    print("  OpenSim wall times (s): " + "; ".join(
        f"{n} " + ", ".join(f"{w:.3f}" for w in r["walls"]) for n, r in runs.items()) +
        "; recording run vs timed run, max |d q| at the end: " +
        ", ".join(f"{r['record_diff']:.1e}" for r in runs.values()))
    print("\ngaitsim: " + "\n         ".join(b["cmd"] for b in benches) + f"\ntrajectories in {work}")


if __name__ == "__main__":
    main()
