"""The Gymnasium environments (issue 34): check_env, determinism, falls, vector form."""
import numpy as np
import pytest

gym = pytest.importorskip("gymnasium")

import gaitsim  # noqa: E402
from gaitsim.gym import GaitEnv, GaitVecEnv  # noqa: E402

SMOKE = "scenarios/smoke.yaml"


@pytest.fixture(scope="module")
def smoke(root):
    return gaitsim.load_scenario(root / SMOKE)


def test_check_env_passes(smoke):
    from gymnasium.utils.env_checker import check_env

    check_env(GaitEnv(smoke, init_noise=0.5), skip_render_check=True)


def episode(env, seed, actions):
    obs, _ = env.reset(seed=seed)
    out = [obs.copy()]
    rewards = []
    for a in actions:
        obs, r, term, trunc, info = env.step(a)
        out.append(obs.copy())
        rewards.append(r)
        if term or trunc:
            break
    return np.array(out), np.array(rewards), info


def test_same_seed_and_actions_give_the_same_episode(smoke):
    rng = np.random.default_rng(0)
    actions = rng.uniform(0.01, 0.5, (300, len(smoke.muscles)))
    env = GaitEnv(smoke, init_noise=0.5)
    a = episode(env, 7, actions)
    b = episode(GaitEnv(smoke, init_noise=0.5), 7, actions)
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
    c = episode(env, 8, actions)
    assert not np.array_equal(a[0][0], c[0][0]), "another seed, another start"


def test_a_second_reset_to_the_same_start_repeats_the_episode(smoke):
    # without init noise a reset clones the rollout the first reset built (its initial
    # state search is skipped): the episode must be the one a new environment gives
    rng = np.random.default_rng(1)
    actions = rng.uniform(0.01, 0.5, (200, len(smoke.muscles)))
    env = GaitEnv(smoke)
    first = episode(env, 0, actions)
    again = episode(env, 0, actions)
    fresh = episode(GaitEnv(smoke), 0, actions)
    for a, b in [(first, again), (first, fresh)]:
        assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])


def test_a_fall_ends_the_episode(smoke):
    env = GaitEnv(smoke)
    obs, rewards, info = episode(env, 0, np.zeros((int(smoke.duration / smoke.control_step) + 10, len(smoke.muscles))))
    ep = info["episode"]
    assert ep["fell"] and ep["duration_s"] < smoke.duration
    assert len(rewards) < smoke.duration / smoke.control_step
    with pytest.raises(RuntimeError, match="call reset"):
        env.step(np.zeros(len(smoke.muscles)))


def test_observation_order_and_bad_actions(smoke):
    env = GaitEnv(smoke)
    obs, _ = env.reset()
    n, m = len(smoke.coordinates), len(smoke.muscles)
    assert env.obs_names[:n] == smoke.coordinates and env.obs_names[n] == smoke.coordinates[0] + "_u"
    assert env.obs_names[2 * n] == smoke.muscles[0] + ".activation" and env.obs_names[-4:] == ["grf_r.x", "grf_r.y", "grf_l.x", "grf_l.y"]
    assert obs.shape == (2 * n + 2 * m + 4,)
    with pytest.raises(ValueError, match="action: field `shape`: 3 excitations given"):
        env.step(np.zeros(3))
    with pytest.raises(ValueError, match=r"action: field `\[2\]`: excitation NaN is not a finite number"):
        env.step(np.where(np.arange(m) == 2, np.nan, 0.1))


def test_the_vector_form_steps_as_the_single_one(smoke):
    rng = np.random.default_rng(1)
    m = len(smoke.muscles)
    actions = rng.uniform(0.01, 0.6, (120, m))
    obs1, rew1, _ = episode(GaitEnv(smoke), 0, actions)
    for threads in (1, 2):
        venv = GaitVecEnv(smoke, 3, threads=threads)
        obs, _ = venv.reset(seed=0)
        assert np.array_equal(obs[1], obs1[0])
        for t in range(len(rew1)):
            obs, rew, term, trunc, info = venv.step(np.tile(actions[t], (3, 1)))
            assert np.array_equal(obs[2], obs1[t + 1]) and rew[0] == rew1[t]
            if term[0] or trunc[0]:
                break
