#!/usr/bin/env python3
"""Figures of an emusim_sweep folder, written into DIR/figures:

  grid sweeps over grasp_offset_x and grasp_offset_y (the workspace energy map):
    workspace_work.png     total work (J, summed over every coordinate) per grasp offset, one
                           heat map per condition
    workspace_premium.png  the suit's premium, suited - unsuited total work (J), rigid and compliant
    A cell with no valid result is grey, hatched by why (the legend under the maps): beyond the
    arms' reach; reachable, but no posture inside the joint ranges places the hands; a joint
    leaves its range during the motion; another validity check failed; or anything else (e.g. no
    equilibrium start). The thesis's grasp (0, 0) is a star.
  one-at-a-time sweeps (the sensitivity report):
    tornado_<figure>.png   one tornado per headline figure: the change of the figure (relative to
                           the baseline) when each parameter is set -X % and +X %
    tornado_totals.png     the four thesis totals side by side
    DIR/findings_robustness.md (written by emusim_sweep --collect) is the findings table.

Usage: plot_sweep.py DIR. A missing or malformed file is one `error:` line on stderr and exit 1.
"""
import csv
import os
import re
import sys
from collections import defaultdict

CONDITIONS = ("rigid_unsuited", "rigid_suited", "compliant_unsuited", "compliant_suited")


class InputError(Exception):
    pass


def read_csv(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(line for line in f if not line.startswith("#")))
    except OSError as e:
        raise InputError(f"{path}: {e.strerror}")
    if len(rows) < 2:
        raise InputError(f"{path}: no data rows")
    return [dict(zip(rows[0], r)) for r in rows[1:]], rows[0]


# Why a cell has no result: legend text and hatch, in the order a premium cell takes its reason.
LABELS = {"unreachable": ("beyond the arms' reach", "xxx"),
          "no_posture": ("reachable, no start posture inside the joint ranges", "///"),
          "out_of_range": ("a joint leaves its range during the pull", "..."),
          "invalid": ("another validity check failed", "\\\\\\"),
          "failed": ("failed otherwise", "ooo"),
          "incomplete": ("not run, or its run folder is damaged (rerun the sweep)", "---")}


def failure_kind(error):
    """Why a run has no result, from its one-line error (ResultValidity.h, SceneAssembly.cpp)."""
    if "unreachable target" in error:
        return "unreachable"
    if ("no posture inside the joint ranges" in error or "initial posture is out of range" in error
            or "equilibrium start is out of range" in error):
        return "no_posture"  # no valid start: assembly, or the static equilibrium from it
    if "invalid result" in error and "max_range_excess_deg" in error:
        return "out_of_range"
    if "invalid result" in error:
        return "invalid"
    return "failed"


def cell_states(rows):
    """(x, y) -> condition -> ("ok", total work J) or (kind, None), kind a key of LABELS."""
    cells = defaultdict(dict)
    for r in rows:
        key = (float(r["grasp_offset_x"]), float(r["grasp_offset_y"]))
        c = r["condition"]
        if r["status"] != "ok":
            # missing or damaged (emusim_sweep --collect's run folder check): no result, not a failure
            kind = failure_kind(r["error"]) if r["status"] == "failed" else "incomplete"
            cells[key][c] = (kind, None)
            continue
        state, total = cells[key].get(c, ("ok", 0.0))
        cells[key][c] = ("ok", total + float(r["work_J"]))
    return cells


def draw_map(ax, xs, ys, value, marks, title, cmap, label):
    import numpy as np
    grid = np.full((len(ys), len(xs)), np.nan)
    for i, y in enumerate(ys):
        for j, x in enumerate(xs):
            v = value(x, y)
            if v is not None:
                grid[i, j] = v
    dx = (xs[1] - xs[0]) if len(xs) > 1 else 0.1
    dy = (ys[1] - ys[0]) if len(ys) > 1 else 0.1
    extent = (xs[0] - dx / 2, xs[-1] + dx / 2, ys[0] - dy / 2, ys[-1] + dy / 2)
    ax.set_facecolor("0.85")
    im = ax.imshow(grid, origin="lower", extent=extent, cmap=cmap, aspect="equal")
    from matplotlib.patches import Rectangle
    for (x, y), kind in marks.items():
        ax.add_patch(Rectangle((x - dx / 2, y - dy / 2), dx, dy, fill=False, hatch=LABELS[kind][1],
                               edgecolor="0.45", linewidth=0))
    ax.plot([0], [0], marker="*", color="white", markeredgecolor="black", markersize=14, linestyle="none",
            label="thesis grasp (0, 0)")
    ax.set_title(title, fontsize=9)
    ax.set_xlabel("grasp offset x, anterior (m)")
    ax.set_ylabel("grasp offset y, superior (m)")
    ax.figure.colorbar(im, ax=ax, label=label, shrink=0.8)


def add_reason_legend(fig, kinds):
    """One legend for the figure: the thesis's grasp and the reasons present among `kinds`."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    handles = [Line2D([], [], marker="*", color="white", markeredgecolor="black", markersize=12, linestyle="none",
                      label="thesis grasp (0, 0)")]
    handles += [Patch(facecolor="0.85", edgecolor="0.45", hatch=hatch, label=text)
                for kind, (text, hatch) in LABELS.items() if kind in kinds]
    fig.legend(handles=handles, loc="lower center", ncol=3, fontsize=8, frameon=False)


def workspace_figures(rows, out):
    import matplotlib.pyplot as plt
    cells = cell_states(rows)
    xs = sorted({k[0] for k in cells})
    ys = sorted({k[1] for k in cells})
    present = [c for c in CONDITIONS if any(c in v for v in cells.values())]
    fig, axes = plt.subplots(2, 2, figsize=(11, 9.5))
    for ax, c in zip(axes.flat, CONDITIONS):
        if c not in present:
            ax.axis("off")
            continue
        marks = {k: v[c][0] for k, v in cells.items() if c in v and v[c][0] != "ok"}
        draw_map(ax, xs, ys, lambda x, y, c=c: cells[(x, y)].get(c, (None, None))[1], marks,
                 f"{c}: total work", "viridis", "total work (J)")
    fig.suptitle("Spartan payload: total joint work over the grasp point (sagittal plane)")
    add_reason_legend(fig, [v for cell in cells.values() for v, _ in cell.values()])
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    fig.savefig(os.path.join(out, "workspace_work.png"), dpi=80)
    plt.close(fig)
    fig, axes = plt.subplots(1, 2, figsize=(11, 5))
    for ax, lower in zip(axes, ("rigid", "compliant")):
        su, un = f"{lower}_suited", f"{lower}_unsuited"

        def premium(x, y):
            a, b = cells[(x, y)].get(su, (None, None))[1], cells[(x, y)].get(un, (None, None))[1]
            return None if a is None or b is None else a - b
        marks = {}
        for k, v in cells.items():
            kinds = [v.get(c, ("failed", None))[0] for c in (su, un)]
            bad = [kd for kd in kinds if kd != "ok"]
            if bad:
                marks[k] = next(kd for kd in LABELS if kd in bad)  # the first reason in LABELS' order
        draw_map(ax, xs, ys, premium, marks, f"{lower}: suit premium (suited - unsuited)", "magma",
                 "work premium (J)")
    add_reason_legend(fig, [v for cell in cells.values() for v, _ in cell.values()])
    fig.tight_layout(rect=(0, 0.1, 1, 1))
    fig.savefig(os.path.join(out, "workspace_premium.png"), dpi=80)
    plt.close(fig)
    return ["workspace_work.png", "workspace_premium.png"]


def tornado(ax, figure, entries):
    """entries: group -> {change: percent}."""
    groups = sorted(entries, key=lambda g: max(abs(v) for v in entries[g].values()))
    for i, g in enumerate(groups):
        for change, pct in entries[g].items():
            minus = change.startswith("-")  # -X % above, +X % below: both show when of one sign
            ax.barh(i + (0.17 if minus else -0.17), pct, color="tab:blue" if minus else "tab:red", height=0.34)
    ax.set_yticks(range(len(groups)))
    ax.set_yticklabels(groups, fontsize=7)
    ax.axvline(0, color="black", linewidth=0.8)
    ax.set_xlabel("change from the baseline (%); blue: -X %, red: +X %", fontsize=8)
    ax.set_title(figure, fontsize=9)


def sensitivity_figures(folder, out):
    import matplotlib.pyplot as plt
    rows, _ = read_csv(os.path.join(folder, "sensitivity.csv"))
    by_figure = defaultdict(lambda: defaultdict(dict))
    for r in rows:
        if r["group"] == "baseline" or r["change_percent"] == "":
            continue
        by_figure[r["figure"]][r["group"]][r["change"]] = float(r["change_percent"])
    written = []
    for figure, entries in by_figure.items():
        fig, ax = plt.subplots(figsize=(7, 4.5))
        tornado(ax, figure, entries)
        fig.tight_layout()
        name = "tornado_" + re.sub(r"[^A-Za-z0-9]+", "_", figure).strip("_") + ".png"
        fig.savefig(os.path.join(out, name), dpi=70)
        plt.close(fig)
        written.append(name)
    totals = [f for f in by_figure if "total (Table" in f]
    if totals:
        fig, axes = plt.subplots(2, 2, figsize=(12, 8))
        for ax, f in zip(axes.flat, sorted(totals, key=lambda f: CONDITIONS.index(f.split()[0]))):
            tornado(ax, f, by_figure[f])
        fig.tight_layout()
        fig.savefig(os.path.join(out, "tornado_totals.png"), dpi=70)
        plt.close(fig)
        written.append("tornado_totals.png")
    return written


def main(argv):
    if len(argv) != 2:
        raise InputError("usage: plot_sweep.py DIR")
    folder = argv[1]
    rows, header = read_csv(os.path.join(folder, "sweep.csv"))
    import matplotlib
    matplotlib.use("Agg")
    out = os.path.join(folder, "figures")
    os.makedirs(out, exist_ok=True)
    if "group" in header and "change" in header:
        written = sensitivity_figures(folder, out)
    elif "grasp_offset_x" in header and "grasp_offset_y" in header:
        written = workspace_figures(rows, out)
    else:
        raise InputError(f"{folder}: neither a grasp-offset grid nor a one-at-a-time sweep: nothing to draw")
    print(f"wrote {len(written)} figure(s) into {out}")


if __name__ == "__main__":
    try:
        main(sys.argv)
    except (InputError, KeyError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(1)
