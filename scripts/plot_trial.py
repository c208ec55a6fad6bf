#!/usr/bin/env python3
"""One trial's time series from its steps.csv: angles against time with the
active waypoints, paddle forces against time, slip against time. When the
trial has a trace.csv (output.trace_hz > 0: the physics-rate record), its
forces and slips are drawn under the control-rate ones, so that the peaks
between control instants show.
Usage: plot_trial.py TRIAL_DIR out.png"""
import os
import sys

from limbmpc_files import fmt, num, read_csv, read_json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(trial, dst):
    rows = read_csv(os.path.join(trial, "steps.csv"))
    summary = read_json(os.path.join(trial, "summary.json"))
    t = [num(r["time"]) for r in rows]
    col = lambda k: [num(r[k]) for r in rows]  # noqa: E731
    # The limb's link names, from the columns (thigh, shank; upper_arm, forearm).
    links = [c[2:] for c in rows[0] if c.startswith("q_")][:2] if rows else ["thigh", "shank"]
    trace_path = os.path.join(trial, "trace.csv")
    trace = read_csv(trace_path) if os.path.exists(trace_path) else []
    tt = [num(r["time"]) for r in trace]
    tcol = lambda k: [num(r[k]) for r in trace]  # noqa: E731
    fig, axes = plt.subplots(3, 1, figsize=(7.5, 8.0), dpi=110, sharex=True)
    ax = axes[0]
    for name, color in zip(links, ("tab:blue", "tab:orange")):
        ax.plot(t, col(f"q_{name}"), label=name, color=color)
    for name, color in zip(links, ("tab:blue", "tab:orange")):
        ax.plot(t, col(f"qdes_{name}"), ls="--", lw=0.8, color=color, label=f"active waypoint ({name})")
    ax.set_ylabel("angle from horizontal (rad)")
    ax.legend(fontsize=7, ncol=2)
    ax.set_title(f"{summary['id']}: success {summary['success']}, R² {fmt(summary['mean_r2'], 4)}, "
                 f"max force {fmt(summary['max_force'], 1)} N")
    # Phase boundaries.
    for a in axes:
        last = None
        for r in rows:
            if r["phase"] != last:
                a.axvline(float(r["time"]), color="grey", lw=0.5, alpha=0.6)
                if a is axes[0]:
                    a.annotate(r["phase"], (float(r["time"]), a.get_ylim()[0]), fontsize=6, color="grey",
                               xytext=(2, 2), textcoords="offset points")
                last = r["phase"]
    ax = axes[1]
    for name, color in zip(links, ("tab:blue", "tab:orange")):
        if trace and f"f_{name}_x" in trace[0]:
            fx, fz = tcol(f"f_{name}_x"), tcol(f"f_{name}_z")
            ax.plot(tt, [(a * a + b * b) ** 0.5 for a, b in zip(fx, fz)], color=color, lw=0.4, alpha=0.45,
                    label=f"|f| {name}, trace.csv")
    for name, color in zip(links, ("tab:blue", "tab:orange")):
        fx, fz = col(f"f_{name}_x"), col(f"f_{name}_z")
        ax.plot(t, [(a * a + b * b) ** 0.5 for a, b in zip(fx, fz)], color=color, label=f"|f| {name} paddle")
        ax.plot(t, col(f"fn_{name}"), color=color, ls=":", lw=0.9, label=f"normal {name}")
    ax.axhline(150, color="tab:red", lw=0.8, label="f_discomfort")
    ax.axhline(5, color="tab:red", lw=0.8, ls="--", label="f_break")
    ax.set_ylabel("paddle force on the " + ("leg" if links[0] == "thigh" else "arm") + " (N)")
    ax.legend(fontsize=7, ncol=3)
    ax = axes[2]
    for name, color in zip(links, ("tab:blue", "tab:orange")):
        if trace and f"slip_{name}" in trace[0]:
            ax.plot(tt, [100 * v for v in tcol(f"slip_{name}")], color=color, lw=0.4, alpha=0.45,
                    label=f"slip {name}, trace.csv")
    for name, color in zip(links, ("tab:blue", "tab:orange")):
        ax.plot(t, [100 * v for v in col(f"slip_{name}")], color=color, label=f"slip {name} (paddle along link)")
        ax.plot(t, [100 * v for v in col(f"contact_shift_{name}")], color=color, ls=":", lw=0.9,
                label=f"contact-point shift {name}")
    ax.axhline(1.5, color="tab:red", lw=0.8, label="1.5 cm limit")
    ax.set_ylabel("cm")
    ax.set_xlabel("time (s)")
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(dst)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
