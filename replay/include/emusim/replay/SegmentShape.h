#pragma once
// The drawn shape of an astronaut segment, from the URDF alone (the bundled URDF has no visual
// geometry): a capsule along the segment, from the link's origin (its parent joint) to its end,
// the mean of its child joints' origins (or, for a last segment such as the hand, twice the
// centre of mass's offset), with the radius of a uniform cylinder of the segment's mass and
// axial moment of inertia, r = sqrt(2 I_axial / m). Where the segment's mass reaches past its
// end (the trunk carries the head and neck), a narrower capsule continues it: the equivalent
// uniform cylinder of the transverse inertia, L = sqrt(12 I_t / m - 3 r^2), centred at the
// centre of mass, gives how far.
#include "emusim/humanmodel/UrdfDescription.h"

#include <Simbody.h>

#include <string>
#include <vector>

namespace emusim {

struct SegmentShape {
  std::string link;
  SimTK::Vec3 start_L, end_L;  // the capsule's axis ends (hemisphere centres), link frame (m)
  double radius_m = 0;
  // The continuation past the end (trunk: neck and head); radius 0: none.
  SimTK::Vec3 extensionEnd_L{0, 0, 0};
  double extensionRadius_m = 0;
  double length_m() const { return (end_L - start_L).norm(); }
};

// One per link with mass, in the URDF's tree order. Throws emusim::Error naming the link for a
// segment of no length (a massive link whose centre of mass and children are at its origin).
std::vector<SegmentShape> segmentShapes(const UrdfDescription& urdf);

}  // namespace emusim
