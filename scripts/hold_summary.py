#!/usr/bin/env python3
"""Summary of the hold study's trials (scripts/hold_study.sh): per variant and
goal, success, whether the goal hold was achieved, the hold's deviation, the
time to the goal and the largest force. Usage: hold_summary.py OUT [out.csv]"""
import csv
import json
import os
import sys


def hold_stats(trial):
    rows = list(csv.DictReader(open(os.path.join(trial, "steps.csv"))))
    hold = [r for r in rows if r["phase"] == "hold_goal"]
    achieved = any(r["phase"] in ("lower", "hold_start") for r in rows)
    if not hold:
        return achieved, float("nan"), float("nan"), 0.0
    g = (float(hold[0]["qdes_thigh"]), float(hold[0]["qdes_shank"]))
    dev = [max(abs(float(r["q_thigh"]) - g[0]), abs(float(r["q_shank"]) - g[1])) for r in hold]
    t = [float(r["time"]) for r in hold]
    # Peak-to-peak of the shank angle in the hold: the oscillation's size.
    qs = [float(r["q_shank"]) for r in hold]
    return achieved, max(dev), max(qs) - min(qs), t[-1] - t[0] + 1.0 / 3.0


def main(out, dst=None):
    table = []
    for variant in sorted(os.listdir(out)):
        vdir = os.path.join(out, variant)
        if not os.path.isdir(vdir):
            continue
        for goal in sorted(os.listdir(vdir)):
            trial = os.path.join(vdir, goal)
            if not os.path.exists(os.path.join(trial, "summary.json")):
                continue
            s = json.load(open(os.path.join(trial, "summary.json")))
            reached_lower, dev, p2p, dur = hold_stats(trial)
            # The trial's own verdict: a hold that ran into its time cap also
            # goes on to the lowering, so reaching it does not mean it held.
            # (Trials older than the held_goal metric: reaching the lowering.)
            achieved = s.get("held_goal", reached_lower)
            table.append({
                "variant": variant, "goal": goal, "success": s["success"], "failure": s["failure"],
                "hold_achieved": achieved, "hold_max_dev": dev, "hold_shank_p2p": p2p, "hold_seconds": dur,
                "time_to_goal": s["time_to_goal"], "time_to_start": s["time_to_start"],
                "max_force": s["max_force"], "mean_r2": s["mean_r2"], "max_slip_cm": s["max_slip_cm"],
                "soft_steps": s["soft_steps"], "prediction_rms_q": s["prediction_rms_q"],
            })
    keys = list(table[0].keys())
    w = csv.DictWriter(open(dst, "w") if dst else sys.stdout, keys)
    w.writeheader()
    for r in table:
        w.writerow({k: (f"{v:.4g}" if isinstance(v, float) else v) for k, v in r.items()})


if __name__ == "__main__":
    main(*sys.argv[1:])
