"""run_sweep and read_sweep: a sweep's tidy table as a NumPy structured array or a DataFrame."""
import csv
import os

import numpy as np

from . import _emusim


def _number(text):
    try:
        return float(text)
    except ValueError:
        return None


def read_sweep(output, as_frame=False):
    """DIR/sweep.csv of a collected sweep: one row per run x condition x coordinate.

    Returns a NumPy structured array (a column whose every cell is a number, or empty, is float64
    with NaN for empty; any other column is text), or a pandas DataFrame with as_frame=True.
    Columns: run_id[,group,change], the varied parameters, then condition, status, error,
    coordinate and the work and torque columns (docs/sweep-files.md).
    """
    path = os.path.join(os.fspath(output), "sweep.csv")
    try:
        with open(path, newline="") as f:
            rows = [row for row in csv.reader(f) if row and not row[0].startswith("#")]
    except OSError as e:
        raise _emusim.Error(f"{path}: cannot be read ({e.strerror}); is {output} a collected sweep folder?") from None
    if not rows:
        raise _emusim.Error(f"{path}: empty; is {output} a collected sweep folder?")
    header, body = rows[0], rows[1:]
    for line, row in enumerate(body, start=2):
        if len(row) != len(header):
            raise _emusim.Error(f"{path}:{line}: {len(row)} fields, the header has {len(header)}")
    columns = list(zip(*body)) if body else [()] * len(header)
    dtype, values = [], []
    for name, cells in zip(header, columns):
        numbers = [_number(c) if c != "" else float("nan") for c in cells]
        if all(n is not None for n in numbers) and not all(c == "" for c in cells):
            dtype.append((name, "f8"))
            values.append(numbers)
        else:
            width = max([len(c) for c in cells] + [1])
            dtype.append((name, f"U{width}"))
            values.append(list(cells))
    table = np.array(list(zip(*values)) if body else [], dtype=dtype)
    if as_frame:
        try:
            import pandas
        except ImportError:
            raise ImportError("as_frame=True needs pandas (Debian: python3-pandas)") from None
        return pandas.DataFrame(table)
    return table


def run_sweep(sweep, output, *, jobs=None, as_frame=False):
    """Runs a sweep file as `emusim_sweep --sweep SWEEP --output OUTPUT` does (local engine) and
    returns OUTPUT/sweep.csv (read_sweep).

    sweep: a shipped sweep's name (models/sweeps) or a sweep-file path. OUTPUT is prepared, or
    resumed when an earlier call (or emusim_sweep) prepared it from the same sweep file: complete
    runs are kept, the rest are run. jobs: threads (default: all cores). Ctrl-C stops it; the runs
    not finished are left missing, and the next call does them.
    """
    _emusim._run_sweep(os.fspath(sweep), os.fspath(output), jobs)
    return read_sweep(output, as_frame=as_frame)
