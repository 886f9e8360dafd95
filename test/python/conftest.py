"""Shared helpers of the Python suite (test/python): where the tools and models are, and readers
for the tools' files that keep every double exactly (the tools write shortest round-trip or 17
significant digits, so float() of a cell is the double the tool held)."""
import csv
import os
import pathlib
import subprocess

import numpy as np
import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("EMUSIM_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BIN_DIR = pathlib.Path(os.environ.get("EMUSIM_BIN_DIR", SOURCE_DIR / "build" / "bin"))
MODELS_DIR = SOURCE_DIR / "models"
PYTHON = os.environ.get("EMUSIM_PYTHON", "/usr/bin/python3")

# A short handwheel: the shipped task with these rows changed (a 1 s quarter turn, 0.5 s held).
# run_task's keyword overrides give the Python side the same rows.
SHORT_HANDWHEEL = {"turn_duration": "1", "settle_duration": "0.5"}


def tool(name):
    path = BIN_DIR / name
    if not path.exists():
        pytest.fail(f"{path} is not built (the Python tests compare against the build's tools)")
    return str(path)


def run_tool(name, *args, cwd=None):
    """Runs a tool that must succeed; returns its CompletedProcess."""
    done = subprocess.run([tool(name), *map(str, args)], cwd=cwd, capture_output=True, text=True)
    if done.returncode != 0:
        pytest.fail(f"{name} {' '.join(map(str, args))} exited {done.returncode}:\n{done.stdout}\n{done.stderr}")
    return done


def tool_error(name, *args, cwd=None):
    """Runs a tool that must fail; returns its one 'error: ' line without the prefix."""
    done = subprocess.run([tool(name), *map(str, args)], cwd=cwd, capture_output=True, text=True)
    assert done.returncode != 0, f"{name} {args} succeeded; expected an error"
    lines = [line for line in done.stderr.splitlines() if line.startswith("error: ")]
    assert len(lines) == 1, f"{name} printed {len(lines)} error lines:\n{done.stderr}"
    return lines[0][len("error: "):]


def read_csv(path):
    """A tool's CSV: leading '#' lines skipped; returns (header, rows as lists of str)."""
    with open(path, newline="") as f:
        lines = [line for line in f if not line.startswith("#")]
    rows = list(csv.reader(lines))
    return rows[0], rows[1:]


def csv_columns(path):
    """A tool's CSV as a dict column -> list of str, in file order."""
    header, rows = read_csv(path)
    return {name: [row[i] for row in rows] for i, name in enumerate(header)}


def floats(cells):
    return np.array([float(c) for c in cells], dtype=np.float64)


def read_storage(path):
    """An OpenSim .mot/.sto: returns (header lines, column names, (N, K) float64 array)."""
    lines = pathlib.Path(path).read_text().splitlines()
    end = lines.index("endheader")
    names = lines[end + 1].split("\t")
    data = np.array([[float(c) for c in line.split("\t")] for line in lines[end + 2:] if line.strip()],
                    dtype=np.float64)
    return lines[:end], names, data


def shipped_task_copy(name, directory, **rows):
    """models/tasks/NAME.csv copied to DIRECTORY/NAME.csv with the value of each row in ROWS
    replaced (each must be in the file once); returns the copy's path."""
    source = MODELS_DIR / "tasks" / f"{name}.csv"
    out = []
    seen = set()
    for line in source.read_text().splitlines(keepends=True):
        key = line.split(",", 1)[0]
        if key in rows:
            fields = next(csv.reader([line]))
            fields[1] = str(rows[key])
            buf = []
            w = csv.writer(_Collect(buf), lineterminator="\n")
            w.writerow(fields)
            line = buf[0]
            seen.add(key)
        out.append(line)
    missing = set(rows) - seen
    assert not missing, f"{source} has no rows {sorted(missing)}"
    path = pathlib.Path(directory) / f"{name}.csv"
    path.write_text("".join(out))
    return path


class _Collect:
    def __init__(self, buf):
        self.buf = buf

    def write(self, s):
        self.buf.append(s)


def assert_float64_array(a, shape):
    assert isinstance(a, np.ndarray), type(a)
    assert a.dtype == np.float64, a.dtype
    assert a.flags["C_CONTIGUOUS"]
    assert a.shape == shape, (a.shape, shape)


def write_angle_csv(path, angles_deg):
    """The hysteresis_trace input: one angle_deg column, repr() numbers (round-trip exact)."""
    with open(path, "w") as f:
        f.write("angle_deg\n")
        for a in angles_deg:
            f.write(repr(float(a)) + "\n")
    return path
