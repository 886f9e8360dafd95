#!/usr/bin/python3
"""Plots the elbow hysteresis test like the thesis's Figures 4.1 and 4.2.

usage: plot_elbow_hysteresis.py DIR (--help)
DIR holds the output of elbow_hysteresis_test: elbow_trace.csv (time_s,angle_deg,torque_Nm),
everett_surface.csv (alpha_deg,beta_deg,everett_Nm) and interface_t60.csv (turning points at
t = 60 s). Writes DIR/figure_4_1_elbow_hysteresis.png and DIR/figure_4_2_everett_surface.png.
Needs python3-matplotlib (Debian package); uses only the standard csv module otherwise.
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from mpl_toolkits.mplot3d import Axes3D  # noqa: E402,F401  (registers the 3-D projection)


def read_columns(path, names):
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
    if not rows:
        raise ValueError(f"{path}: no data rows")
    missing = [n for n in names if n not in rows[0]]
    if missing:
        raise ValueError(f"{path}: missing column(s) {', '.join(missing)}")
    return [[float(r[n]) for r in rows] for n in names]


def figure_4_1(directory):
    t, angle, torque = read_columns(os.path.join(directory, "elbow_trace.csv"),
                                    ["time_s", "angle_deg", "torque_Nm"])
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 8))
    top.plot(t, angle, "k-")
    top.set_xlabel("time (s)")
    top.set_ylabel("elbow angle (deg)")
    top.set_title("EMU elbow hysteresis test (thesis section 4.1)")
    top.grid(True, alpha=0.3)
    bottom.plot(angle, torque, "k-")
    bottom.set_xlabel("elbow angle (deg)")
    bottom.set_ylabel("suit torque (N m), + resists flexion")
    bottom.grid(True, alpha=0.3)
    bottom.annotate("start", (angle[0], torque[0]), textcoords="offset points", xytext=(-10, 10))
    fig.text(0.01, 0.005, "Major loop is a PLACEHOLDER ESTIMATE (models/emu/elbow.csv), not measured data.",
             fontsize=7)
    fig.tight_layout()
    out = os.path.join(directory, "figure_4_1_elbow_hysteresis.png")
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def figure_4_2(directory):
    alpha, beta, everett = read_columns(os.path.join(directory, "everett_surface.csv"),
                                        ["alpha_deg", "beta_deg", "everett_Nm"])
    points, _, current, time = read_columns(os.path.join(directory, "interface_t60.csv"),
                                            ["turning_point_deg", "torque_Nm", "current_angle_deg", "time_s"])
    lookup = {(round(a), round(b)): e for a, b, e in zip(alpha, beta, everett)}

    def surface_at(a, b):
        return lookup.get((round(a), round(b)), 0.0)

    # Interface I(t): staircase through the turning points; the last link is at the current input.
    u = current[0]
    corners = [(points[1] if len(points) > 1 else u, points[0])]
    for k in range(1, len(points)):
        if k % 2 == 1:  # maximum: vertical link down to the next minimum (or to the current input)
            nxt = points[k + 1] if k + 1 < len(points) else u
            corners.append((points[k], nxt))
        else:  # minimum: horizontal link back to the next maximum (or the current input)
            nxt = points[k + 1] if k + 1 < len(points) else u
            corners.append((nxt, points[k]))
    corners.append((u, u))
    fig = plt.figure(figsize=(13, 5.5))
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    ax.plot_trisurf(alpha, beta, everett, cmap="viridis", linewidth=0.1, alpha=0.85)
    xs = [c[0] for c in corners]
    ys = [c[1] for c in corners]
    ax.plot(xs, ys, [surface_at(x, y) + 0.05 for x, y in zip(xs, ys)], "r-", linewidth=3, label="interface I(t)")
    ax.view_init(elev=28, azim=-135)
    ax.set_xlabel("alpha (deg)")
    ax.set_ylabel("beta (deg)")
    ax.set_zlabel("E(alpha, beta) (N m)")
    ax.legend(loc="upper left")
    # Plan view: E as contours over the triangle, the interface and the region S+ it encloses.
    plan = fig.add_subplot(1, 2, 2)
    filled = plan.tricontourf(alpha, beta, everett, levels=20, cmap="viridis")
    fig.colorbar(filled, ax=plan, label="E (N m)")
    region = [(corners[0][0], corners[0][1])] + corners + [(points[0], points[0])]
    plan.fill([c[0] for c in region], [c[1] for c in region], facecolor="none", hatch="//", edgecolor="w",
              linewidth=0, label="S+(t): relays switched on")
    plan.plot(xs, ys, "r-", linewidth=2.5, label="interface I(t)")
    plan.annotate("", xy=(u + 8, u), xytext=(u, u), arrowprops=dict(arrowstyle="->", color="r", lw=2))
    plan.set_xlabel("alpha (deg)")
    plan.set_ylabel("beta (deg)")
    plan.set_aspect("equal")
    plan.legend(loc="upper left", fontsize=8)
    fig.suptitle(f"Elbow Everett surface and interface at t = {time[0]:.1f} s (input {u:.1f} deg, rising; "
                 f"turning points {', '.join(f'{p:.0f}' for p in points)} deg)")
    out = os.path.join(directory, "figure_4_2_everett_surface.png")
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def main(argv):
    parser = argparse.ArgumentParser(prog="plot_elbow_hysteresis.py", description="Plots the elbow hysteresis test "
                                     "like the thesis's Figures 4.1 and 4.2 (DIR/figure_4_1_elbow_hysteresis.png, "
                                     "DIR/figure_4_2_everett_surface.png).")
    parser.add_argument("dir", metavar="DIR", help="the output folder of elbow_hysteresis_test (elbow_trace.csv, "
                        "everett_surface.csv, interface_t60.csv)")
    directory = parser.parse_args(argv[1:]).dir
    try:
        for path in (figure_4_1(directory), figure_4_2(directory)):
            print("wrote", path)
    except (OSError, ValueError, KeyError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
