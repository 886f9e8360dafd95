#!/usr/bin/env python3
"""Draws DIR/breakpoints.png from a break-point search (emusim_sweep --breakpoints FILE --output DIR).

Reads DIR/breakpoints.csv (finding,parameter,holds_from,holds_to) and DIR/breakpoints_ranges.csv
(parameter,scanned_from,scanned_to,base_value,unit,note). One panel per parameter group, one row
per finding: a bar over each multiplier interval where the finding holds, the unscanned part of
[0, 3] hatched grey, the baseline (multiplier 1) a dashed line, a red x above the panel where a
run failed. Findings 1 and 3 hold by
construction (a rigid lower body does no work; the hand path fixes the rigid posture): their
labels say so.

usage: plot_breakpoints.py DIR (--help)
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

BY_CONSTRUCTION = {1: "by construction", 3: "by construction"}


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main(argv):
    parser = argparse.ArgumentParser(prog="plot_breakpoints.py", description="Draws DIR/breakpoints.png from a "
                                     "break-point search: per parameter group and finding, the multipliers where the "
                                     "finding holds.")
    parser.add_argument("dir", metavar="DIR", help="the output folder of emusim_sweep --breakpoints FILE --output DIR "
                        "(breakpoints.csv, breakpoints_ranges.csv)")
    folder = parser.parse_args(argv[1:]).dir
    try:
        rows = read(os.path.join(folder, "breakpoints.csv"))
        ranges = read(os.path.join(folder, "breakpoints_ranges.csv"))
    except OSError as e:
        print(f"error: {e.filename}: {e.strerror} (run emusim_sweep --breakpoints FILE --output {folder} first)", file=sys.stderr)
        return 1
    if not rows or [c for c in ("finding", "parameter", "holds_from", "holds_to") if c not in rows[0]]:
        print(f"error: {folder}/breakpoints.csv: needs the columns finding,parameter,holds_from,holds_to", file=sys.stderr)
        return 1
    groups = [r["parameter"] for r in ranges]
    scanned = {r["parameter"]: (float(r["scanned_from"]), float(r["scanned_to"])) for r in ranges}
    failed = {r["parameter"]: [float(m) for m in r.get("failed_at", "").split()] for r in ranges}
    findings = sorted({int(r["finding"]) for r in rows})
    fig, axes = plt.subplots(1, len(groups), figsize=(2.0 * len(groups) + 1.5, 0.35 * len(findings) + 1.8), sharey=True)
    if len(groups) == 1:
        axes = [axes]
    for ax, g in zip(axes, groups):
        lo, hi = scanned[g]
        for y, f in enumerate(findings):
            for r in rows:
                if r["parameter"] == g and int(r["finding"]) == f and r["holds_from"] != "":
                    a, b = float(r["holds_from"]), float(r["holds_to"])
                    # A one-point interval still gets a visible bar.
                    ax.barh(y, max(b - a, 0.02), left=a if b > a else a - 0.01, height=0.6, color="tab:green")
        for a, b in ((0, lo), (hi, 3)):
            if b > a:
                ax.axvspan(a, b, color="0.85", hatch="//", linewidth=0)
        ax.axvline(1.0, color="k", linestyle="--", linewidth=0.8)
        if failed[g]:  # the runs that failed: no finding can hold there
            ax.plot(failed[g], [-0.8] * len(failed[g]), "x", color="tab:red", markersize=5, clip_on=False)
        ax.set_xlim(0, 3)
        ax.set_xticks([0, 1, 2, 3])
        ax.set_title(g.replace("suit_loop_amplitude_", "suit loop ").replace("_", " "), fontsize=8)
        ax.tick_params(labelsize=7)
        ax.set_xlabel("multiplier", fontsize=7)
    axes[0].set_yticks(range(len(findings)))
    axes[0].set_yticklabels([f"finding {f}" + (f" ({BY_CONSTRUCTION[f]})" if f in BY_CONSTRUCTION else "") for f in findings],
                            fontsize=7)
    axes[0].invert_yaxis()
    fig.suptitle("Where each finding holds (green), one group at a time; dashed: the baseline; hatched: not scanned; red x: the run failed", fontsize=9)
    fig.tight_layout()
    out = os.path.join(folder, "breakpoints.png")
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
