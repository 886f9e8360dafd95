// EmuMassProperties: Table 3.1 masses per element, the 146.40 kg total, physical inertias;
// malformed files are rejected.
#include "TestPaths.h"

#include "emusim/foundation/Error.h"
#include "emusim/humanmodel/EmuMassProperties.h"

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <map>

using emusim::EmuMassProperties;

TEST_CASE("EMU components carry thesis Table 3.1's masses, 146.40 kg in all") {
  const auto emu = EmuMassProperties::readFile(emusim_test::astronautFile("emu_mass_properties.xml"));
  CHECK(emu.totalMass_kg() == Approx(146.40).margin(1e-9));  // 12 significant digits per value
  std::map<std::string, double> byName;
  for (const auto& c : emu.components()) byName[c.name] = c.mass_kg;
  // Table 3.1 [M], single-body elements.
  CHECK(byName.at("primary_life_support_system") == 44.73);
  CHECK(byName.at("secondary_oxygen_pack") == 10.19);
  CHECK(byName.at("avionics_and_battery") == 16.97);
  CHECK(byName.at("hard_upper_torso") == 12.29);
  CHECK(byName.at("helmet_and_visor") == 8.23);
  // Distributed elements sum to their Table 3.1 masses.
  auto sum = [&](const std::string& part) {
    double m = 0;
    for (const auto& kv : byName)
      if (kv.first.find(part) != std::string::npos) m += kv.second;
    return m;
  };
  CHECK(sum("arm_assembly") == Approx(7.87).margin(1e-10));
  CHECK(sum("glove") == Approx(2.31).margin(1e-10));
  CHECK(sum("lcvg_on_") == Approx(2.94).margin(1e-10));
  CHECK(sum("brief_half") + sum("leg_assembly") + sum("boot") == Approx(20.72).margin(1e-10));
  // The table's rows sum to 126.25 kg; its stated total is 146.40 kg: the remainder [D].
  CHECK(byName.at("unlisted_remainder") == Approx(20.15).margin(1e-10));
  for (const auto& c : emu.components()) {
    const auto& I = c.inertia_kgm2;
    CHECK(I[0] + I[1] > I[2]);
    CHECK(I[1] + I[2] > I[0]);
    CHECK(I[0] + I[2] > I[1]);
  }
}

TEST_CASE("malformed EMU files are rejected with file, line and component") {
  const std::string p = "humanmodel_test_emu.xml";
  std::ofstream(p) << "<emu_mass_properties total_mass_kg='2'>\n"
                      "  <component name='a' link='trunk' mass_kg='1' com_m='0 0 0' inertia_kgm2='1 1 3'/>\n"
                      "</emu_mass_properties>\n";
  CHECK_THROWS_WITH(EmuMassProperties::readFile(p), Catch::Contains(p + ":2") &&
                                                        Catch::Contains("'a'") &&
                                                        Catch::Contains("not physical"));
  std::ofstream(p) << "<emu_mass_properties total_mass_kg='2'>\n"
                      "  <component name='a' link='trunk' mass_kg='1' com_m='0 0 0' inertia_kgm2='1 1 1'/>\n"
                      "</emu_mass_properties>\n";
  CHECK_THROWS_WITH(EmuMassProperties::readFile(p), Catch::Contains("sum to 1") &&
                                                        Catch::Contains("total_mass_kg says 2"));
  std::ofstream(p) << "<emu_mass_properties total_mass_kg='1'>\n"
                      "  <component name='a' link='trunk' mass_kg='-1' com_m='0 0 0' inertia_kgm2='1 1 1'/>\n"
                      "</emu_mass_properties>\n";
  CHECK_THROWS_WITH(EmuMassProperties::readFile(p), Catch::Contains("mass_kg must be > 0"));
  std::remove(p.c_str());
}
