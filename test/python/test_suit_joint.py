"""The suit-joint model from Python against hysteresis_trace and identify_suit_joint on the same
inputs, and the Preisach properties (return-point memory, wiping-out) through the history API."""
import copy

import numpy as np
import pytest

import emusim
from conftest import (MODELS_DIR, assert_float64_array, csv_columns, floats, run_tool, write_angle_csv)

JOINTS = ["elbow", "shoulder", "knee", "ankle"]


def programme(model, fractions, points_per_leg=25):
    """Angles (deg) along straight legs between the given fractions of the model's range."""
    lo, hi = model.min_angle_deg, model.max_angle_deg
    legs = [np.linspace(a, b, points_per_leg, endpoint=False) for a, b in zip(fractions[:-1], fractions[1:])]
    f = np.concatenate(legs + [np.array([fractions[-1]])])
    return lo + f * (hi - lo)


# A major loop, minor loops inside it, and a minor loop inside a minor loop.
FRACTIONS = [0.0, 1.0, 0.3, 0.7, 0.45, 0.6, 0.3, 0.8, 0.1, 0.5]


@pytest.mark.parametrize("branch", ["ascending", "descending"])
@pytest.mark.parametrize("joint", JOINTS)
def test_trace_equals_hysteresis_trace(tmp_path, joint, branch):
    m = emusim.SuitJointModel.from_major_loop(joint)
    angles = programme(m, FRACTIONS if branch == "ascending" else [1 - f for f in FRACTIONS])
    write_angle_csv(tmp_path / "in.csv", angles)
    run_tool("hysteresis_trace", "--joint", joint, "--input", tmp_path / "in.csv",
             "--output", tmp_path / "out.csv", "--initial", branch)
    cli = csv_columns(tmp_path / "out.csv")
    assert floats(cli["angle_deg"]).tolist() == angles.tolist()
    torques = m.trace(angle_deg=angles, branch=branch)
    assert_float64_array(torques, angles.shape)
    # The CSV holds shortest round-trip doubles: the same computation gives the same bits.
    assert torques.tolist() == floats(cli["torque_Nm"]).tolist()


def test_trace_of_a_loop_file_path_equals_the_tool(tmp_path):
    path = MODELS_DIR / "emu" / "elbow.csv"
    m = emusim.SuitJointModel.from_major_loop(str(path))
    angles = programme(m, FRACTIONS)
    write_angle_csv(tmp_path / "in.csv", angles)
    run_tool("hysteresis_trace", "--joint", path, "--input", tmp_path / "in.csv", "--output", tmp_path / "out.csv")
    assert m.trace(angle_deg=angles).tolist() == floats(csv_columns(tmp_path / "out.csv")["torque_Nm"]).tolist()


def test_trace_in_radians_is_the_trace_in_degrees():
    m = emusim.SuitJointModel.from_major_loop("elbow")
    angles = programme(m, FRACTIONS)
    in_deg = m.trace(angle_deg=angles)
    in_rad = m.trace(angle_rad=np.radians(angles))
    assert_float64_array(in_rad, angles.shape)
    # deg -> rad -> deg moves an angle by at most a few ulp (1e-14 deg at 115 deg); the loop's
    # slope is below 1 N m/deg, so 1e-9 N m is far above that and far below any model change.
    np.testing.assert_allclose(in_rad, in_deg, rtol=0, atol=1e-9)


def test_everett_equals_the_tools_surface(tmp_path):
    m = emusim.SuitJointModel.from_major_loop("elbow")
    run_tool("hysteresis_trace", "--joint", "elbow", "--everett", "10", "--output", tmp_path / "e.csv")
    cli = csv_columns(tmp_path / "e.csv")
    alpha, beta, everett = floats(cli["alpha_deg"]), floats(cli["beta_deg"]), floats(cli["everett_Nm"])
    assert len(everett) > 50
    got = [m.everett_Nm(a, b) for a, b in zip(alpha, beta)]
    assert all(isinstance(g, float) for g in got)
    assert got == everett.tolist()


def test_range_and_types():
    m = emusim.SuitJointModel.from_major_loop("elbow")
    assert isinstance(m.min_angle_deg, float) and isinstance(m.max_angle_deg, float)
    assert m.min_angle_deg < m.max_angle_deg


def test_return_point_memory():
    """A closed minor loop leaves no trace: back at its start the torque is the same double, and
    the path on from there is the one without the loop."""
    m = emusim.SuitJointModel.from_major_loop("elbow")
    lo, hi = m.min_angle_deg, m.max_angle_deg
    at = lambda f: lo + f * (hi - lo)
    h = m.history(branch="ascending")
    for f in np.linspace(0, 1, 11):
        m.advance(h, at(f))
    for f in np.linspace(1, 0.4, 7):          # down to 0.4 of the range: a reversal at the top
        m.advance(h, at(f))
    before = h.copy()
    torque_before = m.torque_Nm(h, at(0.4))
    for f in [0.5, 0.6, 0.7, 0.6, 0.5]:        # the minor loop: up to 0.7, back down
        m.advance(h, at(f))
    torque_after = m.advance(h, at(0.4))
    assert torque_after == torque_before
    # Just past the loop's start its two turning points are wiped: the memory is the one before.
    below = at(0.35)
    assert m.advance(h, below) == m.advance(before, below)
    assert h.turning_points_deg.tolist() == before.turning_points_deg.tolist()
    assert h.turning_torques_Nm.tolist() == before.turning_torques_Nm.tolist()
    assert h == before
    onward = [at(f) for f in np.linspace(0.35, 0.1, 7)]
    assert m.trace(angle_deg=np.array(onward), history=h).tolist() == \
        m.trace(angle_deg=np.array(onward), history=before).tolist()
    # And the memory matters (the test could fail): at 0.5 on the way down from 0.7 the torque
    # is not the one on the way up from 0.35.
    inside = h.copy()
    m.advance(inside, at(0.7))
    assert m.torque_Nm(inside, at(0.5)) != m.torque_Nm(before, at(0.5))


def test_wiping_out():
    """Going past an earlier maximum wipes that maximum and the minimum after it from the memory:
    the state is the one of a history that never made them."""
    m = emusim.SuitJointModel.from_major_loop("shoulder")
    lo, hi = m.min_angle_deg, m.max_angle_deg
    at = lambda f: lo + f * (hi - lo)
    with_loop = m.history(branch="ascending")
    without = m.history(branch="ascending")
    for f in [0.9, 0.2, 0.6, 0.4]:             # turning points at 0.9, 0.2, 0.6, then at 0.4
        m.advance(with_loop, at(f))
    for f in [0.9, 0.2]:
        m.advance(without, at(f))
    assert len(with_loop) > len(without)
    t_with = m.advance(with_loop, at(0.75))    # past the 0.6 maximum: 0.6 and 0.4 are wiped
    t_without = m.advance(without, at(0.75))
    assert t_with == t_without
    assert with_loop.turning_points_deg.tolist() == without.turning_points_deg.tolist()
    assert with_loop == without


def test_history_api_shapes_and_copies():
    m = emusim.SuitJointModel.from_major_loop("knee")
    h = m.history(branch="descending")
    assert isinstance(h.rising, bool) and h.rising is False
    assert isinstance(h.input_deg, float)
    assert isinstance(h.capacity, int) and h.capacity > 0
    mid = 0.5 * (m.min_angle_deg + m.max_angle_deg)
    for a in [mid, m.max_angle_deg - 1, mid - 5, mid + 5]:
        m.advance(h, a)
    k = len(h)
    assert k == len(h.turning_points_deg) and k >= 2
    assert_float64_array(h.turning_points_deg, (k,))
    assert_float64_array(h.turning_torques_Nm, (k,))
    # The history keeps radians: input_deg is deg -> rad -> deg, an ulp or two off.
    assert h.input_deg == pytest.approx(mid + 5, abs=1e-12) and h.rising is True

    for c in (h.copy(), copy.copy(h)):
        assert c == h and c is not h
        m.advance(c, m.min_angle_deg)          # moving the copy leaves the original where it was
        assert c != h
        assert h.input_deg == pytest.approx(mid + 5, abs=1e-12) and len(h) == k

    # torque_Nm only looks; trace(history=h) starts from a copy.
    snapshot = h.copy()
    m.torque_Nm(h, m.min_angle_deg)
    assert h == snapshot
    angles = np.linspace(mid + 5, m.min_angle_deg, 20)
    traced = m.trace(angle_deg=angles, history=h)
    assert h == snapshot
    stepped = h.copy()
    assert traced.tolist() == [m.advance(stepped, a) for a in angles]

    # The returned arrays are copies too: writing one changes nothing in the history.
    points = h.turning_points_deg
    points[:] = 0.0
    assert h.turning_points_deg.tolist() == snapshot.turning_points_deg.tolist()


def test_history_starts_on_its_branch_by_default():
    m = emusim.SuitJointModel.from_major_loop("elbow")
    up, down = m.history(branch="ascending"), m.history(branch="descending")
    assert up.input_deg == pytest.approx(m.min_angle_deg, abs=1e-12) and up.rising
    assert down.input_deg == pytest.approx(m.max_angle_deg, abs=1e-12) and not down.rising
    at = m.history(branch="ascending", angle_deg=30.0)
    assert at.input_deg == pytest.approx(30.0, abs=1e-12)


def test_identify_suit_joint_equals_the_tool(tmp_path):
    data = MODELS_DIR / "samples" / "elbow_dynamometer_synthetic.csv"
    run_tool("identify_suit_joint", "--data", data, "--output", tmp_path / "ident", "--no-figure")
    report = {q: float(v) for q, v in zip(*(csv_columns(tmp_path / "ident" / "report.csv")[c]
                                            for c in ("quantity", "value")))}
    rec = emusim.read_dynamometer_recording(str(data))
    cols = csv_columns(data)
    for key in ("time_s", "angle_deg", "torque_Nm"):
        assert_float64_array(rec[key], (len(cols[key]),))
        assert rec[key].tolist() == floats(cols[key]).tolist()
    assert len(rec["time_s"]) == report["samples"]

    ident = emusim.identify_suit_joint(rec["time_s"], rec["angle_deg"], rec["torque_Nm"])
    for name in ("power_law_exponent", "loop_area_J", "loop_area_standard_error_J", "branch_noise_Nm",
                 "angle_noise_deg", "reversal_curve_fit_rms_Nm"):
        value = getattr(ident, name)
        assert isinstance(value, float), name
        assert value == report[name], name
    assert ident.uses_measured_curves is (report["measured_reversal_curves"] == 1)
    assert ident.initial_branch in ("ascending", "descending")

    loop = csv_columns(tmp_path / "ident" / "joint_major_loop.csv")
    for key in ("angle_deg", "torque_increasing_Nm", "torque_decreasing_Nm"):
        assert_float64_array(ident.major_loop[key], (len(loop[key]),))
        assert ident.major_loop[key].tolist() == floats(loop[key]).tolist(), key

    # The tool replays the model it loads back from its reversal-curve file: that model, loaded
    # by Python, gives the tool's replay to the bit, on the recording's own angles.
    replay = floats(csv_columns(tmp_path / "ident" / "joint_replay.csv")["torque_model_Nm"])
    written = emusim.SuitJointModel.from_reversal_curves(str(tmp_path / "ident" / "joint_reversal_curves.csv"))
    assert written.trace(angle_deg=rec["angle_deg"], branch=ident.initial_branch).tolist() == replay.tolist()
    # ident.model is the surface in memory, before the file: the same model up to the rounding
    # of building it another way (measured 2026-12-24: 292 of 4559 samples differ, by at most
    # 5.3e-15 N m). 1e-12 N m is 200 times that and 1e-11 of the torques (up to 10 N m).
    model = ident.model
    assert model.min_angle_deg == report["min_angle_deg"]
    assert model.max_angle_deg == report["max_angle_deg"]
    replayed = model.trace(angle_deg=rec["angle_deg"], branch=ident.initial_branch)
    np.testing.assert_allclose(replayed, replay, rtol=0, atol=1e-12)


def test_identify_suit_joint_options_reach_the_identification(tmp_path):
    data = MODELS_DIR / "samples" / "elbow_dynamometer_synthetic.csv"
    run_tool("identify_suit_joint", "--data", data, "--output", tmp_path / "ident", "--no-figure",
             "--grid-spacing", "4", "--reversal-threshold", "3")
    report = {q: float(v) for q, v in zip(*(csv_columns(tmp_path / "ident" / "report.csv")[c]
                                            for c in ("quantity", "value")))}
    rec = emusim.read_dynamometer_recording(str(data))
    ident = emusim.identify_suit_joint(rec["time_s"], rec["angle_deg"], rec["torque_Nm"],
                                       grid_spacing_deg=4.0, reversal_threshold_deg=3.0)
    assert ident.loop_area_J == report["loop_area_J"]
    assert ident.power_law_exponent == report["power_law_exponent"]
    assert len(ident.major_loop["angle_deg"]) == len(csv_columns(tmp_path / "ident" / "joint_major_loop.csv")["angle_deg"])


def test_from_reversal_curves_equals_the_tool(tmp_path):
    data = MODELS_DIR / "samples" / "elbow_dynamometer_synthetic.csv"
    run_tool("identify_suit_joint", "--data", data, "--output", tmp_path / "ident", "--no-figure")
    curves = tmp_path / "ident" / "joint_reversal_curves.csv"
    m = emusim.SuitJointModel.from_reversal_curves(str(curves))
    angles = programme(m, FRACTIONS)
    write_angle_csv(tmp_path / "in.csv", angles)
    run_tool("hysteresis_trace", "--reversal-curves", curves, "--input", tmp_path / "in.csv",
             "--output", tmp_path / "out.csv")
    assert m.trace(angle_deg=angles).tolist() == floats(csv_columns(tmp_path / "out.csv")["torque_Nm"]).tolist()
