// Fuzz target: a URDF description (urdfdom + emusim's checks), without Simbody.
#include "FuzzSupport.h"
#include "emusim/humanmodel/UrdfDescription.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  emusim::fuzz::expectCleanRejection([&] {
    const emusim::UrdfDescription d = emusim::UrdfDescription::parse(emusim::fuzz::text(data, size), "fuzz.urdf");
    (void)d.totalMass_kg();
    (void)d.mobilityCount();
    for (const auto& j : d.joints()) (void)d.link(j.childLink);
  });
  return 0;
}
