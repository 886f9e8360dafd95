#include "emusim/tasks/PayloadTaskOptions.h"

#include "emusim/foundation/Error.h"
#include "emusim/foundation/CsvTable.h"

#include <map>

namespace emusim {

PayloadTaskOptions PayloadTaskOptions::fromTaskFile(const std::string& path) {
  const CsvTable t = CsvTable::readFile(path);
  const auto names = t.textColumn("parameter"), units = t.textColumn("unit");
  const std::size_t valueColumn = t.columnIndex("value");
  t.columnIndex("source");  // every value carries its source
  static const std::map<std::string, std::string> expectedUnit{
      {"payload_mass", "kg"},     {"payload_size_x", "m"},   {"payload_size_y", "m"},   {"payload_size_z", "m"},
      {"path_distance", "m"},     {"path_duration", "s"},    {"path_direction_x", "1"}, {"path_direction_y", "1"},
      {"path_direction_z", "1"}};
  std::map<std::string, double> v;
  for (std::size_t r = 0; r < t.rowCount(); ++r) {
    const std::string where = path + ":" + std::to_string(t.lineOfRow(r)) + ": parameter '" + names[r] + "'";
    const auto it = expectedUnit.find(names[r]);
    if (it == expectedUnit.end()) throw Error(where + " is unknown");
    if (units[r] != it->second) throw Error(where + ": unit must be '" + it->second + "', found '" + units[r] + "'");
    if (v.count(names[r])) throw Error(where + " is given twice");
    v[names[r]] = t.value(r, valueColumn);
  }
  for (const auto& [name, unit] : expectedUnit)
    if (!v.count(name)) throw Error(path + ": missing parameter '" + name + "' (" + unit + ")");
  PayloadTaskOptions o;
  o.payloadMass_kg = v["payload_mass"];
  o.payloadSize_m = SimTK::Vec3(v["payload_size_x"], v["payload_size_y"], v["payload_size_z"]);
  o.path = PayloadPath::sinusoidalVelocity(SimTK::Vec3(v["path_direction_x"], v["path_direction_y"], v["path_direction_z"]),
                                          v["path_distance"], v["path_duration"]);
  return o;
}

}  // namespace emusim
