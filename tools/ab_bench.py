#!/usr/bin/env python3
"""Compare the closed-loop speed of two gaitsim builds on a noisy host (docs/engine.md).

On a shared virtual machine the speed of one binary moves by 30 % within minutes, so two
builds benched one after the other are compared across different hosts. Here both run at
the same time, each pinned to one core (`taskset -c`), one thread each, and the cores are
swapped every round: in every round both see the same host. Contention only ever slows a
run, so the fastest repeats are the figure to compare; the medians are printed beside them.

    python3 tools/ab_bench.py --new NEW_GAITSIM --old OLD_GAITSIM [--rounds 6] [--repeats 5]
        [--scenario S] [--par P]

The default workload is the healthy Ong scenario with its committed optimized parameters
(the figure of docs/optimization.md). Needs two cores and taskset (util-linux). Writes
nothing. Not part of CI.
"""
import argparse
import os
import re
import statistics
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENARIO = os.path.join(REPO, "scenarios/ong2019/healthy_self_selected.yaml")
PAR = os.path.join(REPO, "results/ong2019/healthy_self_selected/best.par")
LINE = re.compile(r"threads 1: .*real-time factor (\d+) per thread \(median of \d+; fastest (\d+)\)")


def start(gaitsim, core, args):
    cmd = ["taskset", "-c", str(core), gaitsim, "bench", "--scenario", args.scenario, "--par", args.par,
           "--threads", "1", "--repeats", str(args.repeats)]
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def finish(proc, gaitsim):
    out, _ = proc.communicate()
    m = LINE.search(out)
    if proc.returncode != 0 or not m:
        sys.exit(f"ab_bench: {gaitsim} bench failed (exit {proc.returncode}):\n{out}")
    return int(m.group(1)), int(m.group(2))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--new", required=True, help="the gaitsim binary with the change")
    ap.add_argument("--old", required=True, help="the gaitsim binary to compare against")
    ap.add_argument("--rounds", type=int, default=6, help="rounds; the cores swap every round (default 6)")
    ap.add_argument("--repeats", type=int, default=5, help="bench repeats per run (default 5)")
    ap.add_argument("--scenario", default=SCENARIO)
    ap.add_argument("--par", default=PAR)
    args = ap.parse_args()
    if args.rounds < 1 or args.repeats < 1:
        sys.exit("ab_bench: --rounds and --repeats must be at least 1")
    for b in (args.new, args.old):
        if not os.access(b, os.X_OK):
            sys.exit(f"ab_bench: {b} is not an executable file")
    print("| round | new core | new median / fastest | old median / fastest | fastest, new / old |")
    print("|---|---|---|---|---|")
    ratios, wins = [], 0
    for r in range(args.rounds):
        core_new = r % 2
        pn, po = start(args.new, core_new, args), start(args.old, 1 - core_new, args)
        (nm, nf), (om, of) = finish(pn, args.new), finish(po, args.old)
        ratios.append(nf / of)
        wins += nf > of
        print(f"| {r + 1} | {core_new} | {nm} / {nf} | {om} / {of} | {nf / of:.3f} |", flush=True)
    print(f"\nnew faster (fastest repeats) in {wins} of {args.rounds} rounds; "
          f"median ratio new/old {statistics.median(ratios):.3f} (range {min(ratios):.3f} to {max(ratios):.3f})")


if __name__ == "__main__":
    main()
