#!/usr/bin/env python3
"""Tables of the population study (configs/population.yaml) from its run
folder: population.csv (one row per trial with the body's sex, stature and
mass, both readings of success, and the force the passive moments add) and
bodies.md (a table per body, and a summary over all of them).

`success` is the trial's own (summary.csv): the paper's criteria (Sec. IV-E),
goal and start each reached within T, no paddle slipping over 1.5 cm.
`held`: both 5 s holds (at the goal, at the start) completed, not a
criterion. Nothing is recomputed here.
Deterministic: the same run folder gives the same files.
Usage: population_tables.py results/population"""
import csv
import math
import os
import sys

from limbmpc_files import fmt, num, read_csv


def in_order(values):
    """Distinct values in the order they first appear (the sweep's order)."""
    return list(dict.fromkeys(values))


def human_of(run, trial_id):
    """sex, stature and mass from a trial's resolved config (trial.yaml)."""
    out, inside = {}, False
    with open(os.path.join(run, "trials", trial_id, "trial.yaml")) as f:
        for line in f:
            if not line.startswith(" "):
                inside = line.startswith("human:")
                continue
            if inside:
                key, _, value = line.strip().partition(": ")
                out[key] = value.strip('"')
    return out["sex"], float(out["stature"]), float(out["mass"])


def main(run):
    rows = read_csv(os.path.join(run, "summary.csv"))
    table = []
    for r in rows:
        sex, stature, mass = human_of(run, r["id"])
        table.append({
            "id": r["id"], "goal": r["id"].split("-")[0], "body": r["body"], "sex": sex, "stature": stature,
            "mass": mass, "passive": r["passive"], "model": r["model"], "success": r["success"] == "true",
            "held": r["held_goal"] == "true" and r["held_start"] == "true", "failure": r["failure"], "allowed_time": num(r["allowed_time"]),
            "time_to_goal": num(r["time_to_goal"]), "time_to_start": num(r["time_to_start"]),
            "max_slip_cm": num(r["max_slip_cm"]), "max_force": num(r["max_force"]),
        })
    BODIES = in_order(t["body"] for t in table)
    PASSIVE = in_order(t["passive"] for t in table)
    MODELS = in_order(t["model"] for t in table)
    by_key = {(t["body"], t["goal"], t["passive"], t["model"]): t for t in table}
    for t in table:
        t["force_added"] = t["max_force"] - by_key[(t["body"], t["goal"], "none", t["model"])]["max_force"]
    columns = ["id", "goal", "body", "sex", "stature", "mass", "passive", "model", "success", "held", "failure",
               "allowed_time", "time_to_goal", "time_to_start", "max_slip_cm", "max_force", "force_added"]
    with open(os.path.join(run, "population.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(columns)
        for t in table:
            w.writerow(["true" if t[c] is True else "false" if t[c] is False else
                        ("" if isinstance(t[c], float) and math.isnan(t[c]) else repr(t[c]) if isinstance(t[c], float) else t[c])
                        for c in columns])

    goals = sorted({t["goal"] for t in table})
    md = ["# Population study: who it works for", "",
          "From the sweep in this run folder's `config.yaml` (scripts/population_tables.py). `success`: the paper's "
          "criteria (goal and start each within T, slip ≤ 1.5 cm); `held`: both 5 s holds completed (not a criterion). "
          "`+force`: the largest paddle force minus that of the same body, goal and "
          "model without passive moments. Model `h`: the controller's h(q) is the person's passive "
          "moments; `no_h`: h = 0 (with passive moments off the two are the same trial).", "", "## Summary", "",
          "Counts, and the means of the first two force columns, are over all the trials of a row, failures included; "
          "the last force column is over its successful trials only.", "",
          "| passive | model | success | held | mean max force, all trials (N) | mean +force, all trials (N) | mean max force, successes (N) |",
          "|---|---|---|---|---|---|---|"]
    for p in PASSIVE:
        for m in MODELS:
            sel = [t for t in table if t["passive"] == p and t["model"] == m]
            ok = [t["max_force"] for t in sel if t["success"]]
            md.append(f"| {p} | {m} | {sum(t['success'] for t in sel)}/{len(sel)} | {sum(t['held'] for t in sel)}/{len(sel)} "
                      f"| {fmt(sum(t['max_force'] for t in sel) / len(sel), 1)} | {fmt(sum(t['force_added'] for t in sel) / len(sel), 1)} "
                      f"| {fmt(sum(ok) / len(ok), 1) if ok else '-'} |")
    md += ["", "Largest paddle force (N), model with h(q): " + " / ".join(PASSIVE) + " passive moments; `*` marks a failed trial.",
           "", "| body | " + " | ".join(goals) + " |", "|---|" + "---|" * len(goals)]
    for b in BODIES:
        cells = []
        for g in goals:
            cells.append(" / ".join(fmt(by_key[(b, g, p, "h")]["max_force"], 1) + ("" if by_key[(b, g, p, "h")]["success"] else "*")
                                    for p in PASSIVE))
        md.append(f"| {b} | " + " | ".join(cells) + " |")
    sel = [t for t in table if t["passive"] == "healthy" and t["model"] == "h"]
    if sel:
        md += ["", f"Healthy passive moments with h(q) in the model: {sum(t['success'] for t in sel)}/{len(sel)} succeed "
               f"({100 * sum(t['success'] for t in sel) / len(sel):.0f} %), {sum(t['held'] for t in sel)}/{len(sel)} hold both."]
    for b in BODIES:
        any_t = next(t for t in table if t["body"] == b)
        md += ["", f"## {b}: {any_t['sex']}, {any_t['stature']:g} m, {any_t['mass']:g} kg", "",
               "| goal | passive | model | success | held | to goal (s) | to start (s) | T (s) | max slip (cm) | max force (N) | +force (N) | failure |",
               "|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for g in goals:
            for p in PASSIVE:
                for m in MODELS:
                    t = by_key[(b, g, p, m)]
                    md.append(f"| {g} | {p} | {m} | {'yes' if t['success'] else 'no'} | {'yes' if t['held'] else 'no'} "
                              f"| {fmt(t['time_to_goal'], 1) if t['time_to_goal'] >= 0 else '-'} "
                              f"| {fmt(t['time_to_start'], 1) if t['time_to_start'] >= 0 else '-'} | {fmt(t['allowed_time'], 1)} "
                              f"| {fmt(t['max_slip_cm'], 3)} | {fmt(t['max_force'], 1)} | {fmt(t['force_added'], 1)} | {t['failure'] or ''} |")
    with open(os.path.join(run, "bodies.md"), "w") as f:
        f.write("\n".join(md) + "\n")


if __name__ == "__main__":
    main(sys.argv[1])
