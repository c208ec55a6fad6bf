"""LimbEnv: the trial protocol as a Gymnasium-style environment.

One step is one control period (1/controller.rate_hz s of physics at the
scene's timestep). The agent replaces the controller: its action is the
change of every paddle's impedance equilibrium, x and z per paddle (m),
clipped to the step limit (controller.limits.step, Eq. 11). The
observation is [q (one angle per link, rad), active waypoint (one per link,
rad), paddle forces on the limb (x, z per paddle, N)]. docs/python.md
documents the reward and the episode's end.
"""
import math

from . import _core
from .api import _as_config


class Box:
    """A box of float64 vectors (gymnasium.spaces.Box's low, high, shape,
    dtype, sample(), seed(), contains()), used when gymnasium is not importable."""

    def __init__(self, low, high, shape, dtype="float64", seed=None):
        import numpy as np
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        self.np_random = np.random.default_rng(seed)

    def seed(self, seed=None):
        import numpy as np
        self.np_random = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        """Uniform within finite bounds; normal where a bound is infinite."""
        import numpy as np
        low, high = self.low, self.high
        finite = np.isfinite(low) & np.isfinite(high)
        out = self.np_random.normal(size=self.shape)
        u = self.np_random.uniform(size=self.shape)
        out = np.where(finite, low + u * (high - low), out)
        return out.astype(self.dtype)

    def contains(self, x):
        import numpy as np
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


def _box(low, high, shape):
    import numpy as np
    try:
        import gymnasium.spaces
        return gymnasium.spaces.Box(low=np.asarray(low, dtype=np.float64), high=np.asarray(high, dtype=np.float64),
                                    shape=shape, dtype=np.float64)
    except ImportError:
        return Box(low, high, shape)


class LimbEnv:
    """The lift (episode="lift", the default) or the whole lift-hold-lower
    trial (episode="trial") of a config, with the agent as its controller.

    reset(seed) places the paddles and settles the limb at the start pose (as
    a trial does) and returns the first control instant's observation;
    step(action) -> (observation, reward, terminated, truncated, info).
    Terminated: the protocol ended (lift: the goal reached, or a failure);
    truncated: its time cap (cap_factor x the allowed time), or time_limit s
    of trial time. info["success"] and info["failure"] say how it ended.
    render() (render_mode="rgb_array") -> height x width x 3 uint8, drawn by
    `limbmpc video`'s renderer (EGL off-screen)."""

    metadata = {"render_modes": ["rgb_array"]}

    def __init__(self, config=None, render_mode=None, episode="lift", time_limit=None, reward_weights=None,
                 width=640, height=360):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode {render_mode!r}: LimbEnv renders rgb_array or nothing (None)")
        if episode not in ("lift", "trial"):
            raise ValueError(f"episode {episode!r}: 'lift' or 'trial'")
        self.config = _as_config(config)
        weights = _core.RewardWeights()
        for key, value in (reward_weights or {}).items():
            if not hasattr(weights, key):
                raise ValueError(f"reward_weights: no weight {key!r} (progress, force, slip, success, failure)")
            setattr(weights, key, float(value))
        self.reward_weights = weights
        self.episode = episode
        self.render_mode = render_mode
        self.width, self.height = int(width), int(height)
        self.time_limit = math.inf if time_limit is None else float(time_limit)
        import numpy as np
        self._engine = _core.EnvEngine(self.config._c, episode == "lift", self.time_limit, weights)
        m, n = self._engine.links, self._engine.paddles
        self.links, self.paddles = m, n
        self.model = self._engine.model  # the controller's LimbModel (contact_jacobian(q), ...)
        angle = np.full(2 * m, math.pi)
        force = np.full(2 * n, math.inf)
        high = np.concatenate([angle, force])
        self.observation_space = _box(-high, high, (2 * m + 2 * n,))
        limit = self._engine.step_limit
        self.action_space = _box(np.full(2 * n, -limit), np.full(2 * n, limit), (2 * n,))
        self.metadata = dict(self.metadata, render_fps=self._rate())

    def _rate(self):
        return float(self.config.to_dict()["controller"]["rate_hz"])

    def reset(self, seed=None, options=None):
        """Starts an episode (a running one is ended first). `seed` seeds the
        action space's sampler and the sensing stage's noise (the physics is
        deterministic); the same seed gives the same episode."""
        if seed is not None:
            self.action_space.seed(int(seed))
        obs = self._engine.reset(None if seed is None else int(seed))
        return obs, self._engine.info()

    def step(self, action):
        obs, reward, terminated, truncated = self._engine.step(action)
        return obs, reward, terminated, truncated, self._engine.info()

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        return self._engine.render(self.width, self.height)

    @property
    def physics_seconds(self):
        """Wall time this episode spent in physics (MuJoCo and the impedance law)."""
        return self._engine.physics_seconds

    def close(self):
        self._engine = None

    @property
    def unwrapped(self):
        return self
