#!/usr/bin/env python3
"""Goal maps side by side, one panel per group of a run folder (e.g. the
paper's controller and beyond_paper's in configs/goal_map_dense.yaml), drawn
as plot_fig4.py draws Fig. 4, and a goal-by-goal comparison.

Usage: plot_goal_map.py RUN_FOLDER OUT_PREFIX [GROUP...]
Writes OUT_PREFIX.png (the maps), OUT_PREFIX.csv (one row per goal: each
group's outcome) and OUT_PREFIX.md (counts, and the goals where the groups
differ). Deterministic: the same run folder gives the same files."""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from limbmpc_files import read_csv, shown_path  # noqa: E402
from plot_fig4 import draw, ran  # noqa: E402


def outcome(r):
    """One word per trial: held, success (hold not completed), failure (it ran
    and failed, whatever the clearance check said), or unreachable (not run)."""
    if not ran(r):
        return "unreachable"
    if r["success"] != "true":
        return "failure"
    return "held" if r.get("held_goal", "true") == "true" else "success"


def main(folder, prefix, *groups):
    rows = read_csv(os.path.join(folder, "summary.csv"))
    groups = list(groups) or sorted({r["group"] for r in rows}, key=lambda g: [r["group"] for r in rows].index(g))
    by = {g: [r for r in rows if r["group"] == g] for g in groups}
    columns = min(len(groups), 4)
    rows_n = (len(groups) + columns - 1) // columns
    fig, axes = plt.subplots(rows_n, columns, figsize=(6.4 * columns, 5.2 * rows_n), dpi=90 if rows_n > 1 else 110,
                             squeeze=False)
    for k, g in enumerate(groups):
        draw(axes[k // columns][k % columns], by[g], f"{g}: {len(by[g])} goals", size=38, annotate=False)
    for k in range(len(groups), rows_n * columns):
        axes[k // columns][k % columns].axis("off")
    fig.tight_layout()
    fig.savefig(prefix + ".png")

    goals = {}
    for g in groups:
        for r in by[g]:
            key = (float(r["goal_thigh"]), float(r["goal_shank"]))
            goals.setdefault(key, {})[g] = r
    with open(prefix + ".csv", "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["goal_thigh", "goal_shank"] + [f"{g}_{c}" for g in groups for c in ("outcome", "failure", "hold_goal_deviation")])
        for key in sorted(goals):
            cells = []
            for g in groups:
                r = goals[key].get(g)
                cells += [outcome(r), r["failure"], r.get("hold_goal_deviation", "")] if r else ["", "", ""]
            first = next(iter(goals[key].values()))
            w.writerow([first["goal_thigh"], first["goal_shank"]] + cells)

    words = ["held", "success", "failure", "unreachable"]
    lines = ["# Goal map: " + " vs ".join(groups), "",
             f"From `{shown_path(folder)}/summary.csv` (scripts/plot_goal_map.py). held: success and the 5 s hold at the goal",
             "completed; success: reached, lowered and back at the start, but the hold at the goal did not complete;",
             "failure: it ran and met a paper failure criterion; unreachable: the goal pose puts the leg into the platform",
             "and the trial was not run (protocol.skip_unreachable). Counts are over every goal of the group.", "",
             "| | " + " | ".join(words) + " | total |", "|---|" + "---|" * (len(words) + 1)]
    for g in groups:
        counts = [sum(outcome(r) == w_ for r in by[g]) for w_ in words]
        lines.append(f"| {g} | " + " | ".join(map(str, counts)) + f" | {len(by[g])} |")
    diff = [k for k in sorted(goals) if len({outcome(goals[k][g]) for g in groups if g in goals[k]}) > 1]
    lines += ["", f"## Goals where they differ ({len(diff)})", "",
              "| thigh | shank | " + " | ".join(groups) + " |", "|---|---|" + "---|" * len(groups)]
    for k in diff:
        cells = []
        for g in groups:
            r = goals[k].get(g)
            cells.append("-" if r is None else outcome(r) + (f" ({r['failure']})" if r["failure"] else ""))
        lines.append(f"| {k[0]:g} | {k[1]:g} | " + " | ".join(cells) + " |")
    with open(prefix + ".md", "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])
