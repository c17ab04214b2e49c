#!/usr/bin/env python3
"""Speed of SCONE and gaitsim on the same .scone and .par files, same machine, same run
(issue 31 item 7; docs/engine.md, "Speed against SCONE"): the real-time factor of
`sconecmd -e` (its own "performance (x real-time)", which times the simulation without start-up)
against `gaitsim bench --scenario` on one thread, and their ratio, for each case at each
accuracy. Run it on quiet cores.

    tools/scone_speed.py --out DIR [--sconecmd PATH] [--gaitsim PATH] [--repeats N]
        [--case NAME=SCONE_FILE:PAR ...] [--accuracy A ...]

Defaults: case (a), the published solution (falls at 1.3 s), and case (b), our healthy
best.par in the published file (walks its 20 s), at the published accuracy 1e-3 and at 1e-5
(case (a) only at 1e-5: SCONE runs (b) at 1e-5 for minutes). Writes DIR/speed.md and prints it.
"""
import argparse
import os
import re
import statistics
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scone_side_by_side import scone_command  # noqa: E402

PUB = "scenarios/ong2019/published/Unimpaired_model.scone"
CASES = [("a", PUB, "scenarios/ong2019/published/import/initializations/SpecifiedSpeed-125.par", [None, 1e-5]),
         ("b", PUB, "results/ong2019/healthy_self_selected/best.par", [None])]


def scone_rtf(args, scenario, par, accuracy, out):
    cmd, dst, env = scone_command(args.sconecmd, scenario, par, accuracy, out)
    rtfs, sim = [], None
    for _ in range(args.repeats):
        p = subprocess.run(cmd, cwd=dst, env=env, capture_output=True, text=True)
        text = p.stdout + p.stderr
        if p.returncode != 0:
            sys.exit(f"sconecmd failed:\n{text}")
        rtfs.append(float(re.search(r"performance \(x real-time\)\s*= (\S+)", text).group(1)))
        sim = float(re.search(r"simulation time\s*= (\S+)", text).group(1))
    return statistics.median(rtfs), sim


def gaitsim_rtf(args, scenario, par, accuracy):
    cmd = [args.gaitsim, "bench", "--scenario", scenario, "--par", par, "--threads", "1", "--repeats", str(args.repeats)]
    if accuracy is not None:
        cmd += ["--accuracy", str(accuracy)]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"gaitsim bench failed:\n{p.stdout}\n{p.stderr}")
    m = re.search(r"real-time factor (\S+) per thread", p.stdout)
    walked = re.search(r"rollout (?:walks|falls after) (\S+) s", p.stdout)
    return float(m.group(1)), float(walked.group(1))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--sconecmd", default=os.environ.get("GAITSIM_SCONECMD"))
    ap.add_argument("--gaitsim", default=os.environ.get("GAITSIM_BIN", "gaitsim"))
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    if not args.sconecmd or not os.path.isfile(args.sconecmd):
        sys.exit("--sconecmd or GAITSIM_SCONECMD must name a built sconecmd (tools/scone/build.sh)")
    if args.repeats < 1:
        sys.exit("--repeats must be at least 1")
    os.makedirs(args.out, exist_ok=True)
    rows = ["| case | accuracy | simulated s (SCONE, gaitsim) | SCONE x real time | gaitsim x real time (1 thread) | ratio |",
            "|---|---|---|---|---|---|"]
    for name, scenario, par, accuracies in CASES:
        for acc in accuracies:
            s, s_sim = scone_rtf(args, scenario, par, acc, args.out)
            g, g_sim = gaitsim_rtf(args, scenario, par, acc)
            label = "published 1e-3" if acc is None else f"{acc:g}"
            rows.append(f"| ({name}) | {label} | {s_sim:.3f}, {g_sim:.3f} | {s:.3g} | {g:.3g} | {g / s:.0f} |")
    text = "\n".join(rows) + "\n"
    open(os.path.join(args.out, "speed.md"), "w").write(text)
    print(text, end="")


if __name__ == "__main__":
    main()
