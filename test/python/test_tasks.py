"""run_task against emusim_task --no-figures on the same task: the shipped handwheel with two rows
changed, by run_task's keyword overrides on the Python side and in a copy of the task file for the
tool. Equal results also prove the overrides reach the task (the shipped rows give a 44 s run)."""
import math

import numpy as np
import pytest

import emusim
from conftest import (SHORT_HANDWHEEL, assert_float64_array, csv_columns, floats, read_csv,
                      read_storage, run_tool, shipped_task_copy)

CONDITIONS = ["rigid_unsuited", "rigid_suited"]


@pytest.fixture(scope="module")
def both(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("handwheel")
    task = shipped_task_copy("handwheel", tmp, **SHORT_HANDWHEEL)
    run_tool("emusim_task", "--task", task, "--output", tmp / "cli", "--conditions", ",".join(CONDITIONS),
             "--no-figures")
    results = emusim.run_task("handwheel", conditions=CONDITIONS,
                              turn_duration=1.0, settle_duration="0.5")
    return tmp / "cli", results


def test_conditions_and_names(both):
    cli, results = both
    assert isinstance(results, dict)
    assert list(results) == CONDITIONS
    for name, r in results.items():
        assert r.condition == name
        assert r.task == "handwheel"


def test_time_and_joint_torques_equal_the_sto(both):
    cli, results = both
    for name, r in results.items():
        _, columns, data = read_storage(cli / name / "inverse_dynamics.sto")
        assert columns[0] == "time"
        assert [c[: -len("_moment")] for c in columns[1:]] == r.coordinates
        assert r.time_s.tolist() == data[:, 0].tolist()
        # The turn (1 s) and the hold (0.5 s) of the overrides, recorded every 0.01 s.
        assert r.time_s[-1] == pytest.approx(1.5, abs=1e-12)
        assert r.joint_torque_Nm.tolist() == data[:, 1:].tolist()


def test_work_equals_summary_csv(both):
    cli, results = both
    header, rows = read_csv(cli / "summary.csv")
    columns = ["work_J", "active_work_J", "passive_work_J", "suit_work_J", "positive_work_J",
               "negative_work_J"]
    checked = 0
    for row in rows:
        cells = dict(zip(header, row))
        r = results[cells["condition"]]
        w = r.work[cells["coordinate"]]
        for c in columns:
            assert w[c] == float(cells[c]), (cells["condition"], cells["coordinate"], c)
        checked += 1
    assert checked == sum(len(r.coordinates) for r in results.values())
    for r in results.values():
        assert set(r.work) == set(r.coordinates)
        assert set(next(iter(r.work.values()))) >= set(columns) | {"signed_work_J"}
        total = sum(w["work_J"] for w in r.work.values())
        # Summed in another order than the module's: a few ulp of the total.
        assert r.total_work_J == pytest.approx(total, rel=1e-12, abs=1e-15)
        assert r.total_work_J > 1.0   # the turn takes work: a run that did nothing fails here


def test_checks_energy_and_drive_equal_checks_csv(both):
    cli, results = both
    header, rows = read_csv(cli / "checks.csv")
    for row in rows:
        cells = dict(zip(header, row))
        r = results[cells["condition"]]
        assert r.valid is (cells["verdict"] == "valid")
        assert r.drive["name"] == cells["drive"]
        assert r.drive["unit"] == cells["drive_unit"]
        assert r.drive["final"] == float(cells["drive_final"])
        assert r.drive["target"] == float(cells["drive_target"])
        assert r.drive["target"] == pytest.approx(math.pi / 2)   # the quarter turn
        for key in ("joint_energy_net_J", "kinetic_energy_change_J", "suit_work_J",
                    "environment_work_J", "energy_residual_J"):
            assert r.energy[key] == float(cells[key]), key
        assert r.replay_max_angle_error_deg == -1.0 == float(cells["replay_max_angle_error_deg"])
        # The checks are checks.csv's tolerance_* columns: each value is the cell of its name
        # (abs_X: |X|), each tolerance the tolerance_ cell, passed is value <= tolerance.
        tolerated = [h[len("tolerance_"):] for h in header if h.startswith("tolerance_")]
        assert sorted(r.checks) == sorted(tolerated)
        for name, check in r.checks.items():
            assert set(check) == {"value", "tolerance", "passed"}, name
            value = float(cells[name]) if name in cells else abs(float(cells[name[len("abs_"):]]))
            assert check["value"] == value, name
            assert check["tolerance"] == float(cells["tolerance_" + name]), name
            assert check["passed"] is (check["value"] <= check["tolerance"]), name
        assert r.valid is all(c["passed"] for c in r.checks.values())


def test_series_equal_the_condition_files(both):
    cli, results = both
    for name, r in results.items():
        n, c = len(r.time_s), len(r.coordinates)
        _, columns, mot = read_storage(cli / name / "coordinates.mot")
        assert columns[1:] == r.coordinates
        # The .mot holds degrees (17 digits): radians -> degrees is one rounding, 1e-12 deg is
        # thousands of ulp at 100 deg and nothing a simulation change could hide in.
        np.testing.assert_allclose(np.degrees(r.q_rad), mot[:, 1:], rtol=0, atol=1e-12)
        work = csv_columns(cli / name / "cumulative_work.csv")
        for j, coordinate in enumerate(r.coordinates):
            assert r.cumulative_work_J[:, j].tolist() == floats(work[coordinate + "_work_J"]).tolist()
        assert r.cumulative_work_J[-1].tolist() == [r.work[k]["work_J"] for k in r.coordinates]
        points = csv_columns(cli / name / "stick_points.csv")
        assert len(r.point_names) > 5
        for p, point in enumerate(r.point_names):
            for axis, a in zip("xyz", range(3)):
                assert r.points_m[:, p, a].tolist() == floats(points[f"{point}_{axis}_m"]).tolist()
        assert r.drive_progress.shape == (n,)
        # The drive per frame, in the drive's unit: from 0 to the final value of checks.csv.
        assert r.drive_progress[0] == 0.0 and r.drive_progress[-1] == r.drive["final"]


def test_suit_series_equal_suit_joints_csv(both):
    cli, results = both
    r = results["rigid_suited"]
    suit = csv_columns(cli / "rigid_suited" / "suit_joints.csv")
    assert len(r.suit_joints) == 8   # shoulders, elbows, knees, ankles: models/emu/suit.csv
    for j, joint in enumerate(r.suit_joints):
        assert r.suit_hysteresis_torque_Nm[:, j].tolist() == floats(suit[f"{joint}_hysteresis_torque_Nm"]).tolist()
        assert r.suit_damping_torque_Nm[:, j].tolist() == floats(suit[f"{joint}_damping_torque_Nm"]).tolist()
        assert r.suit_joint_work_J[:, j].tolist() == floats(suit[f"{joint}_suit_work_J"]).tolist()
        # suit_joints.csv has degrees: one rounding (see the .mot above).
        np.testing.assert_allclose(np.degrees(r.suit_angle_rad[:, j]), floats(suit[f"{joint}_suit_angle_deg"]),
                                   rtol=0, atol=1e-12)
    assert results["rigid_unsuited"].suit_joints == []


def test_shapes_and_dtypes(both):
    _, results = both
    for name, r in results.items():
        n, c = len(r.time_s), len(r.coordinates)
        assert n == 151 and c == 31
        assert_float64_array(r.time_s, (n,))
        for field in ("q_rad", "u_rad_per_s", "udot_rad_per_s2", "joint_torque_Nm", "passive_torque_Nm",
                      "active_torque_Nm", "suit_torque_Nm", "cumulative_work_J"):
            assert_float64_array(getattr(r, field), (n, c))
        j = len(r.suit_joints)
        assert j == (8 if name.endswith("_suited") else 0)
        for field in ("suit_angle_rad", "suit_hysteresis_torque_Nm", "suit_damping_torque_Nm",
                      "suit_joint_work_J"):
            assert_float64_array(getattr(r, field), (n, j))
        assert_float64_array(r.drive_progress, (n,))
        assert_float64_array(r.points_m, (n, len(r.point_names), 3))
        assert isinstance(r.total_work_J, float)
        assert isinstance(r.valid, bool)
    # The unsuited run has no suit torque; the suited one has.
    assert not results["rigid_unsuited"].suit_torque_Nm.any()
    assert np.abs(results["rigid_suited"].suit_torque_Nm).max() > 1.0


def test_net_torque_is_active_plus_passive(both):
    _, results = both
    for r in results.values():
        # active = net - passive per frame, done in double by the module: one rounding.
        np.testing.assert_allclose(r.active_torque_Nm + r.passive_torque_Nm, r.joint_torque_Nm,
                                   rtol=1e-12, atol=1e-12)


def test_interval_override(tmp_path):
    """interval_s is --interval: the same short task recorded every 0.005 s."""
    task = shipped_task_copy("handwheel", tmp_path, **SHORT_HANDWHEEL)
    run_tool("emusim_task", "--task", task, "--output", tmp_path / "cli", "--conditions", "rigid_suited",
             "--interval", "0.005", "--no-figures")
    r = emusim.run_task(str(task), conditions=["rigid_suited"], interval_s=0.005)["rigid_suited"]
    _, _, data = read_storage(tmp_path / "cli" / "rigid_suited" / "inverse_dynamics.sto")
    assert len(r.time_s) == 301
    assert r.time_s.tolist() == data[:, 0].tolist()
    assert r.joint_torque_Nm.tolist() == data[:, 1:].tolist()
    assert r.task == "handwheel"


def test_a_task_files_own_conditions_by_default(tmp_path):
    task = shipped_task_copy("handwheel", tmp_path, conditions="rigid_suited", **SHORT_HANDWHEEL)
    results = emusim.run_task(str(task))
    assert list(results) == ["rigid_suited"]


@pytest.mark.parametrize("options,kwargs", [
    (["--replay"], {"replay": True}),
    (["--thesis-start"], {"thesis_start": True}),
    (["--split-minimises", "net"], {"split_minimises": "net"}),
    (["--strength", "shipped"], {"strength": "shipped"}),
])
def test_run_options_equal_the_tools(tmp_path, options, kwargs):
    """Each keyword is the emusim_task option of that name: the same torques and checks."""
    task = shipped_task_copy("handwheel", tmp_path, **SHORT_HANDWHEEL)
    run_tool("emusim_task", "--task", task, "--output", tmp_path / "cli", "--conditions", "rigid_suited",
             "--no-figures", *options)
    r = emusim.run_task(str(task), conditions=["rigid_suited"], **kwargs)["rigid_suited"]
    _, _, data = read_storage(tmp_path / "cli" / "rigid_suited" / "inverse_dynamics.sto")
    assert r.joint_torque_Nm.tolist() == data[:, 1:].tolist()
    header, rows = read_csv(tmp_path / "cli" / "checks.csv")
    cells = dict(zip(header, rows[0]))
    assert r.replay_max_angle_error_deg == float(cells["replay_max_angle_error_deg"])
    assert r.energy["energy_residual_J"] == float(cells["energy_residual_J"])
    if kwargs == {"replay": True}:
        # The round trip ran: its error is a small non-negative angle, not the -1 of "not run".
        assert 0.0 <= r.replay_max_angle_error_deg < 1.0
    else:
        # And the option changed the run (a keyword that did nothing would fail here).
        default = emusim.run_task(str(task), conditions=["rigid_suited"])["rigid_suited"]
        assert r.joint_torque_Nm.tolist() != default.joint_torque_Nm.tolist(), kwargs


def test_module_facts():
    assert emusim.__version__ == "0.1.0"
    from conftest import MODELS_DIR
    import os
    assert os.path.samefile(emusim.models_dir(), MODELS_DIR)
    assert emusim.shipped_tasks() == sorted(p.stem for p in (MODELS_DIR / "tasks").glob("*.csv"))


def test_one_condition_by_name(tmp_path):
    task = shipped_task_copy("handwheel", tmp_path, **SHORT_HANDWHEEL)
    as_list = emusim.run_task(str(task), conditions=["rigid_suited"])
    as_name = emusim.run_task(str(task), conditions="rigid_suited")
    assert list(as_name) == ["rigid_suited"]
    assert as_name["rigid_suited"].joint_torque_Nm.tolist() == as_list["rigid_suited"].joint_torque_Nm.tolist()
