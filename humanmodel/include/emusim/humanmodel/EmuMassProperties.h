#pragma once
// The EMU's mass properties (thesis Table 3.1, 146.4 kg) as rigid components riding on the
// astronaut's segments (models/astronaut/emu_mass_properties.xml). HumanModel welds one body per
// component to its link when the suit is switched on.
//
// File format (units in the attribute names):
//   <emu_mass_properties total_mass_kg="146.4">
//     <component name="..." link="trunk" mass_kg="44.73" com_m="x y z"
//                inertia_kgm2="ixx iyy izz [ixy ixz iyz]" shape="..." source="..."/>
//   </emu_mass_properties>
// com_m is in the link frame; the inertia is about the component's centre of mass, axes parallel
// to the link frame. total_mass_kg is checked against the sum of the components.
#include <array>
#include <string>
#include <vector>

namespace emusim {

struct EmuComponent {
  std::string name;
  std::string link;
  double mass_kg = 0;
  std::array<double, 3> com_L_m{{0, 0, 0}};
  // ixx, iyy, izz, ixy, ixz, iyz about the centre of mass (kg m^2).
  std::array<double, 6> inertia_kgm2{{0, 0, 0, 0, 0, 0}};
  std::string source;
};

class EmuMassProperties {
public:
  // Throws emusim::Error naming file and line for a malformed file, a non-positive mass, an
  // invalid inertia (triangle inequality), or a stated total that the components do not sum to
  // (tolerance 1e-9 kg: the file holds 12 significant digits).
  static EmuMassProperties readFile(const std::string& path);

  const std::vector<EmuComponent>& components() const { return components_; }
  double totalMass_kg() const;          // sum of the components
  double statedTotalMass_kg() const { return statedTotal_kg_; }
  const std::string& sourceName() const { return source_; }

private:
  std::string source_;
  double statedTotal_kg_ = 0;
  std::vector<EmuComponent> components_;
};

}  // namespace emusim
