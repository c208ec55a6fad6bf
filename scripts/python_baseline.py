"""The learning baseline's evaluation and report (scripts/python_baseline.sh).

  evaluate --policy P --runs R --out O : Fig. 4's 25 goals with the paper's
      MPC and with the learned policy (a Python controller), each a
      run_sweep into R/<controller>; O/<controller>_summary.csv and
      O/comparison.csv (one row per goal and controller).
  report DIR : DIR/README.md and the plots, from DIR's files alone.
"""
import argparse
import csv
import json
import shutil
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "examples" / "python"))

FIELDS = ["controller", "id", "goal_thigh", "goal_shank", "success", "failure", "reached_goal", "time_to_goal",
          "max_force", "max_slip_cm", "simulated_time"]


def evaluate(args):
    import limbmpc
    import random_search
    name = random_search.register_policy(args.policy)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for controller, extra in (("paper_mpc", {}), (name, {"controller.type": name})):
        folder = Path(args.runs) / controller
        table = limbmpc.run_sweep(ROOT / "configs" / "paper_fig4.yaml", out=folder, jobs=args.jobs, set=extra,
                                  resume=True)
        shutil.copyfile(folder / "summary.csv", out / f"{controller}_summary.csv")
        with open(folder / "summary.csv", newline="") as f:
            for r in csv.DictReader(f):
                rows.append({"controller": controller, **{k: r[k] for k in FIELDS[1:]}})
    with open(out / "comparison.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        w.writerows(rows)


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def report(args):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    d = Path(args.dir)
    curve = read_csv(d / "ars" / "learning_curve.csv")
    policy = json.loads((d / "ars" / "policy.json").read_text())
    comparison = read_csv(d / "goals25" / "comparison.csv")
    wall = (d / "wall_time.txt").read_text().strip() if (d / "wall_time.txt").exists() else ""
    s = policy["settings"]

    # Learning curve.
    episodes = [int(r["episodes"]) for r in curve]
    returns = [float(r["return"]) for r in curve]
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(episodes, returns, "o-")
    for r, e, v in zip(curve, episodes, returns):
        if r["success"] == "1":
            ax.plot(e, v, "o", color="tab:green")
    ax.set_xlabel("episodes (lift to Goal 1)")
    ax.set_ylabel("return of the current policy")
    ax.set_title("ARS on LimbEnv (green: reached Goal 1 within the slip limit)", fontsize=9)
    fig.tight_layout()
    fig.savefig(d / "learning_curve.png", dpi=110)

    # The 25 goals.
    by = {}
    for r in comparison:
        by.setdefault(r["controller"], []).append(r)
    controllers = list(by)
    fig, axes = plt.subplots(1, len(controllers), figsize=(5 * len(controllers), 4), sharey=True)
    for ax, c in zip(np.atleast_1d(axes), controllers):
        for r in by[c]:
            ok = r["success"] == "true"
            ax.plot(float(r["goal_thigh"]), float(r["goal_shank"]), "o" if ok else "x",
                    color="tab:green" if ok else "tab:red", ms=8)
        n_ok = sum(r["success"] == "true" for r in by[c])
        ax.set_title(f"{c}: {n_ok} of {len(by[c])} succeed", fontsize=10)
        ax.set_xlabel("goal thigh angle (rad)")
    np.atleast_1d(axes)[0].set_ylabel("goal shank angle (rad)")
    fig.tight_layout()
    fig.savefig(d / "goals25.png", dpi=110)

    def num(v):
        try:
            return float(v)
        except ValueError:
            return float("nan")

    def summary_line(c):
        rs = by[c]
        ok = [r for r in rs if r["success"] == "true"]
        reached = [r for r in rs if r["reached_goal"] == "true"]
        force = [num(r["max_force"]) for r in rs]
        slip = [num(r["max_slip_cm"]) for r in rs]
        return (f"| {c} | {len(ok)} of {len(rs)} | {len(reached)} of {len(rs)} | {np.nanmedian(force):.1f} | "
                f"{np.nanmax(force):.1f} | {np.nanmedian(slip):.2f} | {np.nanmax(slip):.2f} |")

    best = max(curve, key=lambda r: float(r["return"]))
    last = curve[-1]
    lines = [
        "# A learning baseline: augmented random search over LimbEnv",
        "",
        "Written by `scripts/python_baseline.py report` from the files in this folder, which "
        "`scripts/python_baseline.sh` produced" + (f" ({wall})" if wall else "") + f"; policy trained at commit "
        f"{policy['limbmpc_commit'][:7]}.",
        "",
        "**Method.** Augmented random search (Mania, Guy and Recht, NeurIPS 2018; V1-t: the top b of N "
        "random directions, the step scaled by the returns' standard deviation) on a linear policy over "
        "`limbmpc.LimbEnv` (episode = the lift from the start pose to the default config's goal, Goal 1 "
        "(0.628, 0.385) rad; docs/python.md gives the observation, action and reward). "
        + ("Features phi = (waypoint - q) / 0.05 rad" if s.get("features", "error") == "error" else
           "Features phi = [(waypoint - q) / 0.05 rad, q, f / 100 N, 1]") +
        ", action = step_limit * clip(Theta phi, -1, 1), "
        f"Theta {len(policy['theta'])} x {len(policy['theta'][0])} from zero. Budget: {s['iterations']} iterations of "
        f"N = {s['directions']}, b = {s['top']}, nu = {s['noise']}, alpha = {s['step_size']}, episodes capped at "
        f"{s['time_limit']} s of trial time, {curve[-1]['episodes']} episodes in all "
        f"({float(last['wall_seconds']):.0f} s of training wall time on a shared machine).",
        "",
        "## Learning curve (ars/learning_curve.csv, learning_curve.png)",
        "",
        "| iteration | episodes | return | reached Goal 1 | success | time (s) | max slip (cm) | how it ended |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for r in curve:
        lines.append(f"| {r['iteration']} | {r['episodes']} | {float(r['return']):.2f} | {r['reached_goal']} | "
                     f"{r['success']} | {float(r['time']):.2f} | {float(r['max_slip_cm']):.2f} | "
                     f"{r['failure'] or 'reached the goal'} |")
    reached = any(r["success"] == "1" for r in curve)
    lines += [
        "",
        f"The best policy's return was {float(best['return']):.2f} (iteration {best['iteration']}); the final one "
        + ("reaches Goal 1 from the start pose within the allowed time and the slip limit." if last["success"] == "1"
           else (f"reaches Goal 1 from the start pose but does **not** succeed: {last['failure']} (T = the "
                 "movement's allowed time, Sec. IV-E)" if last["reached_goal"] == "1" else
                 "does **not** reach Goal 1 within the budget")
           + (" (an earlier iterate succeeded)." if reached else "; no iterate succeeded.")),
        "",
        "## The learned policy against the paper's MPC on Fig. 4's 25 goals (goals25/, goals25.png)",
        "",
        "Each controller runs the whole lift-hold-lower trial of configs/paper_fig4.yaml (the learned policy "
        "as a Python controller in `limbmpc.run_sweep`, two threads); success is the paper's (Sec. IV-E).",
        "",
        "| controller | success | reached the goal | median peak force (N) | largest peak force (N) | "
        "median max slip (cm) | largest max slip (cm) |",
        "|---|---|---|---|---|---|---|",
    ] + [summary_line(c) for c in controllers] + [
        "",
        "| goal (thigh, shank) | " + " | ".join(f"{c}: success, peak force (N), max slip (cm)" for c in controllers) + " |",
        "|---|" + "---|" * len(controllers),
    ]
    # The MPC's rows against the paper reproduction's (results/paper/fig4), when that folder is there.
    paper = ROOT / "results" / "paper" / "fig4" / "summary.csv"
    mine = d / "goals25" / "paper_mpc_summary.csv"
    if paper.exists() and mine.exists():
        a = {r["id"]: r for r in read_csv(paper)}
        b = {r["id"]: r for r in read_csv(mine)}
        keys = [k for k in next(iter(b.values())) if k != "git_commit"]
        differ = sum(1 for i in b if i not in a or any(a[i].get(k) != b[i][k] for k in keys))
        lines[-3:-3] = ["", f"The paper_mpc rows are results/paper/fig4/summary.csv's: {differ} of {len(b)} rows differ "
                        "(every column but git_commit compared).", ""]
    ids = [r["id"] for r in by[controllers[0]]]
    for i in ids:
        cells = []
        goal = None
        for c in controllers:
            r = next(x for x in by[c] if x["id"] == i)
            goal = (r["goal_thigh"], r["goal_shank"])
            cells.append(f"{'yes' if r['success'] == 'true' else 'no'}, {num(r['max_force']):.1f}, "
                         f"{num(r['max_slip_cm']):.2f}" + ("" if r["success"] == "true" else f" ({r['failure']})"))
        lines.append(f"| {i} ({goal[0]}, {goal[1]}) | " + " | ".join(cells) + " |")
    lines.append("")
    (d / "README.md").write_text("\n".join(lines))
    print("\n".join(lines))


def main():
    p = argparse.ArgumentParser()
    sub = p.add_subparsers(dest="what", required=True)
    e = sub.add_parser("evaluate")
    e.add_argument("--policy", required=True)
    e.add_argument("--runs", required=True)
    e.add_argument("--out", required=True)
    e.add_argument("--jobs", type=int, default=2)
    r = sub.add_parser("report")
    r.add_argument("dir")
    args = p.parse_args()
    evaluate(args) if args.what == "evaluate" else report(args)


if __name__ == "__main__":
    main()
