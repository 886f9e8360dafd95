#include "emusim/humanmodel/KinematicsTable.h"

#include "emusim/foundation/Error.h"
#include "emusim/foundation/StorageTable.h"
#include "emusim/foundation/CsvTable.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace emusim {

namespace {

std::string extensionOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) {
    return static_cast<char>(std::tolower(c));
  });
  return ext;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Every column must belong to a coordinate (catches misspelt names).
void checkColumnsMatchModel(const std::vector<std::string>& labels, const HumanModel& model,
                            const std::string& source) {
  for (const std::string& l : labels) {
    std::string base = l;
    if (endsWith(l, "_speed")) base = l.substr(0, l.size() - 6);
    else if (endsWith(l, "_acceleration")) base = l.substr(0, l.size() - 13);
    if (model.findCoordinateIndex(base) < 0 && model.findCoordinateIndex(l) < 0)
      throw Error(source + ": column '" + l + "' matches no coordinate of " +
                  model.getDescription().sourceName() +
                  " (expected <coordinate>, <coordinate>_speed or <coordinate>_acceleration)");
  }
}

// A coordinate named like another's speed or acceleration column ("x" and "x_speed") makes
// the column "x_speed" mean two things; reject the pair rather than guess.
void rejectAmbiguousCoordinateNames(const HumanModel& model, const std::string& source) {
  const auto& coords = model.getCoordinates();
  for (const auto& c : coords)
    for (const char* suffix : {"_speed", "_acceleration"})
      if (model.findCoordinateIndex(c.name + suffix) >= 0)
        throw Error(source + ": the model " + model.getDescription().sourceName() + " has coordinates '" + c.name +
                    "' and '" + c.name + suffix + "', so a column '" + c.name + suffix +
                    "' would be ambiguous (that coordinate, or the " + (suffix[1] == 's' ? "speed" : "acceleration") +
                    " of '" + c.name + "'); rename one of them");
}

// Derivatives of one column from the GCV smoothing spline of the given degree, fitted on the
// normalized times x (span: the time span they were normalized by): order1 into column `col`
// of d1 and, if d2 is given, order2 into d2.
struct SplineDerivatives {
  const std::string& source;
  const std::vector<std::size_t>& lines;
  const SimTK::Vector& x;
  double span;
  int frames, splineDegree;

  void operator()(const std::vector<double>& values, const std::string& what, int order1, int order2,
                  SimTK::Matrix& d1, SimTK::Matrix* d2, int col) const {
    if (frames < splineDegree + 1)
      throw Error(source + ": " + std::to_string(frames) + " frames are too few to fit the "
                  "degree-" + std::to_string(splineDegree) + " smoothing spline for '" + what +
                  "' (need " + std::to_string(splineDegree + 1) +
                  "); give _speed and _acceleration columns or more frames");
    if (!(span > 0) || !std::isfinite(span))
      throw Error(source + ": the time span " + std::to_string(span) + " s cannot be differentiated over");
    // A coordinate that does not move (every value the same, e.g. a joint the motion holds) has
    // derivatives 0 by construction; the fitted spline's would be rounding noise (1e-16 rad/s),
    // which the work and the suit's cost would report as 1e-15 J where they are 0.
    if (std::all_of(values.begin(), values.begin() + frames, [&](double v) { return v == values.front(); })) {
      for (int r = 0; r < frames; ++r) {
        d1(r, col) = order1 == 0 ? values.front() : 0.0;
        if (d2) (*d2)(r, col) = order2 == 0 ? values.front() : 0.0;
      }
      return;
    }
    SimTK::Vector y(frames);
    for (int r = 0; r < frames; ++r) y[r] = values[static_cast<std::size_t>(r)];
    SimTK::SplineFitter<SimTK::Real> fitter =
        SimTK::SplineFitter<SimTK::Real>::fitFromGCV(splineDegree, x, y);
    const SimTK::Spline_<SimTK::Real>& spline = fitter.getSpline();
    auto derivative = [&](int order, int r) {
      double d = spline.calcDerivative(order, x[r]);
      for (int k = 0; k < order; ++k) d /= span;
      if (!std::isfinite(d))
        throw Error(source + ":" + std::to_string(lines[static_cast<std::size_t>(r)]) + ": the derivative of '" + what +
                    "' from the smoothing spline is not finite (time steps too short for the values?)");
      return d;
    };
    for (int r = 0; r < frames; ++r) {
      d1(r, col) = derivative(order1, r);
      if (d2) (*d2)(r, col) = derivative(order2, r);
    }
  }
};

}  // namespace

KinematicsTable KinematicsTable::readFile(const std::string& path) {
  KinematicsTable k;
  k.source_ = path;
  const std::string ext = extensionOf(path);
  if (ext == "csv") {
    const CsvTable csv = CsvTable::readFile(path);
    const std::size_t t = csv.columnIndex("time");
    if (t != 0) throw Error(path + ": the first column must be 'time'");
    k.labels_.assign(csv.header().begin() + 1, csv.header().end());
    k.columns_.assign(k.labels_.size(), std::vector<double>(csv.rowCount()));
    k.time_.resize(csv.rowCount());
    k.lines_.resize(csv.rowCount());
    // Row by row, as the fields lie in the table's buffer (a column at a time would stride
    // through all of it once per column).
    try {
      for (std::size_t r = 0; r < csv.rowCount(); ++r) {
        k.time_[r] = csv.value(r, 0);
        k.lines_[r] = csv.lineOfRow(r);
        for (std::size_t c = 1; c < csv.header().size(); ++c) k.columns_[c - 1][r] = csv.value(r, c);
      }
    } catch (const Error&) {
      // Of several bad fields, the one named is the first column by column, as it always was.
      for (std::size_t c = 0; c < csv.header().size(); ++c)
        for (std::size_t r = 0; r < csv.rowCount(); ++r) csv.value(r, c);
      throw;
    }
  } else if (ext == "mot" || ext == "sto") {
    const StorageTable s = StorageTable::readFile(path);
    k.inDegrees_ = s.inDegreesGiven ? s.inDegrees : (ext == "mot");
    k.labels_.assign(s.labels.begin() + 1, s.labels.end());
    k.columns_.assign(k.labels_.size(), std::vector<double>(s.rows.size()));
    k.time_.resize(s.rows.size());
    k.lines_.resize(s.rows.size());
    for (std::size_t r = 0; r < s.rows.size(); ++r) {
      k.time_[r] = s.rows[r][0];
      k.lines_[r] = s.lineOfRow(r);
      for (std::size_t c = 1; c < s.labels.size(); ++c) k.columns_[c - 1][r] = s.rows[r][c];
    }
  } else {
    throw Error(path + ": unknown kinematics format '." + ext +
                "'; expected .csv (radians) or an OpenSim .mot/.sto");
  }
  k.checkRows();
  return k;
}

KinematicsTable KinematicsTable::fromColumns(const std::string& source, const std::vector<double>& time_s,
                                             const std::vector<std::string>& labels,
                                             const std::vector<std::vector<double>>& columns, bool inDegrees) {
  if (columns.size() != labels.size())
    throw Error(source + ": " + std::to_string(labels.size()) + " labels but " + std::to_string(columns.size()) + " columns");
  KinematicsTable k;
  k.source_ = source;
  k.inDegrees_ = inDegrees;
  k.time_ = time_s;
  k.labels_ = labels;
  k.columns_ = columns;
  for (std::size_t r = 0; r < time_s.size(); ++r) {
    k.lines_.push_back(r + 1);
    if (!std::isfinite(time_s[r]))
      throw Error(source + ": time at frame " + std::to_string(r + 1) + " is not a finite number");
  }
  for (std::size_t c = 0; c < labels.size(); ++c) {
    if (columns[c].size() != time_s.size())
      throw Error(source + ": column '" + printable(labels[c]) + "' has " + std::to_string(columns[c].size()) +
                  " values for " + std::to_string(time_s.size()) + " frames");
    for (std::size_t r = 0; r < time_s.size(); ++r)
      if (!std::isfinite(columns[c][r]))
        throw Error(source + ": column '" + printable(labels[c]) + "' at frame " + std::to_string(r + 1) +
                    " (t = " + std::to_string(time_s[r]) + " s) is not a finite number");
  }
  k.checkRows();
  return k;
}

void KinematicsTable::checkRows() const {
  std::set<std::string> seen;  // n log n: a file may have very many columns
  for (const std::string& label : labels_)
    if (!seen.insert(label).second) throw Error(source_ + ": column '" + printable(label) + "' appears twice");
  if (time_.empty()) throw Error(source_ + ": no frames");
  for (std::size_t r = 1; r < time_.size(); ++r)
    if (!(time_[r] > time_[r - 1]))
      throw Error(source_ + ":" + std::to_string(lines_[r]) + ": time must increase strictly (" +
                  std::to_string(time_[r]) + " after " + std::to_string(time_[r - 1]) + ")");
}

namespace {

// The column of each coordinate's value, in the model's order. Every coordinate must have one;
// all that are missing are named in one error, so a file is fixed in one go.
std::vector<std::size_t> coordinateColumns(const HumanModel& model, const std::map<std::string, std::size_t>& column,
                                           const std::string& source) {
  const auto& coords = model.getCoordinates();
  for (const auto& coord : coords)
    if (!coord.hasScalarQ)
      throw Error("kinematics: coordinate '" + coord.name + "' of joint '" + coord.joint +
                  "' is part of a floating joint; only joints with one q per coordinate can be "
                  "given as columns");
  std::vector<std::size_t> out;
  std::vector<std::string> missing;
  for (const auto& coord : coords) {
    const auto it = column.find(coord.name);
    if (it == column.end()) missing.push_back(coord.name);
    else out.push_back(it->second);
  }
  if (missing.size() == 1) throw Error(source + ": no column for coordinate '" + missing.front() + "'");
  if (!missing.empty()) {
    std::string names;
    for (const std::string& m : missing) names += (names.empty() ? "'" : ", '") + m + "'";
    throw Error(source + ": no column for coordinates " + names + " (" + std::to_string(missing.size()) + " of the " +
                std::to_string(coords.size()) + " coordinates of " + model.getDescription().sourceName() +
                " are missing)");
  }
  return out;
}

// `values` times `scale` into column `col` of `m`.
void copyScaled(const std::vector<double>& values, double scale, SimTK::Matrix& m, int col) {
  for (int r = 0; r < m.nrow(); ++r) m(r, col) = values[static_cast<std::size_t>(r)] * scale;
}

std::vector<double> scaled(std::vector<double> values, double scale) {
  for (double& v : values) v *= scale;
  return values;
}

}  // namespace

CoordinateTrajectory KinematicsTable::toCoordinates(const HumanModel& model,
                                                    int splineDegree) const {
  const auto& coords = model.getCoordinates();
  const int n = static_cast<int>(coords.size());
  const int frames = static_cast<int>(time_.size());
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < labels_.size(); ++i) column[labels_[i]] = i;

  checkColumnsMatchModel(labels_, model, source_);
  rejectAmbiguousCoordinateNames(model, source_);
  const std::vector<std::size_t> qColumn = coordinateColumns(model, column, source_);

  CoordinateTrajectory out;
  out.time_s = time_;
  out.q.resize(frames, n);
  out.qdot.resize(frames, n);
  out.qddot.resize(frames, n);
  // The spline is fitted on the time normalized to [0, 1] and its derivatives scaled back.
  // Raw times of 1e80 s overflow inside SimTK's search for the GCV smoothing parameter and make
  // it loop forever; on normal times the normalization changes the torques by round-off only
  // (the test ".mot in degrees and CSV in radians" holds them to 1e-9).
  const double t0 = time_.front(), span = time_.back() - time_.front();
  SimTK::Vector x(frames);
  for (int r = 0; r < frames; ++r) x[r] = frames > 1 ? (time_[static_cast<std::size_t>(r)] - t0) / span : 0.0;

  const SplineDerivatives splineDerivatives{source_, lines_, x, span, frames, splineDegree};

  for (int c = 0; c < n; ++c) {
    const auto& coord = coords[static_cast<std::size_t>(c)];
    const double scale = (inDegrees_ && coord.rotational) ? M_PI / 180.0 : 1.0;
    const std::vector<double>& q = columns_[qColumn[static_cast<std::size_t>(c)]];
    copyScaled(q, scale, out.q, c);

    auto sp = column.find(coord.name + "_speed");
    auto ac = column.find(coord.name + "_acceleration");
    if (sp != column.end()) copyScaled(columns_[sp->second], scale, out.qdot, c);
    if (ac != column.end()) copyScaled(columns_[ac->second], scale, out.qddot, c);
    if (sp == column.end() && ac == column.end()) {
      splineDerivatives(scaled(q, scale), coord.name, 1, 2, out.qdot, &out.qddot, c);
      ++out.speedsFromSpline;
      ++out.accelerationsFromSpline;
    } else if (sp == column.end()) {
      splineDerivatives(scaled(q, scale), coord.name, 1, 0, out.qdot, nullptr, c);
      ++out.speedsFromSpline;
    } else if (ac == column.end()) {
      splineDerivatives(scaled(columns_[sp->second], scale), coord.name + "_speed", 1, 0, out.qddot, nullptr, c);
      ++out.accelerationsFromSpline;
    }
  }
  return out;
}

}  // namespace emusim
