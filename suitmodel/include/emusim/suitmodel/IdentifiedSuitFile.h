#pragma once
// A suit file in which one joint's model comes from identified files: the suit's cost for a
// recorded motion (inverse_dynamics --suit-joints) then uses the identified joint, and the
// suit's other joints as before. identify_suit_joint writes it beside the identified files.
//
// The file is self-contained: the rows of the identified joint (both sides: r_elbow and l_elbow
// for "elbow") name `majorLoopFile` and `reversalCurveFile`; every other row's loop file is
// copied into the same folder, so the folder can be moved or shared as a whole.
#include <string>

namespace emusim {

// A suit joint's name without its side: "r_elbow" and "l_elbow" -> "elbow" (the name a joint is
// identified under).
std::string suitJointWithoutSide(const std::string& suitJoint);

// Reads `suitFile` (SuitDefinition format) and writes `folder`/suit.csv; `majorLoopFile` and
// `reversalCurveFile` are file names in `folder`. Returns false and writes nothing if no row of
// the suit file is the joint `joint` (its suit_joint without the r_/l_ side). Throws
// emusim::Error naming the file on a malformed suit file, a file name clash, or if the written
// file does not read back as a valid suit.
bool writeSuitFileWithIdentifiedJoint(const std::string& suitFile, const std::string& joint,
                                      const std::string& majorLoopFile, const std::string& reversalCurveFile,
                                      const std::string& folder);

}  // namespace emusim
