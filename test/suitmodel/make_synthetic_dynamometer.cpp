// Writes the shipped SYNTHETIC dynamometer sample (models/samples/elbow_dynamometer_synthetic.csv):
// the shipped elbow loop's generated-family model (defaults) driven along
// shippedSampleProgramme() with shippedSampleNoise(). usage: make_synthetic_dynamometer MODELS_DIR OUTPUT
#include "SyntheticDynamometer.h"
#include "emusim/foundation/FileOutput.h"
#include "emusim/foundation/ToolMain.h"

#include <cstdio>
#include <string>

namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

int run(int argc, char** argv) {
  if (argc != 3) throw emusim::UsageError{"usage: make_synthetic_dynamometer MODELS_DIR OUTPUT"};
  const std::string models = argv[1];
  const emusim::PreisachModel truth = emusim::PreisachModel::fromMajorLoopFile(models + "/emu/elbow.csv");
  const emusim::test::AngleProgramme p = emusim::test::shippedSampleProgramme();
  const emusim::test::NoiseLevel noise = emusim::test::shippedSampleNoise();
  const emusim::test::SyntheticRecording r = emusim::test::synthesize(truth, p, noise);
  std::string turning;
  for (double a : p.turning_deg) turning += (turning.empty() ? "" : " ") + fixed(a, 0);
  std::string s =
      "# SYNTHETIC dynamometer recording of an EMU elbow: NOT MEASURED DATA (models/SOURCES.md [S13]).\n"
      "# Made by test/suitmodel/make_synthetic_dynamometer (test/suitmodel/SyntheticDynamometer.h).\n"
      "# Model: the shipped elbow loop models/emu/elbow.csv (itself an estimate [E], SOURCES.md [S1]),\n"
      "#   generated power-law family p = 2, 2 deg grid, bilinear cells; history starts ascending at 0 deg.\n"
      "# Angle programme (turning angles, deg): " + turning + ";\n"
      "#   half-cosine legs, mean speed " + fixed(p.meanSpeed_degPerS, 0) + " deg/s, sampled at " + fixed(p.sampleRate_Hz, 0) + " Hz.\n"
      "# Noise: Gaussian, sigma " + fixed(noise.torqueSigma_Nm, 2) + " N m on the torque and " + fixed(noise.angleSigma_deg, 2) +
      " deg on the angle (the torque is the model's at the true angle),\n"
      "#   std::mt19937_64 seed " + std::to_string(noise.seed) + " with Box-Muller deviates; values rounded to 1e-4.\n"
      "# Columns: time_s; angle_deg = elbow flexion; torque_Nm = suit torque, positive toward smaller angles.\n"
      "time_s,angle_deg,torque_Nm\n";
  for (std::size_t i = 0; i < r.time_s.size(); ++i)
    s += fixed(r.time_s[i], 2) + "," + fixed(r.angle_deg[i], 4) + "," + fixed(r.torque_Nm[i], 4) + "\n";
  emusim::writeFileAtomically(argv[2], s);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return emusim::runToolMain(run, argc, argv); }
