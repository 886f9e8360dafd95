#pragma once
// Options of the payload translation task (thesis section 3.3.2: the Spartan payload).
#include "emusim/tasks/ModelScaling.h"
#include "emusim/tasks/PayloadPath.h"

#include <string>

namespace emusim {

enum class LowerBody {
  // Ankles, knees, hips and lumbar locked (thesis 3.3.2.1). The arms then have one redundant
  // degree of freedom each; the shoulder's axial rotation is held at its initial value so the
  // hand path alone determines the arm posture, as the thesis's inverse kinematics did
  // (suited and unsuited postures identical, its Figure 4.3).
  Rigid,
  // Every joint free, moving under passive impedance (and the suit) (thesis 3.3.2.2).
  Compliant,
};

struct PayloadTaskOptions {
  LowerBody lowerBody = LowerBody::Rigid;
  bool suited = false;
  // Thesis eq. 3.16: 0.25 m in 10 s, sinusoidal velocity, pulled straight toward the astronaut
  // (-x, posterior) in the horizontal plane ("0 deg with respect to inertial space").
  PayloadPath path = PayloadPath::sinusoidalVelocity(SimTK::Vec3(-1, 0, 0), 0.25, 10.0);
  double payloadMass_kg = 1200.0;                 // [M] Schaffner et al. 1997 (models/SOURCES.md [S10])
  SimTK::Vec3 payloadSize_m{2.0, 1.2, 1.2};       // [E] equivalent uniform box (models/SOURCES.md [S10])
  double payloadInertiaScale = 1.0;               // multiplies the box's inertia only (sensitivity)
  double recordInterval_s = 0.01;                 // states recorded every 10 ms (at most 100000 frames)
  double integratorAccuracy = 1e-6;               // Runge-Kutta-Merson relative accuracy
  // The astronaut may first hold the payload still for this long (t < 0, not recorded). From the
  // equilibrium start (below) nothing moves during a hold; with equilibriumStart = false it lets
  // the body settle dynamically instead. Default 0, as the thesis. At most 60 s.
  double hold_s = 0.0;
  // Start from static equilibrium (default): with a compliant lower body the thesis's posture is
  // only the initial guess of a static solve (StaticEquilibrium.h) of the whole body, payload
  // held at its start, under the passive joints and the suit; the pull then starts with no
  // start-up transient. false: start in the thesis's posture as it is (a transient follows
  // wherever it is not an equilibrium). No effect with a rigid lower body, whose arms the hand
  // path and the axial holds determine completely.
  bool equilibriumStart = true;
  std::string postureFile;                        // empty: models/astronaut/initial_posture.xml
  std::string suitFile;                           // empty: models/emu/suit.csv
  ModelScaling scaling;                           // estimated parameters as in the files by default

  // Options from a task definition file (models/tasks/spartan_payload.csv): CSV
  // `parameter,value,unit,source` with payload_mass (kg), payload_size_x/y/z (m),
  // path_distance (m), path_duration (s), path_direction_x/y/z; the other options keep their
  // defaults. Errors name the file and line (unknown or repeated parameter, wrong unit) or the
  // parameter that is missing.
  static PayloadTaskOptions fromTaskFile(const std::string& path);
};

}  // namespace emusim
