#!/usr/bin/env python3
"""The goal map of the Fig. 4 study (like the paper's Fig. 4): shank goal on x,
thigh goal on y; success o (filled when the 5 s hold at the goal completed,
hollow when it did not), failure x, goals the leg cannot reach (the goal pose
puts it into the platform) a grey triangle, counted apart; the
hyperextension line; Goals 1 and 2 boxed. Usage: plot_fig4.py results/paper/fig4.csv out.png [title]"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from limbmpc_files import read_csv  # noqa: E402


def draw(ax, rows, title, size=70, annotate=True):
    """One goal map on ax (also used by plot_goal_map.py)."""
    unreachable = [r for r in rows if r.get("reachable", "true") == "false"]
    rows_r = [r for r in rows if r.get("reachable", "true") != "false"]
    ok = [r for r in rows_r if r["success"] == "true" and r.get("held_goal", "true") == "true"]
    unheld = [r for r in rows_r if r["success"] == "true" and r.get("held_goal", "true") != "true"]
    bad = [r for r in rows_r if r["success"] != "true"]
    ax.scatter([float(r["goal_shank"]) for r in ok], [float(r["goal_thigh"]) for r in ok], marker="o",
               color="tab:blue", s=size, label=f"success, goal held ({len(ok)})")
    ax.scatter([float(r["goal_shank"]) for r in unheld], [float(r["goal_thigh"]) for r in unheld], marker="o",
               facecolors="none", edgecolors="tab:blue", s=size, label=f"success, 5 s hold not completed ({len(unheld)})")
    ax.scatter([float(r["goal_shank"]) for r in bad], [float(r["goal_thigh"]) for r in bad], marker="x",
               color="tab:red", s=size, label=f"failure ({len(bad)})")
    ax.scatter([float(r["goal_shank"]) for r in unreachable], [float(r["goal_thigh"]) for r in unreachable], marker="^",
               color="grey", s=size * 0.85, label=f"unreachable: goal pose in the platform ({len(unreachable)})")
    for r in bad if annotate else []:
        why = "platform" if r["platform_contact"] == "true" else r["failure"].split(" (")[0]
        ax.annotate(why, (float(r["goal_shank"]), float(r["goal_thigh"])), textcoords="offset points", xytext=(6, -10),
                    fontsize=6, color="tab:red")
    for name, label in (("goal1", "1"), ("goal2", "2")):
        for r in rows:
            if r["id"] == name:
                x, y = float(r["goal_shank"]), float(r["goal_thigh"])
                ax.add_patch(plt.Rectangle((x - 0.035, y - 0.035), 0.07, 0.07, fill=False, color="black"))
                ax.annotate(label, (x, y), textcoords="offset points", xytext=(-14, 8), fontsize=9)
    thighs = [float(r["goal_thigh"]) for r in rows]
    lo, hi = min(thighs) - 0.1, max(thighs) + 0.1
    ax.plot([lo - 0.01, hi - 0.01], [lo, hi], color="tab:red", lw=1.2, label="knee hyperextension (shank − thigh = −0.01)")
    ax.set_xlabel("shank goal angle (rad from horizontal)")
    ax.set_ylabel("thigh goal angle (rad from horizontal)")
    ax.set_title(title)
    ax.set_ylim(lo, hi)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")


def main(src, dst, title="limbmpc: 25 goal configurations (paper Fig. 4)"):
    fig, ax = plt.subplots(figsize=(6.4, 4.8), dpi=120)
    draw(ax, read_csv(src), title)
    fig.tight_layout()
    fig.savefig(dst)


if __name__ == "__main__":
    main(*sys.argv[1:4])
