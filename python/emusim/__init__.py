"""emusim from Python: the EMU space suit's joint torques and work on a Simbody astronaut.

Every call goes to emusim's C++ libraries (the same code as the command-line tools, so the same
numbers). Units are in the names: _deg, _rad, _Nm (N m), _J, _s, _m. Torque signs and what a
work figure means: docs/conventions.md and docs/work-split.md of the source tree.

The calls a user starts with:
    model = emusim.SuitJointModel.from_major_loop("elbow")
    torque_Nm = model.trace(angle_deg=angles)               # the suit's hysteresis along a motion
    results = emusim.run_task("spartan_payload", conditions=["rigid_suited"], payload_mass=900.0)
    motion = emusim.inverse_dynamics(time_s, coordinates, angle_deg=angles)   # what the suit costs
    table = emusim.run_sweep("spartan_sensitivity", "out/sensitivity")

Errors of emusim's inputs raise emusim.Error (a RuntimeError) with the message the tools print
after "error: "; wrong Python arguments raise ValueError or TypeError. Long calls release the GIL
and stop on Ctrl-C (KeyboardInterrupt).
"""
from ._emusim import (Error, SuitJointHistory, SuitJointIdentification, SuitJointModel, __version__,
                      identify_suit_joint, models_dir, read_dynamometer_recording, shipped_tasks)
from .results import ConditionResult, MotionResult
from .runs import inverse_dynamics, run_task
from .sweeps import read_sweep, run_sweep

__all__ = ["Error", "SuitJointHistory", "SuitJointIdentification", "SuitJointModel", "ConditionResult",
           "MotionResult", "__version__", "identify_suit_joint", "inverse_dynamics", "models_dir",
           "read_dynamometer_recording", "read_sweep", "run_sweep", "run_task", "shipped_tasks"]
