#!/usr/bin/env python3
"""Success rate, the share of completed goal holds, and mean peak force
against each sensing defect's level, one line per controller, from the table.csv of configs/robustness.yaml's run
(groups '<controller>-<condition>', conditions exact, angle<σ rad>,
force<σ N>, latency<s>). Computes no statistic: the shares are the table's
successes / trials and held_goal / trials, the force its mean_max_force.
Usage: plot_robustness.py results/robustness/table.csv out.png"""
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from limbmpc_files import num, read_csv  # noqa: E402

FACTORS = [("angle", "angle noise σ (rad)"), ("force", "force noise σ (N)"), ("latency", "latency (s)")]


def main(src, dst):
    rows = read_csv(src)
    data = {}  # controller -> factor -> [(level, success rate, mean peak force)]
    for r in rows:
        controller, condition = r["group"].split("-", 1)
        point = (int(r["successes"]) / int(r["trials"]), num(r["mean_max_force"]), int(r["held_goal"]) / int(r["trials"]))
        if condition == "exact":
            for f, _ in FACTORS:
                data.setdefault(controller, {}).setdefault(f, []).append((0.0,) + point)
            continue
        m = re.fullmatch(r"(angle|force|latency)([0-9.]+)", condition)
        if not m:
            sys.exit(f"{src}: group {r['group']}: not a condition of configs/robustness.yaml")
        data.setdefault(controller, {}).setdefault(m.group(1), []).append((float(m.group(2)),) + point)
    fig, axes = plt.subplots(2, len(FACTORS), figsize=(12, 6.4), dpi=110, sharey="row")
    for j, (f, label) in enumerate(FACTORS):
        for controller, by in data.items():
            pts = sorted(by.get(f, []))
            line, = axes[0][j].plot([p[0] for p in pts], [p[1] for p in pts], marker="o", label=f"{controller}: success")
            axes[0][j].plot([p[0] for p in pts], [p[3] for p in pts], marker="s", ls="--", mfc="none",
                            color=line.get_color(), label=f"{controller}: 5 s hold at the goal completed")
            axes[1][j].plot([p[0] for p in pts], [p[2] for p in pts], marker="o", label=controller)
        axes[0][j].set_title(label)
        axes[1][j].set_xlabel(label)
        axes[0][j].set_ylim(-0.05, 1.05)
        for i in (0, 1):
            axes[i][j].grid(alpha=0.3)
    axes[0][0].set_ylabel("share of the 8 trials")
    axes[1][0].set_ylabel("mean peak force, successes (N)")
    axes[0][0].legend(fontsize=7)
    fig.suptitle("limbmpc: the paper's controller and tracking_mpc with imperfect sensing")
    fig.tight_layout()
    fig.savefig(dst)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])
