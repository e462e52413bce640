#!/usr/bin/env python3
"""The plot of an edge run (edge.json and trials.csv), written beside them as edge.png: the
trials (success 1, failure 0, by the searched factor), their success rate in bins, the fitted
logistic curve through the crossing, the level, and the crossing with its 95% interval; beside
it, how the estimate and its interval moved batch by batch.
Run by `panelsim edge`; needs Debian's python3-matplotlib."""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def value(text, degrees):
    """A factor value as trials.csv writes it, in the edge's unit."""
    if text.endswith("deg"):
        return float(text[:-3])
    return float(text) * (180 / math.pi if degrees else 1.0)


def main(folder):
    with open(os.path.join(folder, "edge.json")) as f:
        edge = json.load(f)
    with open(os.path.join(folder, "trials.csv")) as f:
        rows = list(csv.DictReader(f))
    degrees = edge["unit"] == "deg"
    xs = [value(r[edge["factor"]], degrees) for r in rows]
    ys = [1 if r["status"] == "ok" else 0 for r in rows]
    lo, hi = edge["range"]
    level, c = edge["success_level"], edge["crossing"]
    unit = " (deg)" if degrees else ""

    fig, (ax, steps) = plt.subplots(1, 2, figsize=(11, 4.2), gridspec_kw={"width_ratios": [3, 2]})
    ax.scatter(xs, [y + 0.03 * ((i % 5) - 2) for i, y in enumerate(ys)], s=14, c=["tab:green" if y else "tab:red" for y in ys], alpha=0.7,
               label="trials (success 1, failure 0)")
    bins = 8
    width = (hi - lo) / bins
    for b in range(bins):
        inside = [y for x, y in zip(xs, ys) if lo + b * width <= x < lo + (b + 1) * width or (b == bins - 1 and x == hi)]
        if inside:
            ax.plot(lo + (b + 0.5) * width, sum(inside) / len(inside), "s", color="grey", ms=4 + min(len(inside), 12))
    ax.plot([], [], "s", color="grey", label="success rate per bin (size: trials)")
    grid = [lo + (hi - lo) * i / 300 for i in range(301)]
    logit = math.log(level / (1 - level))
    curve = [1 / (1 + math.exp(-max(-700, min(700, logit + c["slope"] * (x - c["estimate"]))))) for x in grid]
    ax.plot(grid, curve, color="tab:blue", label="fitted curve" + (" (a step)" if c["step"] else ""))
    ax.axhline(level, color="black", lw=0.8, ls="--", label="level %g%%" % (100 * level))
    low, high = c["ci95"]
    ax.axvspan(low if low is not None else lo, high if high is not None else hi, color="tab:orange", alpha=0.2, label="95% interval")
    ax.axvline(c["estimate"], color="tab:orange")
    ax.set_xlim(lo - 0.02 * (hi - lo), hi + 0.02 * (hi - lo))
    ax.set_ylim(-0.12, 1.12)
    ax.set_xlabel(edge["factor"] + unit)
    ax.set_ylabel("%s success" % edge["task"])
    ax.set_title("%s: %g%% success at %.4g%s" % (edge["study"], 100 * level, c["estimate"], unit), fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="best")

    # Per batch: where its trials went (grey, at its middle) and the estimate with its interval
    # once it had finished (orange, at its end); an open bound is drawn to the plot's edge.
    for b in edge["batches"]:
        end = b["first"] + b["trials"]
        steps.plot([b["first"] + b["trials"] / 2] * 2, b["placed"], color="grey", lw=4, alpha=0.5)
        low, high = b["after"]["ci95"]
        low = low if low is not None else lo - 0.1 * (hi - lo)
        high = high if high is not None else hi + 0.1 * (hi - lo)
        steps.plot([end, end], [low, high], color="tab:orange", lw=2)
        steps.plot([end], [b["after"]["estimate"]], "o", color="tab:orange")
    steps.set_xlabel("trials (grey: a batch; orange: the estimate, 95%, after it)")
    steps.set_ylabel(edge["factor"] + unit)
    g = edge["grid_comparison"]
    same = g["trials_for_same_width"]
    if c["width"] is None:
        title = "%d trials; the interval is open" % edge["trials"]
    else:
        title = "%d trials; a %d-level grid needs %s for this design's median width" % (edge["trials"], g["levels"],
                                                                                     same if same else "more than %d" % g["max_trials_tried"])
    steps.set_title(title, fontsize=9)
    steps.set_ylim(lo - 0.1 * (hi - lo), hi + 0.1 * (hi - lo))
    steps.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "edge.png"), dpi=110)
    print("plot: edge.png")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_edge.py EDGE_FOLDER")
    main(sys.argv[1])
