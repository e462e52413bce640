#!/usr/bin/env python3
"""Plots of a study folder (summary.json and trials.csv), written beside them:
success and end-effector error against each factor (with its Wilson 95% band; one curve per
setting of the visual kinematic controller when the study varies it), histograms of the
end-effector errors, the controller on against off, and the factor ranking (ranking.png).
Run by `panelsim study` and `panelsim report`; needs Debian's python3-matplotlib."""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


SPLIT = "controller.visual_kinematic_controller"


def split_label(value):
    return "VKC on" if value in ("true", "1", "yes") else "VKC off" if value in ("false", "0", "no") else value


def positions(levels):
    """x positions and tick labels of a factor's levels: bin centres, numbers (degrees when any
    level is written in degrees), or evenly spaced categories."""
    if "bin" in levels[0]:
        return [(l["bin"][0] + l["bin"][1]) / 2 for l in levels], None, ""
    labels = [l["level"] for l in levels]
    degrees = any(v.endswith("deg") for v in labels)
    xs = []
    for v in labels:
        try:
            xs.append(float(v[:-3]) if v.endswith("deg") else float(v) * (57.29577951308232 if degrees else 1.0))
        except ValueError:
            return list(range(len(labels))), labels, ""
    return xs, None, " (deg)" if degrees else ""


def curves_of(summary, factor):
    """(name, levels, picker) per curve: one per controller setting when the factor is split by it,
    else one per task (and the whole trial when there are two)."""
    tasks = list(summary.get("tasks", {}))
    if "by" in factor:
        first = tasks[0] if tasks else None
        return [(split_label(g["value"]), g["levels"], lambda l: l, (lambda l, t=first: l["tasks"][t]) if first else None)
                for g in factor["by"]["groups"]]
    curves = [(t, factor["levels"], (lambda l, t=t: l["tasks"][t]), (lambda l, t=t: l["tasks"][t])) for t in tasks]
    if len(curves) > 1:
        curves.insert(0, ("both tasks", factor["levels"], lambda l: l, None))
    return curves


def save(fig, folder, name, written):
    fig.tight_layout()
    fig.savefig(os.path.join(folder, name), dpi=110)
    plt.close(fig)
    written.append(name)


def label_factor_axis(ax, levels, ticks, label):
    # The factor's levels as tick labels when they are not plain numbers (choices, degrees).
    if ticks:
        xs, _, _ = positions(levels)
        ax.set_xticks(xs)
        ax.set_xticklabels(ticks)
    ax.set_xlabel(label)


def plot_factor(folder, summary, key, factor, written):
    levels = factor["levels"]
    if not levels or factor.get("distribution") == "fixed":
        return
    _, ticks, unit = positions(levels)
    curves = curves_of(summary, factor)
    fig, ax = plt.subplots(figsize=(6, 4))
    for name, curve_levels, picker, _ in curves:
        if not curve_levels:
            continue
        xs, _, _ = positions(curve_levels)
        rate = [100 * picker(l)["rate"] for l in curve_levels]
        low = [100 * picker(l)["wilson95"][0] for l in curve_levels]
        high = [100 * picker(l)["wilson95"][1] for l in curve_levels]
        ax.plot(xs, rate, marker="o", label=name)
        ax.fill_between(xs, low, high, alpha=0.2)
    label_factor_axis(ax, levels, ticks, key + unit)
    ax.set_ylabel("success (%), Wilson 95% band")
    ax.set_ylim(-5, 105)
    ax.grid(alpha=0.3)
    ax.legend()
    ax.set_title("%s: success against %s" % (summary["study"], key), fontsize=10)
    save(fig, folder, "success_vs_%s.png" % key.replace(".", "_"), written)

    # End-effector errors: true minus believed (solid) and true minus target at the manipulation
    # waypoint (dashed), medians with a bar up to p90, per curve. Exact zeros (encoders without
    # error, VKC off) have no place on a log axis and are left out.
    fig, ax = plt.subplots(figsize=(6, 4))
    values = []
    for i, (name, curve_levels, _, errors) in enumerate(curves):
        if errors is None:
            continue
        for column, style, what in (("ee_error_m", "-", "true − believed"), ("target_error_m", "--", "true − target")):
            pts = [(x, errors(l)[column]) for x, l in zip(positions(curve_levels)[0], curve_levels)
                   if errors(l)[column].get("n") and errors(l)[column]["median"] > 1e-5]
            if not pts:
                continue
            xs = [x for x, _ in pts]
            med = [1000 * d["median"] for _, d in pts]
            p90 = [1000 * d["p90"] for _, d in pts]
            ax.errorbar(xs, med, yerr=[[0] * len(med), [h - m for h, m in zip(p90, med)]], marker="o", linestyle=style, capsize=3, color="C%d" % i,
                        label="%s, %s" % (name, what))
            values += med + p90
    if values:
        if max(values) / min(values) > 30:
            ax.set_yscale("log")
        label_factor_axis(ax, levels, ticks, key + unit)
        ax.set_ylabel("end-effector error (mm): median, bar to p90")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
        ax.set_title("%s: end-effector error against %s" % (summary["study"], key), fontsize=10)
        save(fig, folder, "errors_vs_%s.png" % key.replace(".", "_"), written)
    else:
        plt.close(fig)


def plot_ranking(folder, summary, written):
    """The ranked effects with their 95% intervals: per task, success (log-odds) and target
    error (mm), the strongest factor on top; hollow markers for separated effects, arrows for
    bounds the data do not set."""
    ranking = summary.get("ranking")
    if not ranking:
        return
    grid = [[(r, "success", "log-odds of success") for r in ranking["success"]],
            [(r, "target error", "target error (mm)") for r in ranking["target_error_mm"]]]
    if not any(r["factors"] for row in grid for r, _, _ in row):
        return
    rows = max(sum(len(f["effects"]) for f in r["factors"]) for row in grid for r, _, _ in row)
    columns = max(len(row) for row in grid)
    fig, axes = plt.subplots(2, columns, figsize=(6.5 * columns, 2 * (0.8 + 0.3 * rows)), squeeze=False)
    for ax, (r, what, unit) in [(axes[i][j], panel) for i, row in enumerate(grid) for j, panel in enumerate(row)]:
        if not r["factors"]:
            ax.set_axis_off()
            ax.set_title("%s: %s: %s" % (r["task"], what, r.get("note", "no ranking")), fontsize=8)
            continue
        labels, y = [], 0
        for rank, f in enumerate(r["factors"]):
            for e in f["effects"]:
                if e["estimate"] is None:
                    continue
                label = f["factor"] + ("" if f["numeric"] else ": %s vs %s" % (e["level"], f["reference"]))
                labels.append(label)
                low, high = e["ci95"]
                finite = [v for v in (low, high, e["estimate"]) if v is not None]
                lo = low if low is not None else min(finite) - 3
                hi = high if high is not None else max(finite) + 3
                colour = "C%d" % (rank % 10)
                ax.plot([lo, hi], [y, y], color=colour, lw=2)
                ax.plot([e["estimate"]], [y], "o", color=colour, mfc="white" if e["separated"] else colour)
                if low is None:
                    ax.annotate("", (lo, y), (lo + 1, y), arrowprops={"arrowstyle": "->", "color": colour})
                if high is None:
                    ax.annotate("", (hi, y), (hi - 1, y), arrowprops={"arrowstyle": "->", "color": colour})
                y += 1
        ax.axvline(0, color="grey", lw=1)
        ax.set_yticks(range(len(labels)))
        ax.set_yticklabels(labels, fontsize=7)
        ax.invert_yaxis()
        ax.set_xlabel(unit + ", 95% interval", fontsize=8)
        ax.set_title("%s: %s (%d trials)" % (r["task"], what, r["trials"]), fontsize=9)
        ax.grid(alpha=0.3, axis="x")
    fig.suptitle("%s: factors ranked by effect (numeric: per 2 SD; levels: vs the reference; hollow: separated)" % summary["study"],
                 fontsize=9)
    save(fig, folder, "ranking.png", written)


def main(folder):
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(folder, "trials.csv")) as f:
        rows = list(csv.DictReader(f))
    written = []
    for key, factor in summary.get("factors", {}).items():
        plot_factor(folder, summary, key, factor, written)

    tasks = [t for t in ("valve", "hotstab") if t in summary.get("tasks", {})]
    if tasks:
        fig, axes = plt.subplots(1, len(tasks), figsize=(5 * len(tasks), 3.6), squeeze=False)
        for ax, task in zip(axes[0], tasks):
            errors = [1000 * float(r[task + "_ee_error_m"]) for r in rows if r.get(task + "_ee_error_m")]
            ax.hist(errors, bins=20, color="tab:blue", alpha=0.8)
            ax.set_xlabel("%s: end-effector error, true − believed (mm)" % task)
            ax.set_ylabel("trials")
            ax.grid(alpha=0.3)
        save(fig, folder, "errors_hist.png", written)

    key = SPLIT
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
        save(fig, folder, "vkc_on_off.png", written)
    plot_ranking(folder, summary, written)
    print("plots: " + ", ".join(written))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_study.py STUDY_FOLDER")
    main(sys.argv[1])
