#!/usr/bin/env python3
"""The soft-tissue study's committed files, from its run folders (scripts/tissue.sh).

Reads OUT/runs/<paper|beyond>-<table1|fig4>/ (summary.csv, and each trial's
summary.json for each paddle's peak force over every physics step) and
writes into OUT:
  trials.csv  one row per trial of both controllers and both studies
  table1.md   Table I per controller and tissue, beside the paper's Table I
  fig4.md     Fig. 4's 25 goals: the outcome of each per controller and tissue
  fig4.png    the goal maps, one per controller and tissue
  README.md   the study's report (report_lines; also scripts/study_reports.py tissue)
Every number in them is computed here from the run folders (trials.csv from
them, the rest from trials.csv read back). Deterministic: the same run
folders give the same files."""
import csv
import math
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from limbmpc_files import fmt, num, read_csv, read_json  # noqa: E402
from paper_tables import PAPER  # noqa: E402  Table I of Chow & Kemp, quoted beside ours

CONTROLLERS = [("paper", "the paper's controller (`configs/tissue/*.yaml` as they are)"),
               ("beyond", "beyond_paper (`--with configs/beyond_paper.yaml`: tracking_mpc, planned path, "
                          "unreachable goals reported and not run)")]
# The tissue options of configs/tissue/*.yaml: (option, human.tissue, model.tissue).
TISSUES = [("none", "none", "false"), ("relaxed", "relaxed", "false"), ("relaxed_model", "relaxed", "true"),
           ("tensed", "tensed", "false"), ("tensed_model", "tensed", "true")]
PADDLES = ["thigh", "shank"]
COLUMNS = (["controller", "study", "id", "goal", "tissue", "human_tissue", "model_tissue", "setting",
            "goal_thigh", "goal_shank", "reachable", "ran", "success", "failure", "held_goal", "held_start",
            "time_to_goal", "mean_slip_cm", "max_slip_cm", "mean_r2", "max_force"] +
           [f"max_force_{p}" for p in PADDLES] +
           ["platform_contact", "prediction_rms_q", "change_rms_q", "prediction_rms_f", "change_rms_f", "git_commit"])


def collect(out):
    rows = []
    tissue_of = {t: (h, m) for t, h, m in TISSUES}
    for controller, _ in CONTROLLERS:
        for study in ("table1", "fig4"):
            run = os.path.join(out, "runs", f"{controller}-{study}")
            for s in read_csv(os.path.join(run, "summary.csv")):
                tissue = s["tissue"]
                goal = s["id"][:-len(f"-{tissue}-{s['setting']}")] if study == "table1" else s["id"][:-len(f"-{tissue}")]
                r = {k: s.get(k, "") for k in COLUMNS}
                r.update({"controller": controller, "study": study, "goal": goal,
                          "human_tissue": tissue_of[tissue][0], "model_tissue": tissue_of[tissue][1],
                          "setting": s.get("setting", "") if study == "table1" else "",
                          "ran": "false" if s["failure"].startswith("unreachable:") else "true",
                          "failure": s["failure"] or s["error"]})
                summary = os.path.join(run, "trials", s["id"], "summary.json")
                if os.path.exists(summary):
                    j = read_json(summary)
                    for p in PADDLES:
                        v = j.get(f"max_force_{p}")
                        r[f"max_force_{p}"] = "" if v is None else repr(float(v))
                rows.append(r)
    return rows


# ---------------------------------------------------------------- helpers

def ok(r):
    return r["success"] == "true"


def mean_sd(values, digits):
    values = [v for v in values if not math.isnan(v)]
    if not values:
        return "-"
    if len(values) == 1:
        return fmt(values[0], digits)
    return f"{fmt(statistics.mean(values), digits)} ± {fmt(statistics.stdev(values), digits)}"


def mean(values, digits):
    values = [v for v in values if not math.isnan(v)]
    return fmt(statistics.mean(values), digits) if values else "-"


def select(rows, controller, study, tissue=None, goal=None):
    return [r for r in rows if r["controller"] == controller and r["study"] == study and
            (tissue is None or r["tissue"] == tissue) and (goal is None or r["goal"] == goal)]


def maximum(values, digits):
    values = [v for v in values if not math.isnan(v)]
    return fmt(max(values), digits) if values else "-"


def table1_row(trials, label):
    """A Table I row in the paper's columns, then ours: means ± SD over successes."""
    good = [r for r in trials if ok(r)]
    return (f"| {label} | {len(good)}/{len(trials)} | {sum(r['held_goal'] == 'true' for r in trials)}, "
            f"{sum(r['held_start'] == 'true' for r in trials)} | "
            f"{mean_sd([num(r['mean_slip_cm']) for r in good], 3)} | {mean_sd([num(r['mean_r2']) for r in good], 4)} | "
            f"{mean_sd([num(r['max_force']) for r in good], 2)} | {maximum([num(r['max_force']) for r in good], 2)} | " +
            " | ".join(mean_sd([num(r[f'max_force_{p}']) for r in good], 1) for p in PADDLES) + " | "
            f"{mean_sd([num(r['prediction_rms_q']) for r in trials], 4)} | {mean_sd([num(r['prediction_rms_f']) for r in trials], 2)} |")


TABLE1_HEAD = ["| Goal, source | Success | Held (goal, start) | Mean Slip (cm) | Mean Linear Fit (R²) | Mean Max Force (N) | "
               "Max Max Force (N) | Peak force thigh paddle (N) | Peak force shank paddle (N) | Prediction RMS q (rad) | "
               "Prediction RMS f (N) |",
               "|---|---|---|---|---|---|---|---|---|---|---|"]
TABLE1_NOTE = ("Success and Held (the 5 s holds at the goal and back at the start that completed; not a criterion) "
               "count over the goal's nine trials, failures included (as `limbmpc report`'s tables); slip, R² and forces are means ± sample SD over its "
               "successful trials (the paper's convention); the one-step prediction errors (`prediction_rms_q`, "
               "`prediction_rms_f`: the linear model's predicted change of the angles and forces against the change "
               "measured at the next control step, RMS over the trial) are means over all nine. Forces are the largest "
               "|f| over every 1 kHz physics step; Max Force is the larger of the two paddles'. Slip: the paddle "
               "centre's largest distance along its link from where it started, mean of the two paddles (cm). The "
               "paper's rows are Table I of Chow & Kemp, \"Robotic Repositioning of Human Limbs via Model Predictive "
               "Control\" (Success, Mean Slip, R², Mean Max Force, Max Max Force; it gives no other column).")


def paper_row(goal):
    p = PAPER[goal]
    return f"| {goal}: paper (Chow & Kemp, Table I) | {p['success']} | - | {p['slip']} | {p['r2']} | {p['force']} | {p['max']} | - | - | - | - |"


def tissue_words(t):
    h, m = {x: (hh, mm) for x, hh, mm in TISSUES}[t]
    if h == "none":
        return "no tissue"
    return f"{h} tissue, model {'knows it' if m == 'true' else 'blind'}"


def table1(rows):
    lines = ["# Table I with soft tissue under the paddles", "",
             "Written by `scripts/tissue_report.py` from trials.csv (`scripts/tissue.sh`). " + TABLE1_NOTE, ""]
    for controller, title in CONTROLLERS:
        lines += [f"## {controller}: {title}", ""] + TABLE1_HEAD
        for goal in ("goal1", "goal2"):
            lines.append(paper_row(goal))
            for t, _, _ in TISSUES:
                lines.append(table1_row(select(rows, controller, "table1", t, goal), f"{goal}: {tissue_words(t)}"))
        lines.append("")
        fails = [r for r in select(rows, controller, "table1") if not ok(r)]
        if fails:
            lines += ["Failures: " + "; ".join(f"`{r['id']}` ({r['failure']})" for r in fails) + ".", ""]
    return lines


def outcome(r):
    if r["ran"] != "true":
        return "unreachable"
    if ok(r):
        return "held" if r["held_goal"] == "true" else "success"
    return "failed" if r["reachable"] == "true" else "failed_unreachable"


def fig4_counts(rs):
    """(successes, held, reachable, successes of the reachable, ran)."""
    reach = [r for r in rs if r["reachable"] == "true"]
    return (sum(ok(r) for r in rs), sum(ok(r) and r["held_goal"] == "true" for r in rs), len(reach),
            sum(ok(r) for r in reach), sum(r["ran"] == "true" for r in rs))


def fig4(rows):
    lines = ["# Fig. 4's 25 goals with soft tissue under the paddles", "",
             "Written by `scripts/tissue_report.py` from trials.csv (`scripts/tissue.sh`). Outcome per goal: held "
             "(success, and the 5 s hold at the goal completed), success (hold not completed), failed (ran, reachable, "
             "did not meet the criteria), failed, unreachable (ran; the goal pose puts the leg into the platform), or "
             "not run (unreachable, reported and not run: beyond_paper's `protocol.skip_unreachable`).", "",
             "| Controller | Tissue | Success | Held | Reachable goals | Success of the reachable |",
             "|---|---|---|---|---|---|"]
    for controller, _ in CONTROLLERS:
        for t, _, _ in TISSUES:
            rs = select(rows, controller, "fig4", t)
            s, h, n_reach, s_reach, _ = fig4_counts(rs)
            lines.append(f"| {controller} | {tissue_words(t)} | {s}/{len(rs)} | {h} | {n_reach} | {s_reach}/{n_reach} |")
    words = {"held": "held", "success": "success", "failed": "failed", "failed_unreachable": "failed, unreachable",
             "unreachable": "not run"}
    for controller, _ in CONTROLLERS:
        goals = list(dict.fromkeys(r["goal"] for r in select(rows, controller, "fig4")))
        by = {(r["goal"], r["tissue"]): r for r in select(rows, controller, "fig4")}
        lines += ["", f"## {controller}", "",
                  "| Goal (thigh, shank) | " + " | ".join(tissue_words(t) for t, _, _ in TISSUES) + " |",
                  "|---|" + "---|" * len(TISSUES)]
        for g in goals:
            first = by[(g, TISSUES[0][0])]
            cells = []
            for t, _, _ in TISSUES:
                r = by.get((g, t))
                if r is None:
                    cells.append("-")
                else:
                    o = outcome(r)
                    cells.append(words[o] + (f": {r['failure']}" if o.startswith("failed") else ""))
            lines.append(f"| ({num(first['goal_thigh']):g}, {num(first['goal_shank']):g}) | " + " | ".join(cells) + " |")
    return lines


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import rcParams
    rcParams["svg.hashsalt"] = "limbmpc"
    style = {"held": ("o", "tab:green"), "success": ("o", "tab:olive"), "failed": ("x", "tab:red"),
             "failed_unreachable": ("^", "tab:red"), "unreachable": ("^", "0.6")}
    words = {"held": "success, held", "success": "success, hold not completed", "failed": "failed",
             "failed_unreachable": "failed, goal in the platform", "unreachable": "not run: goal in the platform"}
    fig, axes = plt.subplots(len(CONTROLLERS), len(TISSUES), figsize=(2.9 * len(TISSUES), 3.3 * len(CONTROLLERS)),
                             sharex=True, sharey=True)
    for i, (controller, _) in enumerate(CONTROLLERS):
        for j, (t, _, _) in enumerate(TISSUES):
            ax = axes[i][j]
            for kind, (marker, colour) in style.items():
                pts = [r for r in select(rows, controller, "fig4", t) if outcome(r) == kind]
                if pts:
                    ax.scatter([num(r["goal_thigh"]) for r in pts], [num(r["goal_shank"]) for r in pts], s=18,
                               marker=marker, c=colour, label=f"{words[kind]} ({len(pts)})")
            ax.set_title(f"{controller}: {tissue_words(t)}", fontsize=7)
            ax.legend(fontsize=5, loc="lower right", frameon=False)
            if i == len(CONTROLLERS) - 1:
                ax.set_xlabel("goal thigh (rad)", fontsize=7)
            if j == 0:
                ax.set_ylabel("goal shank (rad)", fontsize=7)
            ax.tick_params(labelsize=6)
    fig.tight_layout()
    fig.savefig(path, dpi=80, metadata={"Software": None})


def commits(rows):
    c = sorted({r["git_commit"][:7] for r in rows if r.get("git_commit")})
    return ", ".join(f"`{x}`" for x in c) or "unknown"


def report_lines(rows, wall_time=None):
    """results/tissue/README.md from trials.csv's rows (also scripts/study_reports.py tissue)."""
    lines = ["# Soft tissue under the paddles: Table I and Fig. 4", "",
             "Written by `scripts/tissue_report.py` (and `scripts/study_reports.py tissue`) from this folder's "
             "trials.csv, which `scripts/tissue.sh` makes: it runs `configs/tissue/table1.yaml` and "
             "`configs/tissue/fig4.yaml` as they are and with `--with configs/beyond_paper.yaml` into runs/ (git "
             f"ignores it) and calls the report. The trials ran at commit {commits(rows)}."]
    if wall_time:
        lines.append(f"Wall time (`wall_time.txt`, machine-dependent): {wall_time}.")
    lines += ["", "Each trial has the paddles on the rigid limb (`human.tissue: none`, the paper's) or on relaxed or tensed "
              "soft tissue (thigh 3000 / 6000 N/m, shank 4500 / 9000 N/m, damping stiffness × 0.05 s; "
              "`docs/tissue-and-sensing.md`), and the controller's model blind to the tissue (each contact's K the "
              "paddle's) or knowing it (`model.tissue: true`: the paddle in series with the tissue). Without tissue the "
              "model flag changes nothing, so it is not run. Controllers:", ""]
    lines += [f"- `{c}`: {title}" for c, title in CONTROLLERS]
    lines += ["", "| Controller | Tissue | Table I Goal 1 | Table I Goal 2 | Fig. 4 goals | Fig. 4 held (of the successes) | "
              "Fig. 4 reachable goals that succeed | Prediction RMS q (rad) | Prediction RMS f (N) | "
              "Peak force thigh / shank paddle (N) |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    for controller, _ in CONTROLLERS:
        for t, _, _ in TISSUES:
            t1 = select(rows, controller, "table1", t)
            f4 = select(rows, controller, "fig4", t)
            g = {goal: select(rows, controller, "table1", t, goal) for goal in ("goal1", "goal2")}
            s, h, n_reach, s_reach, _ = fig4_counts(f4)
            ran = [r for r in t1 + f4 if r["ran"] == "true"]
            good = [r for r in t1 + f4 if ok(r)]
            lines.append(f"| {controller} | {tissue_words(t)} | {sum(ok(r) for r in g['goal1'])}/{len(g['goal1'])} | "
                         f"{sum(ok(r) for r in g['goal2'])}/{len(g['goal2'])} | {s}/{len(f4)} | {h} | {s_reach}/{n_reach} | "
                         f"{mean([num(r['prediction_rms_q']) for r in ran], 4)} | "
                         f"{mean([num(r['prediction_rms_f']) for r in ran], 2)} | "
                         f"{mean([num(r['max_force_thigh']) for r in good], 1)} / "
                         f"{mean([num(r['max_force_shank']) for r in good], 1)} |")
    lines += ["", "Prediction errors: means over every trial that ran (Table I and Fig. 4); peak forces: means over the "
              "successful trials of Table I and Fig. 4 together of each paddle's largest |f| over every 1 kHz physics step.", ""]

    # The issue's target.
    t1 = select(rows, "beyond", "table1", "relaxed")
    f4 = select(rows, "beyond", "fig4", "relaxed")
    s, _, n_reach, s_reach, _ = fig4_counts(f4)
    t1_ok = sum(ok(r) for r in t1)
    met = t1_ok == len(t1) and s_reach == n_reach and t1
    lines += ["## Target: beyond_paper with relaxed tissue", "",
              "Issue 22: \"beyond_paper with relaxed tissue: every reachable goal of the 25 and every Table I trial "
              "succeeds; the paper's controller: reported as it is.\" Judged on relaxed tissue with the controller's "
              "model blind to it (the tissue is the model error):", "",
              f"- Table I: {t1_ok}/{len(t1)} trials succeed; Fig. 4: {s_reach} of its {n_reach} reachable goals succeed "
              f"({s}/{len(f4)} in all). **Target {'met' if met else 'not met'}.**"]
    fails = [r for r in t1 + f4 if not ok(r) and r["reachable"] == "true"]
    if fails:
        lines.append("- Failing: " + "; ".join(f"`{r['id']}` ({r['failure']})" for r in fails) + ".")
    t1n = select(rows, "beyond", "table1", "none")
    n_fails = [r for r in t1n if not ok(r)]
    lines.append(f"- On the rigid limb (no tissue) beyond_paper's Table I is {len(t1n) - len(n_fails)}/{len(t1n)}" +
                 (": failing " + "; ".join(f"`{r['id']}` ({r['failure']})" for r in n_fails) if n_fails else "") + ".")
    t1m = select(rows, "beyond", "table1", "relaxed_model")
    f4m = select(rows, "beyond", "fig4", "relaxed_model")
    sm, _, nm, smr, _ = fig4_counts(f4m)
    lines.append(f"- With the model knowing the tissue: Table I {sum(ok(r) for r in t1m)}/{len(t1m)}, Fig. 4 {smr} of "
                 f"{nm} reachable goals ({sm}/{len(f4m)} in all).")
    pt1 = select(rows, "paper", "table1", "relaxed")
    pf4 = select(rows, "paper", "fig4", "relaxed")
    ps, _, pn, psr, _ = fig4_counts(pf4)
    lines += [f"- The paper's controller on relaxed tissue, model blind (as it is): Table I "
              f"{sum(ok(r) for r in pt1)}/{len(pt1)}, Fig. 4 {psr} of {pn} reachable goals ({ps}/{len(pf4)} in all).", ""]

    # Against the paper's Table I, point by point.
    lines += ["## Against the paper's Table I", "", TABLE1_NOTE, ""] + TABLE1_HEAD
    for goal in ("goal1", "goal2"):
        lines.append(paper_row(goal))
        for controller, _ in CONTROLLERS:
            for t, _, _ in TISSUES:
                lines.append(table1_row(select(rows, controller, "table1", t, goal), f"{goal}: {controller}, {tissue_words(t)}"))
    lines += ["", "Per-trial failures: [table1.md](table1.md); every goal: [fig4.md](fig4.md); every trial: `trials.csv`.",
              "", "![Fig. 4's goals per controller and tissue](fig4.png)"]
    return lines


def main(out):
    rows = collect(out)
    with open(os.path.join(out, "trials.csv.tmp"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, lineterminator="\n", restval="")
        w.writeheader()
        for r in rows:
            w.writerow(r)
    os.replace(os.path.join(out, "trials.csv.tmp"), os.path.join(out, "trials.csv"))
    rows = read_csv(os.path.join(out, "trials.csv"))  # what is committed, read back
    with open(os.path.join(out, "table1.md"), "w") as f:
        f.write("\n".join(table1(rows)) + "\n")
    with open(os.path.join(out, "fig4.md"), "w") as f:
        f.write("\n".join(fig4(rows)) + "\n")
    plot(rows, os.path.join(out, "fig4.png"))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "results/tissue")
