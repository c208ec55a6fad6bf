#!/usr/bin/env python3
"""Success, completed goal holds and peak force against each sensing
defect's level, one line per controller and goal, from the summary.csv of
configs/robustness.yaml's run (trial ids goal-controller-condition[_seedK]:
conditions exact, angle<σ rad>, force<σ N>, latency<s>). The trials are
those scripts/study_reports.py counts (robustness_rows: a seed is a
variation only where there is noise). Shares are over a cell's trials (its
seeds); the force is the mean over its successful trials.
Usage: plot_robustness.py results/robustness out.png"""
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from limbmpc_files import num  # noqa: E402
from study_reports import robustness_rows, true  # noqa: E402

FACTORS = [("angle", "angle noise σ (rad)"), ("force", "force noise σ (N)"), ("latency", "latency (s)")]


def main(folder, dst):
    _, trials = robustness_rows(folder)
    cells = {}  # (controller, goal) -> factor -> level -> [rows]
    for t in trials:
        key = (t["controller"], t["goal"])
        if t["condition"] == "exact":
            for f, _ in FACTORS:
                cells.setdefault(key, {}).setdefault(f, {}).setdefault(0.0, []).append(t["row"])
            continue
        m = re.fullmatch(r"(angle|force|latency)([0-9.]+)", t["condition"])
        if not m:
            sys.exit(f"{folder}: trial {t['row']['id']}: not a condition of configs/robustness.yaml")
        cells.setdefault(key, {}).setdefault(m.group(1), {}).setdefault(float(m.group(2)), []).append(t["row"])
    fig, axes = plt.subplots(2, len(FACTORS), figsize=(12, 6.8), dpi=110, sharey="row")
    for j, (f, label) in enumerate(FACTORS):
        for (controller, goal), by in sorted(cells.items()):
            levels = sorted(by.get(f, {}))
            rows = [by[f][x] for x in levels]
            success = [sum(true(r["success"]) for r in rs) / len(rs) for rs in rows]
            held = [sum(true(r["success"]) and true(r["held_goal"]) for r in rs) / len(rs) for rs in rows]
            force = []
            for rs in rows:
                ok = [num(r["max_force"]) for r in rs if true(r["success"])]
                force.append(sum(ok) / len(ok) if ok else float("nan"))
            name = f"{controller} {goal}"
            line, = axes[0][j].plot(levels, success, marker="o", label=f"{name}: success")
            axes[0][j].plot(levels, held, marker="s", ls="--", mfc="none", color=line.get_color(),
                            label=f"{name}: hold at the goal completed")
            axes[1][j].plot(levels, force, marker="o", color=line.get_color(), label=name)
        axes[0][j].set_title(label)
        axes[1][j].set_xlabel(label)
        axes[0][j].set_ylim(-0.05, 1.05)
        for i in (0, 1):
            axes[i][j].grid(alpha=0.3)
    axes[0][0].set_ylabel("share of the trials (seeds)")
    axes[1][0].set_ylabel("mean peak force, successes (N)")
    axes[0][0].legend(fontsize=6)
    fig.suptitle("limbmpc: the paper's controller and tracking_mpc with imperfect sensing, per goal")
    fig.tight_layout()
    fig.savefig(dst)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])
