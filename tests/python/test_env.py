"""LimbEnv: the Gymnasium API over the trial protocol."""
import numpy as np
import pytest

import limbmpc
from conftest import SHORT


def short_env(**kw):
    return limbmpc.LimbEnv(limbmpc.load_config(None, set=SHORT), **kw)


def follow(env, obs):
    """A scripted agent: each paddle follows its contact's share of the way to the waypoint."""
    m = env.links
    q, waypoint = obs[:m], obs[m:2 * m]
    J = env.model.contact_jacobian(q)
    return np.clip(J @ (waypoint - q), env.action_space.low, env.action_space.high)


def test_spaces_have_the_documented_shapes_and_bounds():
    env = short_env()
    assert env.observation_space.shape == (8,)  # 2 angles, 2 waypoint angles, 2 x 2 forces
    assert env.action_space.shape == (4,)
    np.testing.assert_array_equal(env.action_space.high, np.full(4, 0.01))
    np.testing.assert_array_equal(env.action_space.low, np.full(4, -0.01))
    np.testing.assert_array_equal(env.observation_space.high[:4], np.full(4, np.pi))
    assert np.all(np.isinf(env.observation_space.high[4:]))
    obs, info = env.reset(seed=0)
    assert obs.shape == (8,) and env.observation_space.contains(obs)
    np.testing.assert_allclose(obs[:2], [0.2, -0.1], atol=0.01)  # settled at the start pose
    a = env.action_space.sample()
    assert env.action_space.contains(a)
    obs, reward, terminated, truncated, info = env.step(a * 100)  # clipped to the step limit
    assert env.observation_space.contains(obs) and np.isfinite(reward)
    assert info["phase"] == "lift" and info["time"] > 0


def test_same_seed_same_episode():
    def episode(env, seed):
        obs, _ = env.reset(seed=seed)
        out = [obs]
        for _ in range(8):
            obs, reward, *_ = env.step(env.action_space.sample() * 0.3)
            out.append(np.append(obs, reward))
        return np.concatenate(out)
    env = short_env()
    a, b = episode(env, 7), episode(env, 7)
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(a, episode(short_env(), 7))
    assert not np.array_equal(a, episode(env, 8))  # another seed samples other actions


def test_an_episode_that_reaches_the_goal_terminates_with_success():
    env = short_env()
    obs, info = env.reset(seed=0)
    total, steps = 0.0, 0
    while True:
        obs, reward, terminated, truncated, info = env.step(follow(env, obs))
        total += reward
        steps += 1
        if terminated or truncated:
            break
    assert terminated and not truncated
    assert info["success"] and info["reached_goal"] and info["failure"] == ""
    np.testing.assert_allclose(obs[:2], [0.30, 0.05], atol=0.011)
    assert total > 0.5 and steps > 5
    with pytest.raises(RuntimeError, match="after the episode ended"):
        env.step(np.zeros(4))


def test_time_limit_truncates_and_reset_starts_afresh():
    env = short_env(time_limit=2.0)
    first, _ = env.reset(seed=1)
    done = False
    for _ in range(20):
        _, _, terminated, truncated, info = env.step(np.zeros(4))
        if terminated or truncated:
            done = True
            break
    assert done and truncated and not terminated and not info["success"]
    assert info["failure"].startswith("time limit")
    again, _ = env.reset(seed=1)
    np.testing.assert_array_equal(first, again)


def test_render_gives_an_rgb_frame():
    env = short_env(render_mode="rgb_array", width=320, height=180)
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (180, 320, 3) and frame.dtype == np.uint8
    assert frame.std() > 5  # a picture, not a blank
    assert short_env().render() is None  # render_mode None renders nothing
