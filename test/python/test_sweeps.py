"""run_sweep on a tiny sweep (2 runs of a short handwheel, 1 condition) against emusim_sweep's
sweep.csv on the same sweep file; read_sweep and as_frame."""
import os

import numpy as np
import pytest

import emusim
from conftest import SHORT_HANDWHEEL, csv_columns, read_csv, run_tool, shipped_task_copy


def tiny_sweep(directory):
    shipped_task_copy("handwheel", directory, **SHORT_HANDWHEEL)
    path = directory / "tiny_sweep.csv"
    path.write_text("parameter,value,unit,source\n"
                    "task,handwheel.csv,-,the shipped handwheel with a 1 s turn and 0.5 s held\n"
                    "conditions,rigid_suited,-,one condition keeps it short\n"
                    "grid:wheel_mass,2 4,kg,two runs\n")
    return path


@pytest.fixture(scope="module")
def both(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("sweep")
    sweep = tiny_sweep(tmp)
    run_tool("emusim_sweep", "--sweep", sweep, "--output", tmp / "cli", "--jobs", "2")
    table = emusim.run_sweep(str(sweep), str(tmp / "py"), jobs=2)
    return tmp, table


def test_table_equals_the_tools_sweep_csv(both):
    tmp, table = both
    header, rows = read_csv(tmp / "cli" / "sweep.csv")
    assert isinstance(table, np.ndarray) and table.dtype.names is not None
    assert list(table.dtype.names) == header
    assert len(table) == len(rows) == 2 * 31      # 2 runs x 31 coordinates
    numeric = set()
    for record, row in zip(table, rows):
        for name, cell in zip(header, row):
            value = record[name]
            if table.dtype[name] == np.float64:
                numeric.add(name)
                assert float(value) == float(cell), (name, cell)
            else:
                assert table.dtype[name].kind == "U", (name, table.dtype[name])
                assert str(value) == cell, (name, cell)
    assert {"wheel_mass", "work_J", "suit_work_J", "max_torque_Nm"} <= numeric
    assert {"run_id", "condition", "status", "coordinate"}.isdisjoint(numeric)
    assert set(table["status"]) == {"ok"}
    assert sorted(set(table["wheel_mass"])) == [2.0, 4.0]
    # The wheel's mass matters (the runs are not one run twice).
    elbow = table[table["coordinate"] == "r_elbow_flexion"]
    assert elbow["work_J"][0] != elbow["work_J"][1]


def test_the_folder_is_the_tools(both):
    tmp, _ = both
    # The same sweep.csv text, and the same manifest (paths differ, so not every file).
    assert (tmp / "py" / "sweep.csv").read_text() == (tmp / "cli" / "sweep.csv").read_text()
    assert (tmp / "py" / "manifest.csv").read_text() == (tmp / "cli" / "manifest.csv").read_text()
    for run in ("r0000", "r0001"):
        assert (tmp / "py" / "runs" / run / "DONE").exists()
        assert (tmp / "py" / "runs" / run / "summary.csv").read_text() == \
            (tmp / "cli" / "runs" / run / "summary.csv").read_text()


def test_read_sweep_and_frames(both):
    tmp, table = both
    again = emusim.read_sweep(str(tmp / "cli"))
    assert again.dtype == table.dtype
    assert again.tolist() == table.tolist()
    frame = emusim.read_sweep(str(tmp / "py"), as_frame=True)
    import pandas
    assert isinstance(frame, pandas.DataFrame)
    assert list(frame.columns) == list(table.dtype.names)
    assert frame["work_J"].dtype == np.float64
    assert frame["work_J"].tolist() == table["work_J"].tolist()
    assert frame["coordinate"].tolist() == table["coordinate"].tolist()


def test_a_finished_sweep_is_resumed_not_redone(both):
    tmp, table = both
    sweep = tmp / "tiny_sweep.csv"
    stamps = {run: os.stat(tmp / "py" / "runs" / run / "DONE").st_mtime_ns for run in ("r0000", "r0001")}
    frame = emusim.run_sweep(str(sweep), str(tmp / "py"), as_frame=True)
    assert frame["work_J"].tolist() == table["work_J"].tolist()
    assert {run: os.stat(tmp / "py" / "runs" / run / "DONE").st_mtime_ns for run in stamps} == stamps
