"""The results of run_task and inverse_dynamics as objects with documented attributes."""


class _Fields:
    """Read-only attributes from a dict the C++ side filled; repr lists them."""

    def __init__(self, fields):
        object.__setattr__(self, "_fields", dict(fields))

    def __getattr__(self, name):
        try:
            return self._fields[name]
        except KeyError:
            raise AttributeError(f"{type(self).__name__} has no attribute '{name}'; it has: "
                                 + ", ".join(sorted(self._fields))) from None

    def __setattr__(self, name, value):
        raise AttributeError(f"{type(self).__name__} is read-only")

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(self._fields))

    def keys(self):
        """The attribute names."""
        return list(self._fields)

    def to_dict(self):
        """The attributes as a plain dict (the same arrays, not copies)."""
        return dict(self._fields)


class ConditionResult(_Fields):
    """One condition of a task run (emusim_task writes the same numbers into DIR/<condition>/).

    N frames, C coordinates (in `coordinates` order), J suit joints, P reported points:
      task, condition          names ("spartan_payload", "rigid_suited")
      coordinates              list of C coordinate names
      time_s                   (N,) s
      q_rad, u_rad_per_s, udot_rad_per_s2   (N, C) angles, speeds, accelerations
      joint_torque_Nm          (N, C) net joint torque, inverse dynamics (the .sto's columns)
      passive_torque_Nm        (N, C) the passive joint law's part of it
      active_torque_Nm         (N, C) net minus passive: the muscles'
      suit_torque_Nm           (N, C) the suit's generalized force on the coordinate (a load)
      cumulative_work_J        (N, C) integral |torque * speed| dt so far
      work                     dict coordinate -> dict work_J, active_work_J, passive_work_J,
                               suit_work_J, positive_work_J, negative_work_J, signed_work_J (J;
                               summary.csv's columns)
      total_work_J             sum over coordinates of work_J
      checks                   dict check -> dict value, tolerance, passed (checks.csv)
      valid                    every check passed
      energy                   dict joint_energy_net_J, kinetic_energy_change_J, suit_work_J,
                               environment_work_J, energy_residual_J
      drive, drive_progress    dict name, unit, final, target; (N,) the drive per frame
      replay_max_angle_error_deg, replay_max_drive_error   -1 unless run with replay=True
      suit_joints, suit_joint_coordinates   lists of J names (empty unsuited)
      suit_angle_rad, suit_angle_rate_rad_per_s, suit_hysteresis_torque_Nm,
      suit_damping_torque_Nm, suit_joint_work_J   (N, J)
      point_names, points_m    list of P names; (N, P, 3) positions in Ground, m
    """

    def __repr__(self):
        n = len(self.time_s)
        return (f"ConditionResult({self.task} {self.condition}: {n} frames, {len(self.coordinates)} coordinates, "
                f"total work {self.total_work_J:.4g} J, {'valid' if self.valid else 'INVALID'})")


class MotionResult(_Fields):
    """Inverse dynamics of a recorded motion (inverse_dynamics writes the same numbers).

    N frames, C model coordinates:
      coordinates              list of C names, the model's order (columns of every table)
      time_s                   (N,) s
      moment                   (N, C) net generalized force, N m (N for a translation); suited
                               when suit=True (the .sto's <coordinate>_moment columns)
      moment_unsuited          (N, C) the same motion without the suit, or None
      passive                  (N, C) the passive law's torque along the motion (0 without passive=True)
      suit_moment_Nm, suit_power_W, suit_work_J   dict coordinate -> (N,) per suit joint
      suit_cost                structured array, one row per coordinate and "total": coordinate,
                               work_unsuited_J, work_suited_J, suit_cost_J, net_work_unsuited_J,
                               net_work_suited_J, net_suit_cost_J, suit_work_J, passive_work_J
                               (the *_suit_cost.csv), or None without the suit
      max_loop_closure_error, max_loop_closure_speed_error   m or rad; m/s or rad/s
    """

    def __repr__(self):
        return f"MotionResult({len(self.time_s)} frames, {len(self.coordinates)} coordinates)"
