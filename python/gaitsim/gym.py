"""Gymnasium environments over gaitsim rollouts (docs/python.md, "Gymnasium").

``GaitEnv(scenario)``: one rollout of the scenario; an action is the model's excitations
(one per muscle, ``scenario.muscles`` order) for one control step, held to
[minimum_excitation, 1]. The scenario's reflex controller still samples its sensors and
runs the leg state machine (foot strikes, the episode's J), but its excitations are
replaced by the action's.

Observation (float64, ``obs_names``): the coordinates (``scenario.coordinates``), their
speeds, each muscle's activation, each muscle's fiber length, and the ground reaction of
the right and left foot (x, y, N) at the last evaluated state.

Reward of a control step of length dt, at mean forward speed v of the centre of mass and
metabolic power P (the library's, at the step's first evaluated state), for body mass m,
scenario duration T and the objective's speed band [v_min, v_max] and weights:

    r = reward_scale * dt / T * (w_speed * max(0, 1 - out_of_range(v, v_min, v_max))
                                 - w_cot * P / (m * max(v, 0.1)))

Summed over a full episode, the first part is w_speed * (1 - J_speed) for steps walked in
the band (J's speed term counts each step so), the second the time-averaged per-step cost
of transport. A fall (or a diverged state) terminates the episode and forfeits the rest;
reaching the scenario's duration truncates it. The episode's J and terms, as
``gaitsim evaluate`` reports them, are in ``info["episode"]`` at its end.
"""
from __future__ import annotations

import json
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from . import Scenario, _gaitsim, load_scenario

__all__ = ["GaitEnv", "GaitVecEnv"]


def _scenario(scenario: Scenario | str) -> Scenario:
    return scenario if isinstance(scenario, Scenario) else load_scenario(scenario)


class _Start:
    """The parameter vector each episode starts from: ``x``, a .par file's values or the
    means, with ``init_noise`` times the declared std of Gaussian noise (held to the
    declared range) drawn from the environment's generator."""

    def __init__(self, sc: Scenario, x, par, init_noise: float):
        p = sc.parameters()
        self.lo, self.hi, self.std = p["min"], p["max"], p["std"]
        if x is not None:
            self.x0 = np.ascontiguousarray(x, dtype=np.float64)
        elif par is not None:
            self.x0 = sc.values_from_par(par)
        else:
            self.x0 = np.ascontiguousarray(p["mean"], dtype=np.float64)
        if not (np.isfinite(init_noise) and init_noise >= 0):
            raise ValueError(f"init_noise: must be a non-negative number, got {init_noise}")
        self.noise = float(init_noise)

    def draw(self, rng: np.random.Generator) -> np.ndarray:
        if self.noise == 0.0:
            return self.x0
        return np.clip(self.x0 + self.noise * self.std * rng.standard_normal(len(self.x0)), self.lo, self.hi)


class GaitEnv(gym.Env):
    """One gaitsim rollout as a Gymnasium environment (see the module's docstring).

    ``copy_obs=False`` returns the same observation array every step, updated in place
    (the fastest form; copy it to keep it)."""

    metadata = {"render_modes": []}

    def __init__(self, scenario: Scenario | str, *, x=None, par=None, init_noise: float = 0.0, reward_scale: float = 1.0,
                 copy_obs: bool = True):
        self.scenario = _scenario(scenario)
        self._core = _gaitsim.EnvCore(self.scenario._inner, float(reward_scale))
        self._start = _Start(self.scenario, x, par, init_noise)
        n = self._core.obs_dim
        self.obs_names: list[str] = self._core.obs_names
        self.observation_space = spaces.Box(-np.inf, np.inf, shape=(n,), dtype=np.float64)
        self.action_space = spaces.Box(self.scenario.minimum_excitation, 1.0, shape=(len(self.scenario.muscles),),
                                       dtype=np.float64)
        self._obs = np.zeros(n)
        self._copy = copy_obs

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        self._core.reset(self._obs, self._start.draw(self.np_random))
        return (self._obs.copy() if self._copy else self._obs), {}

    def step(self, action):
        a = action if type(action) is np.ndarray and action.dtype == np.float64 else np.asarray(action, dtype=np.float64)
        reward, terminated, truncated = self._core.step(a, self._obs)
        info = {"episode": json.loads(self._core.summary())} if terminated or truncated else {}
        return (self._obs.copy() if self._copy else self._obs), reward, terminated, truncated, info


class GaitVecEnv(gym.vector.VectorEnv):
    """``num_envs`` gaitsim rollouts stepped in one call, on ``threads`` workers with the
    GIL released (same observation, action and reward as ``GaitEnv``). An environment
    that ended is reset at the next ``step`` (Gymnasium's next-step autoreset: that step
    returns its first observation and reward 0, its action unused). ``copy=False``
    returns the same arrays every step, updated in place."""

    metadata = {"render_modes": [], "autoreset_mode": getattr(gym.vector, "AutoresetMode", None) and
                gym.vector.AutoresetMode.NEXT_STEP}

    def __init__(self, scenario: Scenario | str, num_envs: int, *, threads: int = 1, x=None, par=None,
                 init_noise: float = 0.0, reward_scale: float = 1.0, copy: bool = True):
        self.scenario = _scenario(scenario)
        self._core = _gaitsim.VecEnvCore(self.scenario._inner, int(num_envs), int(threads), float(reward_scale))
        self._start = _Start(self.scenario, x, par, init_noise)
        self.num_envs = int(num_envs)
        n, m = self._core.obs_dim, len(self.scenario.muscles)
        self.single_observation_space = spaces.Box(-np.inf, np.inf, shape=(n,), dtype=np.float64)
        self.single_action_space = spaces.Box(self.scenario.minimum_excitation, 1.0, shape=(m,), dtype=np.float64)
        self.observation_space = gym.vector.utils.batch_space(self.single_observation_space, self.num_envs)
        self.action_space = gym.vector.utils.batch_space(self.single_action_space, self.num_envs)
        self._obs = np.zeros((self.num_envs, n))
        self._rew = np.zeros(self.num_envs)
        self._term = np.zeros(self.num_envs, dtype=bool)
        self._trunc = np.zeros(self.num_envs, dtype=bool)
        self._reset = np.zeros(self.num_envs, dtype=bool)
        self._copy = copy

    def _draw(self, which) -> None:
        if self._start.noise > 0.0:
            for i in which:
                self._core.set_x(int(i), self._start.draw(self.np_random))

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        if seed is not None:
            self._np_random, self._np_random_seed = gym.utils.seeding.np_random(seed)
        self._draw(range(self.num_envs))
        if self._start.noise == 0.0:
            for i in range(self.num_envs):
                self._core.set_x(i, self._start.x0)
        self._core.reset(self._obs)
        return (self._obs.copy() if self._copy else self._obs), {}

    def step(self, actions):
        a = np.ascontiguousarray(actions, dtype=np.float64)
        self._core.step(a, self._obs, self._rew, self._term, self._trunc, self._reset)
        done = self._term | self._trunc
        if done.any():
            # the parameter vectors of the resets at the next step
            self._draw(np.flatnonzero(done))
        out = (self._obs, self._rew, self._term, self._trunc)
        if self._copy:
            out = tuple(o.copy() for o in out)
        return (*out, {"autoreset": self._reset.copy()} if self._reset.any() else {})

    def episode_summary(self, i: int) -> dict[str, Any]:
        """Environment ``i``'s episode so far, as ``gaitsim evaluate`` reports a rollout."""
        return json.loads(self._core.summary(i))
