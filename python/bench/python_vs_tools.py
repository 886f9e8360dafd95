#!/usr/bin/python3
"""What the Python package costs over the command-line tools, on the same work (a timed run).

Each pair runs the same computation once through emusim's Python package and once through the
tool (its process start, file reading and writing included), `--repeat` times, alternating, and
prints the median wall times and their ratio. The machine is shared: compare the ratios, not
the times (docs/performance.md).

usage: PYTHONPATH=build/python python3 python/bench/python_vs_tools.py BIN_DIR [--angles N] [--repeat K]
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import emusim


def timed(call):
    start = time.perf_counter()
    call()
    return time.perf_counter() - start


def compare(label, python_call, tool_call, repeat):
    py, tool = [], []
    for _ in range(repeat):
        py.append(timed(python_call))
        tool.append(timed(tool_call))
    p, t = statistics.median(py), statistics.median(tool)
    print(f"| {label} | {p:.3f} s | {t:.3f} s | {p / t:.2f} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("bin_dir", help="the build's (or install's) bin/ folder with the tools")
    parser.add_argument("--angles", type=int, default=1_000_000, help="angles traced (default 1e6)")
    parser.add_argument("--repeat", type=int, default=5, help="runs of each, alternating (default 5)")
    args = parser.parse_args()
    tool = lambda name: os.path.join(args.bin_dir, name)
    work = tempfile.mkdtemp(prefix="emusim-bench-")
    quiet = dict(stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)

    # 1. The elbow's hysteresis along a long sinusoid with shrinking amplitude (many reversals).
    t = np.linspace(0.0, 200.0 * np.pi, args.angles)
    angle_deg = 57.5 + 57.5 * np.sin(t) * np.exp(-t / (400.0 * np.pi))
    angles_csv = os.path.join(work, "angles.csv")
    np.savetxt(angles_csv, angle_deg, header="angle_deg", comments="", fmt="%.17g")
    model = emusim.SuitJointModel.from_major_loop("elbow")
    print(f"emusim {emusim.__version__}, Python {sys.version.split()[0]}, {os.cpu_count()} cores; median of {args.repeat}")
    print("| the same work | Python package | tool | ratio |")
    print("|---|---|---|---|")
    compare(f"elbow hysteresis along {args.angles} angles (tool: with its CSV in and out)",
            lambda: model.trace(angle_deg=angle_deg),
            lambda: subprocess.run([tool("hysteresis_trace"), "--joint", "elbow", "--input", angles_csv,
                                    "--output", os.path.join(work, "trace.csv")], **quiet), args.repeat)
    # 2. The Spartan task, one condition, as the study runs it (tool: without figures).
    out = os.path.join(work, "task")
    compare("Spartan payload task, rigid_suited (tool: writes its folder, no figures)",
            lambda: emusim.run_task("spartan_payload", conditions=["rigid_suited"], jobs=1),
            lambda: subprocess.run([tool("emusim_task"), "--task", "spartan_payload", "--conditions", "rigid_suited",
                                    "--jobs", "1", "--no-figures", "--output", out], **quiet), args.repeat)
    return 0


if __name__ == "__main__":
    sys.exit(main())
