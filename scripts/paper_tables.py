#!/usr/bin/env python3
"""Paper tables from the two run folders under results/paper/:
fig4.csv (one row per goal of the Fig. 4 study), table1.csv (Table I per goal,
ours) and table1.md (the paper's Table I beside ours, and every trial).
Deterministic: the same run folders give the same files."""
import csv
import math
import os
import sys

PAPER = {  # Table I of Chow & Kemp
    "goal1": {"success": "8/9", "slip": "0.51 ± 0.098", "r2": "0.993 ± 0.005", "force": "91.996 ± 10.891", "max": "105.025"},
    "goal2": {"success": "8/9", "slip": "0.374 ± 0.120", "r2": "0.998 ± 0.004", "force": "102.927 ± 2.121", "max": "105.240"},
}


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def fmt(x, digits):
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{digits}f}"


def mean_sd(values):
    if not values:
        return float("nan"), float("nan")
    m = sum(values) / len(values)
    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1)) if len(values) > 1 else 0.0
    return m, sd


def main(out):
    fig4 = read(os.path.join(out, "fig4", "summary.csv"))
    with open(os.path.join(out, "fig4.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["goal_thigh", "goal_shank", "id", "success", "failure", "platform_contact", "time_to_goal",
                    "allowed_time", "mean_r2", "max_force", "mean_slip_cm", "soft_steps"])
        for r in fig4:
            w.writerow([r["goal_thigh"], r["goal_shank"], r["id"], r["success"], r["failure"], r["platform_contact"],
                        r["time_to_goal"], r["allowed_time"], r["mean_r2"], r["max_force"], r["mean_slip_cm"],
                        r["soft_steps"]])
    trials = read(os.path.join(out, "table1", "summary.csv"))
    groups = {}
    for r in trials:
        groups.setdefault(r["group"], []).append(r)
    with open(os.path.join(out, "table1.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["goal", "trials", "successes", "mean_slip_cm", "sd_slip_cm", "mean_r2", "sd_r2", "mean_max_force",
                    "sd_max_force", "max_max_force"])
        summary = {}
        for g, rows in groups.items():
            ok = [r for r in rows if r["success"] == "true"]
            slip = mean_sd([float(r["mean_slip_cm"]) for r in ok])
            r2 = mean_sd([float(r["mean_r2"]) for r in ok])
            force = mean_sd([float(r["max_force"]) for r in ok])
            top = max((float(r["max_force"]) for r in ok), default=float("nan"))
            summary[g] = (len(ok), len(rows), slip, r2, force, top)
            w.writerow([g, len(rows), len(ok), repr(slip[0]), repr(slip[1]), repr(r2[0]), repr(r2[1]), repr(force[0]),
                        repr(force[1]), repr(top)])
    lines = ["# Table I: paper vs. limbmpc", "",
             "Means ± sample SD over each goal's successful trials. Slip: the paddle centre's largest distance along its",
             "link from where it started, mean of the two paddles (cm).", "",
             "| Goal | | Success | Mean Slip (cm) | Mean Linear Fit (R²) | Mean Max Force (N) | Max Max Force (N) |",
             "|---|---|---|---|---|---|---|"]
    for g in sorted(summary):
        ok, n, slip, r2, force, top = summary[g]
        p = PAPER.get(g, {})
        lines.append(f"| {g} | paper | {p.get('success', '-')} trials | {p.get('slip', '-')} | {p.get('r2', '-')} | {p.get('force', '-')} | {p.get('max', '-')} |")
        lines.append(f"| {g} | limbmpc | {ok}/{n} trials | {fmt(slip[0], 3)} ± {fmt(slip[1], 3)} | {fmt(r2[0], 4)} ± {fmt(r2[1], 4)} | "
                     f"{fmt(force[0], 2)} ± {fmt(force[1], 2)} | {fmt(top, 2)} |")
    lines += ["", "## Every trial", "",
              "| Trial | Success | Failure | Goal reached (s) | Start reached (s) | T (s) | Slip (cm) | CoP shift (cm) | R² | Max force (N) | Soft steps |",
              "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in trials:
        def num(k, d):
            v = float(r[k])
            return "-" if v < 0 or math.isnan(v) else f"{v:.{d}f}"
        lines.append(f"| {r['id']} | {r['success']} | {r['failure'] or '-'} | {num('time_to_goal', 1)} | {num('time_to_start', 1)} | "
                     f"{num('allowed_time', 1)} | {num('max_slip_cm', 3)} | {num('max_contact_shift_cm', 2)} | {num('mean_r2', 4)} | "
                     f"{num('max_force', 1)} | {r['soft_steps']} |")
    with open(os.path.join(out, "table1.md"), "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "results/paper")
