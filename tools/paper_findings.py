#!/usr/bin/env python3
"""The findings tables of results/ong2019/README.md ("The paper beside us"): each finding of
Ong et al. 2019 (data/reference/ong2019/ and ../shared paper_results.md, transcribed below
with the article's place), the paper's number, ours from the committed sweeps' analyses, and
whether direction and size agree.

    python3 tools/paper_findings.py [RESULTS_DIR]     # default results/ong2019; prints markdown

Reads only committed files: speeds/ and deficits/ sweep_summary.csv, each case's
analysis/analysis.json, the healthy result's analysis, and the Schwartz 2008 parameters."""
import csv, json, math, os, sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RES = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "results", "ong2019")
G = 9.80665


def summary(sweep):
    with open(os.path.join(RES, sweep, "sweep_summary.csv")) as f:
        return {r["case"]: r for r in csv.DictReader(f)}


def analysis(path):
    with open(os.path.join(RES, path, "analysis", "analysis.json")) as f:
        return json.load(f)


def val(a, key):
    d = a["discrete_measures"].get(key) or a["spatiotemporal"].get(key)
    return d["value"]


def normative_by_speed():
    """(dimensionless speed, step length*, cadence*) per Schwartz group, in speed order."""
    rows = {}
    with open(os.path.join(ROOT, "data", "reference", "schwartz2008", "parameters_by_speed.csv")) as f:
        for r in csv.DictReader(f):
            rows[(r["parameter"], r["speed_group"])] = float(r["mean"])
    groups = ["VerySlow", "Slow", "Free", "Fast", "VeryFast"]
    return [(rows[("Dimensionless Speed", g)], rows[("Dimensionless Step Length", g)],
             rows[("Dimensionless Cadence", g)]) for g in groups]


def interp(x, xs, ys):
    if x <= xs[0]:
        return ys[0]
    for i in range(1, len(xs)):
        if x <= xs[i]:
            t = (x - xs[i - 1]) / (xs[i] - xs[i - 1])
            return ys[i - 1] + t * (ys[i] - ys[i - 1])
    return ys[-1]


def pct(a, b):
    return 100.0 * (a / b - 1.0)


def speeds_table():
    s = summary("speeds")
    norm = normative_by_speed()
    out = ["| finding (Ong et al. 2019, Results: prescribed speeds) | paper | ours (`speeds/`) | agree |", "|---|---|---|---|"]
    cases = [f"speed_{v}" for v in ("0.50", "0.75", "1.00", "1.25", "1.50", "1.75", "2.00")]
    within = [c for c in cases if abs(float(s[c]["speed [m/s]"]) - float(c[6:])) <= 0.05]
    missed = ", ".join(f"{c[6:]}: {float(s[c]['speed [m/s]']):.3f}" for c in cases if c not in within)
    out.append(f"| mean speed within 0.05 m/s of the prescribed one | 7 of 7 | {len(within)} of 7 (missed {missed or 'none'}) | "
               f"{'yes' if len(within) == 7 else 'no'} |")
    stance_ok = [c for c in cases if abs(float(s[c]["stance_z"])) <= 2]
    zs = ", ".join(f"{float(s[c]['stance_z']):+.1f}" for c in cases)
    out.append(f"| percent stance within 2 SD of experiment at every speed | 7 of 7 | {len(stance_ok)} of 7 (Z {zs}) | "
               f"{'yes' if len(stance_ok) == 7 else 'no'} |")
    longer, slower, cells = 0, 0, []
    for c in cases:
        a = analysis(os.path.join("speeds", c))
        leg = a["leg_length_m"]
        v = val(a, "speed") / math.sqrt(G * leg)
        sl = val(a, "step_length") / leg
        cad = val(a, "cadence") / 60.0 / math.sqrt(G / leg)
        sl_n = interp(v, [n[0] for n in norm], [n[1] for n in norm])
        cad_n = interp(v, [n[0] for n in norm], [n[2] for n in norm])
        longer += sl > sl_n
        slower += cad < cad_n
        cells.append(f"{c[6:]}: {pct(sl, sl_n):+.0f} %")
    out.append(f"| step length longer, cadence slower than experiment at the same dimensionless speed | longer, slower | "
               f"longer in {longer} of 7, slower in {slower} of 7 (step length vs Schwartz, {'; '.join(cells)}) | "
               f"{'yes' if longer == 7 and slower == 7 else 'partly' if longer >= 4 else 'no'} |")
    cot = [(float(c[6:]), float(s[c]["cost_of_transport [J/(kg m)]"])) for c in cases]
    vmin, cmin = min(cot, key=lambda p: p[1])
    below = cot[0][1] - cmin
    above = cot[-1][1] - cmin
    out.append(f"| cost of transport bowl-shaped, rising more below the optimum than above | yes (Fig 3) | minimum {cmin:.2f} at {vmin:.2f} m/s; "
               f"+{below:.2f} at 0.50, +{above:.2f} at 2.00 J/(kg m) | {'yes' if below > above > -1e-9 else 'no'} |")
    return "\n".join(out)


def self_selected_table():
    s = summary("speeds")
    paper = {"0.50": 1.23, "1.25": 1.21, "2.00": 1.29}
    out = ["| seed (m/s) | paper speed (m/s) | ours (m/s, `speeds/self_selected_from_*`) | within 1.25 +- 0.15 | agree with the paper within 0.05 |", "|---|---|---|---|---|"]
    for seed, p in paper.items():
        v = float(s[f"self_selected_from_{seed}"]["speed [m/s]"])
        out.append(f"| {seed} | {p:.2f} | {v:.3f} | {'yes' if abs(v - 1.25) <= 0.15 else 'no'} | {'yes' if abs(v - p) <= 0.05 else 'no'} |")
    return "\n".join(out)


def deficit_rows(d, h):
    """(finding, paper moderate, paper severe, key, how) for the PF weakness table."""
    return [
        ("self-selected speed (m/s)", "1.01", "0.87", lambda c: float(d[c]["speed [m/s]"]), "{:.2f}"),
        ("percent stance", "69", "74", lambda c: float(d[c]["stance [% cycle]"]), "{:.1f}"),
        ("peak ankle plantarflexion moment vs unimpaired", "-43 %", "-69 %",
         lambda c: pct(float(d[c]["peak_ankle_plantarflexion_moment [N m/kg]"]), val(h, "peak_ankle_plantarflexion_moment")), "{:+.0f} %"),
        ("peak horizontal (propulsive) GRF vs unimpaired", "-55 %", "-70 %",
         lambda c: pct(float(d[c]["peak_propulsive_grf [BW]"]), val(h, "peak_propulsive_grf")), "{:+.0f} %"),
        ("ankle dorsiflexion at initial contact vs unimpaired", "+15 deg", "+16 deg",
         lambda c: float(d[c]["ankle_dorsiflexion_at_contact [deg]"]) - val(h, "ankle_dorsiflexion_at_contact"), "{:+.1f} deg"),
        ("mean ankle dorsiflexion in stance vs unimpaired", "+7 deg", "+11 deg",
         lambda c: float(d[c]["mean_ankle_dorsiflexion_stance [deg]"]) - val(h, "mean_ankle_dorsiflexion_stance"), "{:+.1f} deg"),
    ]


def agree(paper, ours, baseline=None):
    """Same direction of change from unimpaired, and within a third of the paper's change. For
    an absolute measure (speed, stance) `baseline` is our unimpaired value and the size must be
    within 0.1 m/s or 3 % of the cycle."""
    p = float(paper.split()[0])
    if baseline is not None:
        tol = 0.1 if p < 3 else 3.0
        if abs(ours - p) <= tol:
            return "yes"
        return "direction only" if (ours - baseline) * (p - baseline) > 0 else "no"
    if p * ours <= 0:
        return "no"
    return "yes" if abs(ours - p) <= abs(p) / 3 else "direction only"


def deficits_table():
    d = summary("deficits")
    h = analysis("healthy_self_selected")
    out = ["| finding (Results, PF weakness) | paper moderate | ours moderate | agree | paper severe | ours severe | agree |", "|---|---|---|---|---|---|---|"]
    base = {"self-selected speed (m/s)": val(h, "speed"), "percent stance": val(h, "stance")}
    for name, pm, ps, f, fmt in deficit_rows(d, h):
        om, os_, b = f("pf_weak_moderate"), f("pf_weak_severe"), base.get(name)
        out.append(f"| {name} | {pm} | {fmt.format(om)} | {agree(pm, om, b)} | {ps} | {fmt.format(os_)} | {agree(ps, os_, b)} |")
    return "\n".join(out)


def deficit_claims():
    d = summary("deficits")
    h = analysis("healthy_self_selected")
    pf = val(h, "peak_ankle_plantarflexion_moment")
    knee, hip = val(h, "peak_knee_flexion_stance"), val(h, "peak_hip_flexion_stance")
    grf = val(h, "peak_propulsive_grf")
    lines = ["| finding (Results, deficits) | paper | ours (`deficits/`) | agree |", "|---|---|---|---|"]
    single = [f"{c}: {pct(float(d[c]['peak_ankle_plantarflexion_moment [N m/kg]']), pf):+.0f} %" for c in
              ("sol_weak_moderate", "sol_weak_severe", "gas_weak_moderate", "gas_weak_severe")]
    worst = max(abs(pct(float(d[c]["peak_ankle_plantarflexion_moment [N m/kg]"]), pf)) for c in
                ("sol_weak_mild", "sol_weak_moderate", "sol_weak_severe", "gas_weak_mild", "gas_weak_moderate", "gas_weak_severe"))
    lines.append(f"| SOL-only or GAS-only weakness: PF moment minimally affected | minimal | {'; '.join(single)} | {'yes' if worst < 10 else 'no'} |")
    crouch = [(c, float(d[c]["peak_knee_flexion_stance [deg]"]) - knee, float(d[c]["peak_hip_flexion_stance [deg]"]) - hip)
              for c in ("pf_weak_mild", "pf_weak_moderate", "pf_weak_severe")]
    cells = "; ".join(f"{c[8:]}: knee {k:+.1f}, hip {p:+.1f} deg" for c, k, p in crouch)
    lines.append(f"| PF weakness does not produce crouch (no more knee or hip flexion in stance) | no crouch | {cells} | "
                 f"{'yes' if all(k < 5 and p < 5 for _, k, p in crouch) else 'no'} |")
    s = summary("speeds")
    st = float(s["speed_0.75"]["stance [% cycle]"])
    lines.append(f"| unimpaired at 0.75 m/s: percent stance | 63 % | {st:.1f} % (`speeds/speed_0.75`) | {'yes' if abs(st - 63) <= 3 else 'no'} |")
    three = [("sol_contract_severe"), ("pf_contract_moderate"), ("pf_contract_severe")]
    cells = "; ".join(f"{c}: {float(d[c]['speed [m/s]']):.2f} m/s, {float(d[c]['stance [% cycle]']):.1f} %" for c in three)
    slow = sorted(d, key=lambda c: float(d[c]["speed [m/s]"]) if "contract" in c else 9)[:3]
    lines.append(f"| contracture: the three slowest (severe SOL, moderate PF, severe PF) at 1.08 m/s, about 59 % stance | 1.08 m/s, 59 % | {cells}; "
                 f"our three slowest: {', '.join(slow)} | {'yes' if set(slow) == set(three) else 'partly'} |")
    sev = [(c, float(d[c]["ankle_dorsiflexion_at_contact [deg]"]), float(d[c]["mean_ankle_dorsiflexion_stance [deg]"]))
           for c in ("sol_contract_severe", "gas_contract_severe", "pf_contract_severe")]
    cells = "; ".join(f"{c[:3]}: {a:+.1f} at contact, {m:+.1f} mean in stance" for c, a, m in sev)
    lines.append(f"| every severe contracture lands plantarflexed and stays on the toes through stance | yes | {cells} (deg) | "
                 f"{'yes' if all(a < 0 and m < 0 for _, a, m in sev) else 'partly' if all(a < 0 for _, a, _ in sev) else 'no'} |")
    cr = [(c, float(d[c]["peak_knee_flexion_stance [deg]"]) - knee, float(d[c]["peak_hip_flexion_stance [deg]"]) - hip)
          for c in ("sol_contract_severe", "pf_contract_severe", "gas_contract_severe")]
    cells = "; ".join(f"{c[:3]}: knee {k:+.1f}, hip {p:+.1f}" for c, k, p in cr)
    ok = cr[0][1] > 0 and cr[1][1] > 0 and cr[2][1] < min(cr[0][1], cr[1][1])
    hip_ok = cr[0][2] > 0 and cr[1][2] > 0 and cr[2][2] < min(cr[0][2], cr[1][2])
    lines.append(f"| severe SOL and PF contracture crouched (more knee and hip flexion in stance), GAS least | yes | {cells} (deg) | "
                 f"{'yes' if ok and hip_ok else 'knee only' if ok else 'no'} |")
    contr = [c for c in d if "contract" in c]
    ch = [pct(float(d[c]["peak_propulsive_grf [BW]"]), grf) for c in contr]
    lines.append(f"| peak horizontal GRF 2 % to 23 % below unimpaired in every contracture case | -2 to -23 % | {min(ch):+.0f} to {max(ch):+.0f} % "
                 f"({sum(x < 0 for x in ch)} of {len(ch)} below) | {'yes' if all(-23 - 3 <= x <= 0 for x in ch) else 'direction only' if all(x < 0 for x in ch) else 'no'} |")
    z_cols = [k for k in next(iter(d.values())) if k.endswith("_z")]
    counts = sorted(((sum(abs(float(d[c][k])) > 2 for k in z_cols), c) for c in d), reverse=True)
    top = [c for n, c in counts[:4]]
    paper_top = {"pf_weak_moderate", "pf_weak_severe", "sol_contract_severe", "pf_contract_severe"}
    lines.append(f"| most affected by count of measures outside 2 SD: moderate and severe PF weakness, severe SOL and severe PF contracture | those four | "
                 f"{', '.join(f'{c} ({n})' for n, c in counts[:4])} | {len(paper_top & set(top))} of 4 |")
    walked = sum(d[c]["fell"] == "false" and float(d[c]["walked_s"]) >= 30 for c in d)
    lines.append(f"| every deficit case finds a stable gait | 18 of 18 | {walked} of {len(d)} walk the 30 s | {'yes' if walked == 18 else 'no'} |")
    return "\n".join(lines)


if __name__ == "__main__":
    for title, f in (("Prescribed speeds", speeds_table), ("Self-selected speed", self_selected_table),
                     ("Plantarflexor weakness, moderate and severe", deficits_table), ("Other deficit findings", deficit_claims)):
        print(f"### {title}\n\n{f()}\n")
