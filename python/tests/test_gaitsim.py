"""The Python package against the command line (issue 34): same J bit for bit, same error
messages, batch evaluation independent of the thread count, pycma improving J."""
import re

import numpy as np
import pytest

import gaitsim

SMOKE = "scenarios/smoke.yaml"
PAR = "scenarios/ong2019/init/healthy.par"


@pytest.fixture(scope="module")
def smoke(root):
    return gaitsim.load_scenario(root / SMOKE)


def summary_J(path):
    text = path.read_text()
    m = re.search(r"^\s+J: (\S+)$", text, re.M)
    assert m, text
    return float(m.group(1))


def cli_error(cli, *args):
    p = cli(*args, check=False)
    assert p.returncode != 0
    line = [l for l in p.stderr.splitlines() if l.startswith("error: ")][-1]
    return line[len("error: "):]


def test_evaluate_of_a_par_gives_the_cli_J_bit_for_bit(root, smoke, cli, tmp_path):
    cli("evaluate", SMOKE, "--par", PAR, "--out", tmp_path / "e")
    want = summary_J(tmp_path / "e" / "summary.yaml")
    r = smoke.evaluate(root / PAR)
    assert r.J == want
    # and the trajectory is the CLI's trajectory.csv
    cols = (tmp_path / "e" / "trajectory.csv").read_text().splitlines()
    header = cols[0].split(",")
    assert list(r.trajectory) == header
    last = [float(v) for v in cols[-1].split(",")]
    assert [r.trajectory[h][-1] for h in header] == last


def test_parameters_and_means(smoke):
    p = smoke.parameters()
    d = len(p["names"])
    assert d == len(smoke) > 0
    for k in ("mean", "std", "min", "max"):
        assert p[k].shape == (d,)
    assert np.all(p["min"] <= p["mean"]) and np.all(p["mean"] <= p["max"])
    assert smoke.evaluate(trajectory=False).J == smoke.evaluate(p["mean"], trajectory=False).J


def test_evaluate_batch_is_the_same_at_any_thread_count(smoke):
    p = smoke.parameters()
    rng = np.random.default_rng(3)
    X = np.clip(p["mean"] + 0.5 * p["std"] * rng.standard_normal((6, len(smoke))), p["min"], p["max"])
    one = smoke.evaluate_batch(X, threads=1)
    two = smoke.evaluate_batch(X, threads=2)
    assert np.array_equal(one.J, two.J) and np.array_equal(one.distance, two.distance)
    assert len(set(one.J)) > 1, "different parameters, different rollouts"
    assert one.J[2] == smoke.evaluate(X[2], trajectory=False).J
    assert set(one.terms) == set(smoke.terms)


def test_pycma_over_evaluate_batch_improves_J_within_10_generations(smoke):
    cma = pytest.importorskip("cma")
    p = smoke.parameters()
    x0 = p["mean"]
    J0 = smoke.evaluate(x0, trajectory=False).J
    # search in units of the declared std, held to the declared range
    es = cma.CMAEvolutionStrategy(np.zeros(len(x0)), 0.5, {"popsize": 12, "seed": 5, "verbose": -9,
                                                            "bounds": [list((p["min"] - x0) / p["std"]), list((p["max"] - x0) / p["std"])]})
    best = J0
    for _ in range(10):
        Z = np.array(es.ask())
        J = smoke.evaluate_batch(np.clip(x0 + Z * p["std"], p["min"], p["max"]), threads=2).J
        es.tell(list(Z), list(J))
        best = min(best, J.min())
    assert best < J0, (best, J0)


def test_a_bad_par_raises_the_cli_message(root, smoke, cli, tmp_path):
    bad = tmp_path / "bad.par"
    name = smoke.parameters()["names"][0]
    bad.write_text(f"{name} 1e9 0 1\n")
    want = cli_error(cli, "evaluate", SMOKE, "--par", bad, "--out", tmp_path / "e")
    with pytest.raises(ValueError) as e:
        smoke.evaluate(bad)
    assert str(e.value) == want
    assert "lies outside the declared range" in want
    foreign = tmp_path / "foreign.par"
    foreign.write_text("no_such_parameter 1 1 0.1\n")
    want = cli_error(cli, "evaluate", SMOKE, "--par", foreign, "--out", tmp_path / "e")
    with pytest.raises(ValueError) as e:
        smoke.evaluate(foreign)
    assert str(e.value) == want


def test_a_bad_scenario_raises_the_cli_message(root, cli, tmp_path):
    missing = tmp_path / "missing.yaml"
    with pytest.raises(ValueError) as e:
        gaitsim.load_scenario(missing)
    assert str(e.value) == cli_error(cli, "check", missing)
    broken = tmp_path / "broken.yaml"
    broken.write_text((root / SMOKE).read_text().replace("duration: 2", "duration: -2").replace("../models", str(root / "models"))
                      .replace("ong2019/", str(root / "scenarios" / "ong2019") + "/"))
    with pytest.raises(ValueError) as e:
        gaitsim.load_scenario(broken)
    assert str(e.value) == cli_error(cli, "check", broken)
    assert "simulation.duration" in str(e.value)


def test_bad_arrays_and_properties_raise(smoke):
    d = len(smoke)
    with pytest.raises(ValueError, match=r"X: field `shape`: \(3, 2\) given; expected \(n, %d\)" % d):
        smoke.evaluate_batch(np.zeros((3, 2)))
    X = np.tile(smoke.parameters()["mean"], (2, 1))
    X[1, 4] = np.nan
    name = smoke.parameters()["names"][4]
    with pytest.raises(ValueError, match=re.escape(f"X[1]: field `{name}`: value NaN is not a finite number")):
        smoke.evaluate_batch(X)
    with pytest.raises(ValueError, match="field `shape`"):
        smoke.evaluate(np.zeros(d + 1))
    with pytest.raises(ValueError, match="field `simulation.nope`: not a property that can be set"):
        smoke.set("simulation.nope", 1)
    with pytest.raises(ValueError, match=r"--threads"):
        smoke.evaluate_batch(X[:1], threads=0)


def test_set_and_with_deficit_go_through_the_scenario_file(root):
    sc = gaitsim.load_scenario(root / SMOKE)
    full = sc.evaluate(trajectory=False)
    # the derived file restates the simulation section: unchanged, the same rollout
    same = gaitsim.load_scenario(root / SMOKE)
    same.set("simulation.duration", 2)
    assert same.derived and same.evaluate(trajectory=False).J == full.J
    sc.set("simulation.duration", 0.5)
    assert sc.duration == 0.5 and sc.derived
    short = sc.evaluate(trajectory=False)
    assert short.duration <= 0.5 + 1e-12 < full.duration
    with pytest.raises(ValueError, match="field `simulation.duration`: must be within"):
        sc.set("simulation.duration", -1)
    weak = sc.with_deficit("soleus", 0.8, side="right")
    assert weak.evaluate(trajectory=False).J != short.J
    with pytest.raises(ValueError, match=r"deficits\[1\]\.max_isometric_force`: factor 20 is outside"):
        weak.with_deficit("gastroc", max_isometric_force=20)
    with pytest.raises(ValueError, match="a scenario changed in Python"):
        gaitsim.optimize(weak, out="never")


def test_set_reaches_objective_controller_and_optimizer_keys(root, cli, tmp_path):
    sc = gaitsim.load_scenario(root / SMOKE)
    before = sc.evaluate(trajectory=False)
    sc.set("objective.speed.min", 1.4)
    sc.set("objective.speed.weight", 20000)
    changed = sc.evaluate(trajectory=False)
    assert changed.J != before.J
    # the derived file, written out, is the scenario the CLI evaluates: the same J bit for bit
    text = sc.derived_text.replace('base: "smoke.yaml"', f'base: "{root / "scenarios" / "smoke.yaml"}"')
    (tmp_path / "derived.yaml").write_text(text)
    cli("evaluate", tmp_path / "derived.yaml", "--out", tmp_path / "e")
    assert summary_J(tmp_path / "e" / "summary.yaml") == changed.J
    # a controller key (beside its include) and an optimizer key
    per_leg = gaitsim.load_scenario(root / SMOKE)
    per_leg.set("controller.symmetric", False)
    assert len(per_leg) > len(sc)
    per_leg.set("optimizer.runs", 2)
    assert '"runs": 2' in per_leg.derived_text
    with pytest.raises(ValueError, match=re.escape("field `optimizer.runs`: must be within [1, 1000], not 0")):
        per_leg.set("optimizer.runs", 0)
    with pytest.raises(ValueError, match=r"field `objective.nope.weight`: `nope` is not in objective; it holds speed"):
        per_leg.set("objective.nope.weight", 1)


def test_optimize_writes_the_cli_files(root, cli, tmp_path):
    seen = []
    r = gaitsim.optimize(root / SMOKE, max_generations=2, runs=1, lambda_=4, mu=2, threads=2, out=tmp_path / "o",
                         progress=seen.append)
    assert [g["generation"] for g in seen] == [1, 2]
    assert r["finished"] and (tmp_path / "o" / "best.par").exists() and (tmp_path / "o" / "checkpoint.yaml").exists()
    assert r["best_J"] == seen[-1]["best_J"] == min(g["best_J"] for g in seen)
    with pytest.raises(ValueError) as e:
        gaitsim.optimize(root / SMOKE, max_generations=2, out=tmp_path / "o")
    assert str(e.value) == cli_error(cli, "optimize", SMOKE, "--max-generations", 2, "--out", tmp_path / "o")
    # two generations of the smoke scenario do not walk: the CLI's refusal, word for word
    with pytest.raises(ValueError) as e:
        gaitsim.analyze(tmp_path / "o", out=tmp_path / "a1")
    assert str(e.value) == cli_error(cli, "analyze", tmp_path / "o", "--out", tmp_path / "a1")


def test_analyze_returns_analysis_json(root, cli, tmp_path):
    cli("evaluate", "scenarios/ong2019/healthy_self_selected.yaml", "--par", PAR, "--out", tmp_path / "e")
    a = gaitsim.analyze(tmp_path / "e")
    assert (tmp_path / "e" / "analysis" / "report.html").exists()
    import json
    assert a == json.loads((tmp_path / "e" / "analysis" / "analysis.json").read_text())
    assert a


def test_a_progress_exception_stops_after_the_checkpoint(root, tmp_path):
    def stop(g):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        gaitsim.optimize(root / SMOKE, max_generations=3, runs=1, lambda_=4, mu=2, out=tmp_path / "s", progress=stop)
    assert (tmp_path / "s" / "checkpoint.yaml").exists()
    r = gaitsim.optimize(resume=tmp_path / "s")
    assert r["finished"]
