#!/usr/bin/env python3
"""Success and peak force against body size in the population study, from
population.csv (scripts/population_tables.py). Top left: the share of the
three goals each body succeeds at (filled: success by the paper's criteria,
open: success with both 5 s holds completed), one colour per passive-moment setting, nudged apart so that equal
values stay visible. The other panels: the largest paddle force of each
goal against stature (open markers: the trial failed). All with h(q) in the
controller's model. Usage: plot_population.py results/population"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from limbmpc_files import num, read_csv  # noqa: E402

COLOURS = {"none": "tab:blue", "healthy": "tab:green", "stiff": "tab:red"}
NUDGE = {"none": -0.008, "healthy": 0.0, "stiff": 0.008}
MARKERS = {"male": "s", "female": "o"}
GOALS = {"goal1": "Goal 1 (0.628, 0.385)", "goal2": "Goal 2 (0.471, -0.443)", "goal3": "Goal 3 (0.942, 0.742)"}


def main(run):
    rows = [r for r in read_csv(os.path.join(run, "population.csv")) if r["model"] == "h"]
    fig, axes = plt.subplots(2, 2, figsize=(11, 8), dpi=110)
    share_ax = axes[0][0]
    for passive, colour in COLOURS.items():
        for sex, marker in MARKERS.items():
            sel = [r for r in rows if r["passive"] == passive and r["sex"] == sex]
            statures = sorted({num(r["stature"]) for r in sel})
            for reading, filled in (("success", True), ("held", False)):
                share = [sum(r["success"] == "true" and (reading == "success" or r["held"] == "true") for r in sel if num(r["stature"]) == s) /
                         sum(1 for r in sel if num(r["stature"]) == s) for s in statures]
                x = [s + NUDGE[passive] for s in statures]
                share_ax.plot(x, share, ls="-" if filled else "none", marker=marker, color=colour,
                              mfc=colour if filled else "none", ms=7 if filled else 11,
                              label=f"{sex}, {passive}" if filled else None)
    share_ax.set_title("share of the three goals that succeed\n(filled: paper's criteria; open: and both holds completed)")
    share_ax.set_ylabel("share of goals")
    share_ax.set_ylim(-0.05, 1.05)
    share_ax.legend(fontsize=7, loc="lower left", ncol=2)
    for ax, (goal, title) in zip([axes[0][1], axes[1][0], axes[1][1]], GOALS.items()):
        for passive, colour in COLOURS.items():
            for sex, marker in MARKERS.items():
                sel = sorted((r for r in rows if r["goal"] == goal and r["passive"] == passive and r["sex"] == sex),
                             key=lambda r: num(r["stature"]))
                ax.plot([num(r["stature"]) for r in sel], [num(r["max_force"]) for r in sel], color=colour, lw=1)
                for r in sel:
                    ok = r["success"] == "true"
                    ax.plot(num(r["stature"]), num(r["max_force"]), marker=marker, color=colour,
                            mfc=colour if ok else "none", ms=7)
        ax.axhline(150, color="grey", ls="--", lw=0.8)
        ax.set_title(f"largest paddle force, {title}\n(open: the trial failed; dashed: f_discomfort)")
        ax.set_ylabel("N")
    for ax in axes.flat:
        ax.set_xlabel("stature (m)")
        ax.grid(alpha=0.3)
    bodies = sorted({(num(r["stature"]), num(r["mass"]), r["sex"]) for r in rows})
    fig.suptitle("Population study (model with h(q)): " + ", ".join(f"{s[2]} {s[0]:g} m {s[1]:g} kg" for s in bodies),
                 fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(run, "population.png"))


if __name__ == "__main__":
    main(sys.argv[1])
