#!/usr/bin/env python3
"""Paper tables from the two run folders under results/paper/. Computes no
statistic itself: Table I is `limbmpc report`'s table.csv (the one place it
is computed); this script puts the paper's row beside ours and lists the
trials. Writes fig4.csv (one row per goal of the Fig. 4 study, from its
summary.csv), table1.csv (a copy of table1/table.csv) and table1.md.
Deterministic: the same run folders give the same files."""
import csv
import os
import shutil
import sys

from limbmpc_files import fmt, num, read_csv

PAPER = {  # Table I of Chow & Kemp
    "goal1": {"success": "8/9", "slip": "0.51 ± 0.098", "r2": "0.993 ± 0.005", "force": "91.996 ± 10.891", "max": "105.025"},
    "goal2": {"success": "8/9", "slip": "0.374 ± 0.120", "r2": "0.998 ± 0.004", "force": "102.927 ± 2.121", "max": "105.240"},
}
FIG4_COLUMNS = ["goal_thigh", "goal_shank", "id", "reachable", "goal_clearance", "unreachable_reason", "success",
                "failure", "held_goal", "hold_goal_deviation",
                "held_start", "platform_contact", "time_to_goal", "time_to_start", "allowed_time", "mean_r2", "max_force",
                "mean_slip_cm", "soft_steps"]


def main(out):
    fig4 = read_csv(os.path.join(out, "fig4", "summary.csv"))
    with open(os.path.join(out, "fig4.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(FIG4_COLUMNS)
        for r in fig4:
            w.writerow([r[c] for c in FIG4_COLUMNS])
    shutil.copyfile(os.path.join(out, "table1", "table.csv"), os.path.join(out, "table1.csv"))
    table = read_csv(os.path.join(out, "table1.csv"))
    trials = read_csv(os.path.join(out, "table1", "summary.csv"))
    lines = ["# Table I: paper vs. limbmpc", "",
             "Means ± sample SD over each goal's successful trials (`limbmpc report`, table1/table.csv); Success and",
             "Held count over all its trials, failures included. Slip: the paddle centre's largest distance along its",
             "link from where it started, mean of the two paddles (cm).", "",
             "| Goal | | Success | Held (goal, start) | Mean Slip (cm) | Mean Linear Fit (R²) | Mean Max Force (N) | Max Max Force (N) |",
             "|---|---|---|---|---|---|---|---|"]
    for row in sorted(table, key=lambda r: r["group"]):
        g = row["group"]
        p = PAPER.get(g, {})
        lines.append(f"| {g} | paper | {p.get('success', '-')} trials | - | {p.get('slip', '-')} | {p.get('r2', '-')} | "
                     f"{p.get('force', '-')} | {p.get('max', '-')} |")
        lines.append(f"| {g} | limbmpc | {row['successes']}/{row['trials']} trials | {row['held_goal']}, {row['held_start']} | "
                     f"{fmt(row['mean_slip_cm'], 3)} ± "
                     f"{fmt(row['sd_slip_cm'], 3)} | {fmt(row['mean_r2'], 4)} ± {fmt(row['sd_r2'], 4)} | "
                     f"{fmt(row['mean_max_force'], 2)} ± {fmt(row['sd_max_force'], 2)} | {fmt(row['max_max_force'], 2)} |")
    lines += ["", "## Every trial", "",
              "| Trial | Success | Failure | Goal reached (s) | Held at goal (largest deviation, rad) | Start reached (s) | Held at start | T (s) | Max slip (cm) | CoP shift (cm) | R² | Max force (N) | Soft steps |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in trials:
        def cell(k, d):
            v = num(r[k])
            return "-" if v < 0 else fmt(v, d)
        lines.append(f"| {r['id']} | {r['success']} | {r['failure'] or '-'} | {cell('time_to_goal', 1)} | "
                     f"{r['held_goal']} ({cell('hold_goal_deviation', 3)}) | {cell('time_to_start', 1)} | {r['held_start']} | "
                     f"{cell('allowed_time', 1)} | {cell('max_slip_cm', 3)} | "
                     f"{cell('max_contact_shift_cm', 2)} | {cell('mean_r2', 4)} | {cell('max_force', 1)} | {r['soft_steps']} |")
    with open(os.path.join(out, "table1.md"), "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "results/paper")
