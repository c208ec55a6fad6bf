#!/usr/bin/env python3
"""The limbs study's committed files, from its run folders (scripts/limbs.sh).

Reads OUT/runs/<limb>-<fig4|table1>/ (summary.csv, and each trial's steps.csv
for the paddles' peak normal forces) and writes into OUT:
  trials.csv  one row per trial of every limb
  table1.md   Table I's 18 trials per limb: successes and means over successes
  fig4.md     Fig. 4's 25 goals per limb: outcome of each goal
  fig4.png    the three goal maps side by side
  README.md   the study's report, every number computed here from trials.csv
Deterministic: the same run folders give the same files."""
import csv
import math
import os
import statistics
import sys

from limbmpc_files import fmt, num, read_csv

LIMBS = [("two_paddles", "two links, two paddles (the paper's leg)"),
         ("three_paddles", "two links, three paddles (heel paddle, foot welded)"),
         ("three_links", "three links, three paddles (ankle hinged, heel paddle on the foot)")]
PADDLES = ["thigh", "shank", "heel"]
COLUMNS = (["limb", "study", "id", "goal", "setting", "goal_thigh", "goal_shank", "reachable", "success", "failure", "time_to_goal",
            "allowed_time", "max_slip_cm", "mean_slip_cm", "max_force"] +
           [f"peak_fn_{p}" for p in PADDLES] + [f"max_slip_{p}_cm" for p in PADDLES])


def steps_peaks(path):
    """Each paddle's largest normal force and slip over a trial's steps.csv."""
    peaks = {}
    if not os.path.exists(path):
        return peaks
    for row in read_csv(path):
        for p in PADDLES:
            for key, column, scale in ((f"peak_fn_{p}", f"fn_{p}", 1.0), (f"max_slip_{p}_cm", f"slip_{p}", 100.0)):
                v = num(row.get(column, ""))
                if not math.isnan(v):
                    peaks[key] = max(peaks.get(key, -math.inf), scale * v)
    return peaks


def collect(out):
    rows = []
    for limb, _ in LIMBS:
        for study in ("fig4", "table1"):
            run = os.path.join(out, "runs", f"{limb}-{study}")
            for s in read_csv(os.path.join(run, "summary.csv")):
                goal = s["group"] if study == "table1" else s["id"]
                setting = s["id"][len(goal) + 1:] if study == "table1" else ""
                r = {"limb": limb, "study": study, "id": s["id"], "goal": goal, "setting": setting,
                     "goal_thigh": s["goal_thigh"], "goal_shank": s["goal_shank"],
                     "reachable": s["reachable"], "success": s["success"], "failure": s["failure"] or s["error"],
                     "time_to_goal": s["time_to_goal"], "allowed_time": s["allowed_time"],
                     "max_slip_cm": s["max_slip_cm"], "mean_slip_cm": s["mean_slip_cm"], "max_force": s["max_force"]}
                r.update({k: repr(v) for k, v in steps_peaks(os.path.join(run, "trials", s["id"], "steps.csv")).items()})
                rows.append(r)
    return rows


def mean_sd(values, digits):
    values = [v for v in values if not math.isnan(v)]
    if not values:
        return "-"
    if len(values) == 1:
        return fmt(values[0], digits)
    return f"{fmt(statistics.mean(values), digits)} ± {fmt(statistics.stdev(values), digits)}"


def key(r):
    """What makes two limbs' trials the same trial: study, goal angles, setting."""
    return (r["study"], round(num(r["goal_thigh"]), 6), round(num(r["goal_shank"]), 6), r["setting"])


def angles_name(rows, r):
    """The paper's leg's name for r's goal (matched by angles), else r's own."""
    for b in rows:
        if b["limb"] == "two_paddles" and key(b) == key(r):
            return b["goal"]
    return r["goal"]


def ok(r):
    return r["success"] == "true"


def table1(rows):
    lines = ["# Table I's 18 trials on each limb", "",
             "Success over the nine settings of each goal; the other columns are means ± sample SD over that",
             "goal's successful trials (`scripts/limbs_report.py` from trials.csv). Peak normal force: each",
             "paddle's largest normal force over the trial's control steps (N). Slip: the largest over the",
             "paddles of each one's largest distance along its link from where it started (cm).", "",
             "| Limb | Goal | Success | Time to goal (s) | Max slip (cm) | Peak fn thigh (N) | Peak fn shank (N) | Peak fn heel (N) | Failures |",
             "|---|---|---|---|---|---|---|---|---|"]
    for limb, _ in LIMBS:
        for goal in ("goal1", "goal2"):
            trials = [r for r in rows if r["limb"] == limb and r["study"] == "table1" and r["goal"] == goal]
            good = [r for r in trials if ok(r)]
            fails = sorted({f"{r['setting']}: {r['failure']}" for r in trials if not ok(r)})
            cells = [mean_sd([num(r.get(f"peak_fn_{p}", "")) for r in good], 1) for p in PADDLES]
            lines.append(f"| {limb} | {goal} | {len(good)}/{len(trials)} | "
                         f"{mean_sd([num(r['time_to_goal']) for r in good], 1)} | "
                         f"{mean_sd([num(r['max_slip_cm']) for r in good], 2)} | " + " | ".join(cells) + " | " +
                         ("; ".join(fails) if fails else "-") + " |")
    return lines


def outcome(r):
    if ok(r):
        return "success"
    if r["reachable"] != "true":
        return "unreachable"
    return "failed"


def fig4(rows):
    # Goals are matched by their angles (a limb's goal names may spell them differently).
    goals = [r["goal"] for r in rows if r["limb"] == "two_paddles" and r["study"] == "fig4"]
    by = {(r["limb"], angles_name(rows, r)): r for r in rows if r["study"] == "fig4"}
    lines = ["# Fig. 4's 25 goals on each limb", "",
             "Outcome per goal: success; failed (ran and did not meet the criteria, with the reason); or",
             "unreachable (the goal pose puts the leg into the platform; the trial ran all the same, and failed).", "",
             "| Goal | " + " | ".join(limb for limb, _ in LIMBS) + " |", "|---|" + "---|" * len(LIMBS)]
    for g in goals:
        cells = []
        for limb, _ in LIMBS:
            r = by.get((limb, g))
            if r is None:
                cells.append("-")
            elif ok(r):
                cells.append(f"success ({fmt(num(r['time_to_goal']), 1)} s)")
            else:
                cells.append(f"{outcome(r)}: {r['failure']}")
        lines.append(f"| {g} | " + " | ".join(cells) + " |")
    lines.append("")
    lines.append("| Limb | Success | Failed, reachable | Unreachable |")
    lines.append("|---|---|---|---|")
    for limb, _ in LIMBS:
        rs = [by[(limb, g)] for g in goals if (limb, g) in by]
        lines.append(f"| {limb} | {sum(ok(r) for r in rs)}/{len(rs)} | "
                     f"{sum(outcome(r) == 'failed' for r in rs)} | {sum(outcome(r) == 'unreachable' for r in rs)} |")
    return lines


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import rcParams
    rcParams["svg.hashsalt"] = "limbmpc"
    style = {"success": ("o", "tab:green"), "failed": ("x", "tab:red"),
             "unreachable": ("^", "0.6")}
    words = {"success": "success", "failed": "ran and failed",
             "unreachable": "ran and failed: goal pose in the platform"}
    fig, axes = plt.subplots(1, len(LIMBS), figsize=(4.2 * len(LIMBS), 4.8), sharex=True, sharey=True)
    for ax, (limb, title) in zip(axes, LIMBS):
        for kind, (marker, colour) in style.items():
            pts = [r for r in rows if r["limb"] == limb and r["study"] == "fig4" and outcome(r) == kind]
            ax.scatter([num(r["goal_thigh"]) for r in pts], [num(r["goal_shank"]) for r in pts],
                       marker=marker, c=colour, label=f"{words[kind]} ({len(pts)})")
        ax.set_title(title, fontsize=8)
        ax.set_xlabel("goal thigh angle (rad)")
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=1, frameon=False)
    axes[0].set_ylabel("goal shank angle (rad)")
    fig.tight_layout()
    fig.savefig(path, dpi=110, metadata={"Software": None})


def report_lines(rows):
    """results/limbs/README.md from trials.csv's rows (also scripts/study_reports.py limbs)."""
    def fig4_count(limb):
        rs = [r for r in rows if r["limb"] == limb and r["study"] == "fig4"]
        return f"{sum(ok(r) for r in rs)}/{len(rs)}"

    def t1_count(limb, goal):
        rs = [r for r in rows if r["limb"] == limb and r["study"] == "table1" and r["goal"] == goal]
        return f"{sum(ok(r) for r in rs)}/{len(rs)}"

    lines = ["# The leg on two and on three supports", "",
             "Written by `scripts/limbs_report.py` from this folder's trials.csv, which `scripts/limbs.sh` makes",
             "(it runs the six sweeps into runs/, which git ignores, and calls the report). "
             "`wall_time.txt` says when and at which commit.", "",
             "Three limbs, each a limb file under `models/` and a scene:", ""]
    lines += [f"- `{limb}`: {title}" for limb, title in LIMBS]
    lines += ["", "| Limb | Fig. 4 goals succeeded | Table I Goal 1 | Table I Goal 2 |", "|---|---|---|---|"]
    lines += [f"| {limb} | {fig4_count(limb)} | {t1_count(limb, 'goal1')} | {t1_count(limb, 'goal2')} |"
              for limb, _ in LIMBS]
    # What the third support changes, on the trials that both the paper's leg and the other limb lift.
    lines += ["", "## What the third support changes", "",
              "On the trials (Fig. 4 and Table I) that both the paper's two-paddle leg and the other limb complete",
              "successfully: the mean of each paddle's peak normal force (N), and the largest slip (cm).", "",
              "| Limb | Trials both lift | thigh paddle | shank paddle | heel paddle | max slip |",
              "|---|---|---|---|---|---|"]
    base = {key(r): r for r in rows if r["limb"] == "two_paddles"}
    for limb, _ in LIMBS[1:]:
        pairs = [(base[key(r)], r) for r in rows
                 if r["limb"] == limb and key(r) in base and ok(r) and ok(base[key(r)])]

        def mean(values, digits=1):
            values = [v for v in values if not math.isnan(v)]
            return fmt(statistics.mean(values), digits) if values else "-"
        cells = []
        for p in PADDLES:
            two = mean([num(a.get(f"peak_fn_{p}", "")) for a, _ in pairs])
            three = mean([num(b.get(f"peak_fn_{p}", "")) for _, b in pairs])
            cells.append(three if p == "heel" else f"{two} → {three}")
        slip = f"{mean([num(a['max_slip_cm']) for a, _ in pairs], 2)} → {mean([num(b['max_slip_cm']) for _, b in pairs], 2)}"
        lines.append(f"| {limb} | {len(pairs)} | " + " | ".join(cells) + f" | {slip} |")
    lines += ["", "Arrows: the paper's leg → this limb, over the same trials.", "",
              "Files: `trials.csv` (every trial), [table1.md](table1.md), [fig4.md](fig4.md), `fig4.png`:", "",
              "![Fig. 4's goals on each limb](fig4.png)"]
    return lines


def main(out):
    rows = collect(out)
    with open(os.path.join(out, "trials.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, lineterminator="\n", restval="")
        w.writeheader()
        for r in rows:
            w.writerow(r)
    rows = read_csv(os.path.join(out, "trials.csv"))  # what is committed, read back
    with open(os.path.join(out, "table1.md"), "w") as f:
        f.write("\n".join(table1(rows)) + "\n")
    with open(os.path.join(out, "fig4.md"), "w") as f:
        f.write("\n".join(fig4(rows)) + "\n")
    plot(rows, os.path.join(out, "fig4.png"))
    with open(os.path.join(out, "README.md.tmp"), "w") as f:
        f.write("\n".join(report_lines(rows)) + "\n")
    os.replace(os.path.join(out, "README.md.tmp"), os.path.join(out, "README.md"))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "results/limbs")
