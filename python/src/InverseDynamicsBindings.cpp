// emusim.inverse_dynamics: a motion given as arrays through what inverse_dynamics computes
// (MotionSuitCost.h), with and without the suit.
#include "Arrays.h"
#include "Bindings.h"
#include "Interruptible.h"

#include "emusim/foundation/ModelFiles.h"
#include "emusim/tasks/MotionSuitCost.h"

#include <pybind11/stl.h>

#include <array>

namespace py = pybind11;

namespace emusim::python {

namespace {

// The suit-cost table as a NumPy structured array: coordinate (text), then the CSV's columns.
py::object suitCostArray(const std::vector<SuitCostRow>& rows) {
  const py::module_ np = py::module_::import("numpy");
  std::size_t width = 1;
  for (const SuitCostRow& r : rows) width = std::max(width, r.coordinate.size());
  const char* columns[] = {"work_unsuited_J", "work_suited_J", "suit_cost_J", "net_work_unsuited_J", "net_work_suited_J",
                           "net_suit_cost_J", "suit_work_J", "passive_work_J"};
  py::list dtype;
  dtype.append(py::make_tuple("coordinate", "U" + std::to_string(width)));
  for (const char* c : columns) dtype.append(py::make_tuple(c, "f8"));
  py::object table = np.attr("zeros")(rows.size(), np.attr("dtype")(dtype));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const SuitCostRow& r = rows[i];
    table[py::int_(i)] = py::make_tuple(r.coordinate, r.workUnsuited_J, r.workSuited_J, r.suitCost_J, r.netWorkUnsuited_J,
                                        r.netWorkSuited_J, r.netSuitCost_J, r.suitWork_J, r.passiveWork_J);
  }
  return table;
}

DoubleArray momentArray(const std::vector<std::vector<double>>& moment) { return arrayOf(moment); }

py::dict inverseDynamics(const DoubleArray& time_s, const std::vector<std::string>& coordinates,
                         const std::optional<DoubleArray>& angle_deg, const std::optional<DoubleArray>& angle_rad, bool suit,
                         const std::optional<std::string>& urdf, const std::string& feet, bool passive,
                         const std::array<double, 3>& gravity, const std::optional<std::string>& suitJoints,
                         const std::optional<std::string>& suitMass, const std::optional<std::string>& loopClosures,
                         double rangeAllowance_deg) {
  if (angle_deg.has_value() == angle_rad.has_value()) throw py::value_error("give exactly one of angle_deg and angle_rad");
  if (feet != "both" && feet != "right") throw py::value_error("feet must be 'both' or 'right', got '" + feet + "'");
  if (feet == "right" && loopClosures) throw py::value_error("loop_closures needs feet='both'");
  const std::vector<double> t = vectorOf(time_s, "time_s");
  const std::vector<std::vector<double>> columns =
      columnsOf(angle_deg ? *angle_deg : *angle_rad, angle_deg ? "angle_deg" : "angle_rad", t.size(), coordinates.size());
  MotionModelOptions o;
  o.urdf = urdf.value_or("");
  o.bothFeet = feet == "both";
  o.loopClosures = loopClosures.value_or("");
  o.suit = suit || suitJoints || suitMass;
  o.suitMass = suitMass.value_or("");
  o.suitJoints = suitJoints.value_or("");
  o.passive = passive;
  o.gravity_G = SimTK::Vec3(gravity[0], gravity[1], gravity[2]);
  o.rangeAllowance_deg = rangeAllowance_deg;
  const std::shared_ptr<const MotionSuitCost> cost = runInterruptibly<std::shared_ptr<const MotionSuitCost>>(
      [&](const StopRequest& stop) {
        if (o.urdf.empty()) o.urdf = modelFile("astronaut/astronaut.urdf");
        const KinematicsTable motion = KinematicsTable::fromColumns("inverse_dynamics arrays", t, coordinates, columns,
                                                                    angle_deg.has_value());
        return std::make_shared<const MotionSuitCost>(
            costMotion(o, motion, [&](const std::string&, std::size_t, std::size_t) { stop.throwIfRequested(); }));
      });
  py::dict d;
  std::vector<std::string> names;
  for (const auto& c : cost->model->getCoordinates()) names.push_back(c.name);
  d["coordinates"] = names;
  d["time_s"] = arrayOf(cost->trajectory.time_s);
  d["moment"] = momentArray(cost->result.moment);
  d["moment_unsuited"] = cost->unsuited ? py::object(momentArray(cost->unsuited->moment)) : py::object(py::none());
  d["passive"] = momentArray(cost->result.passive);
  py::dict moment, power, work;
  for (std::size_t j = 0; j < cost->result.suit.size(); ++j) {
    const py::str name(names[static_cast<std::size_t>(cost->result.suitCoordinate[j])]);
    moment[name] = arrayOf(cost->result.suit[j].moment_Nm);
    power[name] = arrayOf(cost->result.suit[j].power_W);
    work[name] = arrayOf(cost->result.suit[j].work_J);
  }
  d["suit_moment_Nm"] = moment;
  d["suit_power_W"] = power;
  d["suit_work_J"] = work;
  d["suit_cost"] = o.suit ? suitCostArray(cost->rows) : py::object(py::none());
  d["max_loop_closure_error"] = cost->result.maxLoopClosureError;
  d["max_loop_closure_speed_error"] = cost->result.maxLoopClosureSpeedError;
  return d;
}

}  // namespace

void bindInverseDynamics(py::module_& m) {
  m.def("_inverse_dynamics", &inverseDynamics, py::arg("time_s"), py::arg("coordinates"), py::kw_only(),
        py::arg("angle_deg") = py::none(), py::arg("angle_rad") = py::none(), py::arg("suit") = true,
        py::arg("urdf") = py::none(), py::arg("feet") = "both", py::arg("passive") = false,
        py::arg("gravity_m_per_s2") = std::array<double, 3>{0, 0, 0}, py::arg("suit_joints") = py::none(),
        py::arg("suit_mass") = py::none(), py::arg("loop_closures") = py::none(), py::arg("range_allowance_deg") = 5.0);
}

}  // namespace emusim::python
