#!/usr/bin/env python3
"""Step-size study of the integrator on a closed-loop walking rollout (docs/engine.md).

For each integration step h (0.25, 0.5, 1, 2, 4 ms; or the comma-separated steps in seconds
of the environment variable STEP_STUDY_STEPS) the walking scenario is run at h and at
h/10 with the same control interval, so their difference is integration error only. The
control interval is 1 ms (the published fixed_control_step_size) where h <= 1 ms and h where
h > 1 ms (it must be a whole multiple of the step). Two further comparisons: the control
interval alone (2 ms against 1 ms, both at a 0.1 ms step), and the convergence of the
reference (1 ms, 0.1 ms and 0.01 ms against each other).

Errors, over the first 1 s, 5 s and the whole rollout, sampled every max(h, 1 ms):
  joint angles      rotational coordinates (pelvis tilt included), deg
  pelvis            pelvis_tx and pelvis_ty, mm
  vertical GRF,
  horizontal GRF    each foot, % body weight (body weight from the model's body masses)
"max" is the largest absolute difference over the group's channels and samples, "RMS" the
RMS over time of the worst channel. Closed-loop walking is a limit cycle: a small difference
becomes a phase shift that grows over 30 s, so the pointwise error of long windows overstates
the gait difference. The gait-level table therefore compares what the optimizer sees (falls,
J and its terms) and the gait itself: mean stride time and the largest difference of the
mean gait cycle of the joint angles (strides starting after 5 s, right heel strike to right
heel strike), which a phase shift does not affect.

Speed: each studied step is also run three times with a single trajectory row (so that
formatting the trajectory is not timed); the median wall time gaitsim reports is given.

Run from anywhere (under a minute on one core, one rollout at a time):
    python3 tools/step_study.py --gaitsim target/release/gaitsim [--work DIR]
A change that alters results is set beside this integration error by running the walking
rollouts (init and optimized parameters) with the new and the old build instead:
    python3 tools/step_study.py --builds NEW_GAITSIM OLD_GAITSIM [--work DIR]
Outputs (derived scenarios, trajectories, summaries) go to --work (default: a new temporary
folder); nothing is written into the repository. Prints markdown tables. Not part of CI.
"""
import argparse
import bisect
import csv
import math
import os
import re
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENARIO = os.path.join(REPO, "scenarios/ong2019/healthy_self_selected.yaml")
PAR = os.path.join(REPO, "scenarios/ong2019/init/healthy.par")
STEPS = [float(s) for s in os.environ.get("STEP_STUDY_STEPS", "0.00025,0.0005,0.001,0.002,0.004").split(",")]
PUBLISHED_CONTROL = 0.001
WINDOWS = [1.0, 5.0, None]  # None: the whole rollout
STEADY_FROM = 5.0  # strides starting after this are taken as the limit cycle
GRF_CHANNELS = {"vertical GRF": ["grf_r.y", "grf_l.y"], "horizontal GRF": ["grf_r.x", "grf_l.x"]}


def ms(x):
    return f"{x * 1000:g} ms"


def num(x):
    """Plain decimal text of a step, which the scenario reader takes as a number."""
    return f"{x:.9f}".rstrip("0")


# ---- scenario files -------------------------------------------------------------------

def top_level(text, key):
    """Value of a top-level `key: value` line (comment stripped), or None."""
    m = re.search(rf"^{key}:\s*([^#\n]*)", text, re.M)
    return m.group(1).strip() if m else None


def section_pairs(text, section):
    """The `key: value` lines of a block-style top-level section, in order."""
    lines = text.splitlines()
    start = lines.index(f"{section}:") if f"{section}:" in lines else None
    if start is None:
        # a comment after the section name
        start = next((i for i, l in enumerate(lines) if re.match(rf"{section}:\s*(#.*)?$", l)), None)
    if start is None:
        sys.exit(f"{section}: not found as a block section")
    pairs = []
    for line in lines[start + 1:]:
        if line and not line[0].isspace():
            break
        m = re.match(r"\s+(\w+):\s*([^#]*)", line)
        if m:
            pairs.append((m.group(1), m.group(2).strip()))
    return pairs


def write_scenario(work, step, control):
    """A scenario inheriting the walking case with another step and control interval.

    A derived section replaces the base's section as a whole, so the base's other
    simulation settings (duration, fall height) are copied over."""
    with open(SCENARIO) as f:
        pairs = dict(section_pairs(f.read(), "simulation"))
    pairs["step"] = num(step)
    pairs["control_step"] = num(control)
    # the objective sampled at every step (the scenarios' 10 ms is not a multiple of every
    # studied step), so J's difference is the step's own error, quadrature included
    pairs["measure_step"] = num(step)
    name = f"h{step * 1e6:g}us_c{control * 1e6:g}us"
    path = os.path.join(work, name + ".yaml")
    with open(path, "w") as f:
        f.write(f"base: {SCENARIO}\nsimulation:\n")
        f.writelines(f"  {k}: {v}\n" for k, v in pairs.items())
    return name, path


def body_weight():
    """Model weight (N): sum of the body masses of the scenario's model, times gravity."""
    path = SCENARIO
    while True:
        with open(path) as f:
            text = f.read()
        model = top_level(text, "model")
        if model:
            break
        path = os.path.join(os.path.dirname(path), top_level(text, "base"))
    with open(os.path.join(os.path.dirname(path), model)) as f:
        text = f.read()
    mass = sum(float(m) for m in re.findall(r"\{name:[^}]*\bmass:\s*([-+0-9.eE]+)", text))
    g = abs(float(re.search(r"^gravity:\s*\[[^,]*,\s*([-+0-9.eE]+)", text, re.M).group(1)))
    return mass * g


# ---- running gaitsim ------------------------------------------------------------------

def evaluate(gaitsim, scenario, out, interval, par=PAR):
    """One rollout; returns the wall time of its simulation as gaitsim reports it (not
    reading the inputs or writing the files)."""
    cmd = [gaitsim, "evaluate", scenario, "--par", par, "--out", out,
           "--output-interval", repr(interval), "--force"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed:\n{r.stdout}{r.stderr}")
    m = re.search(r"([0-9.]+) s wall \(real-time factor ([0-9.]+)\)", r.stdout)
    wall, rtf = float(m.group(1)), float(m.group(2))
    with open(os.path.join(out, "summary.yaml")) as f:
        duration = float(read_summary_text(f.read())["duration_s"])
    # Both are printed rounded (wall to 10 ms, the factor to 1): take the more precise.
    return wall if 0.005 / max(wall, 1e-9) < 0.5 / max(rtf, 1e-9) else duration / rtf


def check(gaitsim, scenario):
    r = subprocess.run([gaitsim, "check", scenario], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"gaitsim check {scenario} failed:\n{r.stdout}{r.stderr}")


class Runs:
    """Rollouts by (step, control interval, sample interval), each run once."""

    def __init__(self, gaitsim, work):
        self.gaitsim, self.work, self.done = gaitsim, work, {}

    def get(self, step, control, interval):
        key = (step, control, interval)
        if key not in self.done:
            name, scenario = write_scenario(self.work, step, control)
            check(self.gaitsim, scenario)
            out = os.path.join(self.work, f"{name}_every{interval * 1e6:g}us")
            t0 = time.perf_counter()
            wall = evaluate(self.gaitsim, scenario, out, interval)
            print(f"  {name}: {wall:.3g} s wall, {time.perf_counter() - t0:.1f} s in all", file=sys.stderr)
            self.done[key] = load(out, step, control, wall)
        return self.done[key]

    def timing(self, step, control, repeats=3):
        """Median wall time of a rollout writing a single trajectory row."""
        _, scenario = write_scenario(self.work, step, control)
        out = os.path.join(self.work, "timing")
        walls = sorted(evaluate(self.gaitsim, scenario, out, 3000.0) for _ in range(repeats))
        return walls[len(walls) // 2]


def sample_interval(step):
    """Every 1 ms, or every step if the step is longer (rows fall on whole steps)."""
    return step * max(1, math.ceil(round(PUBLISHED_CONTROL / step, 6)))


# ---- reading results ------------------------------------------------------------------

def load(out, step, control, wall):
    with open(os.path.join(out, "trajectory.csv")) as f:
        rows = csv.reader(f)
        head = next(rows)
        cols = {n: [] for n in head}
        for r in rows:
            for n, v in zip(head, r):
                cols[n].append(float(v) if v else math.nan)
    return {"step": step, "control": control, "wall": wall, "cols": cols,
            "summary": read_summary(os.path.join(out, "summary.yaml"))}


def read_summary(path):
    with open(path) as f:
        return read_summary_text(f.read())


def read_summary_text(text):
    """The flat fields of summary.yaml, and each objective term's value (`<term>` keys)."""
    out, section, term = {}, None, None
    for line in text.splitlines():
        m = re.match(r"(\s*)(-?\s*)([\w.]+):\s*(.*)$", line.rstrip())
        if not m:
            continue
        depth, key, val = len(m.group(1)), m.group(3), m.group(4)
        if depth == 0:
            section, term = key, None
            out[key] = val
        elif section == "objective" and depth == 2:
            term = key
            if val:
                out[key] = val
        elif section == "objective" and depth == 4 and key == "value":
            out[term] = val
    return out


def coordinates(cols):
    """Rotational and translational coordinate names, from the trajectory's header."""
    names = [n for n in cols if n != "time" and "." not in n and not n.endswith("_u")
             and not n.startswith("state_")]
    trans = [n for n in names if re.search(r"_t[xyz]$", n)]
    return [n for n in names if n not in trans], trans


# ---- comparisons ----------------------------------------------------------------------

def aligned(a, b):
    """Sample indices of a and b at the same times (both ended runs are cut to the shorter)."""
    tb = {round(t, 6): i for i, t in enumerate(b["cols"]["time"])}
    return [(i, tb[round(t, 6)]) for i, t in enumerate(a["cols"]["time"]) if round(t, 6) in tb]


def group_error(a, b, pairs, names, scale, until):
    """(max, RMS of the worst channel) of |a - b| * scale over samples with t <= until."""
    ta = a["cols"]["time"]
    idx = [(i, j) for i, j in pairs if until is None or ta[i] <= until + 1e-9]
    worst_max, worst_rms = 0.0, 0.0
    for n in names:
        d = [(a["cols"][n][i] - b["cols"][n][j]) * scale for i, j in idx]
        worst_max = max(worst_max, max(abs(x) for x in d))
        worst_rms = max(worst_rms, math.sqrt(sum(x * x for x in d) / len(d)))
    return worst_max, worst_rms


def errors(a, b, bw):
    """Per window, the four groups' (max, RMS)."""
    rot, trans = coordinates(a["cols"])
    pairs = aligned(a, b)
    out = []
    for w in WINDOWS:
        row = [group_error(a, b, pairs, rot, 180 / math.pi, w),
               group_error(a, b, pairs, [n for n in trans if n.startswith("pelvis")], 1000.0, w)]
        row += [group_error(a, b, pairs, ch, 100.0 / bw, w) for ch in GRF_CHANNELS.values()]
        out.append((w, row))
    return out


def heel_strikes(run, bw):
    """Times the right foot's vertical GRF rises through 5 % body weight (interpolated)."""
    t, f = run["cols"]["time"], run["cols"]["grf_r.y"]
    level = 0.05 * bw
    return [t[k - 1] + (t[k] - t[k - 1]) * (level - f[k - 1]) / (f[k] - f[k - 1])
            for k in range(1, len(t)) if f[k - 1] < level <= f[k]]


def mean_cycle(run, bw, points=101):
    """Mean stride time and the mean gait cycle of each rotational coordinate (deg).

    Kept in the run, since several tables ask for it."""
    if "cycle" not in run:
        run["cycle"] = compute_cycle(run, bw, points)
    return run["cycle"]


def compute_cycle(run, bw, points):
    hs = [x for x in heel_strikes(run, bw) if x >= STEADY_FROM]
    if len(hs) < 2:
        return None, None
    t = run["cols"]["time"]
    rot, _ = coordinates(run["cols"])
    cycle = {n: [0.0] * points for n in rot}
    for t0, t1 in zip(hs, hs[1:]):
        for p in range(points):
            x = t0 + (t1 - t0) * p / (points - 1)
            k = min(max(1, bisect.bisect_left(t, x)), len(t) - 1)
            s = (x - t[k - 1]) / (t[k] - t[k - 1])
            for n in rot:
                v = run["cols"][n]
                cycle[n][p] += math.degrees(v[k - 1] + s * (v[k] - v[k - 1])) / (len(hs) - 1)
    return (hs[-1] - hs[0]) / (len(hs) - 1), cycle


def cycle_difference(a, b, bw):
    _, ca = mean_cycle(a, bw)
    _, cb = mean_cycle(b, bw)
    if ca is None or cb is None:
        return None
    return max(abs(x - y) for n in ca for x, y in zip(ca[n], cb[n]))


# ---- tables ---------------------------------------------------------------------------

def label(run):
    return run.get("name") or f"{ms(run['step'])} (C {ms(run['control'])})"


def table(head, rows):
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for r in rows:
        print("| " + " | ".join(r) + " |")
    print()


def error_table(comparisons, bw):
    head = ["run", "against", "window", "joint angle max / RMS (deg)", "pelvis max / RMS (mm)",
            "vertical GRF max / RMS (% BW)", "horizontal GRF max / RMS (% BW)"]
    rows = []
    for a, b in comparisons:
        end = min(a["cols"]["time"][-1], b["cols"]["time"][-1])
        for w, groups in errors(a, b, bw):
            win = f"{w:g} s" if w is not None and w <= end else f"{end:.3g} s (all)"
            if rows and rows[-1][:3] == [label(a), label(b), win]:
                continue  # a run that ended early: its later windows are the same
            rows.append([label(a), label(b), win] + [f"{m:.3g} / {r:.2g}" for m, r in groups])
    table(head, rows)


def outcome(run):
    s = run["summary"]
    if s.get("diverged") == "true":
        return "diverged"
    return f"fell at {float(s['fall_time_s']):.2f} s" if s.get("fell") == "true" else "walks"


def outcome_table(runs, timings, bw):
    head = ["run", "outcome", "speed (m/s)", "steps", "J", "cost of transport (J/(kg m))",
            "head term", "mean stride (s)", "wall (s)", "real-time factor"]
    rows = []
    for run in runs:
        s = run["summary"]
        stride, _ = mean_cycle(run, bw)
        wall = timings.get((run["step"], run["control"]), run["wall"])
        rows.append([label(run), outcome(run), f"{float(s['speed_m_s']):.4f}", s["steps"],
                     f"{float(s['J']):.4f}", f"{float(s['cost_of_transport']):.4f}",
                     f"{float(s['head_acceleration']):.4f}",
                     f"{stride:.4f}" if stride else "-", f"{wall:.3g}", f"{float(s['duration_s']) / wall:.0f}"])
    table(head, rows)


def gait_difference_table(comparisons, bw):
    head = ["run", "against", "J difference", "cost of transport difference", "speed difference (m/s)",
            "mean stride difference (ms)", "mean-cycle joint angle difference, max (deg)"]
    rows = []
    for a, b in comparisons:
        sa, sb = a["summary"], b["summary"]
        d = lambda k: float(sa[k]) - float(sb[k])
        ta, tb = mean_cycle(a, bw)[0], mean_cycle(b, bw)[0]
        cyc = cycle_difference(a, b, bw)
        rows.append([label(a), label(b), f"{d('J'):+.4f} ({d('J') / float(sb['J']) * 100:+.2f} %)",
                     f"{d('cost_of_transport'):+.4f}", f"{d('speed_m_s'):+.4f}",
                     f"{(ta - tb) * 1000:+.2f}" if ta and tb else "-",
                     f"{cyc:.2f}" if cyc is not None else "-"])
    table(head, rows)


# ---- two builds ------------------------------------------------------------------------

OPTIMIZED = os.path.join(REPO, "results/ong2019/healthy_self_selected/best.par")


def scenario_steps():
    """The walking scenario's own integration step and control interval (s)."""
    with open(SCENARIO) as f:
        pairs = dict(section_pairs(f.read(), "simulation"))
    try:
        step = float(pairs["step"])
        return step, float(pairs.get("control_step", step))
    except (KeyError, ValueError):
        sys.exit(f"{SCENARIO}: simulation.step is not a number in the scenario itself")


def compare_builds(builds, work, bw):
    """The same rollouts by two builds at the scenario's own step, sampled every step."""
    step, control = scenario_steps()
    pairs = []
    for tag, par in (("init", PAR), ("optimized", OPTIMIZED)):
        pair = []
        for name, gaitsim in zip(("new", "old"), builds):
            out = os.path.join(work, f"build_{name}_{tag}")
            wall = evaluate(gaitsim, SCENARIO, out, step, par)
            run = load(out, step, control, wall)
            run["name"] = f"{name} build, {tag} parameters"
            pair.append(run)
        pairs.append(tuple(pair))
    print(f"Walking case: {os.path.relpath(SCENARIO, REPO)}, at its {ms(step)} step; new build {builds[0]}, "
          f"old build {builds[1]}; body weight {bw:.1f} N.\n")
    print("Pointwise differences (new against old):\n")
    error_table(pairs, bw)
    print("Gait-level differences:\n")
    gait_difference_table(pairs, bw)


# ---- main -----------------------------------------------------------------------------

def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--gaitsim", default=os.path.join(REPO, "target/release/gaitsim"))
    ap.add_argument("--work", help="folder for the derived scenarios and rollouts (default: a new temporary folder)")
    ap.add_argument("--builds", nargs=2, metavar=("NEW", "OLD"),
                    help="instead of the study: the scenario's walking rollouts (the shipped init parameters and the "
                         "committed optimized ones) by two gaitsim builds at the scenario's own step, compared with the "
                         "study's tables, to set a change that alters results beside the integration error "
                         "(--gaitsim is then not used)")
    args = ap.parse_args()
    gaitsim = os.path.abspath(args.gaitsim)
    work = os.path.abspath(args.work) if args.work else tempfile.mkdtemp(prefix="step_study_")
    if work == REPO or work.startswith(REPO + os.sep):
        sys.exit("--work must be outside the repository")
    os.makedirs(work, exist_ok=True)
    print(f"work folder: {work}", file=sys.stderr)
    bw = body_weight()
    if args.builds:
        compare_builds([os.path.abspath(b) for b in args.builds], work, bw)
        return
    runs = Runs(gaitsim, work)

    # Integration error: h against h/10 at the same control interval.
    study = []
    for h in STEPS:
        c = PUBLISHED_CONTROL if h <= PUBLISHED_CONTROL else h
        every = sample_interval(h)
        study.append((runs.get(h, c, every), runs.get(h / 10, c, every)))

    # The control interval alone, at a fine step.
    every = sample_interval(0.001)
    control = [(runs.get(0.0001, 0.002, every), runs.get(0.0001, 0.001, every))]

    # Convergence of the reference: 1 ms, 0.1 ms and 0.01 ms against each other.
    r1, r01, r001 = (runs.get(h, 0.001, every) for h in (0.001, 0.0001, 0.00001))
    convergence = [(r1, r01), (r1, r001), (r01, r001)]

    timings = {}
    for a, _ in study:
        timings[(a["step"], a["control"])] = runs.timing(a["step"], a["control"])

    print(f"Walking case: {os.path.relpath(SCENARIO, REPO)} with {os.path.relpath(PAR, REPO)}; "
          f"body weight {bw:.1f} N; C = control interval.\n")
    print("Integration error against step/10 (same control interval):\n")
    error_table(study, bw)
    print("Control interval alone (step 0.1 ms):\n")
    error_table(control, bw)
    print("Convergence of the reference (control interval 1 ms):\n")
    error_table(convergence, bw)
    print("Gait-level differences:\n")
    gait_difference_table(study + control + convergence, bw)
    print("Gait outcomes per run (wall time of the simulated duration; for the studied steps the median "
          "of 3 runs without trajectory output, otherwise the one run with its trajectory rows):\n")
    ordered = sorted({id(r): r for pair in study + control + convergence for r in pair}.values(),
                     key=lambda r: (r["control"], r["step"]))
    outcome_table(ordered, timings, bw)


if __name__ == "__main__":
    main()
