#!/usr/bin/env python3
"""Figures of an emusim_task output folder (any task), written into DIR/figures:

  figure_work.png     work (integral |P| dt, J) per coordinate and condition, the coordinates
                      with the most work
  figure_torques.png  joint torque (N m) against time of those coordinates, one panel per
                      condition; one colour per joint, the right side solid, the left dashed
  figure_stick.png    the astronaut at five instants (light to dark), one row per condition: a
                      sagittal view (x anterior, y superior) beside a frontal view seen from
                      behind (z to the astronaut's right, y superior), both to scale, so a
                      lateral pull shows; right side solid, left dashed; the driven body drawn
                      (the payload or module box and the module's rail, the wheel and its knob)

The driven body's size and directions come from the task file (--task FILE; emusim_task passes
its own), its place from the points the run recorded (stick_points.csv: payload_cm, module_cm,
wheel_centre, knob). Without --task the body is drawn as its recorded point only, and the
figure says so. Every input is read and checked before anything is drawn; a missing or
malformed file or column is one `error:` line on stderr and exit 1, and no figure is written.
"""
import argparse
import csv
import math
import os
import sys

# Each side's leg and arm; the trunk (hips' midpoint, lumbar, shoulders' midpoint) and the pelvis and
# shoulder bars are drawn once, so the two sides do not meet in an X at the lumbar point.
RIGHT = (("r_ankle", "r_knee", "r_hip"), ("r_shoulder", "r_elbow", "r_wrist", "r_hand_cm"))
LEFT = (("l_ankle", "l_knee", "l_hip"), ("l_shoulder", "l_elbow", "l_wrist", "l_hand_cm"))
HUMAN = {p for limbs in RIGHT + LEFT for p in limbs} | {"lumbar"}
TOP = 6  # coordinates shown
INSTANTS = 5
JOINT_COLOURS = ("tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown", "tab:pink",
                 "tab:olive", "tab:cyan", "tab:gray")
BODY_COLOUR = "tab:red"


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


def read_task(path):
    """The task file's parameters: name -> value text."""
    header, rows = read_csv(path)
    if header[:2] != ["parameter", "value"]:
        raise InputError(f"{path}: not a task file (expected the header parameter,value,unit,source)")
    return {r[0].strip(): r[1].strip() for r in rows if len(r) >= 2}


def task_number(task, path, name):
    if name not in task:
        raise InputError(f"{path}: no parameter {name} (needed to draw the driven body)")
    try:
        return float(task[name])
    except ValueError:
        raise InputError(f"{path}: parameter {name} is not a number: '{task[name]}'")


def task_vector(task, path, name):
    v = [task_number(task, path, f"{name}_{a}") for a in "xyz"]
    n = math.sqrt(sum(c * c for c in v))
    if n == 0:
        raise InputError(f"{path}: {name} is the zero vector")
    return [c / n for c in v]


def driven_body(task, path):
    """What to draw of the driven body, from the task file: a dict with its kind and sizes."""
    if task is None:
        return None
    kind = task.get("driven_body", "")
    if kind == "payload":
        return {"kind": "box", "point": "payload_cm", "label": "payload",
                "size": [task_number(task, path, f"payload_size_{a}") for a in "xyz"]}
    if kind == "module":
        return {"kind": "box", "point": "module_cm", "label": "module",
                "size": [task_number(task, path, f"module_size_{a}") for a in "xyz"],
                "rail": task_vector(task, path, "rail_direction")}
    if kind == "wheel":
        return {"kind": "wheel", "point": "wheel_centre", "label": "wheel",
                "radius": task_number(task, path, "wheel_radius"), "axis": task_vector(task, path, "wheel_axis")}
    return None  # a plugin's body: its recorded points are drawn as marks


def motion_duration(task):
    """The driven motion's duration (s) from the task file, or None: the instants drawn span it."""
    for name in ("path_duration", "pull_duration", "turn_duration"):
        if task and name in task:
            try:
                return float(task[name])
            except ValueError:
                raise InputError(f"parameter {name} is not a number: '{task[name]}'")
    return None


def load(out, task_path):
    path = os.path.join(out, "summary.csv")
    header, rows = read_csv(path)
    conditions = list(dict.fromkeys(column(path, header, rows, "condition", False)))
    coords = column(path, header, rows, "coordinate", False)
    work = column(path, header, rows, "work_J")
    by = {}
    for c, name, w in zip(column(path, header, rows, "condition", False), coords, work):
        by.setdefault(name, {})[c] = w
    top = sorted(by, key=lambda n: -max(by[n].values()))[:TOP]
    task = read_task(task_path) if task_path else None
    body = driven_body(task, task_path)
    duration = motion_duration(task)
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
        for n in sorted(HUMAN):
            if n not in names:
                raise InputError(f"{sp}: missing columns of point {n}")
        if body is not None and body["point"] not in names:
            raise InputError(f"{sp}: missing columns of point {body['point']} (the {body['label']} of {task_path})")
        pts = {n: tuple(column(sp, sh, sr, f"{n}_{a}_m") for a in "xyz") for n in names}
        data[c] = {"t": t, "torques": torques, "points": pts, "point_t": column(sp, sh, sr, "time_s")}
    name = os.path.splitext(os.path.basename(task_path))[0] if task_path else os.path.basename(os.path.abspath(out))
    return {"name": name, "duration": duration, "conditions": conditions, "by": by, "top": top, "data": data, "body": body,
            "task_path": task_path}


def joint_key(coordinate):
    """(joint name without its side, side 'right'/'left'/None) of a coordinate."""
    for prefix, side in (("r_", "right"), ("l_", "left")):
        if coordinate.startswith(prefix):
            return coordinate[2:], side
    return coordinate, None


def draw_work(plt, fig_dir, d):
    conditions, top, by = d["conditions"], d["top"], d["by"]
    fig, ax = plt.subplots(figsize=(8, 4.3))
    width = 0.8 / len(conditions)
    for k, c in enumerate(conditions):
        ax.bar([i + k * width for i in range(len(top))], [by[n].get(c, 0.0) for n in top], width, label=c)
    ax.set_xticks([i + 0.4 - width / 2 for i in range(len(top))])
    ax.set_xticklabels(top, rotation=30, ha="right", fontsize=8)
    ax.set_ylabel("work, integral |P| dt (J)")
    ax.set_title(f"{d['name']}: joint work of the {len(top)} coordinates with the most work", fontsize=10)
    ax.legend(title="condition", fontsize=7, title_fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(fig_dir, "figure_work.png"), dpi=80)
    plt.close(fig)


def draw_torques(plt, fig_dir, d):
    from matplotlib.lines import Line2D
    conditions, top, data = d["conditions"], d["top"], d["data"]
    joints = list(dict.fromkeys(joint_key(n)[0] for n in top))
    colour = {j: JOINT_COLOURS[k % len(JOINT_COLOURS)] for k, j in enumerate(joints)}
    style = {"right": "-", "left": "--", None: "-"}
    fig, axes = plt.subplots(1, len(conditions), figsize=(4 * len(conditions), 4.2), sharey=True, squeeze=False)
    for ax, c in zip(axes[0], conditions):
        for n in top:
            j, side = joint_key(n)
            ax.plot(data[c]["t"], data[c]["torques"][n], color=colour[j], linestyle=style[side],
                    linewidth=1.8 if side == "left" else 1.2)  # the dashed left over the solid right
        ax.set_title(c, fontsize=9)
        ax.set_xlabel("time (s)")
    axes[0][0].set_ylabel("net joint torque (N m)")
    handles = [Line2D([], [], color=colour[j], label=j) for j in joints]
    sides = {joint_key(n)[1] for n in top}
    if "right" in sides:
        handles.append(Line2D([], [], color="k", linestyle="-", label="right side (solid)"))
    if "left" in sides:
        handles.append(Line2D([], [], color="k", linestyle="--", label="left side (dashed)"))
    fig.legend(handles=handles, loc="lower center", ncol=min(len(handles), 5), fontsize=7, frameon=False)
    fig.suptitle(f"{d['name']}: net joint torques of the {len(top)} coordinates with the most work\n"
                 "(a dashed line on a solid one: left and right coincide)", fontsize=10)
    fig.tight_layout(rect=(0, 0.12, 1, 1))
    fig.savefig(os.path.join(fig_dir, "figure_torques.png"), dpi=80)
    plt.close(fig)


def box_outline(centre, size, axes_of_view):
    """The (h, v) outline of an axis-aligned box about `centre` in a view of two of x, y, z."""
    a, b = axes_of_view
    h0, h1 = centre[a] - size[a] / 2, centre[a] + size[a] / 2
    v0, v1 = centre[b] - size[b] / 2, centre[b] + size[b] / 2
    return [h0, h1, h1, h0, h0], [v0, v0, v1, v1, v0]


def circle(centre, radius, axis):
    """Points of a circle about `centre` in the plane normal to the unit `axis` (x, y, z lists)."""
    helper = [1.0, 0.0, 0.0] if abs(axis[0]) < 0.9 else [0.0, 1.0, 0.0]
    e1 = [helper[1] * axis[2] - helper[2] * axis[1], helper[2] * axis[0] - helper[0] * axis[2],
          helper[0] * axis[1] - helper[1] * axis[0]]
    n = math.sqrt(sum(c * c for c in e1))
    e1 = [c / n for c in e1]
    e2 = [axis[1] * e1[2] - axis[2] * e1[1], axis[2] * e1[0] - axis[0] * e1[2], axis[0] * e1[1] - axis[1] * e1[0]]
    us = [2 * math.pi * k / 72 for k in range(73)]
    return [[centre[i] + radius * (math.cos(u) * e1[i] + math.sin(u) * e2[i]) for u in us] for i in range(3)]


def draw_body(ax, body, pts, frames, view, shades):
    """The driven body at the first and last instant (faint, then solid), and its recorded marks."""
    a, b = view
    marks = [p for p in pts if p not in HUMAN and not p.startswith(("r_hand", "l_hand"))]
    for p in marks:  # every other recorded point (the body's centre, the knob): its path and marks
        ax.plot(pts[p][a], pts[p][b], color=BODY_COLOUR, linewidth=0.6)  # every sample: the knob's arc
        for j, k in enumerate(frames):
            ax.plot(pts[p][a][k], pts[p][b][k], "o" if p != "knob" else "D", color=shades[j], markersize=3.5,
                    markeredgecolor=BODY_COLOUR)
    if body is None:
        return
    centre = lambda k: [pts[body["point"]][i][k] for i in range(3)]  # noqa: E731
    for j, k in ((0, frames[0]), (len(frames) - 1, frames[-1])):
        faint = j == 0
        if body["kind"] == "box":
            h, v = box_outline(centre(k), body["size"], view)
            ax.plot(h, v, color=BODY_COLOUR, linewidth=0.8 if faint else 1.4, linestyle=":" if faint else "-")
        else:
            xyz = circle(centre(k), body["radius"], body["axis"])
            ax.plot(xyz[a], xyz[b], color=BODY_COLOUR, linewidth=1.4)
    if body.get("rail"):  # the rail: the body's line of travel, through its centre, one box length each way
        c0, c1, r = centre(frames[0]), centre(frames[-1]), body["rail"]
        reach = max(body["size"])
        ends = [[c0[i] + reach * r[i] for i in range(3)], [c1[i] - reach * r[i] for i in range(3)]]
        ax.plot([e[a] for e in ends], [e[b] for e in ends], color="k", linewidth=2.5, alpha=0.35,
                solid_capstyle="butt")


def draw_stick(plt, fig_dir, d):
    from matplotlib.lines import Line2D
    conditions, data, body = d["conditions"], d["data"], d["body"]
    views = ((0, 1, "sagittal view (from the astronaut's right)", "x (m, anterior)"),
             (2, 1, "frontal view (from behind)", "z (m, to the astronaut's right)"))
    fig, axes = plt.subplots(len(conditions), 2, figsize=(9, 3.6 * len(conditions) + 1.4), squeeze=False,
                             gridspec_kw={"width_ratios": (1.4, 1)})
    times = None
    for row, c in enumerate(conditions):
        pts, n = data[c]["points"], len(data[c]["point_t"])
        t = data[c]["point_t"]
        if d["duration"] and t[0] < d["duration"] < t[-1]:  # the motion at four instants, then the end of the record
            frames = [min(range(n), key=lambda k: abs(t[k] - i * d["duration"] / (INSTANTS - 2))) for i in range(INSTANTS - 1)]
            frames.append(n - 1)
        else:
            frames = [round(i * (n - 1) / (INSTANTS - 1)) for i in range(INSTANTS)]
        times = [data[c]["point_t"][k] for k in frames]
        shades = [(0.75 - 0.75 * j / (INSTANTS - 1),) * 2 + (1.0 - 0.3 * j / (INSTANTS - 1),) for j in range(INSTANTS)]
        for col, (a, b, title, xlabel) in enumerate(views):
            ax = axes[row][col]
            for j, k in enumerate(frames):
                for limbs, ls in ((RIGHT, "-"), (LEFT, "--")):
                    for chain in limbs:
                        ax.plot([pts[p][a][k] for p in chain], [pts[p][b][k] for p in chain], color=shades[j],
                                linestyle=ls, linewidth=1.1)
                mid = lambda p, q, i: 0.5 * (pts[p][i][k] + pts[q][i][k])  # noqa: E731
                trunk = [(mid("r_hip", "l_hip", a), mid("r_hip", "l_hip", b)), (pts["lumbar"][a][k], pts["lumbar"][b][k]),
                         (mid("r_shoulder", "l_shoulder", a), mid("r_shoulder", "l_shoulder", b))]
                ax.plot([q[0] for q in trunk], [q[1] for q in trunk], color=shades[j], linewidth=1.1)
                for pair in (("r_hip", "l_hip"), ("r_shoulder", "l_shoulder")):  # pelvis and shoulder girdle
                    ax.plot([pts[p][a][k] for p in pair], [pts[p][b][k] for p in pair], color=shades[j],
                            linewidth=0.7)
            draw_body(ax, body, pts, frames, (a, b), shades)
            ax.set_aspect("equal", adjustable="datalim")
            ax.set_title(f"{c}: {title}", fontsize=8)
            ax.set_xlabel(xlabel, fontsize=8)
            ax.set_ylabel("y (m, superior)", fontsize=8)
            ax.tick_params(labelsize=7)
    handles = [Line2D([], [], color=(0.75 - 0.75 * j / (INSTANTS - 1),) * 2 + (1.0 - 0.3 * j / (INSTANTS - 1),),
                      label=f"t = {t:.3g} s") for j, t in enumerate(times)]
    handles += [Line2D([], [], color="k", linestyle="-", label="right side (solid)"),
                Line2D([], [], color="k", linestyle="--", label="left side (dashed)")]
    if body is not None and body["kind"] == "box":
        handles += [Line2D([], [], color=BODY_COLOUR, linestyle=":", label=f"{body['label']} at the start"),
                    Line2D([], [], color=BODY_COLOUR, label=f"{body['label']} at the end")]
    if body is not None and body["kind"] == "wheel":
        handles.append(Line2D([], [], color=BODY_COLOUR, label="wheel rim"))
    if body is not None and body.get("rail"):
        handles.append(Line2D([], [], color="k", alpha=0.35, linewidth=2.5, label="rail (line of travel)"))
    marks = [p for p in data[conditions[0]]["points"] if p not in HUMAN and not p.startswith(("r_hand", "l_hand"))]
    for p in marks:
        handles.append(Line2D([], [], color=BODY_COLOUR, marker="D" if p == "knob" else "o", markersize=4,
                              label=f"{p.replace('_', ' ')} (its path)"))
    fig.legend(handles=handles, loc="lower center", ncol=4, fontsize=7, frameon=False)
    note = ("\n(no task file given: the driven body is drawn as its recorded point)" if d["task_path"] is None and marks
            else "")
    span = (f"4 instants of the {d['duration']:g} s motion and the end of the record" if d["duration"] and
            times[-2] < times[-1] else f"{INSTANTS} instants")
    fig.suptitle(f"{d['name']}: the astronaut and the driven body\nat {span}, light to dark{note}", fontsize=10)
    fig.tight_layout(rect=(0, 1.1 / (3.6 * len(conditions) + 1.4), 1, 0.98))
    fig.savefig(os.path.join(fig_dir, "figure_stick.png"), dpi=80)
    plt.close(fig)


def draw(out, d):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig_dir = os.path.join(out, "figures")
    os.makedirs(fig_dir, exist_ok=True)
    draw_work(plt, fig_dir, d)
    draw_torques(plt, fig_dir, d)
    draw_stick(plt, fig_dir, d)


def main(argv):
    parser = argparse.ArgumentParser(
        prog="plot_task.py", description="Draws the figures of an emusim_task output folder into DIR/figures "
        "(figure_work.png, figure_torques.png, figure_stick.png).")
    parser.add_argument("dir", metavar="DIR", help="the output folder of emusim_task --output DIR")
    parser.add_argument("--task", metavar="FILE", help="the task file the run used (models/tasks/*.csv): the driven "
                        "body's size and directions; without it the body is drawn as its recorded point only")
    args = parser.parse_args(argv[1:])
    try:
        loaded = load(args.dir, args.task)
    except InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    draw(args.dir, loaded)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
