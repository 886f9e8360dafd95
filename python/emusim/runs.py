"""run_task and inverse_dynamics: the C++ calls with their results wrapped."""
from . import _emusim
from .results import ConditionResult, MotionResult


def run_task(task, conditions=None, *, interval_s=0.01, jobs=None, thesis_start=False, replay=False,
             split_minimises="active", strength=None, **overrides):
    """Runs a task under its conditions, as emusim_task does, and returns {condition: ConditionResult}.

    task: a shipped task's name (emusim.shipped_tasks()) or a task-file path.
    conditions: list of rigid_unsuited, rigid_suited, compliant_unsuited, compliant_suited, or
        one of them (default: the task file's).
    interval_s: recording interval, s (it must divide the task's duration).
    jobs: threads (default: all cores). thesis_start: start in the file's posture as it is, not in
        static equilibrium. replay: also run the inverse-to-forward dynamics round trip.
    split_minimises: "active" or "net" (what the split of the loads between hands and feet minimises).
    strength: None (equal weights), "shipped" or a joint-strength CSV.
    overrides: task-file parameters to change, in the file's units, e.g. payload_mass=900.0 (kg),
        path_duration=5.0 (s), conditions-like lists as lists of names. An unknown name raises
        emusim.Error listing the task type's parameters.
    """
    if isinstance(conditions, str):
        conditions = [conditions]  # one condition's name
    runs = _emusim._run_task(task, conditions, interval_s, jobs, thesis_start, replay, split_minimises, strength,
                             **overrides)
    return {name: ConditionResult(fields) for name, fields in runs.items()}


def inverse_dynamics(time_s, coordinates, *, angle_deg=None, angle_rad=None, suit=True, urdf=None, feet="both",
                     passive=False, gravity_m_per_s2=(0.0, 0.0, 0.0), suit_joints=None, suit_mass=None,
                     loop_closures=None, range_allowance_deg=5.0):
    """Inverse dynamics of a motion given as arrays, as the inverse_dynamics tool computes it.

    time_s: (N,) s, strictly increasing. coordinates: the C column names (every coordinate of the
    model, any order). angle_deg or angle_rad (exactly one): (N, C) values; with angle_deg the
    rotational coordinates are in degrees (a translation is in m either way). Speeds and
    accelerations come from a quintic GCV smoothing spline, as OpenSim's inverse dynamics does.
    suit: also the EMU (mass and joint torques) and what it costs; urdf: default the shipped
    astronaut; feet: "both" (the foot restraint's loop closure) or "right" (the URDF tree);
    passive: passive joint impedance as a load; gravity_m_per_s2: in the foot-restraint frame.
    Returns a MotionResult.
    """
    return MotionResult(_emusim._inverse_dynamics(
        time_s, list(coordinates), angle_deg=angle_deg, angle_rad=angle_rad, suit=suit, urdf=urdf, feet=feet,
        passive=passive, gravity_m_per_s2=tuple(gravity_m_per_s2), suit_joints=suit_joints, suit_mass=suit_mass,
        loop_closures=loop_closures, range_allowance_deg=range_allowance_deg))
