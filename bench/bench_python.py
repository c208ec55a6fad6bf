"""The Python module's costs (issue 21's targets), written to
results/bench/python.md with the machine, its load and the commit:

- a trial with a Python controller vs the same controller in C++
  (README's follow_contacts: identical steps.csv, so identical physics);
  wall time of run_trial alone (no process start, no scene load); <= 1.05x
- LimbEnv.step vs the physics of its control period (MuJoCo's steps and the
  impedance law, sim::World::physics_seconds); <= 1.05x
- import limbmpc, in a fresh interpreter; <= 0.3 s
- two trials in two Python threads vs one after the other; <= 0.6x

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py [--repeats 3] [--out results/bench/python.md]
"""
import argparse
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "examples" / "python"))
import limbmpc  # noqa: E402
import my_controller  # noqa: E402

SHORT = "protocol:\n  goal: [0.35, 0.0]\n  hold_time: 1.0\n  settle_time: 1.0\n"


def cpu_model():
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def python_vs_cpp_controller(repeats, tmp, binary):
    config = Path(tmp) / "short.yaml"
    config.write_text(SHORT)
    name = my_controller.register()
    cfg = limbmpc.load_config(config, set={"controller.type": name, f"controller.{name}.step_limit": 0.004})
    py, cpp = [], []
    for k in range(repeats):
        r = limbmpc.run_trial(cfg)
        py.append(r.wall_seconds)
        p = subprocess.run([binary, config, Path(tmp) / f"cpp{k}", "controller.type=follow_contacts",
                            "controller.follow_contacts.step_limit=0.004"], capture_output=True, text=True)
        cpp.append(float(p.stdout.split("wall_seconds=")[1].split()[0]))
    same = r.steps_csv == (Path(tmp) / "cpp0" / "steps.csv").read_text()
    return min(py), min(cpp), same, len(r.steps_csv.splitlines()) - 1


def env_step_vs_physics(repeats):
    cfg = limbmpc.load_config(None, set={"protocol.goal": [0.35, 0.0]})
    best = None
    for _ in range(repeats):
        env = limbmpc.LimbEnv(cfg)
        obs, _ = env.reset(seed=0)
        m = env.links
        step_wall = physics = 0.0
        steps = 0
        done = False
        while not done:
            q, w = obs[:m], obs[m:2 * m]
            a = np.clip(env.model.contact_jacobian(q) @ (w - q), -0.01, 0.01)
            p0 = env.physics_seconds
            t0 = time.perf_counter()
            obs, _, terminated, truncated, _ = env.step(a)
            step_wall += time.perf_counter() - t0
            physics += env.physics_seconds - p0
            steps += 1
            done = terminated or truncated
        ratio = step_wall / physics
        if best is None or ratio < best[0]:
            best = (ratio, step_wall / steps, physics / steps, steps)
    return best


def import_time(repeats):
    code = "import time; t = time.perf_counter(); import limbmpc; print(time.perf_counter() - t)"
    times = [float(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                                  env=dict(os.environ)).stdout) for _ in range(repeats)]
    return statistics.median(times)


def threads_vs_sequential(repeats):
    cfg = limbmpc.load_config(None, set={"protocol.goal": [0.35, 0.0], "protocol.hold_time": 1.0})
    best = None
    for _ in range(repeats):
        t0 = time.perf_counter()
        limbmpc.run_trial(cfg)
        limbmpc.run_trial(cfg)
        sequential = time.perf_counter() - t0
        threads = [threading.Thread(target=limbmpc.run_trial, args=(cfg,)) for _ in range(2)]
        t0 = time.perf_counter()
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        parallel = time.perf_counter() - t0
        if best is None or parallel / sequential < best[0]:
            best = (parallel / sequential, parallel, sequential)
    return best


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--out", default=str(ROOT / "results" / "bench" / "python.md"))
    p.add_argument("--follow-contacts", default=str(ROOT / "build" / "tests" / "follow_contacts_trial"),
                   help="the C++ reference binary (built with the tests)")
    args = p.parse_args()
    os.chdir(ROOT)
    load_before = os.getloadavg()
    with tempfile.TemporaryDirectory() as tmp:
        py, cpp, same, rows = python_vs_cpp_controller(args.repeats, tmp, args.follow_contacts)
    env_ratio, step_s, phys_s, env_steps = env_step_vs_physics(args.repeats)
    imp = import_time(max(5, args.repeats))
    thr_ratio, par_s, seq_s = threads_vs_sequential(args.repeats)
    load_after = os.getloadavg()
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True, cwd=ROOT).stdout.strip()
    dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], capture_output=True, text=True,
                           cwd=ROOT).stdout.strip()

    def verdict(ok):
        return "meets" if ok else "**misses**"
    lines = [
        "# The Python module's costs",
        "",
        f"Written by `bench/bench_python.py --repeats {args.repeats}` (best of {args.repeats} unless said), "
        f"commit {commit}{' (uncommitted changes)' if dirty else ''}, "
        f"{time.strftime('%Y-%m-%dT%H:%M:%SZ', time.gmtime())}.",
        f"Machine: {cpu_model()}, {os.cpu_count()} cores, Python {platform.python_version()} "
        f"({sys.executable}); load average (1 min) {load_before[0]:.2f} before, {load_after[0]:.2f} after "
        "(the cores are shared: ratios are what to read, not seconds).",
        "",
        "| what | measured | target | |",
        "|---|---|---|---|",
        f"| trial with README's follow_contacts in Python vs in C++ (run_trial's wall time, {rows} control steps; "
        f"steps.csv identical: {same}) | {py:.3f} s vs {cpp:.3f} s = **{py / cpp:.3f}x** | <= 1.05x | {verdict(py / cpp <= 1.05)} |",
        f"| LimbEnv.step vs the physics of its control period ({env_steps} steps of a scripted lift) | "
        f"{1e3 * step_s:.2f} ms vs {1e3 * phys_s:.2f} ms = **{env_ratio:.3f}x** | <= 1.05x | {verdict(env_ratio <= 1.05)} |",
        f"| `import limbmpc` in a fresh interpreter (median of {max(5, args.repeats)}) | **{imp:.3f} s** | <= 0.3 s | {verdict(imp <= 0.3)} |",
        f"| two trials in two Python threads vs one after the other | {par_s:.2f} s vs {seq_s:.2f} s = **{thr_ratio:.3f}x** | <= 0.6x | {verdict(thr_ratio <= 0.6)} |",
        "",
        "The physics of a control period is sim::World::physics_seconds (MuJoCo's mj_step1 and mj_step2 with "
        "the impedance law between them) over the steps of that period; LimbEnv.step's wall time adds the "
        "protocol's per-step work (sensing, checks, the observer) and the hand-over to Python.",
        "",
    ]
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
