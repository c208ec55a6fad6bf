#!/usr/bin/python3
"""Writes results/planning/README.md (and each run's trials_brief.csv) from the
planning study's run folders: scripts/planning.sh calls it.

    /usr/bin/python3 scripts/planning_report.py results/planning

Every number below comes from the run folders' summary.csv and timing.csv
and, while the trial folders exist, the trials' own timing.csv (solve
times) and steps.csv (the adaptive estimates at the end of each trial),
which are first condensed into <run>/trials_brief.csv: the README is
rewritten from those briefs when the trial folders are gone.
"""
import csv
import math
import os
import statistics
import sys

CONTROLLERS = ["paper_mpc", "tracking_mpc", "horizon3", "horizon5", "horizon10", "horizon5_relin", "adaptive",
               "combined"]
SCENARIOS = [
    ("passive", "passive moments 0-3 x the model's (Riener & Edrich), Goals 1, 2"),
    ("table1_30", "Table I's nine settings with +-30 % mass/length model error, Goals 1, 2"),
    ("edge", "the dense leg map's straight-knee edge (17 goals, configs/planning_edge.yaml)"),
    ("arm", "the arm's goal map (20 goals, 1 N force floor)"),
    ("dense", "the dense leg map (134 goals, configs/planning_dense.yaml; unreachable ones not run)"),
    ("population", "six bodies x passive moments none / healthy / stiff x the model with and without them, "
                   "Goals 1-3 (configs/population.yaml, 108 trials)"),
]
DESCRIPTION = {
    "paper_mpc": "the paper's one-step MPC",
    "tracking_mpc": "beyond_paper's controller (velocity_gain 9)",
    "horizon3": "horizon_mpc, N = 3",
    "horizon5": "horizon_mpc, N = 5",
    "horizon10": "horizon_mpc, N = 10",
    "horizon5_relin": "horizon_mpc, N = 5, re-linearised along the plan",
    "adaptive": "adaptive_mpc (one step, estimates online)",
    "combined": "adaptive_mpc, N = 5, velocity_gain 9",
}
ESTIMATES = ["est_mass", "est_length", "est_passive", "est_stiffness"]
BRIEF = ["id", "group", "reachable", "success", "held_goal", "max_force", "max_slip_cm", "time_to_goal",
         "prediction_rms_q", "prediction_rms_f", "failure", "git_commit", "overhead", "solve_median_s", "solve_p99_s",
         "solve_max_s", "steps"] + ESTIMATES


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def quantile(values, q):
    s = sorted(values)
    if not s:
        return float("nan")
    return s[min(len(s) - 1, int(q * (len(s) - 1) + 0.5))]


def brief(run):
    """One line per trial; from the trial folders if present, else the brief written before."""
    path = os.path.join(run, "trials_brief.csv")
    trials = os.path.join(run, "trials")
    if not os.path.isdir(trials):
        return read_csv(path) if os.path.exists(path) else []
    timing = {r["id"]: r for r in read_csv(os.path.join(run, "timing.csv"))} if os.path.exists(
        os.path.join(run, "timing.csv")) else {}
    rows = []
    for s in read_csv(os.path.join(run, "summary.csv")):
        row = {k: s.get(k, "") for k in BRIEF}
        row["overhead"] = timing.get(s["id"], {}).get("overhead", "")
        folder = os.path.join(trials, s["id"])
        solves = []
        if os.path.exists(os.path.join(folder, "timing.csv")):
            solves = [float(r["solve_seconds"]) for r in read_csv(os.path.join(folder, "timing.csv"))]
        row["solve_median_s"] = repr(quantile(solves, 0.5)) if solves else ""
        row["solve_p99_s"] = repr(quantile(solves, 0.99)) if solves else ""
        row["solve_max_s"] = repr(max(solves)) if solves else ""
        row["steps"] = str(len(solves))
        steps_path = os.path.join(folder, "steps.csv")
        if os.path.exists(steps_path):
            steps = read_csv(steps_path)
            if steps and "est_mass" in steps[-1]:
                for e in ESTIMATES:
                    row[e] = steps[-1][e]
        rows.append(row)
    with open(path + ".tmp", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=BRIEF, lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
    os.replace(path + ".tmp", path)
    return rows


def num(x):
    try:
        return float(x)
    except (TypeError, ValueError):
        return float("nan")


def yes(x):
    return str(x).lower() == "true"


def fmt(x, digits=1):
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{digits}f}"


def summarise(rows):
    reach = [r for r in rows if yes(r["reachable"])]
    ok = [r for r in reach if yes(r["success"])]
    solves_med = [num(r["solve_median_s"]) for r in reach if r["solve_median_s"]]
    solves_p99 = [num(r["solve_p99_s"]) for r in reach if r["solve_p99_s"]]
    over = [num(r["overhead"]) for r in reach if r["overhead"]]
    return {
        "n": len(rows), "reachable": len(reach), "success": len(ok),
        "held": sum(yes(r["held_goal"]) for r in reach),
        "force": max((num(r["max_force"]) for r in reach), default=float("nan")),
        "slip": max((num(r["max_slip_cm"]) for r in reach), default=float("nan")),
        "ttg": statistics.median([num(r["time_to_goal"]) for r in ok]) if ok else float("nan"),
        "pq": statistics.median([num(r["prediction_rms_q"]) for r in reach]) * 1e3 if reach else float("nan"),
        "pf": statistics.median([num(r["prediction_rms_f"]) for r in reach]) if reach else float("nan"),
        "solve": statistics.median(solves_med) * 1e6 if solves_med else float("nan"),
        "solve99": statistics.median(solves_p99) * 1e6 if solves_p99 else float("nan"),
        "overhead": statistics.median(over) * 100 if over else float("nan"),
        "failures": sorted({r["failure"] for r in reach if not yes(r["success"]) and r["failure"]}),
        "failed_ids": [r["id"] for r in reach if not yes(r["success"])],
        "not_held": [r["id"] for r in reach if not yes(r["held_goal"])],
        "commits": {r["git_commit"][:7] for r in rows if r["git_commit"]},
    }


def truth(scenario, group):
    """True scales (what the estimates should reach) of a trial's setting, or None where unknown."""
    t = {"est_mass": None, "est_length": None, "est_passive": None}
    if scenario == "table1_30":
        m = l = 1.0
        if group.startswith("mass"):
            m = float(group[4:])
        elif group.startswith("length"):
            l = float(group[6:])
        elif group.startswith("both"):
            m = l = float(group[4:])
        t["est_mass"], t["est_length"] = 1.0 / m, 1.0 / l
    elif scenario == "passive":
        t["est_mass"], t["est_length"], t["est_passive"] = 1.0, 1.0, float(group[len("passive"):])
    return t


def main(root):
    lines = ["# Planning ahead and learning the person: horizon_mpc and adaptive_mpc", "",
             "Written by `scripts/planning_report.py` from the run folders below (`scripts/planning.sh` runs them; "
             "docs/planning.md explains the controllers and the measurements). Do not edit by hand.", ""]
    runs = {}
    for scenario, _ in SCENARIOS:
        for c in CONTROLLERS:
            run = os.path.join(root, scenario, c)
            if os.path.exists(os.path.join(run, "summary.csv")) or os.path.exists(
                    os.path.join(run, "trials_brief.csv")):
                runs[(scenario, c)] = brief(run)
    commits = set()
    for rows in runs.values():
        commits |= summarise(rows)["commits"]
    lines += [f"Commit(s) that produced the trials: {', '.join(sorted(commits)) or '-'}.", ""]
    missing = [f"{sc}/{c}" for sc, _ in SCENARIOS for c in CONTROLLERS if (sc, c) not in runs]
    if missing:
        lines += ["Not run (scripts/planning.sh runs them in priority order; the session's time ran out): " +
                  ", ".join(missing) + ".", ""]
    lines += ["Columns: success as the paper defines it, of the reachable goals (unreachable ones are not run); held: "
              "the 5 s hold at the goal completed; peak force: the largest paddle force of any trial (N); slip: the "
              "largest slip of any trial (cm); time to goal: median over successful trials (s); prediction error: "
              "median over trials of the one-step prediction RMS error of the joint angles (mrad) and forces (N); "
              "solve: median over trials of each trial's median controller step time (us), and the median of their p99s (one "
              "preempted step on this shared machine is a trial's p99); "
              "overhead: median over trials of wall time over the trial's own physics, minus 1.", ""]
    for scenario, title in SCENARIOS:
        present = [c for c in CONTROLLERS if (scenario, c) in runs]
        if not present:
            continue
        lines += [f"## {scenario}: {title}", "",
                  "| controller | success | held | peak force (N) | slip (cm) | time to goal (s) | prediction q (mrad) "
                  "| prediction f (N) | solve median / p99 (us) | overhead (%) |",
                  "|---|---|---|---:|---:|---:|---:|---:|---:|---:|"]
        notes = []
        for c in present:
            s = summarise(runs[(scenario, c)])
            unreach = s["n"] - s["reachable"]
            lines.append(
                f"| {c} | {s['success']}/{s['reachable']}{f' ({unreach} unreachable)' if unreach else ''} | "
                f"{s['held']}/{s['reachable']} | {fmt(s['force'])} | {fmt(s['slip'], 2)} | {fmt(s['ttg'])} | "
                f"{fmt(s['pq'], 2)} | {fmt(s['pf'], 2)} | {fmt(s['solve'], 0)} / {fmt(s['solve99'], 0)} | "
                f"{fmt(s['overhead'], 1)} |")
            if s["failed_ids"]:
                notes.append(f"- {c}: failed {', '.join(s['failed_ids'])} ({'; '.join(s['failures'])})")
            if s["not_held"]:
                notes.append(f"- {c}: not held {', '.join(s['not_held'])}")
        lines += [""] + (["Failures and goals not held:", ""] + notes + [""] if notes else [])
        # The adaptive controllers' estimates against the truth, where it is known.
        for c in ("adaptive", "combined"):
            rows = [r for r in runs.get((scenario, c), []) if r.get("est_mass")]
            if not rows or scenario in ("edge", "arm", "dense", "population"):
                continue
            lines += [f"Estimates of `{c}` at the end of each trial (factor on the configured model; truth in brackets):",
                      "", "| trial | mass | length | passive | stiffness |", "|---|---|---|---|---|"]
            within = {e: [0, 0] for e in ESTIMATES[:3]}
            for r in rows:
                t = truth(scenario, r["group"])
                cells = []
                for e in ESTIMATES:
                    v = num(r[e])
                    tv = t.get(e)
                    cells.append(f"{v:.3f}" + (f" ({tv:.3f})" if tv is not None else ""))
                    if tv is not None and tv > 0:
                        within[e][1] += 1
                        within[e][0] += abs(v / tv - 1.0) <= 0.10
                lines.append(f"| {r['id']} | " + " | ".join(cells) + " |")
            lines += ["", "Within 10 % of the truth: " + ", ".join(
                f"{e[4:]} {k}/{n}" for e, (k, n) in within.items() if n) + " (passive: only where the truth is "
                "known and nonzero; stiffness: the effective stiffness includes the tissue, no truth to compare).", ""]
    # The prediction-error target: adaptive vs paper under +-30 % model error.
    rows_p = runs.get(("table1_30", "paper_mpc"), [])
    rows_a = runs.get(("table1_30", "adaptive"), [])
    err = lambda rows: [num(r["prediction_rms_q"]) * 1e3 for r in rows if not r["group"].startswith("k")]
    nominal = lambda rows: [num(r["prediction_rms_q"]) * 1e3 for r in rows if r["group"].startswith("k")]
    if rows_p and rows_a:
        p, a, n0 = statistics.median(err(rows_p)), statistics.median(err(rows_a)), statistics.median(nominal(rows_p))
        pf = statistics.median([num(r["prediction_rms_f"]) for r in rows_p if not r["group"].startswith("k")])
        af = statistics.median([num(r["prediction_rms_f"]) for r in rows_a if not r["group"].startswith("k")])
        lines += ["## One-step prediction error under +-30 % model error (table1_30's 12 model-error trials)", "",
                  f"- paper_mpc: median {p:.2f} mrad, {pf:.2f} N; adaptive_mpc: median {a:.2f} mrad, {af:.2f} N "
                  f"(ratio {a / p:.2f} in q, {af / pf:.2f} in f; the target was 0.5).",
                  f"- paper_mpc with the exact model (the k500, k1000, k2000 trials): median {n0:.2f} mrad: the part "
                  "of the error no parameter estimate can remove is at least about this (the quasistatic model's own "
                  "error: the leg is still moving when it is measured).", ""]
    with open(os.path.join(root, "README.md.tmp"), "w") as f:
        f.write("\n".join(lines))
    os.replace(os.path.join(root, "README.md.tmp"), os.path.join(root, "README.md"))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "results/planning")
