#!/usr/bin/env python3
"""Markdown table of a sweep's sweep_summary.csv, for results/ong2019/README.md.

Usage: python3 tools/sweep_table.py SWEEP_SUMMARY.csv [--baseline ANALYSIS.json]

With --baseline (the healthy result's analysis/analysis.json) the peak plantarflexion
moment is also given as a change from that gait, the way Ong et al. 2019 report it."""
import csv
import json
import sys


def main():
    args = sys.argv[1:]
    if not args:
        sys.exit(__doc__)
    baseline = None
    if "--baseline" in args:
        i = args.index("--baseline")
        with open(args[i + 1]) as f:
            baseline = json.load(f)["discrete_measures"]["peak_ankle_plantarflexion_moment"]["value"]
        del args[i:i + 2]
    with open(args[0]) as f:
        rows = list(csv.DictReader(f))

    def num(r, k, fmt):
        v = r.get(k, "")
        try:
            return fmt.format(float(v))
        except ValueError:
            return "-"

    head = ["case", "status", "walked (s)", "speed (m/s)", "stance (%)", "DF at contact (deg)",
            "peak PF moment (N m/kg)"]
    if baseline is not None:
        head.append("PF moment vs healthy")
    head += ["peak knee flexion, stance (deg)", "peak hip flexion, stance (deg)", "cost of transport (J/(kg m))", "J"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for r in rows:
        cells = [r["case"], r["status"], num(r, "walked_s", "{:.1f}"), num(r, "speed [m/s]", "{:.3f}"),
                 num(r, "stance [% cycle]", "{:.1f}"), num(r, "ankle_dorsiflexion_at_contact [deg]", "{:+.1f}"),
                 num(r, "peak_ankle_plantarflexion_moment [N m/kg]", "{:.2f}")]
        if baseline is not None:
            try:
                cells.append("{:+.0f} %".format(100 * (float(r["peak_ankle_plantarflexion_moment [N m/kg]"]) / baseline - 1)))
            except (KeyError, ValueError):
                cells.append("-")
        cells += [num(r, "peak_knee_flexion_stance [deg]", "{:.1f}"), num(r, "peak_hip_flexion_stance [deg]", "{:.1f}"),
                  num(r, "cost_of_transport [J/(kg m)]", "{:.2f}"), num(r, "J", "{:.2f}")]
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
