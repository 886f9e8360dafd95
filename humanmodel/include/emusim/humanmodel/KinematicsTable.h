#pragma once
// A recorded motion for inverse dynamics: coordinate values per frame, from
//   - CSV: a `time` column (s) and one column per coordinate (rad or m), optional
//     `<coordinate>_speed` and `<coordinate>_acceleration` columns; '#' lines are comments;
//   - OpenSim .mot/.sto: same column names; rotational columns in degrees when the header says
//     inDegrees=yes (a .mot without an inDegrees line is taken as degrees, as OpenSim's Storage
//     reader does for old .mot files; a .sto without it as radians).
// Missing speeds and accelerations come from a smoothing spline, as in OpenSim's inverse
// dynamics tool: SimTK::SplineFitter::fitFromGCV (generalized cross-validation) of degree 5
// (quintic) per coordinate, differentiated analytically: speeds = d/dt of the q spline,
// accelerations = d2/dt2 of the q spline, or d/dt of a spline fitted to the given speeds when
// only speeds are given.
#include "emusim/humanmodel/HumanModel.h"

#include <Simbody.h>

#include <string>
#include <vector>

namespace emusim {

struct CoordinateTrajectory {
  std::vector<double> time_s;
  // Frames x coordinates, in the order of HumanModel::getCoordinates(); SI units (rad, m).
  SimTK::Matrix q, qdot, qddot;
  int speedsFromSpline = 0;         // how many coordinates got their speeds from the spline
  int accelerationsFromSpline = 0;  // ... and their accelerations
};

class KinematicsTable {
public:
  // Reads by extension (.csv, .mot, .sto); throws emusim::Error naming file, line and column.
  static KinematicsTable readFile(const std::string& path);
  // The same from memory: one column per label (each the length of time_s), in radians and metres,
  // or with rotational coordinates in degrees when inDegrees; `source` names the data in errors,
  // with the 1-based frame number where a file has its line. Throws emusim::Error for a column of
  // the wrong length, a value that is not finite, a label given twice, no frames or time not
  // increasing strictly.
  static KinematicsTable fromColumns(const std::string& source, const std::vector<double>& time_s,
                                     const std::vector<std::string>& labels,
                                     const std::vector<std::vector<double>>& columns, bool inDegrees);

  // Maps the columns onto the model's coordinates; throws emusim::Error for missing coordinate
  // columns (every one missing is named, in one error, with the file), a column matching no
  // coordinate, non-increasing time, or too few frames for the spline (degree + 1) when speeds
  // or accelerations must be computed.
  CoordinateTrajectory toCoordinates(const HumanModel& model, int splineDegree = 5) const;

  const std::string& sourceName() const { return source_; }
  const std::vector<std::string>& labels() const { return labels_; }  // without "time"
  bool inDegrees() const { return inDegrees_; }
  std::size_t frameCount() const { return time_.size(); }

private:
  // The checks every table passes, whatever its origin (labels once, frames, time increasing).
  void checkRows() const;

  std::string source_;
  bool inDegrees_ = false;
  std::vector<double> time_;
  std::vector<std::string> labels_;
  std::vector<std::vector<double>> columns_;  // per label
  std::vector<std::size_t> lines_;            // source line of each frame
};

}  // namespace emusim
