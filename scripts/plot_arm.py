#!/usr/bin/env python3
"""The arm's study (scripts/arm.sh) from its run folders and holds. Computes
no trial statistic itself: outcomes are summary.csv's, Table I is `limbmpc
report`'s table.csv; it adds the normal force each paddle must press with to
hold the arm still at each goal (the placement's static balance, in
holds/<goal>.json from `limbmpc hold`), which is what explains the failures.

Usage: plot_arm.py results/arm
Writes holding.csv, goal_map.csv, goal_map.md, goal_map.png, table1.md and
goal_poses.png (from poses/<goal>.png). Deterministic: the same inputs give
the same files."""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

from limbmpc_files import fmt, num, read_csv, read_json, shown_path  # noqa: E402
from plot_goal_map import outcome  # noqa: E402  (one word per trial, as the leg's maps)

GROUPS = ["paper", "f_break1", "beyond"]
F_BREAK = {"paper": 5.0, "f_break1": 1.0, "beyond": 1.0}  # N, Eq. 13's floor in each group


def normal_force(force, angle):
    """The force on the link along its inward normal (up from the paddle below it)."""
    return -force[0] * math.sin(angle) + force[1] * math.cos(angle)


def holding(folder, goals):
    rows = []
    for name, (q0, q1) in goals.items():
        h = read_json(os.path.join(folder, "holds", name + ".json"))
        fn = [normal_force(p["predicted_force"], q) for p, q in zip(h["paddles"], (q0, q1))]
        rows.append({"goal": name, "upper_arm": q0, "forearm": q1, "fn_upper_arm": fn[0], "fn_forearm": fn[1],
                     "hold_worst_angle_error": h["worst_angle_error"], "hold_fault": h.get("fault", "")})
    return rows


def draw(ax, rows, title, hold_by_goal):
    marks = {"held": ("o", "tab:blue", "success, goal held"), "success": ("o", "none", "success, hold not completed"),
             "failure": ("x", "tab:red", "failure"), "unreachable": ("^", "grey", "not run: a paddle would have to pull")}
    for word, (marker, colour, label) in marks.items():
        pts = [r for r in rows if outcome(r) == word]
        if not pts:
            continue
        xs = [num(r["goal_forearm"]) for r in pts]
        ys = [num(r["goal_upper_arm"]) for r in pts]
        if colour == "none":
            ax.scatter(xs, ys, marker=marker, facecolors="none", edgecolors="tab:blue", s=60, label=f"{label} ({len(pts)})")
        else:
            ax.scatter(xs, ys, marker=marker, color=colour, s=60, label=f"{label} ({len(pts)})")
    # Goals whose static balance needs a paddle to pull (push-only paddles cannot hold them).
    pull = [r for r in rows if min(hold_by_goal[r["group_goal"]]) < 0]
    ax.scatter([num(r["goal_forearm"]) for r in pull], [num(r["goal_upper_arm"]) for r in pull], marker="s",
               facecolors="none", edgecolors="black", s=170, label=f"needs a pulling paddle ({len(pull)})")
    ax.axvline(math.pi / 2, color="grey", ls="--", lw=1, label="forearm vertical")
    ys = [num(r["goal_upper_arm"]) for r in rows]
    lo, hi = min(ys) - 0.15, max(ys) + 0.15
    ax.plot([lo + 0.01, hi + 0.01], [lo, hi], color="tab:red", lw=1.2, label="elbow full extension")
    ax.set_xlabel("forearm goal angle (rad from horizontal)")
    ax.set_ylabel("upper arm goal angle (rad from horizontal)")
    ax.set_ylim(lo, hi)
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")


def main(out):
    rows = read_csv(os.path.join(out, "goal_map", "summary.csv"))
    for r in rows:
        r["group_goal"] = r["id"][: -len(r["group"]) - 1]
    goals = {}
    for r in rows:
        goals.setdefault(r["group_goal"], (num(r["goal_upper_arm"]), num(r["goal_forearm"])))
    hold = holding(out, goals)
    hold_by_goal = {h["goal"]: (h["fn_upper_arm"], h["fn_forearm"]) for h in hold}
    with open(os.path.join(out, "holding.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(hold[0].keys()), lineterminator="\n")
        w.writeheader()
        w.writerows(hold)

    by = {g: [r for r in rows if r["group"] == g] for g in GROUPS}
    fig, axes = plt.subplots(1, len(GROUPS), figsize=(6.2 * len(GROUPS), 5.0), dpi=100)
    for ax, g in zip(axes, GROUPS):
        draw(ax, by[g], f"{g}: {len(by[g])} arm goals", hold_by_goal)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "goal_map.png"))

    cells = {(r["group_goal"], r["group"]): r for r in rows}
    with open(os.path.join(out, "goal_map.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["goal", "upper_arm", "forearm", "fn_upper_arm", "fn_forearm"] +
                   [f"{g}_{c}" for g in GROUPS for c in ("outcome", "failure", "max_slip_cm", "max_force")])
        for name, (q0, q1) in goals.items():
            row = [name, q0, q1, f"{hold_by_goal[name][0]:.3f}", f"{hold_by_goal[name][1]:.3f}"]
            for g in GROUPS:
                r = cells.get((name, g))
                row += [outcome(r), r["failure"], r["max_slip_cm"], r["max_force"]] if r else ["", "", "", ""]
            w.writerow(row)

    words = ["held", "success", "failure", "unreachable"]
    lines = ["# The arm's goal map", "",
             f"From `{shown_path(out)}/goal_map/summary.csv` and `{shown_path(out)}/holds/` (scripts/plot_arm.py). Outcomes as for the leg",
             "(held: success and the 5 s hold at the goal completed). f_n: the normal force each paddle must press",
             "with to hold the arm still at the goal, from the static balance of the arm MuJoCo simulates (the",
             "placement `limbmpc hold` makes; negative: the paddle would have to pull). The paper's QP keeps every",
             "normal force at or above f_break = 5 N (Eq. 13); f_break1 and beyond lower it to 1 N.", "",
             "| | " + " | ".join(words) + " | success of reachable |", "|---|" + "---|" * (len(words) + 1)]
    for g in GROUPS:
        counts = [sum(outcome(r) == w_ for r in by[g]) for w_ in words]
        reachable = len(by[g]) - counts[3]
        lines.append(f"| {g} | " + " | ".join(map(str, counts)) +
                     f" | {counts[0] + counts[1]}/{reachable} = {100.0 * (counts[0] + counts[1]) / max(reachable, 1):.0f} % |")
    lines += ["", "## Every goal", "",
              "| goal | upper arm | forearm | f_n upper arm (N) | f_n forearm (N) | " + " | ".join(GROUPS) + " |",
              "|---|---|---|---|---|" + "---|" * len(GROUPS)]
    for name, (q0, q1) in goals.items():
        fn = hold_by_goal[name]
        out_cells = []
        for g in GROUPS:
            r = cells.get((name, g))
            if r is None:
                out_cells.append("-")
            elif outcome(r) == "unreachable":
                out_cells.append("unreachable (a paddle would pull)" if "pull" in r["unreachable_reason"] else
                                 f"unreachable ({r['unreachable_reason']})")
            else:
                out_cells.append(outcome(r) + (f" ({r['failure']})" if r["failure"] else ""))
        lines.append(f"| {name} | {q0:g} | {q1:g} | {fn[0]:.1f} | {fn[1]:.1f} | " + " | ".join(out_cells) + " |")
    below = {g: [n for n in goals if min(hold_by_goal[n]) < F_BREAK[g]] for g in GROUPS}
    lines += ["", "## What the failures have in common", ""]
    for g in GROUPS:
        failed = [n for n in goals if (n, g) in cells and outcome(cells[(n, g)]) == "failure"]
        inside = [n for n in failed if n in below[g]]
        unreachable = [n for n in goals if (n, g) in cells and outcome(cells[(n, g)]) == "unreachable"]
        lines.append(f"- {g}: {len(unreachable)} goals unreachable (a paddle would have to pull; not run), "
                     f"{len(failed)} failures, {len(inside)} of them at goals where a paddle must press with less "
                     f"than the floor of {F_BREAK[g]:g} N ({', '.join(inside) or 'none'}).")
    with open(os.path.join(out, "goal_map.md"), "w") as f:
        f.write("\n".join(lines) + "\n")

    # The cost, from timing.csv: machine-dependent, so in a file of its own
    # (scripts/check_results.sh compares the outcomes, not the timings).
    lines = ["# The arm's cost", "", "## Cost", "",
             "Each trial's wall time over the wall time inside MuJoCo's step in that trial (timing.csv, measured in",
             "the same process): the MPC, sensing, bookkeeping and files.", "",
             "| sweep | trials run | all trials together | per trial, median | per trial, largest | largest of trials over 10 s simulated |",
             "|---|---|---|---|---|---|"]
    for sweep in ("goal_map", "table1"):
        # Trials not run (unreachable goals) have no physics and no overhead.
        timing = [r for r in read_csv(os.path.join(out, sweep, "timing.csv")) if num(r["physics_seconds"]) > 0]
        over = sorted(num(r["overhead"]) for r in timing)
        total = sum(num(r["wall_seconds"]) for r in timing) / sum(num(r["physics_seconds"]) for r in timing) - 1
        long_ = [num(r["overhead"]) for r in timing if int(r["physics_steps"]) > 10000]
        lines.append(f"| {sweep} | {len(timing)} | {100 * total:+.1f} % | {100 * over[len(over) // 2]:+.1f} % | "
                     f"{100 * over[-1]:+.1f} % | {100 * max(long_):+.1f} % |")
    with open(os.path.join(out, "cost.md"), "w") as f:
        f.write("\n".join(lines) + "\n")

    table = read_csv(os.path.join(out, "table1", "table.csv"))
    trials = read_csv(os.path.join(out, "table1", "summary.csv"))
    t = ["# Table I on the arm", "",
         f"`limbmpc report`'s table ({shown_path(out)}/table1/table.csv): means ± sample SD over each goal's successful trials;",
         "Success and Held count over all its trials, failures included.", "",
         "| Goal | Success | Held (goal, start) | Mean Slip (cm) | Mean Linear Fit (R²) | Mean Max Force (N) | Max Max Force (N) |",
         "|---|---|---|---|---|---|---|"]
    for row in sorted(table, key=lambda r: r["group"]):
        t.append(f"| {row['group']} | {row['successes']}/{row['trials']} | {row['held_goal']}, {row['held_start']} | "
                 f"{fmt(row['mean_slip_cm'], 3)} ± {fmt(row['sd_slip_cm'], 3)} | {fmt(row['mean_r2'], 4)} ± "
                 f"{fmt(row['sd_r2'], 4)} | {fmt(row['mean_max_force'], 2)} ± {fmt(row['sd_max_force'], 2)} | "
                 f"{fmt(row['max_max_force'], 2)} |")
    t += ["", "| Trial | Success | Failure | Goal reached (s) | T (s) | Max slip (cm) | R² | Max force (N) |",
          "|---|---|---|---|---|---|---|---|"]
    for r in trials:
        reached = "-" if num(r["time_to_goal"]) < 0 else fmt(r["time_to_goal"], 1)
        t.append(f"| {r['id']} | {r['success']} | {r['failure'] or '-'} | {reached} | {fmt(r['allowed_time'], 1)} | "
                 f"{fmt(r['max_slip_cm'], 3)} | {fmt(r['mean_r2'], 4)} | {fmt(r['max_force'], 1)} |")
    with open(os.path.join(out, "table1.md"), "w") as f:
        f.write("\n".join(t) + "\n")

    # Every goal pose as placed (t = 0, before any physics step), cropped to
    # the arm (the side camera sees the whole body).
    names = list(goals)
    cols = 5
    fig, axes = plt.subplots((len(names) + cols - 1) // cols, cols, figsize=(3.2 * cols, 2.3 * ((len(names) + cols - 1) // cols)),
                             dpi=100, squeeze=False)
    for k, name in enumerate(names):
        ax = axes[k // cols][k % cols]
        img = mpimg.imread(os.path.join(out, "poses", name + ".png"))
        h, w = img.shape[:2]
        ax.imshow(img[0:int(0.66 * h), 0:int(0.5 * w)])
        r = cells.get((name, "paper"))
        ax.set_title(f"{name}: {outcome(r) if r else '-'} (paper)", fontsize=8)
        ax.axis("off")
    for k in range(len(names), axes.size):
        axes[k // cols][k % cols].axis("off")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "goal_poses.png"))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
