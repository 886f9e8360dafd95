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
  one-parameter sweeps (a grid or list row of one parameter, or an astronauts row alone):
    sweep_<parameter>.png  total work (J, summed over every coordinate) against the parameter, one
                           line per condition run; beside it the suit's premium as a ratio,
                           suited / unsuited total work (x), per lower body with both conditions.
                           A run without a result is left out of its line (the legend counts them).
  one-at-a-time sweeps (the sensitivity report):
    tornado_<figure>.png   one tornado per headline figure: the change of the figure (relative to
                           the baseline) when each parameter is set -X % and +X %
    tornado_totals.png     the four thesis totals side by side
    DIR/findings_robustness.md (written by emusim_sweep --collect) is the findings table.

Conditions not run get no panel. A folder with nothing to draw (e.g. a grid of two parameters
other than the grasp offsets) says so and exits 0 without making DIR/figures. Usage: plot_sweep.py
DIR (--help). A missing or malformed file is one `error:` line on stderr and exit 1.
"""
import argparse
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
    ncol = min(2, len(present))
    nrow = (len(present) + 1) // 2
    fig, axes = plt.subplots(nrow, ncol, figsize=(5.5 * ncol, 4.2 * nrow + 1.1), squeeze=False)
    for ax in axes.flat[len(present):]:
        ax.set_visible(False)  # an odd count: the last cell stays empty, not drawn
    for ax, c in zip(axes.flat, present):
        marks = {k: v[c][0] for k, v in cells.items() if c in v and v[c][0] != "ok"}
        draw_map(ax, xs, ys, lambda x, y, c=c: cells[(x, y)].get(c, (None, None))[1], marks,
                 f"{c}: total work", "viridis", "total work (J)")
    fig.suptitle("Spartan payload: total joint work over the grasp point (sagittal plane)")
    add_reason_legend(fig, [v for cell in cells.values() for v, _ in cell.values()])
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    fig.savefig(os.path.join(out, "workspace_work.png"), dpi=80)
    plt.close(fig)
    lowers = [lower for lower in ("rigid", "compliant") if f"{lower}_suited" in present and f"{lower}_unsuited" in present]
    if not lowers:
        return ["workspace_work.png"]
    fig, axes = plt.subplots(1, len(lowers), figsize=(5.5 * len(lowers), 5), squeeze=False)
    for ax, lower in zip(axes[0], lowers):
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
    ax.set_xlabel("change from the baseline (%)", fontsize=8)
    ax.set_title(figure, fontsize=9)
    from matplotlib.patches import Patch
    ax.legend(handles=[Patch(color="tab:blue", label="parameter -X %"), Patch(color="tab:red", label="parameter +X %")],
              fontsize=7, loc="lower right")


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
        ncol = min(2, len(totals))  # one panel per total the sweep ran: no blank panels
        nrow = (len(totals) + 1) // 2
        fig, axes = plt.subplots(nrow, ncol, figsize=(6 * ncol, 4 * nrow), squeeze=False)
        for ax in axes.flat[len(totals):]:
            ax.set_visible(False)
        for ax, f in zip(axes.flat, sorted(totals, key=lambda f: CONDITIONS.index(f.split()[0]))):
            tornado(ax, f, by_figure[f])
        fig.suptitle("one at a time: the change of each thesis total when one estimated group is set -X % or +X %",
                     fontsize=10)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "tornado_totals.png"), dpi=70)
        plt.close(fig)
        written.append("tornado_totals.png")
    return written


def sweep_axes(header):
    """The swept columns of sweep.csv: those between run_id and condition."""
    if "run_id" not in header or "condition" not in header:
        raise InputError("sweep.csv: missing column run_id or condition")
    return header[header.index("run_id") + 1:header.index("condition")]


def axis_value(text):
    try:
        return float(text)
    except ValueError:
        return None


def one_parameter_figure(rows, name, out):
    """sweep_<name>.png: total work against the one swept parameter, one line per condition, and
    the suit's premium (suited / unsuited, x) per lower body with both conditions."""
    import matplotlib.pyplot as plt
    totals, failed = defaultdict(dict), defaultdict(set)  # condition -> value text -> J; runs without one
    for r in rows:
        c, v = r["condition"], r[name]
        if r["status"] != "ok":
            failed[c].add(v)
            continue
        totals[c][v] = totals[c].get(v, 0.0) + float(r["work_J"])
    values = list(dict.fromkeys(r[name] for r in rows))  # the sweep's order
    numeric = all(axis_value(v) is not None for v in values)
    position = {v: (axis_value(v) if numeric else k) for k, v in enumerate(values)}
    present = [c for c in CONDITIONS if totals.get(c)] + [c for c in totals if c not in CONDITIONS and totals[c]]
    if not present:
        return []
    lowers = [lower for lower in ("rigid", "compliant") if f"{lower}_suited" in present and f"{lower}_unsuited" in present]
    fig, axes = plt.subplots(1, 2 if lowers else 1, figsize=(11 if lowers else 6.5, 4.6), squeeze=False)
    ax = axes[0][0]
    styles = {"rigid_unsuited": ("tab:blue", "-", "o"), "rigid_suited": ("tab:blue", "--", "s"),
              "compliant_unsuited": ("tab:green", "-", "o"), "compliant_suited": ("tab:green", "--", "s")}
    for c in present:
        colour, ls, mk = styles.get(c, ("tab:gray", "-", "^"))
        xs = sorted((position[v], w) for v, w in totals[c].items())
        miss = f", {len(failed[c])} without a result" if failed.get(c) else ""
        ax.plot([x for x, _ in xs], [w for _, w in xs], color=colour, linestyle=ls, marker=mk, label=c + miss)
    ax.set_ylabel("total work, every coordinate (J)")
    ax.set_title("total joint work", fontsize=9)
    ax.legend(fontsize=7, title="condition (solid unsuited, dashed suited)", title_fontsize=7)
    if lowers:
        ax2 = axes[0][1]
        for lower in lowers:
            su, un = totals[f"{lower}_suited"], totals[f"{lower}_unsuited"]
            xs = sorted((position[v], su[v] / un[v]) for v in su if v in un and un[v] > 0)
            ax2.plot([x for x, _ in xs], [p for _, p in xs], color=styles[f"{lower}_suited"][0], marker="D",
                     label=f"{lower} lower body")
        ax2.axhline(1.0, color="0.5", linewidth=0.8)
        ax2.set_ylabel("suit premium, suited / unsuited total work (x)")
        ax2.set_title("the suit's premium (1x: none)", fontsize=9)
        ax2.legend(fontsize=7)
    for a in axes[0]:
        a.set_xlabel(name.replace("_", " "))
        if not numeric:
            a.set_xticks(range(len(values)))
            a.set_xticklabels(values, rotation=20, ha="right", fontsize=7)
        a.grid(alpha=0.3)
    fig.suptitle(f"sweep over {name.replace('_', ' ')}: {len(values)} value(s)", fontsize=10)
    fig.tight_layout()
    file = "sweep_" + re.sub(r"[^A-Za-z0-9]+", "_", name).strip("_") + ".png"
    fig.savefig(os.path.join(out, file), dpi=80)
    plt.close(fig)
    return [file]


def main(argv):
    parser = argparse.ArgumentParser(prog="plot_sweep.py", description="Draws the figures of an emusim_sweep "
                                     "output folder into DIR/figures: the workspace maps of a grasp-offset grid, the "
                                     "lines of a one-parameter sweep, or the tornado plots of a one-at-a-time sweep.")
    parser.add_argument("dir", metavar="DIR", help="the output folder of emusim_sweep --output DIR (with sweep.csv)")
    folder = parser.parse_args(argv[1:]).dir
    rows, header = read_csv(os.path.join(folder, "sweep.csv"))
    import matplotlib
    matplotlib.use("Agg")
    out = os.path.join(folder, "figures")
    axes = [a for a in sweep_axes(header) if a not in ("group", "change")]
    if "group" in header and "change" in header:
        kind = "sensitivity"
    elif "grasp_offset_x" in header and "grasp_offset_y" in header:
        kind = "workspace"
    elif len(axes) == 1:
        kind = "one"
    else:
        print(f"{folder}: nothing to draw: {len(axes)} swept parameters ({', '.join(axes) or 'none'}); plot_sweep.py "
              "draws a grasp-offset grid, a one-parameter sweep or a one-at-a-time sweep; no figures written")
        return
    made = not os.path.isdir(out)
    os.makedirs(out, exist_ok=True)
    try:
        if kind == "sensitivity":
            written = sensitivity_figures(folder, out)
        elif kind == "workspace":
            written = workspace_figures(rows, out)
        else:
            written = one_parameter_figure(rows, axes[0], out)
    except BaseException:
        if made and not os.listdir(out):
            os.rmdir(out)  # an error leaves no empty folder behind
        raise
    if not written:
        if made and not os.listdir(out):
            os.rmdir(out)
        print(f"{folder}: nothing to draw: no run has a result; no figures written")
        return
    print(f"wrote {len(written)} figure(s) into {out}")


if __name__ == "__main__":
    try:
        main(sys.argv)
    except (InputError, KeyError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(1)
