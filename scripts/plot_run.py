#!/usr/bin/env python3
"""Plots of one intervention (`panelsim run --out DIR`), in the manner of the seed paper's
Figs. 9 and 10: each joint's true and estimated value through the task with its phases marked,
and the signal that ends the manipulation (the wrist current for the valve, the connector's
insertion depth for the hot-stab). Writes DIR/joints_valve.png and DIR/joints_hotstab.png.
Needs Debian's python3-matplotlib: /usr/bin/python3 scripts/plot_run.py DIR"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def phases_of(rows):
    spans, start, name = [], None, None
    for r in rows:
        if r["phase"] != name:
            if name is not None:
                spans.append((name, start, float(r["time"])))
            name, start = r["phase"], float(r["time"])
    if name is not None:
        spans.append((name, start, float(rows[-1]["time"])))
    return spans


def plot_task(rows, task, joints, out):
    t = [float(r["time"]) for r in rows]
    spans = phases_of(rows)
    extra = "wrist_current_A" if task == "valve" else "connector_depth_m"
    fig, axes = plt.subplots(len(joints) + 1, 1, figsize=(9, 1.7 * (len(joints) + 1)), sharex=True)
    for ax, joint in zip(axes, joints):
        ax.plot(t, [float(r["true_" + joint]) for r in rows], color="black", lw=1.2, label="true")
        ax.plot(t, [float(r["est_" + joint]) for r in rows], color="tab:red", lw=1.0, ls="--", label="estimated")
        ax.set_ylabel(joint + "\n(rad)", fontsize=8)
        ax.grid(alpha=0.3)
    axes[0].legend(loc="upper right", fontsize=7)
    axes[-1].plot(t, [float(r[extra]) for r in rows], color="tab:blue", lw=1.0)
    axes[-1].set_ylabel(extra.replace("_", " "), fontsize=8)
    axes[-1].grid(alpha=0.3)
    axes[-1].set_xlabel("simulated time (s)")
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for k, (name, a, b) in enumerate(spans):
        for ax in axes:
            ax.axvspan(a, b, color=colours[k % len(colours)], alpha=0.08)
        axes[0].text((a + b) / 2, 1.02, name.replace("_", " "), transform=axes[0].get_xaxis_transform(),
                     rotation=30, fontsize=6, ha="left", va="bottom")
    fig.suptitle("%s: joints through the phases (true solid, estimated dashed)" % task, fontsize=10, y=0.995)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main(folder):
    with open(os.path.join(folder, "timeseries.csv")) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit("plot_run: %s/timeseries.csv has no rows" % folder)
    joints = [c[len("true_"):] for c in rows[0] if c.startswith("true_") and ("est_" + c[len("true_"):]) in rows[0]]
    written = []
    for task in ("valve", "hotstab"):
        task_rows = [r for r in rows if r["task"] == task]
        if task_rows:
            name = os.path.join(folder, "joints_%s.png" % task)
            plot_task(task_rows, task, joints, name)
            written.append(os.path.basename(name))
    print("plots: " + ", ".join(written))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_run.py RUN_FOLDER")
    main(sys.argv[1])
