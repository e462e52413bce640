#!/usr/bin/env python3
"""Box plots of a planner benchmark: `panelsim bench-planners` runs this on its runs.csv.

Usage: /usr/bin/python3 scripts/plot_benchmark.py RUNS.csv OUT_DIR
Writes OUT_DIR/<problem>.png per problem: planning time (the runs that did not crash) and
simplified path length (solved runs) per planner, with each planner's success rate (over all
runs) and crashed runs in its label.
"""
import csv
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt


def main(runs_csv, out_dir):
    problems = {}
    with open(runs_csv, newline="") as f:
        for row in csv.DictReader(f):
            planners = problems.setdefault(row["problem"], {})
            p = planners.setdefault(row["planner"], {"time": [], "length": [], "solved": 0, "runs": 0, "crashed": 0})
            p["runs"] += 1
            if row.get("status") == "crashed":  # its time is until the crash, not a planning time
                p["crashed"] += 1
            else:
                p["time"].append(float(row["time_s"]) * 1e3)
            if row["solved"] == "1":
                p["solved"] += 1
                if row["simplified_length_rad"]:
                    p["length"].append(float(row["simplified_length_rad"]))
    for problem, planners in problems.items():
        names = list(planners)
        labels = ["%s\n%d%%%s" % (n, round(100.0 * planners[n]["solved"] / planners[n]["runs"]),
                                   ", %d crashed" % planners[n]["crashed"] if planners[n]["crashed"] else "") for n in names]
        fig, (top, bottom) = plt.subplots(2, 1, figsize=(max(6.0, 0.7 * len(names)), 7.5), sharex=True)
        top.boxplot([planners[n]["time"] or [float("nan")] for n in names])
        top.set_yscale("log")
        top.set_ylabel("planning time (ms)")
        top.set_title(problem)
        bottom.boxplot([planners[n]["length"] or [float("nan")] for n in names])
        bottom.set_ylabel("simplified length (rad)")
        bottom.set_xticks(range(1, len(names) + 1))
        bottom.set_xticklabels(labels, rotation=45, ha="right", fontsize=8)
        fig.tight_layout()
        slug = re.sub(r"[^A-Za-z0-9]+", "_", problem).strip("_").lower()
        fig.savefig(os.path.join(out_dir, slug + ".png"), dpi=100)
        plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
