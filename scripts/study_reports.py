#!/usr/bin/env python3
"""Each study's report, results/<study>/README.md, written from that study's
result files alone (summary.csv, table.csv, fig4.csv, population.csv, the
analytic CSVs, ...): every number in a report is read or computed here from
those files, none is typed. The prose around them is what the numbers show
when a claim can be checked from the files; a claim the files cannot decide
is not in the report.

Usage: study_reports.py STUDY [FOLDER] [--out FILE]
  STUDY: paper, beyond, ablations, robustness, population, population_bmi30,
         arm, hold_study, limbs, tissue, robustness_filter; FOLDER: where its files are (default results/STUDY);
  FILE: where to write the report (default FOLDER/README.md).
Each study's script calls it last; scripts/check_reports.sh regenerates
every report from the committed files and compares. Deterministic: the same
files give the same bytes."""
import math
import os
import re
import sys
from collections import Counter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from limbmpc_files import fmt, num, read_csv  # noqa: E402

# Table I of Chow & Kemp, "Robotic Repositioning of Human Limbs via Model
# Predictive Control" (the paper's own figures, quoted beside ours).
PAPER_TABLE1 = {"goal1": {"success": "8/9", "slip": "0.51 ± 0.098", "r2": "0.993 ± 0.005", "force": "91.996 ± 10.891"},
                "goal2": {"success": "8/9", "slip": "0.374 ± 0.120", "r2": "0.998 ± 0.004", "force": "102.927 ± 2.121"}}
PAPER_FIG4_SUCCESSES = 17  # of its 25 goals (Fig. 4): its 0.157 rad row and three at 0.314 rad fail


# ---------------------------------------------------------------- helpers

def path(folder, *parts):
    return os.path.join(folder, *parts)


def exists(folder, *parts):
    return os.path.exists(path(folder, *parts))


def true(v):
    return v in ("true", "True", True)


def ran(r):
    """False for a trial that was reported and not run (protocol.skip_unreachable)."""
    return not r.get("failure", "").startswith("unreachable:")


def outcome(r):
    """held, success (hold not completed), failure (ran), or unreachable (not run)."""
    if not ran(r):
        return "unreachable"
    if not true(r["success"]):
        return "failure"
    return "held" if true(r.get("held_goal", "true")) else "success"


def goal_of(r, a="goal_thigh", b="goal_shank"):
    return f"({num(r[a]):g}, {num(r[b]):g})"


def commits(*rowsets):
    c = sorted({r["git_commit"][:7] for rows in rowsets for r in rows if r.get("git_commit")})
    return ", ".join(f"`{x}`" for x in c) or "unknown"


def span(values, digits, unit=""):
    values = [v for v in values if not math.isnan(v)]
    if not values:
        return "-"
    lo, hi = min(values), max(values)
    if fmt(lo, digits) == fmt(hi, digits):
        text = fmt(lo, digits)
    elif lo < 0:  # a dash would read as a minus
        text = f"{fmt(lo, digits)} … {'+' if hi > 0 else ''}{fmt(hi, digits)}"
    else:
        text = f"{fmt(lo, digits)}–{fmt(hi, digits)}"
    return text + (f" {unit}" if unit else "")


def mean_sd(values, digits):
    values = [v for v in values if not math.isnan(v)]
    if not values:
        return "-"
    m = sum(values) / len(values)
    if len(values) < 2:
        return fmt(m, digits)
    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1))
    return f"{fmt(m, digits)} ± {fmt(sd, digits)}"


def wall_time(folder):
    p = path(folder, "wall_time.txt")
    return open(p).read().strip() if os.path.exists(p) else None


def header(title, study, script, folder, rows, extra=""):
    lines = [f"# {title}", "",
             f"Written by `scripts/study_reports.py {study}` at the end of `{script}`, from the files in this folder;",
             f"the trials ran at commit {commits(rows)} (the `git_commit` of each `summary.csv` row).{extra}"]
    w = wall_time(folder)
    if w:
        lines += [f"Wall time (`wall_time.txt`, machine-dependent): {w}."]
    return lines + [""]


def md_table_of(file, first_heading_only=True):
    """The lines of the first Markdown table in file."""
    out, inside = [], False
    for line in open(file):
        if line.startswith("|"):
            inside = True
            out.append(line.rstrip("\n"))
        elif inside and first_heading_only:
            break
    return out


def outcome_counts_table(by_group, label="goals"):
    words = ["held", "success", "failure", "unreachable"]
    lines = [f"| {label} | success and held | success, hold not completed | ran and failed | not run: unreachable | success of those run |",
             "|---|---|---|---|---|---|"]
    for g, rows in by_group.items():
        c = Counter(outcome(r) for r in rows)
        run = len(rows) - c["unreachable"]
        ok = c["held"] + c["success"]
        share = f"{ok}/{run} = {100 * ok / run:.0f} %" if run else "-"
        lines.append(f"| {g} ({len(rows)}) | " + " | ".join(str(c[w]) for w in words) + f" | {share} |")
    return lines


AVERAGES = ("Means ± sample SD are over each row's successful trials (the paper's Table I convention); counts are over "
            "all its trials.")


OUT = None  # --out FILE, else FOLDER/README.md


def write(folder, lines):
    text = "\n".join(lines).rstrip("\n") + "\n"
    dst = OUT or path(folder, "README.md")
    tmp = dst + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, dst)


# ---------------------------------------------------------------- paper

def paper(folder):
    fig4 = read_csv(path(folder, "fig4", "summary.csv"))
    t1 = read_csv(path(folder, "table1", "summary.csv"))
    table = {r["group"]: r for r in read_csv(path(folder, "table1.csv"))}
    L = header("The paper's studies: Table I and Fig. 4", "paper", "scripts/reproduce.sh", folder, fig4 + t1)
    L += ["`scripts/reproduce.sh` runs `configs/paper_table1.yaml` (`table1/`) and `configs/paper_fig4.yaml` (`fig4/`)",
          "and writes the tables and pictures here. The trials' own files (`steps.csv`, `summary.json`, `summary.csv`)",
          "are deterministic: a rerun of the same commit gives the same bytes (`scripts/check_results.sh paper`).", ""]
    L += ["## Table I", "",
          f"`table1.md`, from `table1/table.csv`. {AVERAGES} Our nine trials per goal are three stiffness/damping "
          "settings with the nominal model, then mass, length and both at ±15 % with medium stiffness "
          "(`configs/paper_table1.yaml`).", ""]
    L += md_table_of(path(folder, "table1.md"))
    L += ["", "![Goal 1, nominal: angles with the active waypoints, paddle forces, slip](goal1_nominal.png)", ""]

    # Fig. 4
    n = len(fig4)
    ok = [r for r in fig4 if true(r["success"])]
    held = [r for r in ok if true(r["held_goal"])]
    failed = [r for r in fig4 if not true(r["success"])]
    failed_unreachable = [r for r in failed if not true(r["reachable"])]
    unheld = [r for r in ok if not true(r["held_goal"])]
    reasons = Counter(r["failure"] for r in failed)
    L += ["## Fig. 4", "",
          f"`fig4.csv`, `fig4.png`: {n} goals (`configs/paper_fig4.yaml`). **{len(ok)} of {n} succeed** by the paper's "
          f"criteria, {len(held)} of them with the 5 s hold at the goal completed. The paper reports "
          f"{PAPER_FIG4_SUCCESSES} of 25.", ""]
    if failed:
        L += [f"The {len(failed)} failures ran ({len(failed_unreachable)} of them at goals whose pose puts the leg into the "
              "platform, as the clearance check says before the trial):", "",
              "| goal | failure | why the goal is unreachable |", "|---|---|---|"]
        for r in failed:
            L.append(f"| {goal_of(r)} | {r['failure']} | {r['unreachable_reason'] or '-'} |")
        L += ["", "Failures by reason: " + "; ".join(f"{k}: {v}" for k, v in sorted(reasons.items())) + "."]
    if unheld:
        L += ["", f"Successes whose hold at the goal did not complete ({len(unheld)}): " +
              ", ".join(f"{goal_of(r)} (largest deviation {fmt(num(r['hold_goal_deviation']), 3)} rad)" for r in unheld) +
              "; `results/hold_study/README.md` explains them."]
    L += ["", "![Goal map](fig4.png)", "",
          "Goal poses (like the paper's Fig. 5): `goal1_pose.png`, `goal2_pose.png`; filmstrips (like Fig. 3): "
          "`goal1_filmstrip.png`, `goal2_filmstrip.png`.", ""]

    # Where we differ
    t1_ok = [r for r in t1 if true(r["success"])]
    t1_bad = [r for r in t1 if not true(r["success"])]
    L += ["## Where we differ from the paper", "",
          f"- **Slip.** Mean slip over the successful trials: {fmt(num(table['goal1']['mean_slip_cm']), 3)} cm (Goal 1) and "
          f"{fmt(num(table['goal2']['mean_slip_cm']), 3)} cm (Goal 2), against the paper's "
          f"{PAPER_TABLE1['goal1']['slip'].split(' ')[0]} and {PAPER_TABLE1['goal2']['slip'].split(' ')[0]} cm. "
          "What does move is the contact point (centre of pressure): its largest shift along the link "
          f"(`max_contact_shift_cm`) is {span([num(r['max_contact_shift_cm']) for r in t1_ok], 2, 'cm')} in the successful "
          "trials, not counted as slip (the paper defines slip by the end effector's position along the leg): the damped "
          "paddle hinge lags the leg, so the force's offset supplies the damping torque, without any sliding. The "
          "paddles do not slide because the scene's elliptic friction cones stick up to the Coulomb limit "
          "(`Scene.APaddleSticksUntilTheCoulombLimitOfTheLegsFriction`) and the MPC keeps the forces inside its own, "
          "narrower friction cone (Eq. 12); Gazebo/ODE's softer friction let the paper's paddles creep."]
    for g in ("goal1", "goal2"):
        L.append(f"- **{g}: {table[g]['successes']}/{table[g]['trials']}** (the paper: {PAPER_TABLE1[g]['success']})" +
                 ("; failing: " + ", ".join(f"`{r['id']}` ({r['failure']})" for r in t1_bad if r["id"].startswith(g + "-"))
                  + "." if any(r["id"].startswith(g + "-") for r in t1_bad) else "."))
    L.append(f"- **Peak forces** (mean ± SD over successes): {fmt(num(table['goal1']['mean_max_force']), 2)} ± "
             f"{fmt(num(table['goal1']['sd_max_force']), 2)} N for Goal 1 and {fmt(num(table['goal2']['mean_max_force']), 2)} ± "
             f"{fmt(num(table['goal2']['sd_max_force']), 2)} N for Goal 2, against the paper's {PAPER_TABLE1['goal1']['force']} "
             f"and {PAPER_TABLE1['goal2']['force']} N. Ours are the holding forces at the start pose (Goal 1) or at the "
             "goal (Goal 2), which the model error barely changes; the β-weighted force cost and the step limit keep the "
             "movements from adding peaks.")
    L.append(f"- **Smoothness.** Mean R² {fmt(num(table['goal1']['mean_r2']), 4)} and {fmt(num(table['goal2']['mean_r2']), 4)} "
             f"(the paper: {PAPER_TABLE1['goal1']['r2']} and {PAPER_TABLE1['goal2']['r2']}).")
    nominal = next((r for r in t1 if r["id"] == "goal1-k1000"), None)
    if nominal:
        L.append("- **Beyond the paper: the linear model's one-step prediction** (`goal1-k1000`, `summary.csv`): the "
                 f"predicted Δq misses the measured Δq at the next step by {fmt(num(nominal['prediction_rms_q']), 4)} rad RMS, "
                 f"against a measured change of {fmt(num(nominal['change_rms_q']), 4)} rad RMS; forces "
                 f"{fmt(num(nominal['prediction_rms_f']), 2)} N RMS error against a {fmt(num(nominal['change_rms_f']), 2)} N "
                 "change. The quasistatic model assumes the leg is at rest at each control instant.")
    write(folder, L)


# ---------------------------------------------------------------- beyond

def beyond(folder):
    gm = read_csv(path(folder, "goal_map", "summary.csv"))
    f4 = read_csv(path(folder, "fig4", "summary.csv"))
    t1 = read_csv(path(folder, "table1", "summary.csv"))
    table = {r["group"]: r for r in read_csv(path(folder, "table1.csv"))}
    groups = list(dict.fromkeys(r["group"] for r in gm))
    by = {g: [r for r in gm if r["group"] == g] for g in groups}
    L = header("Beyond the paper: the goal map", "beyond", "scripts/goal_map.sh", folder, gm + f4 + t1)
    L += ["`scripts/goal_map.sh` runs `configs/goal_map_dense.yaml` (`goal_map/`: every goal with the paper's controller "
          "and with `configs/beyond_paper.yaml`), then the paper's own two studies with beyond_paper (`fig4/`, `table1/`). "
          "beyond_paper is the paper's settings with `tracking_mpc`, a planned path around the platform and "
          "`protocol.skip_unreachable` (`configs/beyond_paper.yaml` says why each).", "",
          "![Dense goal map: paper and beyond_paper](goal_map.png)", "",
          "(`goal_map.png`, `.csv`, `.md`; scripts/plot_goal_map.py.) Over all the trials of each controller:", ""]
    L += outcome_counts_table(by)
    goals = {}
    for r in gm:
        goals.setdefault((num(r["goal_thigh"]), num(r["goal_shank"])), {})[r["group"]] = r
    if len(groups) == 2:
        a, b = groups
        diff = [k for k in sorted(goals) if len({outcome(goals[k][g]) for g in groups if g in goals[k]}) > 1]
        L += ["", f"Goal by goal, {a} and {b} differ at {len(diff)} goals (`goal_map.md`):", "",
              f"| goal | {a} | {b} |", "|---|---|---|"]
        for k in diff:
            cells = []
            for g in groups:
                r = goals[k][g]
                extra = r["failure"] or (f"hold deviation {fmt(num(r['hold_goal_deviation']), 3)} rad" if ran(r) else "")
                cells.append(outcome(r) + (f" ({extra})" if extra else ""))
            L.append(f"| ({k[0]:g}, {k[1]:g}) | " + " | ".join(cells) + " |")
        neither = [k for k in sorted(goals) if all(g in goals[k] and outcome(goals[k][g]) in ("failure", "success") for g in groups)]
        if neither:
            L += ["", "Run, and held by neither:", "", f"| goal | {a} | {b} |", "|---|---|---|"]
            for k in neither:
                cells = []
                for g in groups:
                    r = goals[k][g]
                    t = num(r["time_to_goal"])
                    cells.append(outcome(r) + (f": {r['failure']}" if r["failure"] else
                                               f", hold deviation {fmt(num(r['hold_goal_deviation']), 3)} rad") +
                                 (f"; goal reached at {fmt(t, 1)} s of T = {fmt(num(r['allowed_time']), 1)} s" if t >= 0 else ""))
                L.append(f"| ({k[0]:g}, {k[1]:g}) | " + " | ".join(cells) + " |")
        unreach = [r for r in by[b] if not ran(r)]
        if unreach:
            L += ["", f"The {len(unreach)} goals {b} does not run are those whose pose puts the leg into the platform "
                  f"(`unreachable_reason`: {span([-1000 * num(r['goal_clearance']) for r in unreach], 0, 'mm')} inside it)."]
    L += ["", "## The paper's Fig. 4 with beyond_paper", "",
          "`fig4.png` here, `results/paper/fig4.png` with the paper's controller:", ""]
    L += outcome_counts_table({"beyond_paper, 25 goals": f4})
    unheld = [r for r in f4 if outcome(r) == "success"]
    if unheld:
        L += ["", "Successes whose hold did not complete: " + ", ".join(
            f"{goal_of(r)} (deviation {fmt(num(r['hold_goal_deviation']), 3)} rad)" for r in unheld) + "."]
    L += ["", "![Fig. 4 with beyond_paper](fig4.png)", "",
          "## Table I with beyond_paper", "", f"`table1.md`. {AVERAGES}", ""]
    L += md_table_of(path(folder, "table1.md"))
    write(folder, L)


# ---------------------------------------------------------------- ablations

def ablations(folder):
    t1 = read_csv(path(folder, "table1", "summary.csv"))
    goals = read_csv(path(folder, "goals", "summary.csv"))
    controllers = list(dict.fromkeys(r["controller"] for r in t1))
    L = header("Controllers and ablations: what each part of the QP does", "ablations", "scripts/ablations.sh", folder,
               t1 + goals)
    L += ["`scripts/ablations.sh` runs every controller of `docs/controllers.md` on the Table I study "
          "(`configs/ablations.yaml`, `table1/`) and on the 25 goals of Fig. 4 (`configs/ablations_goals.yaml`, `goals/`: "
          "goals whose pose is in the platform are reported, not run). `ablations.md` has both `limbmpc report` tables, "
          "`goal_maps.png` one map per controller, `goal_maps.md` every goal where they differ.", "",
          "Successes count over all the trials of a cell; *held* counts the successes whose 5 s hold at the goal "
          "completed; the peak force is the mean ± sample SD over the successful Goal 2 trials.", "",
          "| controller | Table I Goal 1: successes, held | Goal 2 | 25 goals: run, successes, held | peak force, Goal 2 (N) | failures by reason (Table I and 25 goals) |",
          "|---|---|---|---|---|---|"]
    for c in controllers:
        cells = []
        for g in ("goal1", "goal2"):
            sel = [r for r in t1 if r["controller"] == c and r["id"].startswith(g + "-")]
            ok = [r for r in sel if true(r["success"])]
            cells.append(f"{len(ok)}/{len(sel)}, {sum(true(r['held_goal']) for r in ok)}")
        sel = [r for r in goals if r["controller"] == c]
        run = [r for r in sel if ran(r)]
        ok = [r for r in run if true(r["success"])]
        cells.append(f"{len(run)}, {len(ok)}, {sum(true(r['held_goal']) for r in ok)}")
        g2 = [num(r["max_force"]) for r in t1 if r["controller"] == c and r["id"].startswith("goal2-") and true(r["success"])]
        cells.append(mean_sd(g2, 1))
        why = Counter(r["failure"].split(" (")[0] for r in t1 + goals if r["controller"] == c and ran(r) and not true(r["success"]))
        cells.append("; ".join(f"{k}: {v}" for k, v in sorted(why.items())) or "-")
        L.append(f"| `{c}` | " + " | ".join(cells) + " |")
    slips = {c: [num(r["max_slip_cm"]) for r in t1 + goals if r["controller"] == c and "slip" in r["failure"]] for c in controllers}
    for c, v in slips.items():
        if v:
            L += ["", f"`{c}`: {len(v)} trials fail on slip, largest {fmt(max(v), 1)} cm."]
    L += ["", "The kinematic baseline moves each paddle with J·Δq_des plus the change of the holding offset K⁻¹(f_hold − f), "
          "which drives the measured forces to the holding forces of the controller's model. That model has no foot, so "
          "it asks too little of the shank paddle: the shank sinks and the thigh rises. The paper's MPC meets the same "
          "model error without that trap: its force cost only pulls toward smaller forces, and the far heavier tracking "
          "term (α against β) decides where the leg goes.",
          "", "![Goal maps, one per controller](goal_maps.png)"]
    write(folder, L)


# ---------------------------------------------------------------- robustness

NOISE = re.compile(r"(angle|force)[0-9.]+")


def robustness_rows(folder):
    """One row per distinct trial: (controller, condition, seed, goal, row).
    A seed varies nothing where there is no noise (exact sensing, latency
    only): of such trials only one per goal counts, whichever seed it has
    (the configs before commit-time of this script ran four seeds there)."""
    rows = read_csv(path(folder, "summary.csv"))
    out, seen = [], {}
    for r in rows:
        parts = r["id"].split("-")
        goal, controller, sensing = parts[0], parts[1], parts[2]
        condition, _, seed = sensing.partition("_")
        if len(parts) > 3:  # the layout with a seed variation set
            seed = parts[3]
        noisy = bool(NOISE.fullmatch(condition))
        key = (controller, condition, goal, seed if noisy else "")
        if key in seen:
            seen[key]["repeats"].append(r)
            continue
        seen[key] = {"controller": controller, "condition": condition, "goal": goal, "seed": seed if noisy else "", "row": r,
                     "repeats": []}
        out.append(seen[key])
    return rows, out


def same_metrics(a, b):
    """Two summary.csv rows with the same outcome and metrics (names, seeds and commits aside)."""
    names = {"index", "id", "group", "seed", "sensing", "git_commit"}
    return all(a[k] == b[k] for k in a if k not in names)


def robustness(folder):
    rows, trials = robustness_rows(folder)
    L = header("With real sensors: robustness", "robustness", "scripts/robustness.sh", folder, rows)
    L += ["`scripts/robustness.sh` runs `configs/robustness.yaml`: the paper's controller and `tracking_mpc` on Goals 1 "
          "and 2 with one sensing defect at a time (`docs/sensing.md`), several noise seeds where there is noise and one "
          "trial where there is none (exact sensing, latency alone).", ""]
    dup = len(rows) - len(trials)
    if dup:
        same = sum(same_metrics(t["row"], r) for t in trials for r in t["repeats"])
        L += [f"Of the {len(rows)} trials in `summary.csv`, {dup} are a seed varied where nothing is random; {same} of "
              f"them have every metric of the trial they repeat, {dup - same} differ. They are left out: the tables count "
              f"{len(trials)} distinct trials.", ""]
    L += ["![Success, completed holds and peak force against each sensing defect](robustness.png)", "",
          "Per goal: trials (seeds), successes, successes whose 5 s hold at the goal completed, and the peak force as "
          "mean ± sample SD over the successful trials (one value where one trial succeeded).", ""]
    controllers = list(dict.fromkeys(t["controller"] for t in trials))
    conditions = list(dict.fromkeys(t["condition"] for t in trials))
    goals = list(dict.fromkeys(t["goal"] for t in trials))
    head = "| sensing | " + " | ".join(f"{c} {g}: trials, successes, held | peak force (N)" for c in controllers for g in goals) + " |"
    L += [head, "|---|" + "---|---|" * (len(controllers) * len(goals))]
    for cond in conditions:
        cells = []
        for c in controllers:
            for g in goals:
                sel = [t["row"] for t in trials if t["controller"] == c and t["condition"] == cond and t["goal"] == g]
                ok = [r for r in sel if true(r["success"])]
                cells.append(f"{len(sel)}, {len(ok)}, {sum(true(r['held_goal']) for r in ok)}")
                cells.append(mean_sd([num(r["max_force"]) for r in ok], 1))
        L.append(f"| {cond} | " + " | ".join(cells) + " |")
    L += ["", "The holds ask the *true* angles to stay within the goal threshold for 5 s, so they are what noise costs "
          "first. tracking_mpc differentiates the measured angles, so angle noise enters its aim multiplied by its gain; "
          "`sensing.force_filter_hz` filters only forces."]
    fails = [t for t in trials if not true(t["row"]["success"])]
    if fails:
        L += ["", "Failures: " + "; ".join(f"`{t['row']['id']}` ({t['row']['failure']})" for t in fails) + "."]
    write(folder, L)


# ---------------------------------------------------------------- population

def population(folder, study="population"):
    summary = read_csv(path(folder, "summary.csv"))
    pop = read_csv(path(folder, "population.csv"))
    cfg = f"configs/{study}.yaml"
    L = header("Who it works for: other bodies, passive joint moments" if study == "population"
               else "Who it works for, at BMI 30", study, "scripts/population.sh", folder, summary)
    L += [f"`scripts/population.sh` runs `{cfg}`: the bodies and passive moments of `docs/bodies.md`, each goal with the "
          "controller's model with the person's passive moments h(q) (`h`) and without (`no_h`, h = 0 as in the paper). "
          "`population.csv` has every trial, `bodies.md` a table per body (scripts/population_tables.py).", ""]
    if exists(folder, "population.png"):
        L += ["![Success and peak force against body size](population.png)", ""]
    passive = list(dict.fromkeys(t["passive"] for t in pop))
    models = list(dict.fromkeys(t["model"] for t in pop))
    L += ["Success and holds count over all the trials of a row; the peak force is given both ways, the mean over "
          "all the trials of the row (failures included, as `bodies.md`'s summary) and the mean ± SD over its successes.", "",
          "| passive moments | model | success | both holds completed | peak force, all trials (N) | peak force, successes (N) |",
          "|---|---|---|---|---|---|"]
    for p in passive:
        for m in models:
            sel = [t for t in pop if t["passive"] == p and t["model"] == m]
            if not sel:
                continue
            ok = [t for t in sel if true(t["success"])]
            forces = [num(t["max_force"]) for t in sel]
            L.append(f"| {p} | {m} | {len(ok)}/{len(sel)} | {sum(true(t['held']) for t in sel)}/{len(sel)} | "
                     f"{fmt(sum(forces) / len(forces), 1)} | {mean_sd([num(t['max_force']) for t in ok], 1)} |")
    L += ["", "Peak forces by body, `bodies.md` (model with h(q); `*` a failed trial):", ""]
    lines = open(path(folder, "bodies.md")).read().split("\n")
    start = next(i for i, l in enumerate(lines) if l.startswith("| body |"))
    k = start
    while k < len(lines) and lines[k].startswith("|"):
        k += 1
    L += lines[start:k]
    # Failures and the platform: every failing trial with its goal clearance.
    by_id = {r["id"]: r for r in summary}
    fails = [t for t in pop if not true(t["success"])]
    if fails:
        L += ["", "Every failed trial, with how far its goal pose is from the platform (`goal_clearance`, negative: inside):", "",
              "| trial | failure | goal clearance (mm) |", "|---|---|---|"]
        for t in fails:
            L.append(f"| `{t['id']}` | {t['failure']} | {fmt(1000 * num(by_id[t['id']]['goal_clearance']), 0)} |")
    inside_ok = [r for r in summary if not true(r["reachable"]) and true(r["success"])]
    if inside_ok:
        L += ["", f"{len(inside_ok)} trials succeed although the check finds their goal pose "
              f"{span([-1000 * num(r['goal_clearance']) for r in inside_ok], 0, 'mm')} into the platform (the ankle turns, "
              "the contact is soft)."]
    sel = [t for t in pop if t["passive"] == "healthy" and t["model"] == "h"]
    if sel:
        ok = sum(true(t["success"]) for t in sel)
        clear = [t for t in sel if true(by_id[t["id"]]["reachable"])]
        L += ["", f"**Against the target** (healthy passive moments, h(q) in the model, at least 90 % succeed): "
              f"{ok}/{len(sel)} = {100 * ok / len(sel):.0f} %, **{'met' if ok >= 0.9 * len(sel) else 'not met'}** over every "
              f"trial; over the trials whose goal pose clears the platform, {sum(true(t['success']) for t in clear)}/{len(clear)}."]
    added = [t for t in pop if t["passive"] != "none" and t["model"] == "h"]
    if added:
        L += ["", "The force the passive moments add (`+force`: the peak force minus the same body's, goal's and model's "
              "without passive moments), model with h(q):", "", "| goal | " + " | ".join(p for p in passive if p != "none") + " |",
              "|---|" + "---|" * (len(passive) - 1)]
        for g in sorted({t["goal"] for t in pop}):
            L.append(f"| {g} | " + " | ".join(span([num(t["force_added"]) for t in added if t["goal"] == g and t["passive"] == p],
                                                   1, "N") for p in passive if p != "none") + " |")
    if study == "population":
        L += ["", "The same statures at BMI 30: `results/population_bmi30/README.md`."]
    write(folder, L)


# ---------------------------------------------------------------- arm

def arm(folder):
    gm = read_csv(path(folder, "goal_map", "summary.csv"))
    t1 = read_csv(path(folder, "table1", "summary.csv"))
    hold = read_csv(path(folder, "holding.csv"))
    L = header("The arm: the paper's formulation on the right arm", "arm", "scripts/arm.sh", folder, gm + t1)
    L += ["`scripts/arm.sh` runs `configs/arm_goal_map.yaml` (`goal_map/`: each goal with the paper's controller and "
          "settings, the same with the normal-force floor f_break of Eq. 13 at 1 N, and beyond_paper's settings with that "
          "floor; in all three a goal no push-only paddle can hold is reported, not run) and `configs/arm_table1.yaml` "
          "(`table1/`), holds each goal with `limbmpc hold` (`holds/`, `holding.csv`) and renders it (`poses/`). "
          "The arm itself: `docs/arm.md`.", "",
          "![The arm's goal poses, as placed](goal_poses.png)", "", "## The goal map", "",
          "`goal_map.md` (scripts/plot_arm.py), counted over all the trials of each group:", ""]
    groups = list(dict.fromkeys(r["group"] for r in gm))
    L += outcome_counts_table({g: [r for r in gm if r["group"] == g] for g in groups})
    L += ["", "![The arm's goal map](goal_map.png)", ""]
    pull = [h for h in hold if min(num(h["fn_upper_arm"]), num(h["fn_forearm"])) < 0]
    push = [h for h in hold if h not in pull]
    if pull:
        L += [f"- **{len(pull)} goals need a paddle to pull** to hold the arm still (`holding.csv`: normal force "
              f"{span([min(num(h['fn_upper_arm']), num(h['fn_forearm'])) for h in pull], 2, 'N')}). Held by the placement with "
              f"no MPC (`limbmpc hold`, 5 s), their worst angle error is {span([num(h['hold_worst_angle_error']) for h in pull], 2, 'rad')}, "
              f"against {span([num(h['hold_worst_angle_error']) for h in push], 3, 'rad')} at the other {len(push)}."]
    fb = {"paper": 5.0}
    below = [h for h in push if min(num(h["fn_upper_arm"]), num(h["fn_forearm"])) < fb["paper"]]
    if below:
        paper_rows = {r["id"][: -len(r["group"]) - 1]: r for r in gm if r["group"] == "paper"}
        L.append(f"- **Goals below the paper's 5 N floor** (a paddle needs less than f_break to hold the arm): " + ", ".join(
            f"{h['goal']} ({fmt(min(num(h['fn_upper_arm']), num(h['fn_forearm'])), 1)} N: paper "
            f"{outcome(paper_rows[h['goal']]) if h['goal'] in paper_rows else '-'})" for h in below) + ".")
    lines = open(path(folder, "goal_map.md")).read().split("\n") + open(path(folder, "cost.md")).read().split("\n")
    for section in ("## What the failures have in common", "## Cost"):
        if section in lines:
            k = lines.index(section)
            e = next((i for i in range(k + 1, len(lines)) if lines[i].startswith(("# ", "## "))), len(lines))
            L += ["", "#" + section] + lines[k + 1:e]
            if section == "## Cost":
                while L[-1] == "":
                    L.pop()
                L += ["", "(`cost.md`: machine-dependent, from `timing.csv`.)"]
    while L[-1] == "":
        L.pop()
    L += ["", "## Table I on the arm", "", f"`table1.md`. {AVERAGES}", ""]
    L += md_table_of(path(folder, "table1.md"))
    write(folder, L)


# ---------------------------------------------------------------- hold_study

def hold_study(folder):
    grid = read_csv(path(folder, "grid_analytic.csv"))
    trials = read_csv(path(folder, "trials_summary.csv"))
    L = ["# Holding near full knee extension", "",
         "Written by `scripts/study_reports.py hold_study` from the files in this folder: `build/study/hold_map` "
         "(`study/hold_map.cpp`) writes the analytic CSVs, `scripts/hold_study.sh OUT` runs the trials "
         "(`trials_summary.csv` by `scripts/hold_summary.py`), `scripts/plot_hold_study.py` draws the figures.", "",
         "The question: why do some near-extension goals of Fig. 4 reach the goal and then not hold it? The analysis "
         "linearises the closed loop at each goal's hold: `min_eig_S_true_exact` is the smallest eigenvalue of the "
         "simulated leg's stiffness on its paddles (negative: statically unstable), `min_eig_S_model` the same in the "
         "controller's model, and `rho_reduced` the modulus of the MPC's closed loop around a reduced plant per step "
         "(above 1: the hold oscillates and grows).", ""]
    unstable = [r for r in grid if num(r["min_eig_S_true_exact"]) < 0]
    stable = [r for r in grid if num(r["min_eig_S_true_exact"]) >= 0]
    L += [f"Of the {len(grid)} Fig. 4 goals (`grid_analytic.csv`), {len(unstable)} have a negative eigenvalue:", "",
          "| goal | smallest eigenvalue, simulated leg (N·m/rad) | in the controller's model | \\|z\\| per step | period (s) |",
          "|---|---|---|---|---|"]
    for r in unstable:
        L.append(f"| {goal_of(r, 'thigh', 'shank')} | {fmt(num(r['min_eig_S_true_exact']), 2)} | {fmt(num(r['min_eig_S_model']), 1)} | "
                 f"{fmt(num(r['rho_reduced']), 4)} | {fmt(num(r['period_reduced_s']), 1)} |")
    if stable:
        L += ["", f"At the other {len(stable)}: smallest eigenvalue {span([num(r['min_eig_S_true_exact']) for r in stable], 2, 'N·m/rad')}, "
              f"|z| {span([num(r['rho_reduced']) for r in stable], 3)}."]
    L += ["", "![Eigenvalues and loop modulus over the goals](hold_eigen_map.png)", ""]
    ab = sorted(f for f in os.listdir(folder) if f.startswith("ablation_") and f.endswith("_analytic.csv"))
    if unstable and ab:
        keys = [(num(r["thigh"]), num(r["shank"])) for r in unstable]
        L += ["## What each change predicts at those goals", "",
              "`ablation_<change>_analytic.csv`: |z| per step at each of the goals above, and the trials of the same change "
              "(`trials_summary.csv`, variant `abl_<change>`, where run): success; hold achieved.", "",
              "| change | " + " | ".join(f"({a:g}, {b:g})" for a, b in keys) + " |", "|---|" + "---|" * len(keys)]
        rows = {"none (paper)": {(num(r["thigh"]), num(r["shank"])): r for r in grid}}
        for f in ab:
            rows[f[len("ablation_"):-len("_analytic.csv")]] = {(num(r["thigh"]), num(r["shank"])): r for r in read_csv(path(folder, f))}
        for name, by in rows.items():
            cells = []
            for a, b in keys:
                r = by.get((a, b))
                z = fmt(num(r["rho_reduced"]), 3) if r else "-"
                variant = "paper_mpc" if name == "none (paper)" else "abl_" + name.lower()
                t = [x for x in trials if x["variant"].lower() == variant and x["goal"] == f"t{a:g}_s{b:g}"]
                if t:
                    z += f"; {'ok' if t[0]['success'] == 'True' else 'fail'}, {'held' if t[0]['hold_achieved'] == 'True' else 'not held'}"
                cells.append(z)
            L.append(f"| {name} | " + " | ".join(cells) + " |")
        L += [""]
    variants = list(dict.fromkeys(t["variant"] for t in trials if not t["variant"].startswith("abl_")))
    kept = sorted(os.path.join(v, g) for v in os.listdir(path(folder, "trials")) for g in os.listdir(path(folder, "trials", v))
                  if exists(folder, "trials", v, g, "summary.json")) if exists(folder, "trials") else []
    kept_json = [open(path(folder, "trials", k, "summary.json")).read() for k in kept]
    kept_commits = sorted({m[:7] for j in kept_json for m in re.findall(r'"git_commit": "([0-9a-f]+)"', j)})
    if variants:
        L += ["## The trials", "",
              "`trials_summary.csv`, by `scripts/hold_study.sh` and `scripts/hold_summary.py`: success; hold achieved; the "
              "hold's shank peak-to-peak; time to the goal; largest force." +
              (f" `trials/` keeps {len(kept)} of these trials ({', '.join(kept)}), run at commit "
               f"{', '.join(kept_commits) or 'unknown'} (their `summary.json`)." if kept else "") +
              (" Those predate the `held_goal` metric: their success still required the 5 s hold to complete, so "
               "\"fail; no\" here is a hold that did not complete (now a success whose hold did not complete, as in "
               "`results/paper/README.md`)." if kept_json and not any('"held_goal"' in j for j in kept_json) else ""), "",
              "| goal | " + " | ".join(variants) + " |", "|---|" + "---|" * len(variants)]
        goals = list(dict.fromkeys(t["goal"] for t in trials if t["variant"] in variants))
        for g in goals:
            cells = []
            for v in variants:
                t = next((x for x in trials if x["variant"] == v and x["goal"] == g), None)
                cells.append("-" if t is None else
                             f"{'ok' if t['success'] == 'True' else 'fail'}; {'yes' if t['hold_achieved'] == 'True' else 'no'}; "
                             f"{fmt(num(t['hold_shank_p2p']), 3)} rad; "
                             f"{fmt(num(t['time_to_goal']), 1) + ' s' if num(t['time_to_goal']) >= 0 else 'goal not reached'}; "
                             f"{fmt(num(t['max_force']), 1)} N")
            L.append(f"| {g} | " + " | ".join(cells) + " |")
        L += ["", "![Hold time series](hold_timeseries.png)"]
    L += ["", "## Why, and the remedy", "",
          "The MPC moves x_eq by an increment computed from the measured state every control period: integral action "
          "only. Where the simulated leg on its paddles is statically unstable (a negative eigenvalue above), a purely "
          "integral, quasistatic update cannot stabilise it; the controller's own model, which believes the leg is "
          "stiff there, does not see it. Proportional action on the leg's motion can: `velocity_mpc` asks the paper's "
          "QP for Δq_des − κ(q − q_previous), and `tracking_mpc` damps only the motion relative to the moving target, "
          "so the lift is not slowed; `configs/beyond_paper.yaml` uses `tracking_mpc` (`results/beyond/README.md`). "
          "`velocity_gain_scan.csv` has the predicted |z| against κ at every goal, "
          "`hold_step_validation.png` the reduced plant against MuJoCo's sampled step response."]
    write(folder, L)


def limbs(folder):
    import limbs_report
    write(folder, limbs_report.report_lines(read_csv(path(folder, "trials.csv"))))


def tissue(folder):
    import tissue_report
    write(folder, tissue_report.report_lines(read_csv(path(folder, "trials.csv")), wall_time(folder)))


# ---------------------------------------------------------------- robustness_filter

# Issue 22's target for the angle filter: at angle noise sigma 0.01 rad the
# paper's controller and tracking_mpc (beyond_paper's) succeed and hold at
# least as often as results/robustness reported with the true-angle protocol
# (before the protocol decided on the sensed angles): the paper's 8 of 8
# trials (2 goals x 4 seeds) succeed and 2 hold, tracking's 8 of 8 succeed.
FILTER_TARGET_SIGMA = "angle0.01"
FILTER_TARGET = {"paper": {"success": 8, "held": 2}, "tracking": {"success": 8, "held": 0}}


def robustness_filter(folder):
    rows = read_csv(path(folder, "summary.csv"))
    L = header("The angle filter against angle noise", "robustness_filter", "scripts/robustness_filter.sh", folder, rows)
    L += ["`scripts/robustness_filter.sh` runs `configs/robustness_filter.yaml` (into `runs/`, which git ignores; "
          "`summary.csv` is its summary): `results/robustness`'s angle-noise conditions, exact sensing and the "
          "0.2 s latency, with `sensing.angle_filter` `lowpass` and `kalman` at their defaults "
          "(`docs/tissue-and-sensing.md`), for the paper's controller and `tracking_mpc` (beyond_paper's) on Goals 1 and "
          "2, four seeds where there is noise. The protocol decides arrival and holds on the filter's estimate "
          "(`held_goal`: the 5 s hold at the goal completed, as the robot judged it); success and every metric are "
          "judged on the true state, and the target table gives the true angles' largest deviation from the goal "
          "during the completed holds (`hold_goal_deviation`).", "",
          "Per goal: trials (seeds), successes, successes whose hold at the goal completed, and the peak force as "
          "mean ± sample SD over the successful trials.", ""]
    filters = list(dict.fromkeys(r["filter"] for r in rows))
    controllers = list(dict.fromkeys(r["controller"] for r in rows))
    goals = list(dict.fromkeys(r["id"].split("-")[0] for r in rows))

    def cond(r):
        return r["sensing"].partition("_")[0]

    def sel(f, c, s, g=None):
        return [r for r in rows if r["filter"] == f and r["controller"] == c and cond(r) == s and
                (g is None or r["id"].split("-")[0] == g)]
    conditions = list(dict.fromkeys(cond(r) for r in rows))
    for f in filters:
        L += [f"## `{f}`", "",
              "| sensing | " + " | ".join(f"{c} {g}: trials, successes, held | peak force (N)" for c in controllers
                                        for g in goals) + " |",
              "|---|" + "---|---|" * (len(controllers) * len(goals))]
        for s in conditions:
            cells = []
            for c in controllers:
                for g in goals:
                    t = sel(f, c, s, g)
                    ok = [r for r in t if true(r["success"])]
                    cells += [f"{len(t)}, {len(ok)}, {sum(true(r['held_goal']) for r in ok)}",
                              mean_sd([num(r["max_force"]) for r in ok], 1)]
            L.append(f"| {s} | " + " | ".join(cells) + " |")
        L.append("")
    L += ["## Target", "",
          "Issue 22: \"With the angle filter, the paper's controller and beyond_paper succeed and hold at least as often "
          "at σ 0.01 rad as results/robustness claims today with the true-angle protocol (paper 8/8 and 2 holds; "
          "tracking 8/8).\" Counted over both goals and the four seeds:", "",
          "| filter | controller | successes | held | true deviation in the completed holds (rad) | target | |",
          "|---|---|---|---|---|---|---|"]
    verdicts = []
    for f in filters:
        for c in controllers:
            t = sel(f, c, FILTER_TARGET_SIGMA)
            ok = [r for r in t if true(r["success"])]
            held = sum(true(r["held_goal"]) for r in ok)
            want = FILTER_TARGET.get(c)
            if want is None:
                continue
            met = len(ok) >= want["success"] and held >= want["held"]
            verdicts.append((f, met))
            dev = span([num(r["hold_goal_deviation"]) for r in ok if true(r["held_goal"])], 3)
            L.append(f"| {f} | {c} | {len(ok)}/{len(t)} | {held} | {dev} | ≥ {want['success']} successes"
                     + (f", ≥ {want['held']} held" if want["held"] else "") + f" | {'met' if met else 'not met'} |")
    L.append("")
    for f in filters:
        mets = [m for g, m in verdicts if g == f]
        L.append(f"- `{f}`: **target {'met' if mets and all(mets) else 'not met'}** for both controllers"
                 if mets and all(mets) else f"- `{f}`: **target not met**")
    fails = [r for r in rows if not true(r["success"])]
    if fails:
        L += ["", "Failures: " + "; ".join(f"`{r['id']}` ({r['failure']})" for r in fails) + "."]
    unheld = [r for r in rows if true(r["success"]) and not true(r["held_goal"])]
    if unheld:
        L += ["", f"In the main sweep (`summary.csv`), successes whose hold at the goal did not complete ({len(unheld)}): " +
              ", ".join(f"`{r['id']}` ({fmt(num(r['hold_goal_deviation']), 3)} rad)" for r in unheld) +
              " (largest true deviation during the hold)."]
    if exists(folder, "kalman_scan.csv"):
        scan = read_csv(path(folder, "kalman_scan.csv"))
        L += ["", "## The Kalman filter's process noise", "",
              "`configs/robustness_filter_kalman.yaml` (`kalman_scan.csv`): the Kalman filter at σ 0.01 rad with "
              "`sensing.kalman_process_noise` from 0.005 to 0.1 rad/√s (its default is 0.05), both controllers, both goals, four seeds. A larger "
              "process noise gives the measurement more weight against the motion the controller's model predicts.", "",
              "| process noise (rad/√s) | controller | successes | held | true deviation in the completed holds (rad) | "
              "peak force (N) |", "|---|---|---|---|---|---|"]
        for w in dict.fromkeys(r["process_noise"] for r in scan):
            for c in dict.fromkeys(r["controller"] for r in scan):
                t = [r for r in scan if r["process_noise"] == w and r["controller"] == c]
                ok = [r for r in t if true(r["success"])]
                held = [r for r in ok if true(r["held_goal"])]
                L.append(f"| {w.lstrip('w')} | {c} | {len(ok)}/{len(t)} | {len(held)} | "
                         f"{span([num(r['hold_goal_deviation']) for r in held], 3)} | "
                         f"{mean_sd([num(r['max_force']) for r in ok], 1)} |")
        reasons = Counter(r["failure"] for r in scan if not true(r["success"]))
        if reasons:
            L += ["", "Kalman scan (`kalman_scan.csv`), failures by reason: " + "; ".join(f"{k}: {v}" for k, v in sorted(reasons.items())) + "."]
    write(folder, L)


STUDIES = {"limbs": limbs, "paper": paper, "beyond": beyond, "ablations": ablations, "robustness": robustness,
           "population": population, "population_bmi30": lambda f: population(f, "population_bmi30"),
           "arm": arm, "hold_study": hold_study, "tissue": tissue, "robustness_filter": robustness_filter}

if __name__ == "__main__":
    args = sys.argv[1:]
    if "--out" in args:
        k = args.index("--out")
        if k + 1 >= len(args):
            sys.exit(__doc__)
        OUT = args[k + 1]
        del args[k:k + 2]
    if len(args) not in (1, 2) or args[0] not in STUDIES:
        sys.exit(__doc__)
    STUDIES[args[0]](args[1] if len(args) == 2 else os.path.join("results", args[0]))
