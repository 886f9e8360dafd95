#pragma once
// Parameters of the identification of a suit joint from a dynamometer recording
// (SuitJointIdentification.h). Angles in degrees, as the recording has them.

namespace emusim {

// The smallest reversal threshold accepted (deg). A dynamometer's angle is read to about
// 0.01 deg at best (encoder and printed resolution; the shipped sample is rounded to 1e-4 deg
// and has 0.05 deg of noise): a threshold below that declares a reversal at every jitter of
// the reading, so the legs would be a sample or two long instead of the motion's.
constexpr double kMinReversalThreshold_deg = 0.01;

struct IdentificationOptions {
  // Reversal rule (hysteresis on the angle): while rising, the running maximum becomes a
  // reversal once the angle has fallen this far below it (and mirrored while falling). It must
  // exceed the angle noise's peak-to-peak (a few sigma) and be shorter than the smallest
  // intended leg; motion inside it is treated as noise on one leg.
  double reversalThreshold_deg = 2.0;
  // A turning point within this of the recording's lowest (highest) turning angle counts as
  // reaching negative (positive) saturation, i.e. wiping the joint's memory.
  double saturationBand_deg = 1.0;
  // Grid of the major loop, of the reversal curves and of the Everett nodes (the default is
  // SurfaceOptions' 2 degrees, so a model read back from the files has the same nodes).
  double gridSpacing_deg = 2.0;
  // Each grid value is a weighted local linear fit of the samples within this many grid
  // spacings of the node (triangular weights): it averages the noise of every pass nearby.
  double fitWindow_spacings = 1.0;
  // Least samples a branch needs within the window of each node.
  int minSamplesPerNode = 3;
  // The loop must enclose an area of at least this many standard errors (else: not hysteretic).
  double minLoopAreaStandardErrors = 3.0;

  // Throws emusim::Error naming the option and its bound: an angle, window or factor that is
  // not finite and > 0, a reversal threshold below kMinReversalThreshold_deg, fewer than 2
  // samples per node. SuitJointIdentification::fromRecording calls it.
  void validate() const;
};

}  // namespace emusim
