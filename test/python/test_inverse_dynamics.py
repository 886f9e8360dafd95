"""inverse_dynamics on arrays against the inverse_dynamics tool on a file holding the same numbers:
the first 200 frames of models/samples/reach_cycles_synthetic.mot, in radians, as a CSV of repr()
numbers (so the tool reads exactly the doubles the Python call gets)."""
import numpy as np
import pytest

import emusim
from conftest import MODELS_DIR, assert_float64_array, csv_columns, read_csv, read_storage, run_tool

FRAMES = 200
URDF = MODELS_DIR / "astronaut" / "astronaut.urdf"


@pytest.fixture(scope="module")
def motion(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("reach")
    header, names, data = read_storage(MODELS_DIR / "samples" / "reach_cycles_synthetic.mot")
    assert "inDegrees=yes" in header
    time_s = data[:FRAMES, 0].copy()
    angle_rad = np.radians(data[:FRAMES, 1:])
    coordinates = names[1:]
    path = tmp / "reach.csv"
    with open(path, "w") as f:
        f.write(",".join(["time"] + coordinates) + "\n")
        for t, row in zip(time_s, angle_rad):
            f.write(",".join([repr(float(t))] + [repr(float(v)) for v in row]) + "\n")
    return tmp, path, time_s, coordinates, angle_rad


def run_cli(tmp, kinematics, name, *options):
    out = tmp / f"{name}.sto"
    run_tool("inverse_dynamics", "--urdf", URDF, "--kinematics", kinematics, "--output", out, *options)
    return out


def moments_by_name(columns, data, suffix):
    return {c[: -len(suffix)]: data[:, i] for i, c in enumerate(columns)
            if c.endswith(suffix) and not (suffix == "_moment" and c.endswith("_suit_moment"))}


def test_suited_equals_the_tool(motion):
    tmp, path, time_s, coordinates, angle_rad = motion
    sto = run_cli(tmp, path, "suited", "--suit")
    _, columns, data = read_storage(sto)
    res = emusim.inverse_dynamics(time_s, coordinates, angle_rad=angle_rad, suit=True)
    n, c = FRAMES, len(coordinates)
    assert sorted(res.coordinates) == sorted(coordinates)
    assert_float64_array(res.time_s, (FRAMES,))
    assert res.time_s.tolist() == data[:, 0].tolist() == time_s.tolist()
    assert_float64_array(res.moment, (n, c))
    assert_float64_array(res.moment_unsuited, (n, c))
    assert_float64_array(res.passive, (n, c))
    moment = moments_by_name(columns, data, "_moment")
    assert list(moment) == res.coordinates        # the tool's columns are in model order too
    for j, coordinate in enumerate(res.coordinates):
        assert res.moment[:, j].tolist() == moment[coordinate].tolist(), coordinate
    suit_joint_coordinates = list(moments_by_name(columns, data, "_suit_moment"))
    assert len(suit_joint_coordinates) == 8
    for key, suffix in (("suit_moment_Nm", "_suit_moment"), ("suit_power_W", "_suit_power"),
                        ("suit_work_J", "_suit_work")):
        got = getattr(res, key)
        want = moments_by_name(columns, data, suffix)
        assert sorted(got) == sorted(want), key
        for coordinate, series in want.items():
            assert_float64_array(got[coordinate], (n,))
            assert got[coordinate].tolist() == series.tolist(), (key, coordinate)
    # The suit costs something: suited and unsuited differ at the elbow (a test that can fail).
    j = res.coordinates.index("r_elbow_flexion")
    assert np.abs(res.moment[:, j] - res.moment_unsuited[:, j]).max() > 1.0
    assert isinstance(res.max_loop_closure_error, float)
    assert 0.0 <= res.max_loop_closure_error < 1e-9   # both feet fixed, a closed-loop motion


def test_suit_cost_equals_the_tools_summary(motion):
    tmp, path, time_s, coordinates, angle_rad = motion
    sto = run_cli(tmp, path, "cost", "--suit")
    header, rows = read_csv(tmp / "cost_suit_cost.csv")
    res = emusim.inverse_dynamics(time_s, coordinates, angle_rad=angle_rad, suit=True)
    cost = res.suit_cost
    assert isinstance(cost, np.ndarray) and cost.dtype.names is not None
    assert list(cost.dtype.names) == header
    assert len(cost) == len(rows) == len(coordinates) + 1
    assert cost["coordinate"][-1] == "total"
    for record, row in zip(cost, rows):
        assert str(record["coordinate"]) == row[0]
        for name, cell in zip(header[1:], row[1:]):
            assert cost.dtype[name] == np.float64
            assert float(record[name]) == float(cell), (row[0], name)


def test_unsuited_equals_the_tool_and_the_suited_runs_unsuited_part(motion):
    tmp, path, time_s, coordinates, angle_rad = motion
    _, columns, data = read_storage(run_cli(tmp, path, "plain"))
    plain = emusim.inverse_dynamics(time_s, coordinates, angle_rad=angle_rad, suit=False)
    moment = moments_by_name(columns, data, "_moment")
    for j, coordinate in enumerate(plain.coordinates):
        assert plain.moment[:, j].tolist() == moment[coordinate].tolist(), coordinate
    assert plain.moment_unsuited is None
    assert plain.suit_moment_Nm == {} or plain.suit_moment_Nm is None
    suited = emusim.inverse_dynamics(time_s, coordinates, angle_rad=angle_rad, suit=True)
    # The suited call's unsuited moments are the plain run's (the same solver on the same motion).
    assert suited.moment_unsuited.tolist() == plain.moment.tolist()


@pytest.mark.parametrize("options,kwargs", [
    (["--feet", "right"], {"feet": "right"}),
    (["--passive"], {"passive": True}),
    (["--gravity", "0,-1.62,0"], {"gravity_m_per_s2": (0.0, -1.62, 0.0)}),
])
def test_options_equal_the_tools(motion, options, kwargs):
    tmp, path, time_s, coordinates, angle_rad = motion
    name = "opt_" + "_".join(o.strip("-").replace(",", "_") for o in options)
    _, columns, data = read_storage(run_cli(tmp, path, name, *options))
    res = emusim.inverse_dynamics(time_s, coordinates, angle_rad=angle_rad, suit=False, **kwargs)
    moment = moments_by_name(columns, data, "_moment")
    for j, coordinate in enumerate(res.coordinates):
        assert res.moment[:, j].tolist() == moment[coordinate].tolist(), (options, coordinate)
    default = emusim.inverse_dynamics(time_s, coordinates, angle_rad=angle_rad, suit=False)
    assert res.moment.tolist() != default.moment.tolist(), f"{options} changed nothing"


def test_degrees_are_radians(motion):
    tmp, path, time_s, coordinates, angle_rad = motion
    rad = emusim.inverse_dynamics(time_s, coordinates, angle_rad=angle_rad, suit=True)
    deg = emusim.inverse_dynamics(time_s, coordinates, angle_deg=np.degrees(angle_rad), suit=True)
    # deg -> rad moves each angle by an ulp or so; the spline's accelerations amplify that by
    # about 1/dt^2 = 1e4: 1e-6 N m is a thousand times that and far below any modelling change.
    np.testing.assert_allclose(deg.moment, rad.moment, rtol=0, atol=1e-6)


def test_columns_are_matched_by_name(motion):
    """Columns are matched by name: the same motion given in reversed column order gives the same
    moments in model order."""
    tmp, path, time_s, coordinates, angle_rad = motion
    ref = emusim.inverse_dynamics(time_s, coordinates, angle_rad=angle_rad, suit=False)
    rev = emusim.inverse_dynamics(time_s, coordinates[::-1], angle_rad=angle_rad[:, ::-1].copy(), suit=False)
    assert rev.coordinates == ref.coordinates
    assert rev.moment.tolist() == ref.moment.tolist()
