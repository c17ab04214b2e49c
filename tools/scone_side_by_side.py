#!/usr/bin/env python3
"""SCONE and gaitsim on the same .scone and .par files, side by side (docs/scone.md, "SCONE as
a peer"). Runs `sconecmd -e` (its .sto result) and `gaitsim evaluate`, and reports per channel
the largest difference over the first 0.1, 0.5, 1 and 2 s, the first time a coordinate differs
by more than 1e-3 rad (1 mm for translations) and which channel moved first, each tool's walked
time, distance, speed, steps and objective with its parts, and a plot of both when matplotlib
is installed.

    tools/scone_side_by_side.py SCENARIO.scone PAR --out DIR [--accuracy A] [--step S]
        [--sconecmd PATH] [--gaitsim PATH] [--json]

`--accuracy` sets both tools' integration_accuracy (SCONE: a property override of the
OpenSimModel; gaitsim: --accuracy), `--step` gaitsim's maximum step (its --step; SCONE's is its
control step). sconecmd is $GAITSIM_SCONECMD or --sconecmd, built by tools/scone/build.sh; its
libraries are found next to it in the build cache. Everything is written under --out: the
scenario's folder is copied to DIR/scone (sconecmd evaluates a .par beside a .scone of the
same name), gaitsim writes DIR/gaitsim, the report is DIR/report.txt (and .json, .png).
"""
import argparse
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys

WINDOWS = [0.1, 0.5, 1.0, 2.0]
TRANSLATIONS = {"pelvis_tx", "pelvis_ty"}


def read_sto(path):
    """SCONE's result .sto: {column: [values]} after `endheader`."""
    with open(path) as f:
        lines = f.read().splitlines()
    start = next(i for i, l in enumerate(lines) if l.strip() == "endheader") + 1
    head = lines[start].split("\t")
    cols = {h.strip(): [] for h in head}
    for l in lines[start + 1:]:
        if not l.strip():
            continue
        for h, v in zip(head, l.split("\t")):
            cols[h.strip()].append(float(v))
    return cols


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    cols = {h: [] for h in rows[0]}
    for r in rows[1:]:
        for h, v in zip(rows[0], r):
            cols[h].append(float(v))
    return cols


def at(times, values, t):
    """Linear interpolation of a column at time t (None outside)."""
    if t < times[0] - 1e-12 or t > times[-1] + 1e-12:
        return None
    lo, hi = 0, len(times) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if times[mid] <= t:
            lo = mid
        else:
            hi = mid
    if times[hi] == times[lo]:
        return values[lo]
    w = (t - times[lo]) / (times[hi] - times[lo])
    return values[lo] + w * (values[hi] - values[lo])


def scone_library_path(sconecmd):
    """LD_LIBRARY_PATH for a sconecmd in build.sh's cache: CACHE/build/scone/bin/sconecmd."""
    cache = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(sconecmd)))))
    libs = [os.path.join(cache, "install", d, "lib") for d in ("opensim3", "simbody")]
    return ":".join([l for l in libs if os.path.isdir(l)] + [os.environ.get("LD_LIBRARY_PATH", "")])


def scone_command(sconecmd, scenario, par, accuracy, out):
    """The scenario's folder copied to OUT/scone with PAR beside the .scone under its name
    (sconecmd evaluates a .par with the .scone of its name); returns (sconecmd -e command
    without -r, its folder, its environment)."""
    dst = os.path.join(out, "scone")
    if os.path.exists(dst):
        shutil.rmtree(dst)
    shutil.copytree(os.path.dirname(os.path.abspath(scenario)), dst)
    stem = os.path.splitext(os.path.basename(scenario))[0]
    shutil.copyfile(par, os.path.join(dst, stem + ".par"))
    cmd = [sconecmd, "-e", os.path.join(dst, stem + ".par"), "-q"]
    if accuracy is not None:
        cmd.append(f"CmaOptimizer.SimulationObjective.OpenSimModel.integration_accuracy={accuracy}")
    env = dict(os.environ, LD_LIBRARY_PATH=scone_library_path(sconecmd), XDG_CONFIG_HOME=os.path.join(out, "scone-config"))
    return cmd, dst, env


def run_scone(args, out):
    """sconecmd -e on a copy of the scenario's folder; returns (.sto columns, printed report)."""
    cmd, dst, env = scone_command(args.sconecmd, args.scenario, args.par, args.accuracy, out)
    cmd += ["-r", os.path.join(dst, "result")]
    p = subprocess.run(cmd, cwd=dst, env=env, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"sconecmd failed ({p.returncode}):\n{p.stdout}\n{p.stderr}")
    return read_sto(os.path.join(dst, "result.sto")), parse_scone_report(p.stdout + p.stderr)


def parse_scone_report(text):
    """`result = J`, its top-level measures (two-space indent) and their reports."""
    rep = {"parts": {}}
    for line in text.splitlines():
        m = re.match(r"^\S+ (\s*)(\S[^=]*?)\s*= (\S+)", line)
        if not m:
            continue
        indent, key, val = len(m.group(1)), m.group(2).strip(), m.group(3)
        try:
            v = float(val)
        except ValueError:
            continue
        if indent == 0 and key == "result":
            rep["J"] = v
        elif indent == 0 and key == "simulation time":
            rep["time"] = v
        elif indent == 2:
            rep["parts"][key] = v
        elif indent == 4 and key == "step_count":
            rep["steps"] = int(v)
    return rep


def run_gaitsim(args, out):
    dst = os.path.join(out, "gaitsim")
    cmd = [args.gaitsim, "evaluate", args.scenario, "--par", args.par, "--out", dst, "--output-interval", "0.001", "--force"]
    if args.accuracy is not None:
        cmd += ["--accuracy", str(args.accuracy)]
    if args.step is not None:
        cmd += ["--step", str(args.step)]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"gaitsim evaluate failed ({p.returncode}):\n{p.stdout}\n{p.stderr}")
    summary = open(os.path.join(dst, "summary.yaml")).read()
    rep = {"parts": {}}
    section = None
    for line in summary.splitlines():
        if re.match(r"^\S", line):
            section = None
        m = re.match(r"^(duration_s|distance_m|speed_m_s|fall_time_s): (\S+)", line)
        if m and m.group(2) != "null":
            rep[m.group(1)] = float(m.group(2))
        if line.startswith("  J: "):
            rep["J"] = float(line.split()[1])
        if line.strip() == "measures:":
            section = "measures"
            continue
        if line.strip() == "gait_measure:":
            section = "gait"
            continue
        m = re.match(r"^    (\S+): (\S+)$", line)
        if m and section == "measures":
            rep["parts"][m.group(1)] = float(m.group(2))
        if m and section == "gait" and m.group(1) == "step_count":
            rep["steps"] = int(m.group(2))
    return read_csv(os.path.join(dst, "trajectory.csv")), rep


def compare(scone, ours):
    """Per channel: largest |difference| within each window; the first coordinate to pass
    its threshold."""
    coords = [c for c in ours if c != "time" and c in scone and not c.endswith("_u") and "." not in c]
    channels = [c for c in scone if c in ours and c != "time" and (c in coords or c.endswith("_u") or c.endswith(".activation"))]
    ts = scone["time"]
    end = min(ts[-1], ours["time"][-1])
    largest = {c: [0.0] * len(WINDOWS) for c in channels}
    first = None
    for k, t in enumerate(ts):
        if t > end + 1e-12:
            break
        for c in channels:
            o = at(ours["time"], ours[c], t)
            if o is None:
                continue
            d = abs(o - scone[c][k])
            for w, lim in enumerate(WINDOWS):
                if t <= lim + 1e-12:
                    largest[c][w] = max(largest[c][w], d)
            if first is None and c in coords and d > 1e-3:
                first = (t, c, d)
    return largest, first, end


def report(args, scone, srep, ours, grep_, out):
    largest, first, end = compare(scone, ours)
    lines = [f"{args.scenario} with {args.par}" + (f", accuracy {args.accuracy}" if args.accuracy is not None else "")
             + (f", gaitsim step {args.step}" if args.step is not None else ""), ""]
    # distances at the last row both have (SCONE's .sto has a row every 10 ms)
    t_end = min(scone["time"][-1], ours["time"][-1])
    dist = lambda c: at(c["time"], c["pelvis_tx"], t_end) - c["pelvis_tx"][0]
    s_time, g_time = srep.get("time", scone["time"][-1]), grep_.get("duration_s", ours["time"][-1])
    lines.append(f"{'':24}{'SCONE':>14}{'gaitsim':>14}")
    lines.append(f"{'walked time (s)':24}{s_time:14.4f}{g_time:14.4f}")
    lines.append(f"{'pelvis distance (m)':24}{dist(scone):14.4f}{dist(ours):14.4f}   (to {t_end:.3f} s)")
    lines.append(f"{'speed (m/s)':24}{dist(scone) / t_end:14.4f}{dist(ours) / t_end:14.4f}")
    lines.append(f"{'steps (GaitMeasure)':24}{srep.get('steps', -1):14d}{grep_.get('steps', -1):14d}")
    lines.append(f"{'J':24}{srep.get('J', math.nan):14.6g}{grep_.get('J', math.nan):14.6g}")
    for k in srep["parts"]:
        lines.append(f"{'  ' + k:24}{srep['parts'][k]:14.6g}{grep_['parts'].get(k, math.nan):14.6g}")
    lines.append("")
    lines.append("first coordinate beyond 1e-3 rad / 1 mm: " + (f"{first[1]} at {first[0]:.3f} s ({first[2]:.2e})" if first else "none"))
    lines.append("")
    lines.append(f"{'largest |difference|':36}" + "".join(f"{'<= ' + str(w) + ' s':>12}" for w in WINDOWS))
    for c, v in sorted(largest.items(), key=lambda kv: -kv[1][-1]):
        lines.append(f"{c:36}" + "".join(f"{x:12.2e}" for x in v))
    text = "\n".join(lines) + "\n"
    open(os.path.join(out, "report.txt"), "w").write(text)
    data = {"scone": srep, "gaitsim": grep_, "first": first, "largest": largest, "compared_to_s": end}
    open(os.path.join(out, "report.json"), "w").write(json.dumps(data, indent=1))
    plot(scone, ours, out)
    return text, data


def plot(scone, ours, out):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not installed: no plot", file=sys.stderr)
        return
    coords = ["pelvis_tilt", "pelvis_ty", "hip_flexion_r", "knee_angle_r", "ankle_angle_r", "hip_flexion_l", "knee_angle_l", "ankle_angle_l"]
    fig, axes = plt.subplots(4, 2, figsize=(10, 10), sharex=True)
    for ax, c in zip(axes.flat, coords):
        ax.plot(scone["time"], scone[c], label="SCONE")
        ax.plot(ours["time"], ours[c], "--", label="gaitsim")
        ax.set_title(c)
    axes.flat[0].legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "side_by_side.png"), dpi=90)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scenario")
    ap.add_argument("par")
    ap.add_argument("--out", required=True)
    ap.add_argument("--accuracy", type=float)
    ap.add_argument("--step", type=float)
    ap.add_argument("--sconecmd", default=os.environ.get("GAITSIM_SCONECMD"))
    ap.add_argument("--gaitsim", default=os.environ.get("GAITSIM_BIN", "gaitsim"))
    ap.add_argument("--json", action="store_true", help="print the report's JSON instead of its text")
    args = ap.parse_args()
    if not args.sconecmd:
        sys.exit("--sconecmd or GAITSIM_SCONECMD must name a built sconecmd (tools/scone/build.sh)")
    for flag, path in (("SCENARIO", args.scenario), ("PAR", args.par), ("--sconecmd", args.sconecmd)):
        if not os.path.isfile(path):
            sys.exit(f"{flag}: {path} is not a file")
    os.makedirs(args.out, exist_ok=True)
    scone, srep = run_scone(args, args.out)
    ours, grep_ = run_gaitsim(args, args.out)
    text, data = report(args, scone, srep, ours, grep_, args.out)
    print(json.dumps(data) if args.json else text, end="" if not args.json else "\n")


if __name__ == "__main__":
    main()
