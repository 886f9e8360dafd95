#!/usr/bin/python3
"""Plots the Spartan payload study like the thesis's Figures 4.3-4.10.

usage: plot_spartan_payload.py [--figures-dir OUT] DIR

DIR is the output directory of `spartan_payload --output DIR`. For each condition folder present
(rigid_unsuited, rigid_suited, compliant_unsuited, compliant_suited) it reads coordinates.mot
(joint angles), inverse_dynamics.sto (<coordinate>_moment, N m), cumulative_work.csv
(time_s,<coordinate>_work_J) and stick_points.csv (time_s,<point>_x_m,_y_m,_z_m in Ground), and
writes into DIR/figures/ (or OUT):

  figure_4_3_rigid_stick_figures.png      figure_4_7_compliant_stick_figures.png
  figure_4_4_rigid_joint_angles.png       figure_4_8_compliant_joint_angles.png
  figure_4_5_rigid_joint_torques.png      figure_4_9_compliant_joint_torques.png
  figure_4_6_rigid_cumulative_work.png    figure_4_10_compliant_cumulative_work.png

Unsuited is drawn solid, suited dashed, as in the thesis. A missing condition folder is skipped
with a note (the study may have been run with --conditions); a lower body with no condition gets
no figures. Every input is read and checked before any figure is drawn: a missing directory,
file or column, or a malformed number, prints one `error: ...` line on stderr and exits 1.
Needs python3-matplotlib (Debian package); otherwise only the standard library.
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LOWER_BODIES = ("rigid", "compliant")
SUITS = ("unsuited", "suited")
# (label, coordinate) of the six joints the thesis plots: right side, sagittal flexion.
JOINTS = (("ankle", "r_ankle_flexion"), ("knee", "r_knee_flexion"), ("hip", "r_hip_flexion"),
          ("shoulder", "r_shoulder_flexion"), ("elbow", "r_elbow_flexion"),
          ("wrist", "r_wrist_flexion"))
# Right-side chain of the stick figure, foot to hand; the payload CM is a separate marker.
CHAIN = ("r_ankle", "r_knee", "r_hip", "lumbar", "r_shoulder", "r_elbow", "r_wrist", "r_hand_cm")
PAYLOAD = "payload_cm"
STICK_TIMES_S = (0.0, 2.0, 4.0, 6.0, 8.0, 10.0)
STYLE = {"unsuited": dict(color="tab:blue", linestyle="-", linewidth=1.6),
         "suited": dict(color="tab:red", linestyle="--", linewidth=1.6)}
FIGURES = {  # lower body -> figure numbers of (stick figures, angles, torques, work)
    "rigid": (3, 4, 5, 6),
    "compliant": (7, 8, 9, 10),
}
FOOTNOTE = "Suit loops are placeholder estimates (models/emu)"


class InputError(Exception):
    pass


class Table:
    """Column labels and the raw text of the data rows of one file; columns become numbers only
    when asked for (`require`), so the columns no figure uses cost nothing."""

    def __init__(self, path, labels, rows):
        self.path, self.labels, self.rows = path, labels, rows  # rows: (line number, tokens)
        if not rows:
            raise InputError(f"{path}: no data rows")
        for line_no, tokens in rows:
            if len(tokens) != len(labels):
                raise InputError(f"{path}:{line_no}: {len(tokens)} values, but there are "
                                 f"{len(labels)} column labels")

    def require(self, names):
        """The named columns as lists of floats; all missing names in one error."""
        missing = [n for n in names if n not in self.labels]
        if missing:
            raise InputError(f"{self.path}: missing column(s) {', '.join(missing)}")
        out = []
        for n in names:
            i = self.labels.index(n)
            column = []
            for line_no, tokens in self.rows:
                try:
                    v = float(tokens[i])
                except ValueError:
                    v = math.nan
                if not math.isfinite(v):
                    raise InputError(f"{self.path}:{line_no}: column '{n}' is not a finite "
                                     f"number: '{tokens[i][:20]}'")
                column.append(v)
            out.append(column)
        return out


def read_lines(path):
    try:
        with open(path, newline="") as f:
            return f.read().splitlines()
    except OSError as e:
        raise InputError(f"{path}: cannot read ({e.strerror})") from None
    except UnicodeDecodeError:
        raise InputError(f"{path}: not a text file") from None


def read_storage(path):
    """Reads an OpenSim storage (.sto/.mot) file as StorageTable does: returns (Table, inDegrees,
    None if the header does not say)."""
    lines = read_lines(path)
    in_degrees = None
    n_rows = None
    k = 0
    while k < len(lines) and lines[k].strip() != "endheader":
        key, eq, value = lines[k].partition("=")
        if eq:
            key, value = key.strip(), value.strip()
            if key == "inDegrees":
                if value.lower() in ("yes", "y"):
                    in_degrees = True
                elif value.lower() in ("no", "n"):
                    in_degrees = False
                else:
                    raise InputError(f"{path}:{k + 1}: inDegrees must be yes or no, got '{value}'")
            elif key in ("nRows", "nr", "datarows"):
                try:
                    n_rows = int(value)
                except ValueError:
                    raise InputError(f"{path}:{k + 1}: nRows must be an integer, got '{value}'") from None
        k += 1
    if k == len(lines):
        raise InputError(f"{path}: no 'endheader' line; not an OpenSim storage (.sto/.mot) file")
    k += 1
    while k < len(lines) and not lines[k].strip():
        k += 1
    if k == len(lines):
        raise InputError(f"{path}: no column labels after 'endheader'")
    label_line = lines[k]
    labels = [c.strip() for c in label_line.split("\t")] if "\t" in label_line else label_line.split()
    labels = [c for c in labels if c]
    if not labels or labels[0] != "time":
        raise InputError(f"{path}:{k + 1}: expected column labels starting with 'time', "
                         f"got '{label_line.strip()[:40]}'")
    rows = [(n, line.replace(",", " ").split()) for n, line in enumerate(lines[k + 1:], start=k + 2)
            if line.strip()]
    table = Table(path, labels, rows)
    if n_rows is not None and n_rows != len(rows):
        raise InputError(f"{path}: header says nRows={n_rows} but there are {len(rows)} data rows")
    return table, in_degrees


def read_csv(path):
    """Reads a CSV file whose first line is the header."""
    lines = read_lines(path)
    if not lines or not lines[0].strip():
        raise InputError(f"{path}: empty file (no header line)")
    rows = list(csv.reader(lines))
    header = [h.strip() for h in rows[0]]
    data = [(n, [c.strip() for c in r]) for n, r in enumerate(rows[1:], start=2)
            if any(c.strip() for c in r)]
    return Table(path, header, data)


def load_condition(folder):
    """Everything the figures need from one condition folder, checked."""
    def path(name):
        p = os.path.join(folder, name)
        if not os.path.isfile(p):
            raise InputError(f"{p}: file missing")
        return p

    coords = [c for _, c in JOINTS]
    p = path("coordinates.mot")
    table, in_degrees = read_storage(p)
    time, *angles = table.require(["time"] + coords)
    if in_degrees is False:
        angles = [[math.degrees(v) for v in a] for a in angles]
    d = {"angle_t": time, "angle": dict(zip(coords, angles))}

    p = path("inverse_dynamics.sto")
    table, _ = read_storage(p)
    time, *torques = table.require(["time"] + [c + "_moment" for c in coords])
    d["torque_t"], d["torque"] = time, dict(zip(coords, torques))

    p = path("cumulative_work.csv")
    table = read_csv(p)
    time, *work = table.require(["time_s"] + [c + "_work_J" for c in coords])
    d["work_t"], d["work"] = time, dict(zip(coords, work))

    p = path("stick_points.csv")
    table = read_csv(p)
    names = CHAIN + (PAYLOAD,)
    cols = table.require(["time_s"] + [f"{n}_{a}_m" for n in names for a in "xyz"])
    d["stick_t"] = t = cols[0]
    step = (t[-1] - t[0]) / max(len(t) - 1, 1)
    if all(nearest_row(t, ts, 0.5 * step + 1e-9) is None for ts in STICK_TIMES_S):
        raise InputError(f"{p}: no row at any of t = {', '.join(f'{x:g}' for x in STICK_TIMES_S)} s "
                         f"(rows span {t[0]:g} to {t[-1]:g} s)")
    d["stick"] = {n: (cols[1 + 3 * i], cols[2 + 3 * i]) for i, n in enumerate(names)}  # x, y
    return d


def nearest_row(times, t, tolerance):
    k = min(range(len(times)), key=lambda i: abs(times[i] - t))
    return k if abs(times[k] - t) <= tolerance else None


def footnote(fig):
    fig.text(0.01, 0.005, FOOTNOTE, fontsize=7, style="italic", color="0.3")


def save(fig, out_dir, name):
    out = os.path.join(out_dir, name)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def stick_figure(lower, data, number, out_dir):
    suits = [s for s in SUITS if s in data]
    # Frames at the thesis's instants; an instant outside a (short) recording is left out.
    frames = {}
    for s in suits:
        t = data[s]["stick_t"]
        step = (t[-1] - t[0]) / max(len(t) - 1, 1)
        frames[s] = [(ts, nearest_row(t, ts, 0.5 * step + 1e-9)) for ts in STICK_TIMES_S]
    xs, ys = [], []
    for s in suits:
        for _, k in frames[s]:
            if k is not None:
                for n in CHAIN + (PAYLOAD,):
                    xs.append(data[s]["stick"][n][0][k])
                    ys.append(data[s]["stick"][n][1][k])
    pad = 0.08
    xlim = (min(xs) - pad, max(xs) + pad)
    ylim = (min(ys) - pad, max(ys) + pad)
    ncol = len(STICK_TIMES_S)
    aspect = (xlim[1] - xlim[0]) / (ylim[1] - ylim[0])
    aspect = min(max(aspect, 0.35), 2.0)
    panel_h = min(2.6, 14.0 / (ncol * aspect))  # at most ~16 in wide
    panel_w = panel_h * aspect
    width, height = 1.0 + ncol * (panel_w + 0.15), 1.7 + len(suits) * (panel_h + 0.2)
    fig, axes = plt.subplots(len(suits), ncol, squeeze=False, sharex=True, sharey=True,
                             figsize=(width, height))
    # Fixed margins (inches): tight_layout would double the drawing time.
    fig.subplots_adjust(left=0.85 / width, right=1 - 0.1 / width, bottom=0.75 / height,
                        top=1 - 0.85 / height, wspace=0.08, hspace=0.12)
    for row, s in enumerate(suits):
        pts = data[s]["stick"]
        first = frames[s][0][1] if frames[s][0][1] is not None else 0
        for col, (ts, k) in enumerate(frames[s]):
            ax = axes[row][col]
            ax.set_aspect("equal", adjustable="box")
            ax.set_xlim(*xlim)
            ax.set_ylim(*ylim)
            ax.grid(True, alpha=0.25)
            if row == 0:
                ax.set_title(f"t = {ts:g} s", fontsize=10)
            if col == 0:
                ax.set_ylabel(f"{s}\ny (m, superior)")
            if row == len(suits) - 1:
                ax.set_xlabel("x (m, anterior)")
            if k is None:
                ax.text(0.5, 0.5, "not recorded", transform=ax.transAxes, ha="center", fontsize=8)
                continue
            if k != first:  # the starting posture, faint, for reference
                ax.plot([pts[n][0][first] for n in CHAIN], [pts[n][1][first] for n in CHAIN],
                        color="0.8", linewidth=1.0, linestyle=STYLE[s]["linestyle"])
            ax.plot([pts[n][0][k] for n in CHAIN], [pts[n][1][k] for n in CHAIN],
                    marker="o", markersize=3, **STYLE[s])
            ax.plot([pts[n][0][k] for n in CHAIN[:1]], [pts[n][1][k] for n in CHAIN[:1]],
                    marker="^", markersize=6, color="k")  # foot restraint
            ax.plot([pts[PAYLOAD][0][k]], [pts[PAYLOAD][1][k]], marker="s", markersize=8,
                    markerfacecolor="none", markeredgecolor="k", linestyle="none")
            ax.plot([pts["r_hand_cm"][0][k], pts[PAYLOAD][0][k]],
                    [pts["r_hand_cm"][1][k], pts[PAYLOAD][1][k]], color="k", linewidth=0.6,
                    linestyle=":")
    title = (f"Figure 4.{number} (emusim): astronaut position during the payload translation task, "
             f"{lower} lower body")
    if len(suits) == 2 and identical_stick(data, frames):
        title += "\n(suited and unsuited positions identical)"
    fig.suptitle(title, fontsize=11)
    fig.text(0.99, 0.005, "right side, sagittal (x-y) plane; square: payload CM; triangle: ankle",
             fontsize=7, ha="right", color="0.3")
    footnote(fig)
    return save(fig, out_dir, f"figure_4_{number}_{lower}_stick_figures.png")


def identical_stick(data, frames):
    worst = 0.0
    for (_, ku), (_, ks) in zip(frames["unsuited"], frames["suited"]):
        if ku is None or ks is None:
            continue
        for n in CHAIN + (PAYLOAD,):
            for a in (0, 1):
                worst = max(worst, abs(data["unsuited"]["stick"][n][a][ku] -
                                       data["suited"]["stick"][n][a][ks]))
    return worst < 1e-6


def joint_figure(lower, data, number, key, ylabel, what, out_dir, name, min_span, totals=False):
    fig, axes = plt.subplots(2, 3, figsize=(12, 6.5), sharex=True)
    fig.subplots_adjust(left=0.065, right=0.99, bottom=0.09, top=0.9, wspace=0.28, hspace=0.22)
    for ax, (label, coord) in zip(axes.flat, JOINTS):
        for s in SUITS:
            if s not in data:
                continue
            values = data[s][key][coord]
            legend = s
            if totals:
                legend += f" ({values[-1]:.2f} J)"  # the thesis's tables' precision
            ax.plot(data[s][key + "_t"], values, label=legend, **STYLE[s])
        # A locked or idle joint's trace is constant up to round-off: keep a minimum span so
        # 1e-12 of noise is not blown up to the full height of the panel.
        values = [v for s in SUITS if s in data for v in data[s][key][coord]]
        low, high = min(values), max(values)
        if totals:  # cumulative work rises from 0
            ax.set_ylim(min(0.0, 1.08 * low), max(1.08 * high, min_span))
        elif high - low < min_span:
            mid = 0.5 * (high + low)
            ax.set_ylim(mid - 0.6 * min_span, mid + 0.6 * min_span)
        ax.ticklabel_format(axis="y", useOffset=False)
        ax.set_title(label)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        if totals:  # each panel's legend carries its total work
            ax.legend(fontsize=7, loc="upper left")
    if not totals:
        axes.flat[0].legend(fontsize=8, loc="best")
    for ax in axes[1]:
        ax.set_xlabel("time (s)")
    fig.suptitle(f"Figure 4.{number} (emusim): {what} for the payload translation task, "
                 f"{lower} lower body (right side; suited dashed, unsuited solid)", fontsize=11)
    footnote(fig)
    return save(fig, out_dir, name)


def main(argv):
    parser = argparse.ArgumentParser(
        prog=os.path.basename(argv[0]),
        description="Plots the Spartan payload study (spartan_payload --output DIR) like the "
                    "thesis's Figures 4.3-4.10.")
    parser.add_argument("dir", metavar="DIR", help="output directory of spartan_payload")
    parser.add_argument("--figures-dir", metavar="OUT",
                        help="where to write the PNG files (default DIR/figures)")
    args = parser.parse_args(argv[1:])
    directory = args.dir
    out_dir = args.figures_dir or os.path.join(directory, "figures")
    try:
        if not os.path.isdir(directory):
            raise InputError(f"{directory}: no such directory (expected the output of "
                             "spartan_payload --output DIR)")
        # Read and check everything first, so a bad file leaves no figures half-made.
        studies = {}
        for lower in LOWER_BODIES:
            for suit in SUITS:
                folder = os.path.join(directory, f"{lower}_{suit}")
                if not os.path.isdir(folder):
                    print(f"note: {folder} not present; {lower} {suit} skipped")
                    continue
                studies.setdefault(lower, {})[suit] = load_condition(folder)
        if not studies:
            raise InputError(f"{directory}: none of the condition folders "
                             f"{', '.join(l + '_' + s for l in LOWER_BODIES for s in SUITS)} "
                             "is present")
        try:
            os.makedirs(out_dir, exist_ok=True)
        except OSError as e:
            raise InputError(f"{out_dir}: cannot create the figures directory ({e.strerror})") from None
        for lower in LOWER_BODIES:
            if lower not in studies:
                continue
            data = studies[lower]
            n_stick, n_angle, n_torque, n_work = FIGURES[lower]
            print("wrote", stick_figure(lower, data, n_stick, out_dir))
            print("wrote", joint_figure(lower, data, n_angle, "angle", "flexion angle (deg)",
                                        "joint angles", out_dir,
                                        f"figure_4_{n_angle}_{lower}_joint_angles.png", 1.0))
            print("wrote", joint_figure(lower, data, n_torque, "torque", "net joint torque (N m)",
                                        "joint torques (inverse dynamics)", out_dir,
                                        f"figure_4_{n_torque}_{lower}_joint_torques.png", 0.2))
            print("wrote", joint_figure(lower, data, n_work, "work", "cumulative work (J)",
                                        "cumulative joint work", out_dir,
                                        f"figure_4_{n_work}_{lower}_cumulative_work.png", 0.01,
                                        totals=True))
    except InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    except OSError as e:  # e.g. a figure that cannot be saved
        where = f"{e.filename}: " if e.filename else ""
        print(f"error: {where}{e.strerror or e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
