#!/usr/bin/env python3
"""Plots of a study folder (summary.json and trials.csv), written beside them:
success against each factor with its Wilson 95% band, histograms of the end-effector errors,
and the visual kinematic controller on against off when the study varies it.
Run by `panelsim study` and `panelsim report`; needs Debian's python3-matplotlib."""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(folder):
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(folder, "trials.csv")) as f:
        rows = list(csv.DictReader(f))
    written = []
    for key, factor in summary.get("factors", {}).items():
        levels = factor["levels"]
        if not levels:
            continue
        numeric = "bin" in levels[0]
        xs = [(l["bin"][0] + l["bin"][1]) / 2 if numeric else i for i, l in enumerate(levels)]
        fig, ax = plt.subplots(figsize=(6, 4))
        curves = [(t, (lambda t: lambda l: l["tasks"][t])(t)) for t in summary.get("tasks", {})]
        if len(curves) > 1:
            curves.insert(0, ("both tasks", lambda l: l))
        for name, picker in curves:
            rate = [100 * picker(l)["rate"] for l in levels]
            low = [100 * picker(l)["wilson95"][0] for l in levels]
            high = [100 * picker(l)["wilson95"][1] for l in levels]
            ax.plot(xs, rate, marker="o", label=name)
            ax.fill_between(xs, low, high, alpha=0.2)
        if not numeric:
            ax.set_xticks(xs)
            ax.set_xticklabels([l["level"] for l in levels])
        ax.set_xlabel(key)
        ax.set_ylabel("success (%), Wilson 95% band")
        ax.set_ylim(-5, 105)
        ax.grid(alpha=0.3)
        ax.legend()
        ax.set_title("%s: success against %s" % (summary["study"], key), fontsize=10)
        name = "success_vs_%s.png" % key.replace(".", "_")
        fig.tight_layout()
        fig.savefig(os.path.join(folder, name), dpi=110)
        plt.close(fig)
        written.append(name)

    tasks = [t for t in ("valve", "hotstab") if t in summary.get("tasks", {})]
    if tasks:
        fig, axes = plt.subplots(1, len(tasks), figsize=(5 * len(tasks), 3.6), squeeze=False)
        for ax, task in zip(axes[0], tasks):
            errors = [1000 * float(r[task + "_ee_error_m"]) for r in rows if r.get(task + "_ee_error_m")]
            ax.hist(errors, bins=20, color="tab:blue", alpha=0.8)
            ax.set_xlabel("%s: end-effector error, true − believed (mm)" % task)
            ax.set_ylabel("trials")
            ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(folder, "errors_hist.png"), dpi=110)
        plt.close(fig)
        written.append("errors_hist.png")

    key = "controller.visual_kinematic_controller"
    if key in summary.get("factors", {}) and tasks:
        fig, ax = plt.subplots(figsize=(6, 3.8))
        groups = {}
        for r in rows:
            for task in tasks:
                if r.get(task + "_ee_error_m"):
                    groups.setdefault((r[key], task), []).append(1000 * float(r[task + "_ee_error_m"]))
        labels = sorted(groups)
        ax.boxplot([groups[l] for l in labels], labels=["%s\nVKC %s" % (t, "on" if v in ("true", "1") else "off") for v, t in labels])
        ax.set_ylabel("end-effector error (mm)")
        ax.set_title("visual kinematic controller on against off")
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(folder, "vkc_on_off.png"), dpi=110)
        plt.close(fig)
        written.append("vkc_on_off.png")
    print("plots: " + ", ".join(written))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_study.py STUDY_FOLDER")
    main(sys.argv[1])
