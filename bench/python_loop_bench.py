#!/usr/bin/python3
"""The Python bindings' cost (issue 14): a Python loop of N valve trials (panelsim.run, each with
its timeseries turned into numpy arrays) against the CLI's trials per second on the same trials
(`panelsim study --threads 1`, every trial in a forked process of its own, without a record).
Target: the Python loop no more than 5% slower.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_loop_bench.py [TRIALS [ROUNDS]]   (20, 2)

The two run in turns (CLI, Python, CLI, ...) so that a change of the machine's load hits both.
Figures: wall seconds and CPU seconds per trial (the CLI's children's user + system time; the
Python process's own), which a loaded machine inflates less than wall time."""
import os
import pathlib
import resource
import subprocess
import sys
import tempfile
import time

import panelsim

ROOT = pathlib.Path(__file__).resolve().parents[1]
PANELSIM = os.environ.get("PANELSIM", str(ROOT / "build" / "panelsim"))
TRIALS = int(sys.argv[1]) if len(sys.argv) > 1 else 20
ROUNDS = int(sys.argv[2]) if len(sys.argv) > 2 else 2


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def cli_round(study, out):
    cpu, start = children_cpu(), time.perf_counter()
    subprocess.run([PANELSIM, "study", str(study), "--threads", "1", "--out", str(out)], check=True, capture_output=True)
    wall = time.perf_counter() - start
    rows = (out / "trials.csv").read_text().splitlines()[1:]
    seeds = [int(r.split(",")[1]) for r in rows]
    return wall, children_cpu() - cpu, seeds


def python_round(seeds):
    cpu, start = time.process_time(), time.perf_counter()
    world = panelsim.load_world("worlds/tank.yaml")
    ok = sum(panelsim.run(world, task="valve", seed=s, time_limit=600).success for s in seeds)
    return time.perf_counter() - start, time.process_time() - cpu, ok


def main():
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        study = tmp / "study.yaml"
        # No factor changes the world: each trial is worlds/tank.yaml at the study's seed for it.
        study.write_text(f"world: {ROOT / 'worlds' / 'tank.yaml'}\ntasks: valve\ntrials: {TRIALS}\nseed: 1\n"
                         "factors:\n  arm.encoders.offset: {fixed: 0}\n")
        print(f"{'round':>5} {'what':>7} {'trials':>6} {'wall_s':>8} {'trials/s':>9} {'cpu_s/trial':>12} {'load':>5}")
        totals = {"cli": [0.0, 0.0], "python": [0.0, 0.0]}
        for k in range(ROUNDS):
            load = os.getloadavg()[0]
            wall, cpu, seeds = cli_round(study, tmp / f"cli-{k}")
            totals["cli"][0] += wall
            totals["cli"][1] += cpu
            print(f"{k:>5} {'cli':>7} {TRIALS:>6} {wall:8.2f} {TRIALS / wall:9.3f} {cpu / TRIALS:12.3f} {load:5.1f}")
            load = os.getloadavg()[0]
            wall, cpu, ok = python_round(seeds)
            totals["python"][0] += wall
            totals["python"][1] += cpu
            print(f"{k:>5} {'python':>7} {TRIALS:>6} {wall:8.2f} {TRIALS / wall:9.3f} {cpu / TRIALS:12.3f} {load:5.1f}  ({ok} succeeded)")
        cw, cc = totals["cli"]
        pw, pc = totals["python"]
        print(f"python over cli: wall {100 * (pw / cw - 1):+.1f}%, cpu {100 * (pc / cc - 1):+.1f}% (target <= +5%)")


if __name__ == "__main__":
    main()
