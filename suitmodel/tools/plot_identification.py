#!/usr/bin/env python3
"""Figure of an identify_suit_joint output folder: DIR/NAME_identification.png with

  left   the recorded torque against angle (grey dots) and the identified model replayed on the
         same angles (line), with the extracted major loop (dashed);
  right  the identified Everett surface E(alpha, beta) = (torque at the reversal alpha - torque on
         the reversal curve from alpha at beta) / 2, N m, over the Preisach triangle, with the
         measured reversal angles marked (the rest of the triangle is the fitted family's shape).

Usage: plot_identification.py DIR NAME (--help). A missing or malformed file is one `error:` line on
stderr and exit 1.
"""
import argparse
import csv
import os
import sys


class InputError(Exception):
    pass


def read_columns(path, names):
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(line for line in f if not line.startswith("#")))
    except OSError as e:
        raise InputError(f"{path}: {e.strerror}")
    if len(rows) < 2:
        raise InputError(f"{path}: no data rows")
    header = rows[0]
    out = []
    for name in names:
        if name not in header:
            raise InputError(f"{path}: missing column {name}")
        k = header.index(name)
        try:
            out.append([float(r[k]) for r in rows[1:]])
        except (ValueError, IndexError):
            raise InputError(f"{path}: column {name} is not numeric")
    return out


def curves_by_reversal(path):
    rev, ang, tor = read_columns(path, ("reversal_angle_deg", "angle_deg", "torque_Nm"))
    curves = {}
    for r, a, t in zip(rev, ang, tor):
        curves.setdefault(r, []).append((a, t))
    return {r: sorted(p) for r, p in curves.items()}


def everett_grid(curves):
    """E at each curve's points: (top torque - torque) / 2, as (alpha, beta, E) triples."""
    points = []
    for alpha, pts in curves.items():
        top = pts[-1][1]
        points += [(alpha, beta, 0.5 * (top - t)) for beta, t in pts]
    return points


def draw(folder, name):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    _, angle, measured, model = read_columns(os.path.join(folder, f"{name}_replay.csv"),
                                             ("time_s", "angle_deg", "torque_measured_Nm", "torque_model_Nm"))
    loop = read_columns(os.path.join(folder, f"{name}_major_loop.csv"),
                        ("angle_deg", "torque_increasing_Nm", "torque_decreasing_Nm"))
    family = curves_by_reversal(os.path.join(folder, f"{name}_reversal_curves.csv"))
    measured_path = os.path.join(folder, f"{name}_measured_curves.csv")
    measured_spans = []  # (reversal angle, lowest angle) of each measured curve
    try:
        measured_spans = [(a, pts[0][0]) for a, pts in sorted(curves_by_reversal(measured_path).items())]
    except InputError:
        measured_spans = []  # no measured reversal curves: the file has a header only

    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 5))
    left.plot(angle, measured, ".", ms=1.5, color="0.6", label="recorded (noisy)")
    left.plot(angle, model, "-", lw=0.8, color="C0", label="identified model, replayed")
    left.plot(loop[0], loop[1], "--", color="C3", lw=1, label="extracted major loop")
    left.plot(loop[0], loop[2], "--", color="C3", lw=1)
    left.set_xlabel("angle (deg)")
    left.set_ylabel("suit torque (N m, positive toward smaller angles)")
    left.set_title(f"{name}: data vs model")
    left.legend(loc="upper left", fontsize=8)

    pts = everett_grid(family)
    alpha, beta, value = zip(*pts)
    tri = right.tricontourf(beta, alpha, value, levels=20, cmap="viridis")
    fig.colorbar(tri, ax=right, label="E (N m)")
    lo = min(beta)
    for a, lowest in measured_spans:
        right.plot([lowest, a], [a, a], color="w", lw=0.8)
    right.plot([lo, max(alpha)], [lo, max(alpha)], color="k", lw=0.8)
    right.set_xlabel("beta (deg)")
    right.set_ylabel("alpha, reversal angle (deg)")
    right.set_title("Everett surface (white: measured reversal curves)")
    fig.tight_layout()
    fig.savefig(os.path.join(folder, f"{name}_identification.png"), dpi=110)


def main():
    parser = argparse.ArgumentParser(prog="plot_identification.py", description="Draws DIR/NAME_identification.png "
                                     "from an identify_suit_joint output folder: the recorded and replayed torque "
                                     "against angle, and the identified Everett surface.")
    parser.add_argument("dir", metavar="DIR", help="the output folder of identify_suit_joint")
    parser.add_argument("name", metavar="NAME", help="the joint's name, the prefix of its files (e.g. elbow)")
    args = parser.parse_args()
    try:
        draw(args.dir, args.name)
    except InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
