#!/usr/bin/env python3
"""Figures of an emusim_task output folder (any task), written into DIR/figures:

  figure_work.png     work (integral |P| dt, J) per coordinate and condition, the coordinates
                      with the most work
  figure_torques.png  joint torque (N m) against time of those coordinates, one panel per condition
  figure_stick.png    stick figures in the sagittal plane (x forward, y up) at five instants, one
                      panel per condition, with the task's own points (payload, module, knob)

Usage: plot_task.py DIR. Every input is read and checked before anything is drawn; a missing or
malformed file or column is one `error:` line on stderr and exit 1.
"""
import csv
import os
import sys

CHAIN = ("r_ankle", "r_knee", "r_hip", "lumbar", "r_shoulder", "r_elbow", "r_wrist", "r_hand_cm")
LEFT_ARM = ("r_shoulder", "l_shoulder", "l_elbow", "l_wrist", "l_hand_cm")
HUMAN = set(CHAIN + LEFT_ARM + ("l_ankle", "l_knee", "l_hip"))
TOP = 6  # coordinates shown


class InputError(Exception):
    pass


def read_csv(path):
    try:
        with open(path, newline="") as f:
            rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    except OSError as e:
        raise InputError(f"{path}: {e.strerror}")
    if len(rows) < 2:
        raise InputError(f"{path}: no data rows")
    return rows[0], rows[1:]


def column(path, header, rows, name, number=True):
    if name not in header:
        raise InputError(f"{path}: missing column {name}")
    i = header.index(name)
    try:
        return [float(r[i]) if number else r[i] for r in rows]
    except (ValueError, IndexError):
        raise InputError(f"{path}: column {name} has a value that is not a number")


def read_storage(path):
    try:
        with open(path) as f:
            lines = f.read().splitlines()
    except OSError as e:
        raise InputError(f"{path}: {e.strerror}")
    if "endheader" not in lines:
        raise InputError(f"{path}: no endheader line")
    k = lines.index("endheader")
    header = lines[k + 1].split("\t")
    try:
        rows = [[float(v) for v in line.split("\t")] for line in lines[k + 2:] if line.strip()]
    except ValueError:
        raise InputError(f"{path}: a value that is not a number")
    return header, rows


def load(out):
    path = os.path.join(out, "summary.csv")
    header, rows = read_csv(path)
    conditions = list(dict.fromkeys(column(path, header, rows, "condition", False)))
    coords = column(path, header, rows, "coordinate", False)
    work = column(path, header, rows, "work_J")
    by = {}
    for c, name, w in zip(column(path, header, rows, "condition", False), coords, work):
        by.setdefault(name, {})[c] = w
    top = sorted(by, key=lambda n: -max(by[n].values()))[:TOP]
    data = {}
    for c in conditions:
        sto = os.path.join(out, c, "inverse_dynamics.sto")
        h, r = read_storage(sto)
        label = {}
        for n in top:  # a rotational coordinate's moment, or a translational one's force
            label[n] = next((n + s for s in ("_moment", "_force") if n + s in h), None)
            if label[n] is None:
                raise InputError(f"{sto}: missing column {n}_moment")
        t = [row[0] for row in r]
        torques = {n: [row[h.index(label[n])] for row in r] for n in top}
        sp = os.path.join(out, c, "stick_points.csv")
        sh, sr = read_csv(sp)
        names = [x[:-4] for x in sh[1:] if x.endswith("_x_m")]
        for n in CHAIN:
            if n not in names:
                raise InputError(f"{sp}: missing columns of point {n}")
        pts = {n: (column(sp, sh, sr, n + "_x_m"), column(sp, sh, sr, n + "_y_m")) for n in names}
        data[c] = {"t": t, "torques": torques, "points": pts, "point_t": column(sp, sh, sr, "time_s")}
    return conditions, by, top, data


def draw(out, conditions, by, top, data):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig_dir = os.path.join(out, "figures")
    os.makedirs(fig_dir, exist_ok=True)
    fig, ax = plt.subplots(figsize=(8, 4))
    width = 0.8 / len(conditions)
    for k, c in enumerate(conditions):
        ax.bar([i + k * width for i in range(len(top))], [by[n].get(c, 0.0) for n in top], width, label=c)
    ax.set_xticks([i + 0.4 - width / 2 for i in range(len(top))])
    ax.set_xticklabels(top, rotation=30, ha="right", fontsize=8)
    ax.set_ylabel("work (J)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(fig_dir, "figure_work.png"), dpi=80)
    fig, axes = plt.subplots(1, len(conditions), figsize=(4 * len(conditions), 3.5), sharey=True, squeeze=False)
    for ax, c in zip(axes[0], conditions):
        for n in top:
            ax.plot(data[c]["t"], data[c]["torques"][n], label=n)
        ax.set_title(c, fontsize=9)
        ax.set_xlabel("time (s)")
    axes[0][0].set_ylabel("joint torque (N m)")
    axes[0][-1].legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(fig_dir, "figure_torques.png"), dpi=80)
    fig, axes = plt.subplots(1, len(conditions), figsize=(3.5 * len(conditions), 4), squeeze=False)
    for ax, c in zip(axes[0], conditions):
        pts, n = data[c]["points"], len(data[c]["point_t"])
        for j, k in enumerate(round(i * (n - 1) / 4) for i in range(5)):
            shade = 0.2 + 0.8 * j / 4
            for chain in (CHAIN, LEFT_ARM):
                ax.plot([pts[p][0][k] for p in chain if p in pts], [pts[p][1][k] for p in chain if p in pts],
                        color=(0, 0, shade), linewidth=1)
            for p in pts:
                if p not in HUMAN and not p.startswith("r_hand") and not p.startswith("l_hand"):
                    ax.plot(pts[p][0][k], pts[p][1][k], "o", color=(shade, 0, 0), markersize=3)
        ax.set_aspect("equal")
        ax.set_title(c, fontsize=9)
        ax.set_xlabel("x (m)")
    axes[0][0].set_ylabel("y (m)")
    fig.tight_layout()
    fig.savefig(os.path.join(fig_dir, "figure_stick.png"), dpi=80)


def main():
    if len(sys.argv) != 2:
        print("usage: plot_task.py DIR", file=sys.stderr)
        return 2
    try:
        loaded = load(sys.argv[1])
    except InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    draw(sys.argv[1], *loaded)
    return 0


if __name__ == "__main__":
    sys.exit(main())
