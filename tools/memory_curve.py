#!/usr/bin/env python3
"""Resident memory and open file handles of one command over its run (docs/optimization.md,
"Memory over long runs").

    tools/memory_curve.py --csv OUT.csv [--every 1] [--warmup 0.1] -- gaitsim optimize ...

Samples /proc/<pid>/status (VmRSS, VmHWM) and /proc/<pid>/fd every --every seconds until the
command ends, writes one CSV row per sample (time_s, rss_mib, peak_mib, fds), and prints the
resident memory at the end of the warm-up (the first --warmup fraction of the run), at the
end, its largest value after the warm-up, the growth after warm-up in percent, and the open
files at both ends. Linux only; the standard library only. Exit status: the command's.
"""
import argparse
import csv
import os
import subprocess
import sys
import time


def sample(pid):
    """(rss MiB, peak MiB, open fds) of a live process, or None once it has gone."""
    try:
        with open(f"/proc/{pid}/status") as f:
            fields = dict(l.split(":", 1) for l in f if ":" in l)
        fds = len(os.listdir(f"/proc/{pid}/fd"))
    except (FileNotFoundError, ProcessLookupError, PermissionError):
        return None
    kib = lambda k: int(fields.get(k, "0 kB").split()[0])
    return kib("VmRSS") / 1024, kib("VmHWM") / 1024, fds


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--csv", required=True, help="where the samples go (must not exist)")
    ap.add_argument("--every", type=float, default=1.0, help="seconds between samples")
    ap.add_argument("--warmup", type=float, default=0.1, help="fraction of the run taken as warm-up")
    ap.add_argument("command", nargs=argparse.REMAINDER)
    a = ap.parse_args()
    cmd = a.command[1:] if a.command[:1] == ["--"] else a.command
    if not cmd:
        ap.error("no command given (put it after --)")
    if os.path.exists(a.csv):
        ap.error(f"--csv {a.csv} exists; nothing is overwritten")
    if not (a.every > 0 and 0 <= a.warmup < 1):
        ap.error("--every must be > 0 and --warmup within [0, 1)")
    p = subprocess.Popen(cmd)
    rows, t0 = [], time.monotonic()
    while p.poll() is None:
        s = sample(p.pid)
        if s:
            rows.append((time.monotonic() - t0, *s))
        time.sleep(a.every)
    tmp = a.csv + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time_s", "rss_mib", "peak_mib", "fds"])
        w.writerows([(f"{t:.1f}", f"{r:.1f}", f"{h:.1f}", n) for t, r, h, n in rows])
    os.replace(tmp, a.csv)
    if len(rows) < 3:
        print(f"{len(rows)} samples only: the command ended too soon to show a curve", file=sys.stderr)
        return p.returncode
    k = max(1, int(len(rows) * a.warmup))
    warm, end = rows[k - 1], rows[-1]
    after = max(r[1] for r in rows[k - 1:])
    print(f"{len(rows)} samples over {end[0]:.0f} s; resident memory {warm[1]:.1f} MiB after warm-up "
          f"({warm[0]:.0f} s), {end[1]:.1f} MiB at the end, largest after warm-up {after:.1f} MiB "
          f"(growth {100 * (after - warm[1]) / warm[1]:+.1f} %); open files {warm[3]} -> {end[3]} "
          f"(largest {max(r[3] for r in rows)})")
    return p.returncode


if __name__ == "__main__":
    sys.exit(main())
