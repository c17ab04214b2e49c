"""Speed of the Python package next to `gaitsim bench --scenario` (docs/python.md).

    python python/benchmarks/bench.py [--scenario S] [--par P] [--threads 1,2] [--repeats 5]

Runs, back to back: the CLI's closed-loop bench; evaluate_batch on the same scenario,
parameters and batch (16 x threads identical rollouts, median of the repeats); GaitEnv.step
on one thread; GaitVecEnv at each thread count. Prints one line per measurement.
"""
import argparse
import os
import re
import subprocess
import sys
import time

import numpy as np

import gaitsim
from gaitsim.gym import GaitEnv, GaitVecEnv

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def cli_bench(exe, scenario, par, threads, repeats):
    out = subprocess.run([exe, "bench", "--scenario", scenario, "--par", par, "--threads", ",".join(map(str, threads)),
                          "--repeats", str(repeats)], cwd=ROOT, capture_output=True, text=True, check=True).stdout
    rates = {}
    for m in re.finditer(r"threads (\d+): ([\d.]+) rollouts/s, ([\d.]+) us/step/thread", out):
        rates[int(m.group(1))] = (float(m.group(2)), float(m.group(3)))
    return rates


def batch_rate(sc, x, t, repeats):
    X = np.tile(x, (16 * t, 1))
    walls = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        sc.evaluate_batch(X, threads=t)
        walls.append(time.perf_counter() - t0)
    return 16 * t / sorted(walls)[len(walls) // 2], 16 * t / min(walls)


def env_rate(sc, par, steps):
    env = GaitEnv(sc, par=par, copy_obs=False)
    rng = np.random.default_rng(0)
    actions = rng.uniform(0.01, 0.3, (1000, len(sc.muscles)))
    env.reset(seed=0)
    done, n, wall = 0, 0, 0.0
    while n < steps:
        t0 = time.perf_counter()
        for k in range(1000):
            _, _, term, trunc, _ = env.step(actions[k])
            if term or trunc:
                break
        wall += time.perf_counter() - t0
        n += k + 1
        if term or trunc:
            env.reset()
            done += 1
    return n / wall


def vec_rate(sc, par, n_envs, threads, steps):
    venv = GaitVecEnv(sc, n_envs, threads=threads, par=par, copy=False)
    venv.reset(seed=0)
    rng = np.random.default_rng(0)
    actions = rng.uniform(0.01, 0.3, (n_envs, len(sc.muscles)))
    calls = max(1, steps // n_envs)
    t0 = time.perf_counter()
    for _ in range(calls):
        venv.step(actions)
    return calls * n_envs / (time.perf_counter() - t0)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenario", default="scenarios/smoke.yaml")
    ap.add_argument("--par", default="scenarios/ong2019/init/healthy.par")
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--env-steps", type=int, default=200_000)
    ap.add_argument("--gaitsim", default=os.environ.get("GAITSIM_BIN", os.path.join(ROOT, "target", "release", "gaitsim")))
    a = ap.parse_args()
    threads = [int(t) for t in a.threads.split(",")]
    sc = gaitsim.load_scenario(os.path.join(ROOT, a.scenario))
    par = os.path.join(ROOT, a.par)
    x = sc.values_from_par(par)
    per_ctrl = round(sc.control_step / (sc.duration / max(1, round(sc.duration / sc.control_step))))
    print(f"machine: {os.cpu_count()} cores; scenario {a.scenario}, {a.par}; control step {sc.control_step} s")
    cli = cli_bench(a.gaitsim, a.scenario, a.par, threads, a.repeats)
    for t in threads:
        med, fast = batch_rate(sc, x, t, a.repeats)
        c = cli[t][0]
        print(f"threads {t}: evaluate_batch {med:.1f} rollouts/s (fastest {fast:.1f}); gaitsim bench {c:.1f} rollouts/s; "
              f"ratio {med / c:.3f}")
    cli_steps = 1e6 / cli[1][1]
    e = env_rate(sc, par, a.env_steps)
    print(f"GaitEnv.step, 1 thread: {e:,.0f} steps/s (CLI integration steps per thread {cli_steps:,.0f}/s)")
    for t in threads:
        v = vec_rate(sc, par, 64, t, a.env_steps)
        print(f"GaitVecEnv 64 envs, {t} threads: {v:,.0f} steps/s, {v / t:,.0f} per thread "
              f"({v / t / cli_steps:.2f} of the CLI's per-thread step rate)")


if __name__ == "__main__":
    sys.exit(main())
