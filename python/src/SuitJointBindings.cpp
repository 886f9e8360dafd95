// emusim.SuitJointModel, SuitJointHistory, identify_suit_joint, read_dynamometer_recording: the
// suit-joint model of suitmodel/ (Preisach, PreisachModel.h) from Python, in degrees.
#include "Arrays.h"
#include "Bindings.h"
#include "Interruptible.h"

#include "emusim/foundation/CsvTable.h"
#include "emusim/foundation/Units.h"
#include "emusim/suitmodel/DynamometerRecording.h"
#include "emusim/suitmodel/MajorLoop.h"
#include "emusim/suitmodel/MajorLoopFile.h"
#include "emusim/suitmodel/PreisachModel.h"
#include "emusim/suitmodel/SuitJointIdentification.h"

#include <pybind11/stl.h>

#include <memory>
#include <optional>

namespace py = pybind11;

namespace emusim::python {

namespace {

// A suit joint's model as Python holds it: the immutable PreisachModel and, when it came from a
// major loop, that loop (for plots).
struct SuitJointModel {
  std::shared_ptr<const PreisachModel> model;
  std::string source;
  std::optional<MajorLoop> majorLoop;
};

InitialBranch branchOf(const std::string& name) {
  if (name == "ascending") return InitialBranch::Ascending;
  if (name == "descending") return InitialBranch::Descending;
  throw py::value_error("branch must be 'ascending' or 'descending', got '" + name + "'");
}

std::string branchName(InitialBranch b) { return b == InitialBranch::Ascending ? "ascending" : "descending"; }

SurfaceOptions surfaceOptions(const std::string& interpolation, double nodeSpacing_deg) {
  SurfaceOptions s;
  s.nodeSpacing_deg = nodeSpacing_deg;
  if (interpolation == "smooth") s.interpolation = SurfaceInterpolation::SmoothMonotone;
  else if (interpolation != "bilinear") throw py::value_error("interpolation must be 'bilinear' or 'smooth', got '" + interpolation + "'");
  return s;
}

SuitJointModel fromMajorLoop(const std::string& joint, const std::string& family, const std::string& interpolation,
                             double nodeSpacing_deg) {
  FamilyOptions f;
  if (family == "thesis") f.construction = FamilyConstruction::ThesisAppendixA;
  else if (family != "powerlaw") throw py::value_error("family must be 'powerlaw' or 'thesis', got '" + family + "'");
  f.curveSpacing_deg = nodeSpacing_deg;  // as hysteresis_trace: nodes finer than the curves only interpolate
  const std::string path = majorLoopFileForJoint(joint);
  SuitJointModel m;
  m.model = std::make_shared<const PreisachModel>(
      PreisachModel::fromMajorLoopFile(path, f, surfaceOptions(interpolation, nodeSpacing_deg)));
  m.source = path;
  m.majorLoop = MajorLoop::fromCsvFile(path);
  return m;
}

SuitJointModel fromReversalCurves(const std::string& path, const std::string& interpolation, double nodeSpacing_deg) {
  SuitJointModel m;
  m.model = std::make_shared<const PreisachModel>(
      PreisachModel::fromReversalCurveFile(path, surfaceOptions(interpolation, nodeSpacing_deg)));
  m.source = path;
  return m;
}

PreisachHistory newHistory(const SuitJointModel& m, const std::string& branch, std::optional<double> angle_deg) {
  const InitialBranch b = branchOf(branch);
  const EverettSurface& s = m.model->surface();
  const double angle_rad = angle_deg ? *angle_deg * kRadPerDeg
                                     : (b == InitialBranch::Ascending ? s.minAngle_rad() : s.maxAngle_rad());
  if (!std::isfinite(angle_rad)) throw Error("suit joint " + m.source + ": the history's angle is not a finite number");
  return m.model->makeHistory(b, angle_rad);
}

// The angles in radians from exactly one of angle_deg and angle_rad.
std::vector<double> anglesRad(const std::optional<DoubleArray>& angle_deg, const std::optional<DoubleArray>& angle_rad) {
  if (angle_deg.has_value() == angle_rad.has_value()) throw py::value_error("give exactly one of angle_deg and angle_rad");
  if (angle_rad) return vectorOf(*angle_rad, "angle_rad");
  std::vector<double> a = vectorOf(*angle_deg, "angle_deg");
  for (double& x : a) x *= kRadPerDeg;  // as hysteresis_trace converts its angle_deg column
  return a;
}

DoubleArray trace(const SuitJointModel& m, const std::optional<DoubleArray>& angle_deg,
                  const std::optional<DoubleArray>& angle_rad, const std::string& branch,
                  const std::optional<PreisachHistory>& history) {
  const std::vector<double> angles = anglesRad(angle_deg, angle_rad);
  if (angles.empty()) return arrayOf(std::vector<double>{});
  PreisachHistory h = history ? *history : m.model->makeHistory(branchOf(branch), angles.front());
  const std::vector<double> torques = runInterruptibly<std::vector<double>>([&](const StopRequest& stop) {
    std::vector<double> out(angles.size());
    for (std::size_t i = 0; i < angles.size(); ++i) {
      if (i % 65536 == 0) stop.throwIfRequested();
      if (!std::isfinite(angles[i]))
        throw Error("suit joint " + m.source + ": angle " + std::to_string(i) + " (0-based) is not a finite number");
      out[i] = m.model->advance(h, angles[i]);
    }
    return out;
  });
  return arrayOf(torques);
}

DoubleArray degrees(const std::vector<double>& rad) {
  std::vector<double> d = rad;
  for (double& x : d) x *= kDegPerRad;
  return arrayOf(d);
}

py::dict majorLoopDict(const MajorLoop& loop) {
  py::dict d;
  d["angle_deg"] = degrees(loop.angles_rad());
  d["torque_increasing_Nm"] = arrayOf(loop.increasingTorques_Nm());
  d["torque_decreasing_Nm"] = arrayOf(loop.decreasingTorques_Nm());
  d["loop_area_J"] = loop.loopArea_J();
  return d;
}

// The identification as Python sees it: the numbers, and the identified model.
struct Identification {
  std::shared_ptr<const SuitJointIdentification> result;
  SuitJointModel model;
};

Identification identify(const DoubleArray& time_s, const DoubleArray& angle_deg, const DoubleArray& torque_Nm,
                        double reversalThreshold_deg, double saturationBand_deg, double gridSpacing_deg,
                        const std::string& source) {
  const std::vector<double> t = vectorOf(time_s, "time_s"), a = vectorOf(angle_deg, "angle_deg"),
                            f = vectorOf(torque_Nm, "torque_Nm");
  if (a.size() != t.size() || f.size() != t.size())
    throw py::value_error("time_s, angle_deg and torque_Nm must have one length, got " + std::to_string(t.size()) + ", " +
                          std::to_string(a.size()) + " and " + std::to_string(f.size()));
  IdentificationOptions o;
  o.reversalThreshold_deg = reversalThreshold_deg;
  o.saturationBand_deg = saturationBand_deg;
  o.gridSpacing_deg = gridSpacing_deg;
  return runInterruptibly<Identification>([&](const StopRequest&) {
    Identification id;
    id.result = std::make_shared<const SuitJointIdentification>(
        SuitJointIdentification::fromRecording(DynamometerRecording::fromSamples(source, t, a, f), o));
    id.model.model = std::make_shared<const PreisachModel>(id.result->surface());
    id.model.source = source + " (identified)";
    id.model.majorLoop = id.result->majorLoop();
    return id;
  });
}

}  // namespace

void bindSuitJoint(py::module_& m) {
  py::class_<PreisachHistory>(m, "SuitJointHistory",
                              "The memory of one suit joint: its dominant turning points (deg) and the torque at each "
                              "(N m). A plain value: copy() gives an independent one.")
      .def_property_readonly("turning_points_deg", [](const PreisachHistory& h) { return degrees(h.turningPoints_rad()); },
                             "turning points, oldest first (index 0: the minimum angle), deg")
      .def_property_readonly("turning_torques_Nm", [](const PreisachHistory& h) { return arrayOf(h.turningTorques_Nm()); },
                             "torque at each turning point, N m")
      .def_property_readonly("input_deg", [](const PreisachHistory& h) { return h.input_rad() * kDegPerRad; },
                             "the angle the history was last moved to, deg")
      .def_property_readonly("rising", &PreisachHistory::rising, "True while the angle rises from the last minimum")
      .def_property_readonly("capacity", &PreisachHistory::capacity, "most turning points kept")
      .def("__len__", &PreisachHistory::size)
      .def("copy", [](const PreisachHistory& h) { return h; }, "an independent copy")
      .def("__copy__", [](const PreisachHistory& h) { return h; })
      .def("__deepcopy__", [](const PreisachHistory& h, py::dict) { return h; }, py::arg("memo"))
      .def("__eq__", [](const PreisachHistory& a, const PreisachHistory& b) { return a == b; })
      .def("__repr__", [](const PreisachHistory& h) {
        return "SuitJointHistory(" + std::to_string(h.size()) + " turning points, input " +
               std::to_string(h.input_rad() * kDegPerRad) + " deg, " + (h.rising() ? "rising" : "falling") + ")";
      });

  py::class_<SuitJointModel>(m, "SuitJointModel",
                             "A suit joint's hysteresis model (Preisach, on an Everett surface). Torque in N m, "
                             "positive when the suit pushes the joint toward smaller angles; angles in deg.")
      .def_static("from_major_loop", &fromMajorLoop, py::arg("joint"), py::arg("family") = "powerlaw",
                  py::arg("interpolation") = "bilinear", py::arg("node_spacing_deg") = 2.0,
                  "The model generated from a major loop: joint is a shipped suit joint (elbow, shoulder, knee, "
                  "ankle: models/emu/<joint>.csv) or a major-loop CSV (angle_deg,torque_increasing_Nm,"
                  "torque_decreasing_Nm). family: 'powerlaw' or 'thesis'; interpolation: 'bilinear' or 'smooth'.")
      .def_static("from_reversal_curves", &fromReversalCurves, py::arg("path"), py::arg("interpolation") = "bilinear",
                  py::arg("node_spacing_deg") = 2.0,
                  "The model of measured first-order reversal curves (CSV reversal_angle_deg,angle_deg,torque_Nm).")
      .def_property_readonly("source", [](const SuitJointModel& s) { return s.source; }, "the file it came from")
      .def_property_readonly("min_angle_deg", [](const SuitJointModel& s) { return s.model->surface().minAngle_rad() * kDegPerRad; })
      .def_property_readonly("max_angle_deg", [](const SuitJointModel& s) { return s.model->surface().maxAngle_rad() * kDegPerRad; })
      .def_property_readonly("major_loop", [](const SuitJointModel& s) -> py::object {
        return s.majorLoop ? py::object(majorLoopDict(*s.majorLoop)) : py::none();
      }, "dict angle_deg, torque_increasing_Nm, torque_decreasing_Nm (arrays), loop_area_J; None for reversal curves")
      .def("everett_Nm", [](const SuitJointModel& s, double alpha_deg, double beta_deg) {
        return s.model->surface().everett_Nm(alpha_deg * kRadPerDeg, beta_deg * kRadPerDeg);
      }, py::arg("alpha_deg"), py::arg("beta_deg"), "the Everett function E(alpha, beta), N m")
      .def("history", &newHistory, py::arg("branch") = "ascending", py::arg("angle_deg") = py::none(),
           "A new history on the branch ('ascending': came up from the minimum angle, the thesis's choice; "
           "'descending'), at angle_deg (default: the branch's start, the minimum or maximum angle).")
      .def("torque_Nm", [](const SuitJointModel& s, const PreisachHistory& h, double angle_deg) {
        return s.model->torque_Nm(h, angle_deg * kRadPerDeg);
      }, py::arg("history"), py::arg("angle_deg"),
           "The torque at angle_deg reached monotonically from the history's input (N m); the history is unchanged.")
      .def("advance", [](const SuitJointModel& s, PreisachHistory& h, double angle_deg) {
        return s.model->advance(h, angle_deg * kRadPerDeg);
      }, py::arg("history"), py::arg("angle_deg"),
           "Moves the history to angle_deg (a change of direction records a reversal) and returns the torque (N m).")
      .def("trace", &trace, py::kw_only(), py::arg("angle_deg") = py::none(), py::arg("angle_rad") = py::none(),
           py::arg("branch") = "ascending", py::arg("history") = py::none(),
           "The torques (N m) along a sequence of angles (give angle_deg or angle_rad), from a new history on "
           "`branch` at the first angle, or from a copy of `history` (left unchanged). Every change of direction is "
           "a reversal. The same numbers as hysteresis_trace --input.")
      .def("__repr__", [](const SuitJointModel& s) { return "SuitJointModel('" + s.source + "')"; });

  py::class_<Identification>(m, "SuitJointIdentification", "A suit joint identified from a dynamometer recording.")
      .def_property_readonly("model", [](const Identification& i) { return i.model; }, "the identified SuitJointModel")
      .def_property_readonly("major_loop", [](const Identification& i) { return majorLoopDict(i.result->majorLoop()); })
      .def_property_readonly("power_law_exponent", [](const Identification& i) { return i.result->powerLawExponent(); })
      .def_property_readonly("uses_measured_curves", [](const Identification& i) { return i.result->usesMeasuredCurves(); })
      .def_property_readonly("loop_area_J", [](const Identification& i) { return i.result->loopArea_J(); })
      .def_property_readonly("loop_area_standard_error_J", [](const Identification& i) { return i.result->loopAreaStandardError_J(); })
      .def_property_readonly("branch_noise_Nm", [](const Identification& i) { return i.result->branchNoise_Nm(); })
      .def_property_readonly("angle_noise_deg", [](const Identification& i) { return i.result->angleNoise_rad() * kDegPerRad; })
      .def_property_readonly("reversal_curve_fit_rms_Nm", [](const Identification& i) { return i.result->reversalCurveFitRms_Nm(); })
      .def_property_readonly("initial_branch", [](const Identification& i) { return branchName(i.result->initialBranch()); })
      .def_property_readonly("coverage", [](const Identification& i) {
        const TriangleCoverage& c = i.result->coverage();
        py::dict d;
        d["measured_fraction"] = c.measuredFraction;
        d["interpolated_fraction"] = c.interpolatedFraction;
        d["extrapolated_fraction"] = c.extrapolatedFraction;
        d["lowest_reversal_deg"] = c.lowestReversal_rad * kDegPerRad;
        d["highest_reversal_deg"] = c.highestReversal_rad * kDegPerRad;
        return d;
      }, "the share of the Preisach triangle the data determine");

  m.def("identify_suit_joint", &identify, py::arg("time_s"), py::arg("angle_deg"), py::arg("torque_Nm"), py::kw_only(),
        py::arg("reversal_threshold_deg") = 2.0, py::arg("saturation_band_deg") = 1.0, py::arg("grid_spacing_deg") = 2.0,
        py::arg("source") = "arrays",
        "Identifies a suit joint's Preisach model from a dynamometer recording (time s, angle deg, torque N m with "
        "the suit-model sign), as identify_suit_joint does; `source` names the data in errors.");
  m.def("read_dynamometer_recording", [](const std::string& path) {
    const DynamometerRecording r = DynamometerRecording::readFile(path);  // validated as the tool does
    py::dict d;
    d["time_s"] = arrayOf(r.time_s);
    d["angle_deg"] = arrayOf(CsvTable::readFile(path).column("angle_deg"));  // the file's degrees, not rad -> deg
    d["torque_Nm"] = arrayOf(r.torque_Nm);
    return d;
  }, py::arg("path"), "A recording CSV time_s,angle_deg,torque_Nm as a dict of arrays.");
}

}  // namespace emusim::python
