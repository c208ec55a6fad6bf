"""A learning baseline: augmented random search (ARS, Mania, Guy and Recht,
"Simple random search of static linear policies is competitive for
reinforcement learning", NeurIPS 2018; their V1-t: top-b directions, reward
scaled by its standard deviation) on a linear policy over LimbEnv, learning
to lift the leg from the start pose to Goal 1 (the default config's goal).

The policy is linear in the waypoint error, scaled so that Theta is O(1):
    phi = (waypoint - q) / 0.05 rad,   action = step_limit * clip(Theta phi, -1, 1),
Theta 2n x m (8 numbers for the leg), from zero. (--features full adds the
angles, the forces / 100 N and a bias: 2n x (2m + 2n + 1).) Earlier tries,
with the full features and nu = 0.3, alpha = 0.5, and with these features and
nu = 0.15, alpha = 0.04, took steps that lost a paddle's contact within a few
iterations and did not recover in the iterations they were given; the
defaults take smaller ones. Episodes of one iteration run two at
a time in Python threads (LimbEnv releases the GIL while physics runs).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/random_search.py --out results/python/ars
writes learning_curve.csv (one row per iteration) and policy.json (Theta,
the features and the settings). scripts/python_baseline.sh runs it and
compares the learned policy with the paper's MPC on Fig. 4's 25 goals.
"""
import argparse
import csv
import json
import math
import os
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

import limbmpc

ANGLE_SCALE = 0.05   # rad: waypoint errors in units of this
FORCE_SCALE = 100.0  # N


def features(q, waypoint, force, full=False):
    if not full:
        return (waypoint - q) / ANGLE_SCALE
    return np.concatenate([(waypoint - q) / ANGLE_SCALE, q, force / FORCE_SCALE, [1.0]])


def policy_action(theta, q, waypoint, force, step_limit):
    full = theta.shape[1] != len(q)  # the feature set Theta was made for
    return step_limit * np.clip(theta @ features(q, waypoint, force, full), -1.0, 1.0)


def episode(env, theta, seed):
    """One lift episode with policy theta: its return and how it ended."""
    obs, info = env.reset(seed=seed)
    m, limit = env.links, env.action_space.high[0]
    total = 0.0
    while True:
        a = policy_action(theta, obs[:m], obs[m:2 * m], obs[2 * m:], limit)
        obs, reward, terminated, truncated, info = env.step(a)
        total += reward
        if terminated or truncated:
            return total, info


def train(args):
    cfg = limbmpc.load_config(args.config, set=args.set)
    envs = [limbmpc.LimbEnv(cfg, time_limit=args.time_limit) for _ in range(args.threads)]
    m, n = envs[0].links, envs[0].paddles
    theta = np.zeros((2 * n, 2 * m + 2 * n + 1) if args.features == "full" else (2 * n, m))
    rng = np.random.default_rng(args.seed)
    pool = ThreadPoolExecutor(max_workers=args.threads)
    rows, episodes, t0 = [], 0, time.time()

    def run_all(thetas):
        # Episode k on env k % threads; each thread owns one env.
        def worker(t):
            return [episode(envs[t], thetas[k], 0) for k in range(t, len(thetas), args.threads)]
        parts = list(pool.map(worker, range(args.threads)))
        out = [None] * len(thetas)
        for t, part in enumerate(parts):
            for j, r in enumerate(part):
                out[t + j * args.threads] = r
        return out

    for it in range(args.iterations + 1):
        # Evaluate the current policy (deterministic: the physics is).
        ret, info = run_all([theta])[0]
        episodes += 1
        rows.append({"iteration": it, "episodes": episodes, "return": ret, "success": int(bool(info["success"])),
                     "reached_goal": int(bool(info["reached_goal"])), "time": info["time"],
                     "max_slip_cm": info["max_slip_cm"], "failure": info["failure"],
                     "wall_seconds": round(time.time() - t0, 1)})
        print(f"iteration {it:3d}: return {ret:8.3f}  success {int(bool(info['success']))}  "
              f"t {info['time']:6.2f} s  {info['failure'] or 'reached the goal'}", flush=True)
        if it == args.iterations:
            break
        deltas = rng.standard_normal((args.directions,) + theta.shape)
        results = run_all([theta + args.noise * d for d in deltas] + [theta - args.noise * d for d in deltas])
        episodes += len(results)
        plus = np.array([r[0] for r in results[:args.directions]])
        minus = np.array([r[0] for r in results[args.directions:]])
        top = np.argsort(-np.maximum(plus, minus))[:args.top]
        sigma = np.concatenate([plus[top], minus[top]]).std()
        if sigma < 1e-9:
            continue
        step = sum((plus[k] - minus[k]) * deltas[k] for k in top)
        theta = theta + args.step_size / (args.top * sigma) * step
    pool.shutdown()
    return theta, rows, envs[0]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--config", default=None, help="config (default: the paper's, Goal 1)")
    p.add_argument("--set", action="append", default=[], help="key=value, as limbmpc --set")
    p.add_argument("--iterations", type=int, default=15)
    p.add_argument("--directions", type=int, default=8, help="N: random directions per iteration")
    p.add_argument("--top", type=int, default=4, help="b: the best directions used")
    p.add_argument("--noise", type=float, default=0.05, help="nu: exploration noise")
    p.add_argument("--step-size", type=float, default=0.03, help="alpha")
    p.add_argument("--time-limit", type=float, default=32.0, help="s of trial time per episode")
    p.add_argument("--features", choices=["error", "full"], default="error")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--out", default=None, help="folder for learning_curve.csv and policy.json")
    args = p.parse_args(argv)
    theta, rows, env = train(args)
    if args.out:
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        with open(out / "learning_curve.csv", "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
        policy = {"theta": theta.tolist(), "angle_scale": ANGLE_SCALE, "force_scale": FORCE_SCALE,
                  "step_limit": float(env.action_space.high[0]), "links": env.links, "paddles": env.paddles,
                  "settings": {k: v for k, v in vars(args).items() if k != "out"},
                  "limbmpc_commit": limbmpc.git_commit}
        (out / "policy.json").write_text(json.dumps(policy, indent=1) + "\n")
    return theta, rows


class LinearPolicy(limbmpc.Controller):
    """A learned policy as a controller (for trials and sweeps): the same
    action LimbEnv's agent takes, from the state a controller is given."""
    diagnostic_names = []
    theta = None
    step_limit = 0.01

    def step(self, state, dq_des):
        a = policy_action(self.theta, state.q, state.q + dq_des, state.force, self.step_limit)
        return limbmpc.ControlStep(dx_eq=a, kind="hard")


def register_policy(policy_file, name="ars_linear"):
    policy = json.loads(Path(policy_file).read_text())
    cls = type("LearnedPolicy", (LinearPolicy,), {"theta": np.array(policy["theta"]),
                                                  "step_limit": policy["step_limit"]})
    limbmpc.register_controller(name, "a linear policy learned by augmented random search (random_search.py)", cls)
    return name


if __name__ == "__main__":
    main()
