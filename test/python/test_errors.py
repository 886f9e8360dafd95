"""Errors: a C++ error arrives as emusim.Error with the message the tool prints after 'error: '
for the same input; wrong Python arguments are ValueError."""
import re

import numpy as np
import pytest

import emusim
from conftest import (MODELS_DIR, SHORT_HANDWHEEL, read_storage, shipped_task_copy, tool_error,
                      write_angle_csv)


def as_argument(message, option):
    """A tool's usage error names its option and points at --help ("--task 'x' is neither ...
    (see --help)"); the Python call names its argument ("task 'x' is neither ..."). The rest of
    the message is the same."""
    if message.endswith(" (see --help)"):
        message = message[: -len(" (see --help)")]
    assert message.startswith(f"--{option} "), message
    return message[2:]


def without_source(message, path):
    """The tool names its input file ('FILE: ' or 'FILE:LINE: '); a Python array has none."""
    return re.sub("^" + re.escape(str(path)) + r"(:\d+)?: ", "", message)


def test_error_is_a_runtime_error():
    assert issubclass(emusim.Error, RuntimeError)


def test_unknown_task_name(tmp_path):
    want = tool_error("emusim_task", "--task", "no_such_task", "--output", tmp_path / "out")
    with pytest.raises(emusim.Error) as e:
        emusim.run_task("no_such_task")
    assert str(e.value) == as_argument(want, "task")
    assert "handwheel" in str(e.value)      # it lists the shipped tasks


def test_missing_task_file(tmp_path):
    path = tmp_path / "nonexistent.csv"
    want = tool_error("emusim_task", "--task", path, "--output", tmp_path / "out")
    with pytest.raises(emusim.Error) as e:
        emusim.run_task(str(path))
    assert str(e.value) == want


def test_unknown_condition(tmp_path):
    task = shipped_task_copy("handwheel", tmp_path, **SHORT_HANDWHEEL)
    want = tool_error("emusim_task", "--task", task, "--conditions", "no_such_condition",
                      "--output", tmp_path / "out")
    with pytest.raises(emusim.Error) as e:
        emusim.run_task(str(task), conditions=["no_such_condition"])
    assert str(e.value) == want


def test_unknown_override_parameter():
    """No tool takes an override (the tool's nearest input is a task-file row, whose message names
    the file's line): the error names the parameter and lists the task type's parameters."""
    with pytest.raises(emusim.Error) as e:
        emusim.run_task("handwheel", conditions=["rigid_suited"], no_such_parameter=1.0)
    message = str(e.value)
    assert "'no_such_parameter'" in message
    assert "turn_duration" in message and "settle_duration" in message


def test_override_out_of_bounds():
    with pytest.raises(emusim.Error) as e:
        emusim.run_task("handwheel", conditions=["rigid_suited"], turn_duration=0.0)
    assert "turn_duration" in str(e.value)


def test_unknown_sweep_name(tmp_path):
    want = tool_error("emusim_sweep", "--sweep", "no_such_sweep", "--output", tmp_path / "out")
    with pytest.raises(emusim.Error) as e:
        emusim.run_sweep("no_such_sweep", str(tmp_path / "py"))
    assert str(e.value) == as_argument(want, "sweep")
    assert not (tmp_path / "py").exists()


def test_unknown_joint(tmp_path):
    write_angle_csv(tmp_path / "in.csv", [0.0, 10.0])
    want = tool_error("hysteresis_trace", "--joint", "wrist", "--input", tmp_path / "in.csv",
                      "--output", tmp_path / "out.csv")
    with pytest.raises(emusim.Error) as e:
        emusim.SuitJointModel.from_major_loop("wrist")
    assert str(e.value) == want


def test_missing_files(tmp_path):
    path = tmp_path / "nonexistent.csv"
    write_angle_csv(tmp_path / "in.csv", [0.0, 10.0])
    want = tool_error("hysteresis_trace", "--reversal-curves", path, "--input", tmp_path / "in.csv",
                      "--output", tmp_path / "out.csv")
    with pytest.raises(emusim.Error) as e:
        emusim.SuitJointModel.from_reversal_curves(str(path))
    assert str(e.value) == want
    want = tool_error("identify_suit_joint", "--data", path, "--output", tmp_path / "ident")
    with pytest.raises(emusim.Error) as e:
        emusim.read_dynamometer_recording(str(path))
    assert str(e.value) == want


def test_nan_angle_in_a_trace(tmp_path):
    """The tool refuses the NaN in its file; the Python call refuses it in the array. No tool has
    the same input (a file names its line), so the message is checked for what it must name."""
    write_angle_csv(tmp_path / "in.csv", [0.0, float("nan")])
    want = tool_error("hysteresis_trace", "--joint", "elbow", "--input", tmp_path / "in.csv",
                      "--output", tmp_path / "out.csv")
    assert "not finite" in want
    m = emusim.SuitJointModel.from_major_loop("elbow")
    for kwargs in ({"angle_deg": np.array([0.0, np.nan])}, {"angle_rad": np.array([0.0, np.nan])}):
        with pytest.raises(emusim.Error) as e:
            m.trace(**kwargs)
        assert "finite" in str(e.value) or "nan" in str(e.value).lower(), str(e.value)
    with pytest.raises(emusim.Error):
        m.advance(m.history(), float("nan"))


def reach(frames=60):
    _, names, data = read_storage(MODELS_DIR / "samples" / "reach_cycles_synthetic.mot")
    return data[:frames, 0].copy(), names[1:], np.radians(data[:frames, 1:])


def test_nan_angle_in_inverse_dynamics():
    time_s, coordinates, angle_rad = reach()
    angle_rad[4, 2] = np.nan
    with pytest.raises(emusim.Error) as e:
        emusim.inverse_dynamics(time_s, coordinates, angle_rad=angle_rad)
    assert "finite" in str(e.value) or "nan" in str(e.value).lower(), str(e.value)
    assert coordinates[2] in str(e.value)


def test_missing_coordinate(tmp_path):
    time_s, coordinates, angle_rad = reach()
    drop = coordinates.index("r_elbow_flexion")
    kept = coordinates[:drop] + coordinates[drop + 1:]
    path = tmp_path / "missing.csv"
    with open(path, "w") as f:
        f.write(",".join(["time"] + kept) + "\n")
        for t, row in zip(time_s, np.delete(angle_rad, drop, axis=1)):
            f.write(",".join(repr(float(v)) for v in [t, *row]) + "\n")
    want = without_source(tool_error("inverse_dynamics", "--urdf", MODELS_DIR / "astronaut" / "astronaut.urdf",
                                     "--kinematics", path, "--output", tmp_path / "out.sto"), path)
    assert "'r_elbow_flexion'" in want
    with pytest.raises(emusim.Error) as e:
        emusim.inverse_dynamics(time_s, kept, angle_rad=np.delete(angle_rad, drop, axis=1).copy())
    assert str(e.value).endswith(want), str(e.value)


def test_value_errors():
    m = emusim.SuitJointModel.from_major_loop("elbow")
    a = np.array([0.0, 10.0, 20.0])
    with pytest.raises(ValueError):
        m.trace(angle_deg=a, angle_rad=np.radians(a))            # both
    with pytest.raises(ValueError):
        m.trace()                                                # neither
    with pytest.raises(ValueError):
        m.trace(angle_deg=np.zeros((3, 2)))                      # not one angle series
    with pytest.raises(ValueError):
        m.trace(angle_deg=a, branch="sideways")
    with pytest.raises(ValueError):
        m.history(branch="sideways")

    time_s, coordinates, angle_rad = reach(20)
    with pytest.raises(ValueError):
        emusim.inverse_dynamics(time_s, coordinates, angle_rad=angle_rad, angle_deg=np.degrees(angle_rad))
    with pytest.raises(ValueError):
        emusim.inverse_dynamics(time_s, coordinates)

    rec = {"time_s": np.arange(5.0), "angle_deg": np.arange(5.0), "torque_Nm": np.arange(4.0)}
    with pytest.raises(ValueError):
        emusim.identify_suit_joint(rec["time_s"], rec["angle_deg"], rec["torque_Nm"])


@pytest.mark.parametrize("case", ["columns", "frames", "one-dimensional"])
def test_inverse_dynamics_shape_mismatch_is_a_value_error(case):
    # Was a RuntimeError from pybind11 formatting the message (BUGS-py.md 1, fixed in 55f97d8).
    time_s, coordinates, angle_rad = reach(20)
    args = {"columns": (time_s, coordinates, angle_rad[:, :-1].copy()),
            "frames": (time_s[:-1].copy(), coordinates, angle_rad),
            "one-dimensional": (time_s, coordinates, angle_rad[:, 0].copy())}[case]
    with pytest.raises(ValueError) as e:
        emusim.inverse_dynamics(args[0], args[1], angle_rad=args[2])
    assert "shape" in str(e.value) or "dimension" in str(e.value), str(e.value)


def test_inverse_dynamics_column_errors():
    time_s, coordinates, angle_rad = reach(20)
    with pytest.raises(emusim.Error) as e:
        emusim.inverse_dynamics(time_s, coordinates[:-1] + [coordinates[0]], angle_rad=angle_rad)
    assert f"'{coordinates[0]}' appears twice" in str(e.value)
    with pytest.raises(emusim.Error) as e:
        emusim.inverse_dynamics(time_s, coordinates[:-1] + ["no_such_coordinate"], angle_rad=angle_rad)
    assert "'no_such_coordinate' matches no coordinate" in str(e.value)
    with pytest.raises(ValueError):
        emusim.inverse_dynamics(time_s, coordinates, angle_rad=angle_rad, feet="left")
