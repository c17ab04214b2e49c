"""gaitsim from Python: predictive gait simulation (planar musculoskeletal model, reflex
controller, CMA-ES). The same library as the ``gaitsim`` command line: every rollout,
parameter file, optimization and analysis goes through its code (docs/python.md).

    >>> import gaitsim
    >>> sc = gaitsim.load_scenario("scenarios/smoke.yaml")
    >>> r = sc.evaluate()                     # the parameter means
    >>> r.J, r.fell, r.speed
    >>> b = sc.evaluate_batch(X)              # X: n x d, in parallel, GIL released
"""
from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from typing import Any, Callable, Mapping, Sequence

import numpy as np

from . import _gaitsim

__all__ = ["load_scenario", "Scenario", "Result", "BatchResult", "optimize", "analyze", "VERSION"]

VERSION: str = _gaitsim.VERSION

PathLike = str | os.PathLike


@dataclass
class Result:
    """One rollout: J, every objective term, and the gait's numbers, as summary.yaml
    reports them (``summary`` holds that file's content), and the trajectory: the columns
    of ``gaitsim evaluate``'s trajectory.csv, a dict of numpy arrays (``trajectory_frame()``
    gives a pandas DataFrame when pandas is installed)."""

    J: float
    terms: dict[str, float]
    fell: bool
    fall_time: float | None
    duration: float
    distance: float
    speed: float
    steps: int
    summary: dict[str, Any]
    trajectory: dict[str, np.ndarray] = field(repr=False, default_factory=dict)

    def trajectory_frame(self):
        """The trajectory as a pandas DataFrame (pandas must be installed)."""
        import pandas as pd

        return pd.DataFrame(self.trajectory)


@dataclass
class BatchResult:
    """Rollouts of ``evaluate_batch``: one entry per row of X in every array."""

    J: np.ndarray
    fell: np.ndarray
    duration: np.ndarray
    distance: np.ndarray
    speed: np.ndarray
    steps: np.ndarray
    terms: dict[str, np.ndarray]

    def __len__(self) -> int:
        return len(self.J)


def _result(summary_json: str, header: Sequence[str], data: np.ndarray) -> Result:
    s = json.loads(summary_json)
    o = s["objective"]
    terms = {k: v["value"] for k, v in o.items() if isinstance(v, dict) and "value" in v}
    traj: dict[str, np.ndarray] = {}
    if len(data):
        table = data.reshape(-1, len(header))
        traj = {name: table[:, i].copy() for i, name in enumerate(header)}
    return Result(J=o["J"], terms=terms, fell=s["fell"], fall_time=s.get("fall_time_s"), duration=s["duration_s"],
                  distance=s["distance_m"], speed=s["speed_m_s"], steps=s["steps"], summary=s, trajectory=traj)


class Scenario:
    """A loaded scenario (YAML or SCONE .scone file). Build with ``load_scenario``."""

    def __init__(self, inner: _gaitsim.Scenario):
        self._inner = inner

    # -- description
    @property
    def name(self) -> str:
        return self._inner.name

    @property
    def file(self) -> str:
        """The scenario file it was loaded from."""
        return self._inner.file

    @property
    def derived(self) -> bool:
        """True when ``set`` or ``with_deficit`` changed it (``derived_text`` is the scenario
        file that would say so)."""
        return self._inner.derived_text is not None

    @property
    def derived_text(self) -> str | None:
        return self._inner.derived_text

    @property
    def muscles(self) -> list[str]:
        return self._inner.muscles

    @property
    def coordinates(self) -> list[str]:
        return self._inner.coordinates

    @property
    def duration(self) -> float:
        return self._inner.duration

    @property
    def control_step(self) -> float:
        return self._inner.control_step

    @property
    def minimum_excitation(self) -> float:
        return self._inner.minimum_excitation

    @property
    def terms(self) -> list[str]:
        """The objective terms J reports, in order."""
        return self._inner.terms

    def parameters(self) -> dict[str, Any]:
        """The free parameters: ``names`` (list) and ``mean``, ``std``, ``min``, ``max``
        (arrays), in the order of every parameter vector."""
        return self._inner.parameters()

    def __len__(self) -> int:
        return len(self._inner.parameters()["names"])

    def __repr__(self) -> str:
        return repr(self._inner)

    # -- changes
    def set(self, key: str, value: float | int | str | bool | list | None) -> None:
        """Set a property in place, as SconePy's ``Scenario.set``: ``simulation.duration``,
        ``simulation.integrator``, ``simulation.step``, ``simulation.accuracy``,
        ``simulation.control_step``, ``simulation.measure_step``, ``simulation.fall_height``,
        and any dotted key under ``objective.``, ``controller.`` or ``optimizer.``
        (``objective.speed.min``, ``controller.symmetric``, ``optimizer.runs``; a list item
        by its index). The scenario is loaded again through the library with the changed section, so
        every check and message is the scenario file's."""
        self._inner.set(key, value)

    def with_deficit(self, muscle: str, weakness: float | None = None, *, side: str | None = None,
                     max_isometric_force: float | None = None, optimal_fiber_length: float | None = None,
                     tendon_slack_length: float | None = None) -> "Scenario":
        """A new scenario with one more ``deficits:`` entry. ``weakness`` w scales the
        maximum isometric force by 1 - w (0.6: 60 % weaker); ``side`` is both (default),
        right or left for a name without _r/_l; the factors are as in a scenario file."""
        return Scenario(self._inner.with_deficit(muscle, weakness, side=side, max_isometric_force=max_isometric_force,
                                                 optimal_fiber_length=optimal_fiber_length,
                                                 tendon_slack_length=tendon_slack_length))

    # -- rollouts
    def values_from_par(self, path: PathLike) -> np.ndarray:
        """A .par file's best values for this scenario's free parameters (declared means
        for those it does not name), as ``gaitsim evaluate --par`` reads them."""
        return _gaitsim.values_from_par(self._inner, os.fspath(path))

    def evaluate(self, x: np.ndarray | Sequence[float] | PathLike | None = None, *, trajectory: bool = True,
                 output_interval: float = 0.01) -> Result:
        """One rollout of parameter vector ``x`` (None: the declared means; a path: a .par
        file's best values). The trajectory has a row every ``output_interval`` s."""
        par = None
        if x is None:
            xs = self.parameters()["mean"]
        elif isinstance(x, (str, os.PathLike)):
            par = os.fspath(x)
            xs = self.values_from_par(par)
        else:
            xs = np.ascontiguousarray(x, dtype=np.float64)
            if xs.ndim != 1:
                raise ValueError(f"x: field `shape`: {xs.shape} given; expected ({len(self)},)")
        s, header, data = _gaitsim.evaluate(self._inner, xs, output_interval, par, trajectory)
        return _result(s, header, data)

    def evaluate_batch(self, X: np.ndarray | Sequence[Sequence[float]], *, threads: int | None = None) -> BatchResult:
        """Rollouts of the rows of ``X`` (n x d) in parallel on ``threads`` workers (None:
        every core) with the GIL released. The results do not depend on the thread count."""
        X = np.ascontiguousarray(X, dtype=np.float64)
        if X.ndim != 2:
            raise ValueError(f"X: field `shape`: {X.shape} given; expected (n, {len(self)})")
        d = _gaitsim.evaluate_batch(self._inner, X, threads)
        return BatchResult(J=d["J"], fell=d["fell"], duration=d["duration"], distance=d["distance"], speed=d["speed"],
                           steps=d["steps"], terms=d["terms"])


def load_scenario(path: PathLike) -> Scenario:
    """Load a scenario: one of our YAML files or a SCONE .scone file (as ``gaitsim check``)."""
    return Scenario(_gaitsim.load_scenario(os.fspath(path)))


def _flag(args: list[str], name: str, value: Any) -> None:
    if value is not None:
        args += [name, os.fspath(value) if isinstance(value, os.PathLike) else str(value)]


def optimize(scenario: Scenario | PathLike | None = None, *, init: PathLike | None = None, init_std: str | None = None,
             init_mean: str | None = None, runs: int | None = None, max_generations: int | None = None,
             max_sets: int | None = None, lambda_: int | None = None, mu: int | None = None, threads: int | None = None,
             seed: int | None = None, out: PathLike | None = None, resume: PathLike | None = None,
             progress: Callable[[dict[str, Any]], Any] | None = None) -> dict[str, Any]:
    """``gaitsim optimize`` (docs/optimization.md) with the same options, result folder and
    checkpoints. ``progress`` is called after every generation with a dict (set,
    generation, position, length, best_J, line). Ctrl-C, or an exception raised by
    ``progress``, stops it after that generation's checkpoint (``resume=`` continues it)
    and is raised again. Returns the result folder, best J, best.par and its rollout."""
    args: list[str] = []
    if scenario is not None:
        if isinstance(scenario, Scenario):
            if scenario.derived:
                raise ValueError(f"{scenario.file}: field `scenario`: a scenario changed in Python (set, with_deficit) is not "
                                 "a file the result folder can record; write derived_text into a scenario file and optimize that")
            scenario = scenario.file
        args.append(os.fspath(scenario))
    for name, value in [("--init", init), ("--init-std", init_std), ("--init-mean", init_mean), ("--runs", runs),
                        ("--max-generations", max_generations), ("--max-sets", max_sets), ("--lambda", lambda_),
                        ("--mu", mu), ("--threads", threads), ("--seed", seed), ("--out", out), ("--resume", resume)]:
        _flag(args, name, value)
    args.append("--quiet")
    r = json.loads(_gaitsim.optimize(args, progress))
    return r


def analyze(result: PathLike, *, out: PathLike | None = None, reference: str | None = None, hip_offset: float | None = None,
            grf_threshold: float | None = None, force: bool = False) -> dict[str, Any]:
    """``gaitsim analyze RESULT`` (docs/analysis.md): writes its files (report.html, figures,
    curves.csv, ...) into ``out`` (default RESULT/analysis) and returns analysis.json."""
    args = [os.fspath(result)]
    _flag(args, "--out", out)
    _flag(args, "--reference", reference)
    _flag(args, "--hip-offset", hip_offset)
    _flag(args, "--grf-threshold", grf_threshold)
    if force:
        args.append("--force")
    _gaitsim.analyze(args)
    folder = os.fspath(out) if out is not None else os.path.join(os.fspath(result), "analysis")
    with open(os.path.join(folder, "analysis.json"), encoding="utf-8") as f:
        return json.load(f)
