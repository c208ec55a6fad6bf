#!/usr/bin/env python3
"""Plots of the hold study (results/hold_study/README.md).
Usage: plot_hold_study.py RESULTS_DIR RUNS_DIR
  RESULTS_DIR: results/hold_study (analytic tables, step responses; plots go here)
  RUNS_DIR: the trials of scripts/hold_study.sh"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def rows(path):
    return list(csv.DictReader(open(path)))


def hold_series(res, runs):
    fig, axes = plt.subplots(2, 1, figsize=(8, 6.5), dpi=110, sharex=False)
    for ax, goal in zip(axes, ["t0.628_s0.55", "t0.785_s0.7"]):
        for variant, color in [("paper_mpc", "tab:red"), ("velocity_mpc", "tab:blue")]:
            p = os.path.join(runs, variant, goal, "steps.csv")
            if not os.path.exists(p):
                continue
            r = [x for x in rows(p) if x["phase"] in ("lift", "hold_goal")]
            t = [float(x["time"]) for x in r]
            ax.plot(t, [float(x["q_shank"]) for x in r], color=color, label=f"{variant}: shank")
            ax.plot(t, [float(x["q_thigh"]) for x in r], color=color, ls="--", lw=0.8, label=f"{variant}: thigh")
            h = [x for x in r if x["phase"] == "hold_goal"]
            if h:
                ax.axvline(float(h[0]["time"]), color=color, lw=0.5, alpha=0.6)
        g = [float(v) for v in goal[1:].replace("_s", ",").split(",")]
        for v in g:
            ax.axhspan(v - 0.01, v + 0.01, color="grey", alpha=0.15)
        ax.set_title(f"goal ({g[0]}, {g[1]}): lift and hold (vertical lines: hold begins; bands: goal ± 0.01 rad)",
                     fontsize=8)
        ax.set_ylabel("angle from horizontal (rad)")
        ax.legend(fontsize=7, ncol=2)
    axes[-1].set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(os.path.join(res, "hold_timeseries.png"))


def eigen_map(res):
    a = rows(os.path.join(res, "grid_analytic.csv"))
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2), dpi=110)
    th = [float(x["thigh"]) for x in a]
    sh = [float(x["shank"]) for x in a]
    for ax, key, title, lim in [
        (axes[0], "min_eig_S_true_exact", "smallest eigenvalue of the simulated leg's stiffness\n"
         "dg/dq + J'KJ - d(J')/dq f at the hold forces (N m/rad)", None),
        (axes[1], "rho_reduced", "largest |eigenvalue| of the closed loop\n(paper MPC + reduced leg), per 1/3 s step", None),
    ]:
        v = [float(x[key]) for x in a]
        if key == "rho_reduced":
            sc = ax.scatter(sh, th, c=v, cmap="coolwarm", vmin=0.85, vmax=1.05, s=90, edgecolor="k")
        else:
            sc = ax.scatter(sh, th, c=v, cmap="coolwarm_r", vmin=-10, vmax=10, s=90, edgecolor="k")
        for x, y, val, row in zip(sh, th, v, a):
            label = f"{val:.3f}" if key == "rho_reduced" else f"{val:.1f}"
            if key == "rho_reduced" and float(row["period_reduced_s"]) > 0 and val > 0.98:
                label += f"\n{float(row['period_reduced_s']):.1f} s"
            ax.annotate(label, (x, y), fontsize=6, xytext=(6, -3), textcoords="offset points")
        xs = [-0.65, 0.8]
        ax.plot(xs, [x + 0.01 for x in xs], color="red", lw=0.8)  # knee limit: shank - thigh <= -0.01
        ax.set_xlabel("shank goal (rad)")
        ax.set_ylabel("thigh goal (rad)")
        ax.set_title(title, fontsize=8)
        fig.colorbar(sc, ax=ax)
    fig.tight_layout()
    fig.savefig(os.path.join(res, "hold_eigen_map.png"))


def step_validation(res):
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), dpi=110)
    for ax, name, title in [(axes[0], "v_t0.628_s0.55", "(0.628, 0.55): open-loop unstable"),
                            (axes[1], "v_goal1", "Goal 1 (0.628, 0.385)")]:
        p = os.path.join(res, f"{name}_step.csv")
        if not os.path.exists(p):
            continue
        m = rows(p)
        r = rows(os.path.join(res, f"{name}_reduced_step.csv"))
        t = [float(x["t"]) for x in m]
        for (col_m, col_r, label, color) in [
            ("q_shank/xeq_shank_z", "y1/u3", "dq_shank / dx_eq,shank,z", "tab:orange"),
            ("q_thigh/xeq_thigh_z", "y0/u1", "dq_thigh / dx_eq,thigh,z", "tab:blue"),
            ("q_shank/xeq_thigh_z", "y1/u1", "dq_shank / dx_eq,thigh,z", "tab:green"),
        ]:
            ax.plot(t, [float(x[col_m]) for x in m], color=color, label=f"MuJoCo {label}")
            ax.plot(t, [float(x[col_r]) for x in r][: len(t)], color=color, ls="--", label="reduced model")
        ax.set_title(f"sampled step response, {title}", fontsize=8)
        ax.set_xlabel("time after the step (s)")
        ax.set_ylabel("rad/m")
        ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(res, "hold_step_validation.png"))


if __name__ == "__main__":
    res, runs = sys.argv[1], sys.argv[2]
    hold_series(res, runs)
    eigen_map(res)
    step_validation(res)
