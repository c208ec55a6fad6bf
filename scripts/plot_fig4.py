#!/usr/bin/env python3
"""The goal map of the Fig. 4 study (like the paper's Fig. 4): shank goal on x,
thigh goal on y; success o (filled when the 5 s hold at the goal completed,
hollow when it did not), a trial that ran and failed x (with its reason), a
goal that ran although its pose is in the platform ringed grey, and a goal
that was not run because its pose is in the platform a grey triangle (with
how deep); the hyperextension line; Goals 1 and 2 boxed. Usage: plot_fig4.py results/paper/fig4.csv out.png [title]"""
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from limbmpc_files import read_csv  # noqa: E402


def ran(r):
    """False for a goal reported and not run (protocol.skip_unreachable: its failure says "unreachable: ...")."""
    return not r.get("failure", "").startswith("unreachable:")


def into_platform(r):
    """The clearance check's depth in mm ("the goal pose puts the r_foot 171 mm into the platform"), or ''."""
    m = re.search(r"(\d+) mm into", r.get("unreachable_reason", ""))
    return m.group(1) + " mm" if m else ""


def short_failure(failure):
    """A few words for a map: "timeout in lift (the leg touched the platform)" -> "timeout"."""
    m = re.match(r"lost contact \((\w+) paddle\)", failure)
    if m:
        return "lost " + m.group(1)
    return "timeout" if failure.startswith("timeout") else failure.split(" (")[0]


def draw(ax, rows, title, size=70, annotate=True):
    """One goal map on ax (also used by plot_goal_map.py). A goal that ran is
    drawn by its outcome whatever the clearance check said (a goal whose pose
    is in the platform and that ran and failed is a failure, ringed grey);
    only a goal that was not run is a grey triangle, with its reason."""
    not_run = [r for r in rows if not ran(r)]
    rows_r = [r for r in rows if ran(r)]
    ok = [r for r in rows_r if r["success"] == "true" and r.get("held_goal", "true") == "true"]
    unheld = [r for r in rows_r if r["success"] == "true" and r.get("held_goal", "true") != "true"]
    bad = [r for r in rows_r if r["success"] != "true"]
    in_platform = [r for r in rows_r if r.get("reachable", "true") == "false"]
    ax.scatter([float(r["goal_shank"]) for r in ok], [float(r["goal_thigh"]) for r in ok], marker="o",
               color="tab:blue", s=size, label=f"success, goal held ({len(ok)})")
    ax.scatter([float(r["goal_shank"]) for r in unheld], [float(r["goal_thigh"]) for r in unheld], marker="o",
               facecolors="none", edgecolors="tab:blue", s=size, label=f"success, 5 s hold not completed ({len(unheld)})")
    if bad:
        ax.scatter([float(r["goal_shank"]) for r in bad], [float(r["goal_thigh"]) for r in bad], marker="x",
                   color="tab:red", s=size, label=f"ran and failed ({len(bad)})")
    if in_platform:
        ax.scatter([float(r["goal_shank"]) for r in in_platform], [float(r["goal_thigh"]) for r in in_platform],
                   marker="o", facecolors="none", edgecolors="grey", s=size * 2.6, lw=0.8,
                   label=f"ran, though the goal pose is in the platform ({len(in_platform)})")
    if not_run:
        ax.scatter([float(r["goal_shank"]) for r in not_run], [float(r["goal_thigh"]) for r in not_run], marker="^",
                   color="grey", s=size * 0.85, label=f"not run: goal pose in the platform ({len(not_run)})")
    for r in bad if annotate else []:
        why = short_failure(r["failure"])
        depth = into_platform(r) if r.get("reachable", "true") == "false" else ""
        ax.annotate(why + (f"\n{depth} in" if depth else ""), (float(r["goal_shank"]), float(r["goal_thigh"])), textcoords="offset points", xytext=(6, -10),
                    fontsize=6, color="tab:red")
    for r in not_run if annotate else []:
        ax.annotate((into_platform(r) + " in") if into_platform(r) else "unreachable", (float(r["goal_shank"]), float(r["goal_thigh"])),
                    textcoords="offset points", xytext=(6, -10), fontsize=6, color="dimgrey")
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
