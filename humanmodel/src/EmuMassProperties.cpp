#include "emusim/humanmodel/EmuMassProperties.h"

#include "XmlAttributes.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace emusim {

EmuMassProperties EmuMassProperties::readFile(const std::string& path) {
  const detail::XmlFile file(path, "emu_mass_properties");
  EmuMassProperties out;
  out.source_ = path;
  out.statedTotal_kg_ = file.number(file.root(), "total_mass_kg");
  std::set<std::string> names;
  for (const TiXmlElement* e = file.root().FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (std::string(e->Value()) != "component")
      throw Error(file.where(*e) + " is unexpected; expected <component>");
    EmuComponent c;
    c.name = file.text(*e, "name");
    if (!names.insert(c.name).second)
      throw Error(file.where(*e) + " repeats the component name '" + c.name + "'");
    c.link = file.text(*e, "link");
    c.mass_kg = file.number(*e, "mass_kg");
    if (!(c.mass_kg > 0))
      throw Error(file.where(*e) + " component '" + c.name + "': mass_kg must be > 0");
    c.com_L_m = file.numbers<3>(*e, "com_m");
    const std::string inertiaText = file.text(*e, "inertia_kgm2");
    try {
      const auto i6 = file.numbers<6>(*e, "inertia_kgm2");
      c.inertia_kgm2 = i6;
    } catch (const Error&) {
      const auto i3 = file.numbers<3>(*e, "inertia_kgm2");
      c.inertia_kgm2 = {{i3[0], i3[1], i3[2], 0, 0, 0}};
    }
    const auto& I = c.inertia_kgm2;
    const double slop = std::max(I[0] + I[1] + I[2], 1.0) * 1e-14;
    if (I[0] < 0 || I[1] < 0 || I[2] < 0 || I[0] + I[1] + slop < I[2] ||
        I[0] + I[2] + slop < I[1] || I[1] + I[2] + slop < I[0] ||
        I[0] + slop < std::abs(2 * I[5]) || I[1] + slop < std::abs(2 * I[4]) ||
        I[2] + slop < std::abs(2 * I[3]))
      throw Error(file.where(*e) + " component '" + c.name + "': inertia_kgm2 '" + inertiaText +
                  "' is not physical (moments >= 0, triangle inequality, products bounded)");
    if (file.has(*e, "source")) c.source = file.text(*e, "source");
    out.components_.push_back(c);
  }
  if (out.components_.empty()) throw Error(path + ": no <component> elements");
  if (std::abs(out.totalMass_kg() - out.statedTotal_kg_) > 1e-9)
    throw Error(path + ": the components sum to " + std::to_string(out.totalMass_kg()) +
                " kg but total_mass_kg says " + std::to_string(out.statedTotal_kg_));
  return out;
}

double EmuMassProperties::totalMass_kg() const {
  double m = 0;
  for (const EmuComponent& c : components_) m += c.mass_kg;
  return m;
}

}  // namespace emusim
