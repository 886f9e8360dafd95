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

  figure_suit_loops.png                   (suit joint loops traversed; see below)

Unsuited is drawn solid, suited dashed, as in the thesis. A missing condition folder is skipped
with a note (the study may have been run with --conditions); a lower body with no condition gets
no figures.

figure_suit_loops.png has one panel per right-side suit joint (r_shoulder, r_elbow, r_knee,
r_ankle; those present): the joint's major loop from DIR/suit_major_loops.csv
(suit_joint,angle_deg,torque_increasing_Nm,torque_decreasing_Nm; long format, rows sorted by
angle) and the (suit angle, hysteresis torque f) path each suited condition traversed, from
<lower>_suited/suit_joints.csv (time_s, then for every suit joint <j>: <j>_suit_angle_deg,
<j>_hysteresis_torque_Nm, <j>_damping_torque_Nm, <j>_passive_torque_Nm, <j>_suit_power_W,
<j>_suit_work_J; a <j>_suit_angle_deg column defines a joint). If no suited condition has a
suit_joints.csv, or suit_major_loops.csv is missing, that figure is skipped with a note.
CSV files may start with comment lines beginning with '#'.

Every input present is read and checked before any figure is drawn: a missing directory, file or
column, or a malformed number, prints one `error: ...` line on stderr and exits 1. The figures
are drawn in two processes (--jobs 1 for one). Time series are drawn from every 5th sample plus
each 5-sample bucket's extremes (the loop paths keep every reversal); the data are not altered.
Needs python3-matplotlib (Debian package); otherwise only the standard library.
"""
import argparse
import csv
import gc
import math
import os
import sys

# matplotlib (and numpy) are imported only once the inputs are checked (`_import_matplotlib`):
# an input error is reported without their ~0.5 s start-up, and pyplot is never imported.
Figure = FigureCanvasAgg = np = offset_copy = None
DPI = 80  # 12 x 6.5 in -> 960 x 520 px: tick labels stay legible; 100 dpi costs 40 % more CPU
PNG_OPTIONS = {"compress_level": 1}  # zlib level 1: files ~1.5x larger, encoding ~4x faster
DECIMATE = 5  # plot every 5th sample (plus bucket extremes); 1001 samples -> ~400 points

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
# The suit-loop figure: right-side suit joints, in this order, and the suited conditions' colours.
SUIT_PANELS = ("r_shoulder", "r_elbow", "r_knee", "r_ankle")
SUIT_QUANTITIES = ("suit_angle_deg", "hysteresis_torque_Nm", "damping_torque_Nm",
                   "passive_torque_Nm", "suit_power_W", "suit_work_J")
# Rigid wide and light below, compliant narrow and dark on top, so paths that coincide both show.
LOOP_STYLE = {"rigid": dict(color="tab:red", linestyle="-", linewidth=4.0, alpha=0.55, zorder=3),
              "compliant": dict(color="darkgreen", linestyle="-", linewidth=1.6, zorder=4)}
SHORT_PATH = 0.06  # a path spanning less than this fraction of its panel's angles gets a magnified inset
MAJOR_LOOPS = "suit_major_loops.csv"
SUIT_JOINTS = "suit_joints.csv"
SUIT_FIGURE = "figure_suit_loops.png"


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

    def check(self, names):
        """Raises one error naming every missing column."""
        missing = [n for n in names if n not in self.labels]
        if missing:
            raise InputError(f"{self.path}: missing column(s) {', '.join(missing)}")

    def text(self, name):
        """The named column as stripped strings."""
        self.check([name])
        i = self.labels.index(name)
        return [tokens[i].strip() for _, tokens in self.rows]

    def require(self, names):
        """The named columns as lists of floats; all missing names in one error."""
        self.check(names)
        out = []
        for n in names:
            i = self.labels.index(n)
            try:  # fast path; fsum is inf or nan if any value is, and raises on overflow
                column = [float(tokens[i]) for _, tokens in self.rows]
                ok = math.isfinite(math.fsum(column))
            except (ValueError, OverflowError):
                ok = False
            if not ok:  # find the first bad value (an fsum overflow of finite values passes)
                column = []
                for line_no, tokens in self.rows:
                    try:
                        v = float(tokens[i])
                    except ValueError:
                        v = math.nan
                    if not math.isfinite(v):
                        raise InputError(f"{self.path}:{line_no}: column '{n}' is not a finite "
                                         f"number: '{tokens[i].strip()[:20]}'")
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
    """Reads a CSV file whose first line, after any leading '#' comment lines, is the header.
    Cells keep their surrounding blanks (float() ignores them); text cells are stripped by
    Table.text."""
    lines = read_lines(path)
    k = 0
    while k < len(lines) and lines[k].lstrip().startswith("#"):
        k += 1
    if k == len(lines) or not lines[k].strip():
        raise InputError(f"{path}: empty file (no header line)")
    body = lines[k + 1:]
    if any('"' in line for line in body):  # quoted cells: the csv module; else a plain split
        data = [(n, r) for n, r in enumerate(csv.reader(body), start=k + 2)
                if any(c.strip() for c in r)]
    else:  # a line of blanks and commas only is no row, as with the csv module
        data = [(n, line.split(",")) for n, line in enumerate(body, start=k + 2)
                if line.replace(",", "").strip()]
    header = [h.strip() for h in next(csv.reader([lines[k]]))]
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


def load_suit_joints(path):
    """The (suit angle, hysteresis torque) path of each right-side suit joint of one suited
    condition's suit_joints.csv, checked."""
    table = read_csv(path)
    suffix = "_suit_angle_deg"
    joints = [c[:-len(suffix)] for c in table.labels if c.endswith(suffix) and len(c) > len(suffix)]
    if not joints:
        raise InputError(f"{path}: no <joint>{suffix} column (expected time_s,<j>{suffix},"
                         f"<j>_hysteresis_torque_Nm,... for each suit joint <j>)")
    table.check(["time_s"] + [f"{j}_{q}" for j in joints for q in SUIT_QUANTITIES])
    shown = [j for j in SUIT_PANELS if j in joints]
    cols = table.require(["time_s"] + [f"{j}_{q}" for j in shown
                                       for q in ("suit_angle_deg", "hysteresis_torque_Nm")])
    return {"t": cols[0], "path": {j: (cols[1 + 2 * i], cols[2 + 2 * i]) for i, j in enumerate(shown)}}


def load_major_loops(path):
    """suit joint -> (angles, increasing-branch torques, decreasing-branch torques), by angle."""
    table = read_csv(path)
    table.check(["suit_joint", "angle_deg", "torque_increasing_Nm", "torque_decreasing_Nm"])
    names = table.text("suit_joint")
    angle, inc, dec = table.require(["angle_deg", "torque_increasing_Nm", "torque_decreasing_Nm"])
    loops = {}
    for (line_no, _), name, a, i, d in zip(table.rows, names, angle, inc, dec):
        if not name:
            raise InputError(f"{path}:{line_no}: empty suit_joint")
        loops.setdefault(name, []).append((a, i, d))
    out = {}
    for name, rows in loops.items():
        if len(rows) < 2:
            raise InputError(f"{path}: suit joint '{name}' has {len(rows)} row; a major loop "
                             "needs at least 2")
        rows.sort()
        out[name] = tuple(list(c) for c in zip(*rows))
    return out


def _import_matplotlib():
    """Imports matplotlib's object-oriented API with the Agg canvas (no pyplot, no GUI)."""
    global Figure, FigureCanvasAgg, np, offset_copy
    os.environ.setdefault("MPLBACKEND", "Agg")
    import numpy
    from matplotlib.backends.backend_agg import FigureCanvasAgg as canvas
    from matplotlib.figure import Figure as figure
    from matplotlib.transforms import offset_copy as offset
    import matplotlib
    # Every panel has a grid: from the rc parameters, set up as the axes are made (Axes.grid()
    # afterwards would update every tick again). The defaults are kept otherwise.
    matplotlib.rcParams.update({"axes.grid": True, "grid.alpha": 0.3})
    Figure, FigureCanvasAgg, np, offset_copy = figure, canvas, numpy, offset


def new_figure(nrows, ncols, figsize, **kwargs):
    fig = Figure(figsize=figsize, dpi=DPI)
    FigureCanvasAgg(fig)
    return fig, fig.subplots(nrows, ncols, squeeze=False, **kwargs)


def envelope(t, y, step=DECIMATE):
    """(t, y) at every step-th sample plus each step-sample bucket's minimum and maximum and the
    last sample: a curve that looks the same, peaks and reversals included, with ~3/step of
    the points."""
    y = np.asarray(y)
    n = len(y)
    if n <= 3 * step:
        return t, y
    m = (n // step) * step
    buckets = y[:m].reshape(-1, step)
    base = np.arange(0, m, step)
    k = np.unique(np.concatenate((base, base + buckets.argmin(axis=1),
                                  base + buckets.argmax(axis=1), np.arange(m, n))))
    return np.asarray(t)[k], y[k]


def loop_path(x, y, step=DECIMATE):
    """A (suit angle, torque) path at every step-th sample plus every sample where the angle or
    the torque turns or stands still (every reversal of the loop), first and last."""
    x, y = np.asarray(x), np.asarray(y)
    n = len(x)
    if n <= 3 * step:
        return x, y
    keep = np.zeros(n, dtype=bool)
    keep[::step] = True
    keep[[0, n - 1]] = True
    for v in (x, y):
        d = np.diff(v)
        keep[1:-1] |= d[:-1] * d[1:] <= 0
    return x[keep], y[keep]


def label_axes(ax, title="", xlabel="", ylabel="", **title_kwargs):
    """Titles and labels at fixed places. matplotlib would otherwise lay out every axis's tick
    labels again at each draw to place the title and the axis labels, ~40% of the drawing time:
    the title sits 6 pt above the frame (nothing is drawn above it), the x label 17.6 pt below it
    (the height of one line of 10 pt tick labels, as matplotlib places it). Only a y label is
    placed by matplotlib, as its tick labels' width varies."""
    ax.set_title(title, y=1.0, pad=6.0, **title_kwargs)
    ax.set_xlabel(xlabel)
    ax.xaxis.set_label_coords(0.5, 0.0, transform=offset_copy(ax.transAxes, ax.figure, y=-17.6,
                                                              units="points"))
    ax.set_ylabel(ylabel)
    if not ylabel:
        ax.yaxis.set_label_coords(0.0, 0.5)


def footnote(fig):
    fig.text(0.01, 0.005, FOOTNOTE, fontsize=7, style="italic", color="0.3")


def save(fig, out_dir, name):
    out = os.path.join(out_dir, name)
    fig.savefig(out, dpi=DPI, pil_kwargs=PNG_OPTIONS)
    return out


def stick_figure(lower, data, number, out_dir):
    """Sequential positions side by side in one panel per condition, like the thesis's Figures
    4.3 and 4.7: each instant is drawn shifted right by a fixed spacing (one axes instead of a
    grid of small ones: the ticks of a dozen axes cost most of the drawing time)."""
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
    x0, x1 = min(xs) - pad, max(xs) + pad
    y0, y1 = min(ys) - pad, max(ys) + pad + 0.12  # room for the time labels
    spacing = (x1 - x0) + 0.1  # metres between the instants' origins
    ncol = len(STICK_TIMES_S)
    total_w = ncol * spacing
    scale = min(13.0 / total_w, 2.2 / (y1 - y0))  # inches per metre, at most ~15 in wide
    width, height = 1.2 + total_w * scale, 1.5 + len(suits) * ((y1 - y0) * scale + 0.35)
    fig, axes = new_figure(len(suits), 1, (width, height), sharex=True, sharey=True)
    fig.subplots_adjust(left=0.9 / width, right=1 - 0.2 / width, bottom=0.45 / height,
                        top=1 - 0.8 / height, hspace=0.35 / ((y1 - y0) * scale))
    axes[0][0].yaxis.get_major_locator().set_params(nbins=4)
    for row, s in enumerate(suits):
        ax = axes[row][0]
        pts = data[s]["stick"]
        first = frames[s][0][1] if frames[s][0][1] is not None else 0
        ax.set_aspect("equal", adjustable="box")
        ax.set_xlim(x0, x0 + total_w)
        ax.set_ylim(y0, y1)
        ax.set_xticks([])
        label_axes(ax, ylabel=f"{s}\ny (m, superior)", fontsize=10)
        for col, (ts, k) in enumerate(frames[s]):
            dx = col * spacing
            ax.text(dx + 0.5 * (x0 + x1), y1 - 0.04, f"t = {ts:g} s", ha="center", va="top", fontsize=9)
            if k is None:
                ax.text(dx + 0.5 * (x0 + x1), 0.5 * (y0 + y1), "not recorded", ha="center", fontsize=8)
                continue
            if k != first:  # the starting posture, faint, for reference
                ax.plot([pts[n][0][first] + dx for n in CHAIN], [pts[n][1][first] for n in CHAIN],
                        color="0.8", linewidth=1.0, linestyle=STYLE[s]["linestyle"])
            ax.plot([pts[n][0][k] + dx for n in CHAIN], [pts[n][1][k] for n in CHAIN],
                    marker="o", markersize=3, **STYLE[s])
            ax.plot([pts[CHAIN[0]][0][k] + dx], [pts[CHAIN[0]][1][k]], marker="^", markersize=6,
                    color="k")  # foot restraint
            ax.plot([pts[PAYLOAD][0][k] + dx], [pts[PAYLOAD][1][k]], marker="s", markersize=8,
                    markerfacecolor="none", markeredgecolor="k", linestyle="none")
            ax.plot([pts["r_hand_cm"][0][k] + dx, pts[PAYLOAD][0][k] + dx],
                    [pts["r_hand_cm"][1][k], pts[PAYLOAD][1][k]], color="k", linewidth=0.6,
                    linestyle=":")
    title = (f"Figure 4.{number} (emusim): astronaut position during the payload translation task, "
             f"{lower} lower body")
    if len(suits) == 2 and identical_stick(data, frames):
        title += "\n(suited and unsuited positions identical)"
    fig.suptitle(title, fontsize=11)
    from matplotlib.lines import Line2D
    handles = [Line2D([], [], marker="o", markersize=3, label=s, **STYLE[s]) for s in suits]
    handles += [Line2D([], [], color="0.8", linewidth=1.0, label="grey: the posture at t = 0, for reference"),
                Line2D([], [], marker="s", markersize=7, markerfacecolor="none", markeredgecolor="k", linestyle="none",
                       label="payload centre of mass"),
                Line2D([], [], marker="^", markersize=6, color="k", linestyle="none", label="ankle (foot restraint)"),
                Line2D([], [], color="k", linewidth=0.6, linestyle=":", label="right hand to payload centre")]
    fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 1 - 0.32 / height), ncol=len(handles),
               fontsize=7, frameon=False)
    fig.text(0.99, 0.005, "right side, sagittal (x-y) plane, anterior to the right, instants side by side",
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


_JOINT_PANELS = None  # this process's (figure, axes) for the joint figures, see joint_panels


def joint_panels():
    """The 2 x 3 panels of the joint figures: made once per process, then emptied for each next
    figure (making the axes and their ticks costs about as much as drawing them)."""
    global _JOINT_PANELS
    if _JOINT_PANELS is None:
        fig, axes = new_figure(2, 3, (12, 6.5), sharex=True)
        fig.subplots_adjust(left=0.065, right=0.99, bottom=0.09, top=0.9, wspace=0.28,
                            hspace=0.22)
        for ax in axes.flat:
            ax.yaxis.get_major_locator().set_params(nbins=6)
        _JOINT_PANELS = fig, axes
        return fig, axes
    fig, axes = _JOINT_PANELS
    for text in list(fig.texts):
        text.remove()
    for ax in axes.flat:
        for line in list(ax.lines):
            line.remove()
        if ax.get_legend() is not None:
            ax.get_legend().remove()
        ax.relim()
        ax.autoscale(True)
    return fig, axes


def idle_joints(data, key):
    """The joints whose trace is zero in every condition (|value| < 1e-9: a locked joint's work is
    round-off): the cumulative-work figure names them instead of drawing empty panels."""
    return [label for label, coord in JOINTS
            if all(abs(v) < 1e-9 for s in SUITS if s in data for v in data[s][key][coord])]


def joint_figure(lower, data, number, key, ylabel, what, out_dir, name, min_span, totals=False):
    idle = idle_joints(data, key) if totals else []
    joints = [(label, coord) for label, coord in JOINTS if label not in idle]
    if idle and joints:  # fewer panels than the shared 2 x 3: a figure of their own
        ncol = min(3, len(joints))
        nrow = (len(joints) + ncol - 1) // ncol
        height = 1.7 + 2.8 * nrow  # 12 in wide as the shared panels: the title fits
        fig, axes = new_figure(nrow, ncol, (12, height), sharex=True)
        fig.subplots_adjust(left=0.07, right=0.99, bottom=0.55 / height, top=1 - 1.05 / height, wspace=0.2,
                            hspace=0.22)
        for ax in axes.flat[len(joints):]:
            ax.set_visible(False)
        fig.text(0.5, 1 - 0.5 / height, f"no work in either condition (0 J, not drawn): {', '.join(idle)}"
                 + ("; ankle, knee and hip are locked in the rigid lower body"
                    if lower == "rigid" and set(idle) >= {"ankle", "knee", "hip"} else ""),
                 fontsize=9, ha="center", va="top", color="0.25")
        xlabel_from = len(joints) - ncol
    else:
        fig, axes = joint_panels()
        joints, xlabel_from = JOINTS, 3
    for k, (ax, (label, coord)) in enumerate(zip(axes.flat, joints)):
        for s in SUITS:
            if s not in data:
                continue
            values = data[s][key][coord]
            legend = s
            if totals:
                legend += f" ({values[-1]:.2f} J)"  # the thesis's tables' precision
            ax.plot(*envelope(data[s][key + "_t"], values), label=legend, **STYLE[s])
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
        label_axes(ax, title=label, ylabel=ylabel, xlabel="time (s)" if k >= xlabel_from else "")
        if totals:  # each panel's legend carries its total work
            ax.legend(fontsize=7, loc="upper left")
    if not totals:
        axes.flat[0].legend(fontsize=8, loc="best")
    # fig.text, not suptitle: joint_panels removes every figure text for the next figure.
    fig.text(0.5, 0.98, f"Figure 4.{number} (emusim): {what} for the payload translation task, "
             f"{lower} lower body (right side; suited dashed, unsuited solid)", fontsize=11,
             ha="center", va="top")
    footnote(fig)
    return save(fig, out_dir, name)


def number(v, digits=1):
    """v to `digits` decimals; a value that rounds to zero has no sign (no "-0.0")."""
    text = f"{v:.{digits}f}"
    return text[1:] if text.startswith("-") and float(text) == 0 else text


def suit_loop_figure(suit, loops, out_dir):
    """figure_suit_loops.png: per right-side suit joint, the major loop and the paths traversed."""
    joints = [j for j in SUIT_PANELS if any(j in suit[lower]["path"] for lower in suit)]
    ncol = min(len(joints), 2)
    nrow = (len(joints) + 1) // 2
    width, height = 1.0 + 5.0 * ncol, 1.5 + 3.9 * nrow
    fig, axes = new_figure(nrow, ncol, (width, height))
    fig.subplots_adjust(left=0.8 / width, right=1 - 0.15 / width, bottom=0.95 / height,
                        top=1 - 0.95 / height, wspace=0.28, hspace=0.32)
    for ax in axes.flat[len(joints):]:
        ax.set_visible(False)
    for ax, j in zip(axes.flat, joints):
        lowers = [lower for lower in LOWER_BODIES if lower in suit and j in suit[lower]["path"]]
        xs = [v for lower in lowers for v in suit[lower]["path"][j][0]]
        ys = [v for lower in lowers for v in suit[lower]["path"][j][1]]
        # Every panel shows its whole major loop (so the loop closes) and every path traversed.
        a, inc, dec = loops[j]
        low, high = min(xs + [a[0]]), max(xs + [a[-1]])
        margin = 0.04 * (high - low) if high > low else 1.0
        xlim = (low - margin, high + margin)
        ylow, yhigh = min(ys + inc + dec), max(ys + inc + dec)
        pad = 0.06 * (yhigh - ylow) if yhigh > ylow else 0.1 * max(abs(yhigh), 1.0)
        ax.plot(a, inc, color="k", linewidth=0.8, label="major loop, increasing angle")
        ax.plot(a, dec, color="0.55", linewidth=0.8, label="major loop, decreasing angle")
        short = []
        for lower in lowers:
            x, y = suit[lower]["path"][j]
            span = max(x) - min(x)
            ax.plot(*loop_path(x, y), label=f"{lower} suited: {number(x[0])} to {number(x[-1])} deg", **LOOP_STYLE[lower])
            colour = LOOP_STYLE[lower]["color"]
            ax.plot([x[0]], [y[0]], marker="o", markersize=6, linestyle="none", markeredgecolor="k", color=colour, zorder=5)
            ax.plot([x[-1]], [y[-1]], marker="s", markersize=5, linestyle="none", markeredgecolor="k", color=colour, zorder=5)
            if 1e-3 <= span < SHORT_PATH * (xlim[1] - xlim[0]):
                short.append(lower)
        ax.plot([], [], marker="o", markersize=6, linestyle="none", markeredgecolor="k", markerfacecolor="none",
                label="start (t = 0)")
        ax.plot([], [], marker="s", markersize=5, linestyle="none", markeredgecolor="k", markerfacecolor="none",
                label="end")
        still = [lower for lower in lowers if max(suit[lower]["path"][j][0]) -
                 min(suit[lower]["path"][j][0]) < 1e-3]
        if still:  # a locked joint's path is its start marker alone
            ax.text(0.5, 0.04, f"{' and '.join(still)} suited: suit angle constant", fontsize=8,
                    ha="center", color="0.3", transform=ax.transAxes)
        if short:  # a short path would be a dot at this scale: magnified in an inset
            inset = ax.inset_axes([0.56, 0.07, 0.41, 0.38])
            px = [v for lower in short for v in suit[lower]["path"][j][0]]
            py = [v for lower in short for v in suit[lower]["path"][j][1]]
            wx = max(max(px) - min(px), 0.5)
            ix = (min(px) - 0.25 * wx, max(px) + 0.25 * wx)
            inset.plot(a, inc, color="k", linewidth=0.8)
            inset.plot(a, dec, color="0.55", linewidth=0.8)
            for lower in lowers:  # the other paths too, where they pass through the window
                x, y = suit[lower]["path"][j]
                inset.plot(*loop_path(x, y), **LOOP_STYLE[lower])
                inset.plot([x[0]], [y[0]], marker="o", markersize=5, linestyle="none", markeredgecolor="k",
                           color=LOOP_STYLE[lower]["color"], zorder=5)
                inset.plot([x[-1]], [y[-1]], marker="s", markersize=4, linestyle="none", markeredgecolor="k",
                           color=LOOP_STYLE[lower]["color"], zorder=5)
            wy = max(max(py) - min(py), 0.05)
            inset.set_xlim(*ix)
            inset.set_ylim(min(py) - 0.3 * wy, max(py) + 0.3 * wy)
            inset.tick_params(labelsize=6)
            inset.set_title(f"{' and '.join(short)} suited, magnified", fontsize=7, pad=2)
            ax.indicate_inset_zoom(inset, edgecolor="0.4")
        ax.set_xlim(*xlim)
        ax.set_ylim(ylow - pad, yhigh + pad)
        ax.legend(fontsize=6, loc="upper left")
        side, name = j.split("_", 1)
        label_axes(ax, title={"r": "right ", "l": "left "}.get(side, side + " ") +
                   name.replace("_", " "), xlabel="suit angle (deg)", ylabel="suit torque f (N m)")
    fig.suptitle("emusim: suit joint loops traversed during the payload translation task "
                 f"(right side)\n{FOOTNOTE}", fontsize=11)
    fig.text(0.99, 0.005, "f > 0 resists increasing suit angle; hysteresis torque only "
             "(no damping)", fontsize=7, ha="right", color="0.3")
    footnote(fig)
    return save(fig, out_dir, SUIT_FIGURE)


def run_jobs(jobs, n_procs):
    """Runs the figure jobs, (group, cost, callable returning the path written), in n_procs
    processes (os.fork; the data are already in memory): the jobs of one group in one process
    (the joint figures share their axes), the groups spread by cost. Returns the paths in the
    jobs' order; an OSError in any job is raised here as one InputError."""
    if n_procs < 2 or len(jobs) < 2 or not hasattr(os, "fork"):
        return [job() for _, _, job in jobs]
    groups = {}
    for k, (group, cost, _) in enumerate(jobs):
        g = groups.setdefault(group, [0.0, []])
        g[0] += cost
        g[1].append(k)
    load, mine, theirs = [0.0, 0.0], [], []
    for cost, ks in sorted(groups.values(), key=lambda g: -g[0]):
        side = 0 if load[0] <= load[1] else 1
        load[side] += cost
        (mine if side == 0 else theirs).extend(ks)
    if not theirs:
        return [job() for _, _, job in jobs]
    sys.stdout.flush()
    sys.stderr.flush()
    read_end, write_end = os.pipe()
    gc.freeze()  # the child's collector leaves the inherited objects alone: fewer copied pages
    pid = os.fork()
    if pid == 0:  # child: its jobs, then one line per result ("ok PATH" or "error MESSAGE")
        os.close(read_end)
        status, lines = 0, []
        try:
            for k in theirs:
                lines.append(f"{k} ok {jobs[k][2]()}")
        except OSError as e:
            lines.append(f"{-1} error {os_error_text(e)}")
            status = 1
        except BaseException as e:  # a bug: still one line, not a silent hang
            lines.append(f"{-1} error figure process failed: {type(e).__name__}: {e}")
            status = 1
        with os.fdopen(write_end, "w") as w:
            w.write("\n".join(line.replace("\n", " ") for line in lines) + "\n")
        os._exit(status)
    os.close(write_end)
    results, error = {}, None
    try:
        for k in mine:
            results[k] = jobs[k][2]()
    except OSError as e:
        error = os_error_text(e)
    with os.fdopen(read_end) as r:
        reply = r.read()
    _, status = os.waitpid(pid, 0)
    for line in reply.splitlines():
        k, kind, text = line.split(" ", 2)
        if kind == "ok":
            results[int(k)] = text
        elif error is None:
            error = text
    if error is None and (status != 0 or len(results) != len(jobs)):
        error = f"the second figure process failed (wait status {status})"
    if error is not None:
        raise InputError(error)
    return [results[k] for k in range(len(jobs))]


def os_error_text(e):
    where = f"{e.filename}: " if e.filename else ""
    return f"{where}{e.strerror or e}"


def main(argv):
    parser = argparse.ArgumentParser(
        prog=os.path.basename(argv[0]),
        description="Plots the Spartan payload study (spartan_payload --output DIR) like the "
                    "thesis's Figures 4.3-4.10, and the suit joint loops traversed.")
    parser.add_argument("dir", metavar="DIR", help="output directory of spartan_payload")
    parser.add_argument("--figures-dir", metavar="OUT",
                        help="where to write the PNG files (default DIR/figures)")
    parser.add_argument("--jobs", type=int, choices=(1, 2), default=min(2, os.cpu_count() or 1),
                        help="processes drawing the figures (default 2, or 1 on one core)")
    parser.add_argument("--wait-for-go", action="store_true",
                        help="load matplotlib, then wait for a line 'go' on standard input before "
                             "reading DIR (spartan_payload starts the script before its simulations); "
                             "end of input without 'go' exits without drawing")
    args = parser.parse_args(argv[1:])
    if args.wait_for_go:
        _import_matplotlib()
        if sys.stdin.readline().strip() != "go":
            print("not drawn: the study did not complete")
            return 0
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
        suit_paths = {}
        for lower in LOWER_BODIES:
            if "suited" in studies.get(lower, {}):
                p = os.path.join(directory, f"{lower}_suited", SUIT_JOINTS)
                if os.path.isfile(p):
                    suit_paths[lower] = load_suit_joints(p)
                else:
                    print(f"note: {p} not present; {lower} suited left out of {SUIT_FIGURE}")
        p = os.path.join(directory, MAJOR_LOOPS)
        loops = load_major_loops(p) if os.path.isfile(p) else None
        suit_joints = [j for j in SUIT_PANELS if any(j in c["path"] for c in suit_paths.values())]
        if loops is None:
            print(f"note: {p} not present; {SUIT_FIGURE} skipped")
        elif not suit_paths:
            print(f"note: no suited condition with a {SUIT_JOINTS}; {SUIT_FIGURE} skipped")
        elif not suit_joints:
            print(f"note: no right-side suit joint ({', '.join(SUIT_PANELS)}) in "
                  f"{', '.join(lower + '_suited/' + SUIT_JOINTS for lower in suit_paths)}; "
                  f"{SUIT_FIGURE} skipped")
        else:
            absent = [j for j in suit_joints if j not in loops]
            if absent:
                raise InputError(f"{p}: no major loop for suit joint(s) {', '.join(absent)}")
        try:
            os.makedirs(out_dir, exist_ok=True)
        except OSError as e:
            raise InputError(f"{out_dir}: cannot create the figures directory ({e.strerror})") from None
        _import_matplotlib()
        # (group, estimated cost, job); the joint figures of one process share their axes.
        jobs = []
        for lower in LOWER_BODIES:
            if lower not in studies:
                continue
            data = studies[lower]
            n_stick, n_angle, n_torque, n_work = FIGURES[lower]
            jobs += [
                (f"stick {lower}", 0.5 * len(data), lambda lower=lower, data=data, n=n_stick:
                    stick_figure(lower, data, n, out_dir)),
                ("joint", 0.6, lambda lower=lower, data=data, n=n_angle:
                    joint_figure(lower, data, n, "angle", "flexion angle (deg)", "joint angles",
                                 out_dir, f"figure_4_{n}_{lower}_joint_angles.png", 1.0)),
                ("joint", 0.3, lambda lower=lower, data=data, n=n_torque:
                    joint_figure(lower, data, n, "torque", "net joint torque (N m)",
                                 "joint torques (inverse dynamics)", out_dir,
                                 f"figure_4_{n}_{lower}_joint_torques.png", 0.2)),
                ("joint", 0.35, lambda lower=lower, data=data, n=n_work:
                    joint_figure(lower, data, n, "work", "cumulative work (J)",
                                 "cumulative joint work", out_dir,
                                 f"figure_4_{n}_{lower}_cumulative_work.png", 0.01, totals=True)),
            ]
        if loops is not None and suit_joints:
            jobs.append(("suit loops", 0.1 + 0.1 * len(suit_joints),
                         lambda: suit_loop_figure(suit_paths, loops, out_dir)))
        for path in run_jobs(jobs, args.jobs):
            print("wrote", path)
    except InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    except OSError as e:  # e.g. a figure that cannot be saved
        print(f"error: {os_error_text(e)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
