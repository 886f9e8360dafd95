"""Writes docs/python-tour.ipynb (nbformat 4, no outputs): the Python tour of emusim.

Usage: /usr/bin/python3 test/python/make_python_tour.py [OUTPUT]  (default: docs/python-tour.ipynb
beside this repository's test/). Edit the cells here, rerun, commit both; python.notebook runs it.
"""
import pathlib
import sys

import nbformat
from nbformat import v4

CELLS = [
    ("markdown", """\
# emusim from Python: a tour

The suit-joint model, a task run suited and unsuited, a payload study in a loop of `run_task`
calls, and a small sweep. Every call here is the one the command-line tools make: the same
inputs give the same numbers (test/python checks it). Run it with the build's Python module on
the path, from the source folder (docs/python.md; the path must be absolute, the kernel runs in
`docs/`):

```text
PYTHONPATH=$PWD/build/python /usr/bin/python3 -m nbconvert --to notebook --execute --output-dir /tmp docs/python-tour.ipynb
```

or open it in any Jupyter front end whose kernel is that Python with that `PYTHONPATH`.

Units are in every name: `_deg`, `_rad`, `_Nm`, `_J`, `_s`, `_kg`."""),
    ("code", """\
import pathlib
import sys
import tempfile

import matplotlib.pyplot as plt
import numpy as np

import emusim

print("Python", sys.executable)
print("emusim", emusim.__version__, "models from", emusim.models_dir())
print("shipped tasks:", ", ".join(emusim.shipped_tasks()))"""),
    ("markdown", """\
## 1. A suit joint: the elbow's hysteresis loop

`SuitJointModel.from_major_loop("elbow")` is the shipped EMU elbow (models/emu/elbow.csv, a
Preisach model on its major loop). `trace` runs it along an angle series from a branch; the
torque is positive when the suit pushes toward smaller angles. The minor loop (up to 80°, down
to 40°, back up to 80°) closes on itself: the Preisach model's return-point memory."""),
    ("code", """\
elbow = emusim.SuitJointModel.from_major_loop("elbow")
lo, hi = elbow.min_angle_deg, elbow.max_angle_deg
print(f"elbow range {lo:.1f} to {hi:.1f} deg")

major_deg = np.concatenate([np.linspace(lo, hi, 200), np.linspace(hi, lo, 200)])
minor_deg = np.concatenate([np.linspace(lo, 80, 160), np.linspace(80, 40, 80), np.linspace(40, 80, 80)])
major_Nm = elbow.trace(angle_deg=major_deg, branch="ascending")
minor_Nm = elbow.trace(angle_deg=minor_deg, branch="ascending")

first_at_80 = minor_Nm[159]   # the first arrival at 80 deg
print(f"at 80 deg: {first_at_80:.6f} N m on the way up, {minor_Nm[-1]:.6f} N m after the minor loop")
print(f"loop area (work per major cycle): {abs(np.trapz(major_Nm, major_deg)) * np.pi / 180:.2f} J")

fig, ax = plt.subplots(figsize=(6, 4))
ax.plot(major_deg, major_Nm, label="major loop")
ax.plot(minor_deg[160:], minor_Nm[160:], label="minor loop 80° → 40° → 80°")
ax.set_xlabel("elbow angle (deg)")
ax.set_ylabel("suit torque (N m)")
ax.set_title("EMU elbow: Preisach model")
ax.legend()
plt.show()"""),
    ("markdown", """\
## 2. The Spartan payload task, suited and unsuited

`run_task` runs a task file (a shipped name or a path) under its conditions, here the study's
task as shipped, rigid body, without and with the suit. Each condition's result holds the
motion, the net joint torques of inverse dynamics, the work and the validity checks."""),
    ("code", """\
spartan = emusim.run_task("spartan_payload", conditions=["rigid_unsuited", "rigid_suited"])
for name, r in spartan.items():
    print(f"{name:15s} {'valid' if r.valid else 'INVALID'}  joint work {r.total_work_J:6.2f} J  "
          f"r_elbow_flexion {r.work['r_elbow_flexion']['work_J']:6.2f} J")

coordinate = "r_elbow_flexion"
fig, ax = plt.subplots(figsize=(6, 4))
for name, r in spartan.items():
    j = r.coordinates.index(coordinate)
    ax.plot(r.time_s, r.joint_torque_Nm[:, j], label=name)
ax.set_xlabel("time (s)")
ax.set_ylabel(f"{coordinate} net joint torque (N m)")
ax.set_title("Spartan payload: the suit's share of the elbow torque")
ax.legend()
plt.show()"""),
    ("markdown", """\
## 3. The payload's mass in a loop

Any task-file row can be overridden by a keyword (`payload_mass=...`); the file itself is not
changed. Three masses, rigid body, unsuited and suited."""),
    ("code", """\
masses_kg = [300.0, 1200.0, 3000.0]
conditions = ["rigid_unsuited", "rigid_suited"]
work_J = {c: [] for c in conditions}
for mass in masses_kg:
    runs = emusim.run_task("spartan_payload", conditions=conditions, payload_mass=mass)
    for c in conditions:
        work_J[c].append(runs[c].total_work_J)
    print(f"payload {mass:6.0f} kg: joint work unsuited {work_J['rigid_unsuited'][-1]:6.2f} J, "
          f"suited {work_J['rigid_suited'][-1]:6.2f} J (suit {runs['rigid_suited'].energy['suit_work_J']:5.2f} J)")

fig, ax = plt.subplots(figsize=(6, 4))
for c in conditions:
    ax.plot(masses_kg, work_J[c], "o-", label=c)
ax.set_xlabel("payload mass (kg)")
ax.set_ylabel("joint work, all coordinates (J)")
ax.set_title("Spartan payload: joint work against the payload's mass")
ax.legend()
plt.show()"""),
    ("markdown", """\
Unsuited, the work grows with the mass: it is the work of accelerating and braking the payload.
Suited, the suit's hysteresis (about 30 J, the same at every mass) dominates, and the payload's
share nearly vanishes in the sum: between rest and rest the payload's inertia does no net work,
and where the arms push against the suit's resistance the payload's load partly offsets it."""),
    ("markdown", """\
## 4. A small sweep

`run_sweep` runs a sweep file as `emusim_sweep` does (the folder is the same; a rerun resumes
it) and returns its `sweep.csv`, here as a pandas DataFrame."""),
    ("code", """\
folder = pathlib.Path(tempfile.mkdtemp(prefix="emusim-tour-"))
sweep_file = folder / "payload_sweep.csv"
sweep_file.write_text("parameter,value,unit,source\\n"
                      "task,spartan_payload,-,the study's task as shipped\\n"
                      "conditions,rigid_suited,-,one condition\\n"
                      "grid:payload_mass,600 2400,kg,two runs\\n")
table = emusim.run_sweep(str(sweep_file), str(folder / "sweep"), as_frame=True)
print("wrote", folder / "sweep" / "sweep.csv")
table[table.coordinate == "r_elbow_flexion"][["run_id", "payload_mass", "status", "work_J", "suit_work_J"]]"""),
]


def build():
    nb = v4.new_notebook()
    nb.metadata = {"kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"},
                   "language_info": {"name": "python"}}
    for i, (kind, source) in enumerate(CELLS):
        cell = v4.new_markdown_cell(source) if kind == "markdown" else v4.new_code_cell(source)
        cell.id = f"tour-{i:02d}"     # fixed ids: rerunning the script changes nothing
        nb.cells.append(cell)
    nbformat.validate(nb)
    return nb


def main():
    out = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else \
        pathlib.Path(__file__).resolve().parents[2] / "docs" / "python-tour.ipynb"
    nbformat.write(build(), str(out))
    print("wrote:", out)


if __name__ == "__main__":
    main()
