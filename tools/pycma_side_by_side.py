#!/usr/bin/env python3
"""Our CMA-ES next to pycma on the same objective, start, width and budget.

pycma (defaults: active CMA, BoundTransform boundary handling, maxstd a third of the
range) runs with the same lambda and mu from the same mean and per-parameter std, and
scores every candidate through `gaitsim evaluate`; `gaitsim optimize` runs one run of one
set with the same budget and seeds. The script prints best J against generation for both
and a summary at the last generation.

    pip install cma
    cargo build --release
    python3 tools/pycma_side_by_side.py scenarios/ong2019/speed_1.25.yaml \
        --init scenarios/ong2019/init/healthy.par --generations 100 --seeds 1,2,3,4,5

Everything it writes goes under --work (default: a new temporary folder).
"""
import argparse
import concurrent.futures as cf
import csv
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

try:
    import cma
except ImportError:
    sys.exit("pycma is not installed: pip install cma")


def declared(gaitsim, scenario):
    """name -> (mean, std, min, max) as `gaitsim check` prints them."""
    out = subprocess.run([gaitsim, "check", scenario], capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(out.stderr)
    rows, on = {}, False
    for line in out.stdout.splitlines():
        c = line.split()
        if c[:5] == ["name", "mean", "std", "min", "max"]:
            on = True
        elif on and len(c) == 5:
            rows[c[0]] = tuple(float(v) for v in c[1:])
    return rows


def start(params, init, mode, column):
    """Mean and std as gaitsim seeds them (io::par::seed_from_par)."""
    names = list(params)
    mean = np.array([params[n][0] for n in names])
    std = np.array([params[n][1] for n in names])
    if init:
        for line in open(init):
            c = line.split()
            if not c or c[0].startswith("#") or c[0] not in params:
                continue
            i = names.index(c[0])
            vals = [float(v) for v in c[1:]]
            mean[i] = vals[1] if column == "mean" and len(vals) > 1 else vals[0]
            if mode == "file" and len(vals) > 2:
                std[i] = vals[2]
    return names, mean, std


def evaluate(gaitsim, scenario, names, x, folder):
    os.makedirs(folder, exist_ok=True)
    par = os.path.join(folder, "x.par")
    with open(par, "w") as f:
        for n, v in zip(names, x):
            f.write(f"{n}\t{float(v)!r}\n")
    out = subprocess.run([gaitsim, "evaluate", scenario, "--par", par, "--out", folder, "--force",
                          "--output-interval", "1"], capture_output=True, text=True)
    m = re.search(r"^J (\S+) =", out.stdout, re.M)
    if out.returncode != 0 or not m:
        raise RuntimeError(f"gaitsim evaluate failed: {out.stderr}")
    return float(m.group(1))


def run_pycma(a, names, mean, std, lo, hi, seed, pool):
    es = cma.CMAEvolutionStrategy(mean, 1.0, {"popsize": a.lam, "CMA_mu": a.mu, "bounds": [lo, hi],
                                              "CMA_stds": std, "seed": seed, "verbose": -9})
    best, curve = np.inf, []
    for g in range(a.generations):
        xs = es.ask()
        folders = [os.path.join(a.work, f"pycma_s{seed}", f"c{k}") for k in range(len(xs))]
        f = list(pool.map(lambda p: evaluate(a.gaitsim, a.scenario, names, *p), zip(xs, folders)))
        es.tell(xs, f)
        best = min(best, min(f))
        curve.append(best)
    return curve


def run_gaitsim(a, seed):
    out = os.path.join(a.work, f"gaitsim_s{seed}")
    cmd = [a.gaitsim, "optimize", a.scenario, "--runs", "1", "--max-sets", "1", "--max-generations", str(a.generations),
           "--lambda", str(a.lam), "--mu", str(a.mu), "--seed", str(seed), "--init-std", a.init_std,
           "--init-mean", a.init_mean, "--threads", str(a.threads), "--quiet", "--out", out]
    if a.init:
        cmd += ["--init", a.init]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(r.stderr)
    best, curve = np.inf, []
    for row in csv.DictReader(open(os.path.join(out, "history.csv"))):
        best = min(best, float(row["best"]))
        curve.append(best)
    return curve


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("scenario")
    p.add_argument("--init", help="seeding .par (default: the scenario's means and stds)")
    p.add_argument("--init-std", choices=["file", "scenario"], default="file")
    p.add_argument("--init-mean", choices=["mean", "best"], default="mean")
    p.add_argument("--generations", type=int, default=100)
    p.add_argument("--seeds", default="1,2,3,4,5")
    p.add_argument("--lambda", dest="lam", type=int, default=16)
    p.add_argument("--mu", type=int, default=8)
    p.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    p.add_argument("--gaitsim", default=os.path.join(os.path.dirname(__file__), "..", "target", "release", "gaitsim"))
    p.add_argument("--work", default=None, help="folder for all output (default: a new temporary folder)")
    a = p.parse_args()
    a.work = a.work or tempfile.mkdtemp(prefix="pycma_side_by_side_")
    params = declared(a.gaitsim, a.scenario)
    names, mean, std = start(params, a.init, a.init_std, a.init_mean)
    lo = [params[n][2] for n in names]
    hi = [params[n][3] for n in names]
    seeds = [int(s) for s in a.seeds.split(",")]
    curves = {}
    with cf.ThreadPoolExecutor(a.threads) as pool:
        for s in seeds:
            curves[("gaitsim", s)] = run_gaitsim(a, s)
            curves[("pycma", s)] = run_pycma(a, names, mean, std, lo, hi, s, pool)
            print(f"seed {s}: gaitsim {curves[('gaitsim', s)][-1]:.4f}, pycma {curves[('pycma', s)][-1]:.4f}", flush=True)
    print(f"\nbest J by generation ({a.scenario}, init {a.init}, width {a.init_std}, lambda {a.lam}, mu {a.mu})")
    print("generation " + " ".join(f"{o + '_s' + str(s):>10}" for o in ["gaitsim", "pycma"] for s in seeds))
    step = max(1, a.generations // 10)
    for g in list(range(step - 1, a.generations, step)):
        print(f"{g + 1:>10} " + " ".join(f"{curves[(o, s)][g]:>10.4f}" for o in ["gaitsim", "pycma"] for s in seeds))
    for o in ["gaitsim", "pycma"]:
        last = [curves[(o, s)][-1] for s in seeds]
        print(f"{o}: median {np.median(last):.4f}, mean {np.mean(last):.4f}, best {min(last):.4f}, worst {max(last):.4f}")
    print(f"(output in {a.work})")


if __name__ == "__main__":
    main()
