// identify_suit_joint: a suit joint's Preisach model identified from a dynamometer recording.
// See --help and SuitJointIdentification.h for the method.
#include "emusim/foundation/CommandLine.h"
#include "emusim/foundation/CsvTable.h"
#include "emusim/foundation/Error.h"
#include "emusim/foundation/FileOutput.h"
#include "emusim/foundation/OutputFolder.h"
#include "emusim/foundation/QuantityTable.h"
#include "emusim/foundation/ModelFiles.h"
#include "emusim/foundation/NumberFormat.h"
#include "emusim/foundation/PythonScripts.h"
#include "emusim/foundation/ToolMain.h"
#include "emusim/foundation/Units.h"
#include "emusim/humanmodel/UrdfDescription.h"
#include "emusim/suitmodel/IdentificationReport.h"
#include "emusim/suitmodel/IdentifiedSuitFile.h"
#include "emusim/suitmodel/MajorLoop.h"
#include "emusim/suitmodel/PreisachModel.h"
#include "emusim/suitmodel/SuitJointIdentification.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <unistd.h>


namespace {

namespace fs = std::filesystem;
using Usage = emusim::UsageError;

const char* kWhat = "identify_suit_joint: a suit joint's Preisach model identified from a dynamometer recording";
const char* kNotes =
    "FILE: dynamometer recording, CSV time_s,angle_deg,torque_Nm (leading '#' lines are its\n"
    "provenance; torque positive when the suit pushes toward smaller angles), any number of\n"
    "flexion-extension cycles, noisy. Writes DIR whole (built beside it, moved into place when\n"
    "complete; an existing DIR is replaced only if identify_suit_joint wrote it and nothing in it\n"
    "has changed since; --data and --suit may not lie inside DIR):\n"
    "  NAME_major_loop.csv       major loop (angle_deg,torque_increasing_Nm,torque_decreasing_Nm)\n"
    "  NAME_reversal_curves.csv  reversal curves (reversal_angle_deg,angle_deg,torque_Nm); both\n"
    "                            can be named in suit.csv (major_loop_file, reversal_curve_file)\n"
    "  NAME_replay.csv           time_s,angle_deg,torque_measured_Nm,torque_model_Nm\n"
    "  NAME_measured_curves.csv  the measured reversal curves averaged onto the grid (inspection)\n"
    "  report.md, report.csv     errors of the replayed model, coverage of the Preisach triangle\n"
    "  NAME_identification.png   data vs model, and the Everett surface (matplotlib)\n"
    "  suit.csv                  when NAME is a joint of the suit file (--suit; e.g. elbow): that suit\n"
    "                            with NAME's rows (both sides) on the identified files and copies of its\n"
    "                            other loops, for inverse_dynamics --suit-joints DIR/suit.csv\n";

// The string options given (by name) and the numbers into `numbers`; exitNow set after --help
// or --version.
std::map<std::string, std::string> parseOptions(int argc, char** argv, std::optional<int>& exitNow,
                                                emusim::IdentificationOptions& numbers) {
  auto app = emusim::makeCommandLine("identify_suit_joint", kWhat, kNotes);
  std::map<std::string, std::string> text;
  std::string data, output, joint = "joint", suit;
  bool noFigure = false;
  app->add_option("--data", data, "the dynamometer recording (see below); required")->type_name("FILE");
  app->add_option("--output", output, "the folder to write (see below); required")->type_name("DIR");
  app->add_option("--joint", joint, "name of the joint in file names and reports")->type_name("NAME")->capture_default_str();
  app->add_option("--suit", suit, "the suit file DIR/suit.csv is based on")->type_name("FILE")->default_str("models/emu/suit.csv");
  emusim::addNumber(*app, "--reversal-threshold", numbers.reversalThreshold_deg, emusim::positiveNumber(), "DEG",
                    "a reversal is declared once the angle has come back this far from its running extreme, deg "
                    "(above the angle noise)");
  emusim::addNumber(*app, "--saturation-band", numbers.saturationBand_deg, emusim::positiveNumber(), "DEG",
                    "turning points this close to the lowest/highest angle count as saturation, deg");
  emusim::addNumber(*app, "--grid-spacing", numbers.gridSpacing_deg, emusim::positiveNumber(), "DEG",
                    "grid of the loop, curves and Everett nodes, deg (2: as suit.csv's models use)");
  app->add_flag("--no-figure", noFigure, "do not draw the figure");
  if ((exitNow = emusim::parseCommandLine(*app, argc, argv))) return text;
  for (const auto& [name, value] : {std::pair<const char*, const std::string&>{"--data", data}, {"--output", output},
                                    {"--joint", joint}, {"--suit", suit}})
    if (app->count(name)) text[name] = value;
  if (noFigure) text["--no-figure"] = "1";
  return text;
}

std::string commentBlock(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += "#   " + l + "\n";
  return s;
}

std::string majorLoopText(const emusim::MajorLoop& loop, const std::string& joint, const std::string& data,
                          const std::vector<std::string>& provenance) {
  std::string s = "# " + joint + " major hysteresis loop identified by identify_suit_joint from " + data + "\n" +
                  "# (major branches averaged onto the grid; see report.md beside this file). Data provenance:\n" +
                  commentBlock(provenance) +
                  "# Columns: angle_deg; torque_increasing_Nm / torque_decreasing_Nm = suit torque while the angle\n"
                  "#   rises / falls (N m, positive toward smaller angles). The branches meet at both ends.\n"
                  "angle_deg,torque_increasing_Nm,torque_decreasing_Nm\n";
  for (std::size_t j = 0; j < loop.angles_rad().size(); ++j)
    s += emusim::formatFullPrecision(loop.angles_rad()[j] * emusim::kDegPerRad) + "," +
         emusim::formatFullPrecision(loop.increasingTorques_Nm()[j]) + "," +
         emusim::formatFullPrecision(loop.decreasingTorques_Nm()[j]) + "\n";
  return s;
}

std::string curvesText(const std::vector<emusim::ReversalCurve>& curves, const std::string& header) {
  std::string s = header + "reversal_angle_deg,angle_deg,torque_Nm\n";
  for (const auto& c : curves)
    for (std::size_t j = 0; j < c.angle_rad.size(); ++j)
      s += emusim::formatFullPrecision(c.reversal_rad * emusim::kDegPerRad) + "," +
           emusim::formatFullPrecision(c.angle_rad[j] * emusim::kDegPerRad) + "," +
           emusim::formatFullPrecision(c.torque_Nm[j]) + "\n";
  return s;
}

std::vector<emusim::ReversalCurve> asCurves(const std::vector<emusim::MeasuredReversalCurve>& measured) {
  std::vector<emusim::ReversalCurve> out;
  for (const auto& m : measured) out.push_back({m.reversal_rad, m.angle_rad, m.torque_Nm});
  return out;
}

std::string replayText(const emusim::DynamometerRecording& rec, const emusim::RecordingReplay& replay) {
  std::string s = "time_s,angle_deg,torque_measured_Nm,torque_model_Nm\n";
  for (std::size_t i = 0; i < rec.size(); ++i)
    s += emusim::formatFullPrecision(rec.time_s[i]) + "," + emusim::formatFullPrecision(rec.angle_rad[i] * emusim::kDegPerRad) +
         "," + emusim::formatFullPrecision(rec.torque_Nm[i]) + "," +
         emusim::formatResult(replay.modelTorque_Nm[i], "torque_model_Nm", i + 1) + "\n";
  return s;
}

// Runs plot_identification.py (beside this program) on the output folder.
void drawFigure(const std::string& folder, const std::string& joint) {
  emusim::runPythonScript(emusim::scriptBesideProgram("plot_identification.py"), {folder, joint},
                          "nothing written (use --no-figure to skip the figure)");
}

std::string checkedJointName(const std::string& joint) {
  bool ok = !joint.empty();
  for (char c : joint) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-');
  if (!ok) throw Usage{"--joint NAME may contain letters, digits, '_' and '-' only, got '" + emusim::printable(joint) + "'"};
  return joint;
}

// The shipped astronaut's range of motion of the suit joint `joint` (e.g. "elbow": r_elbow and
// l_elbow of the suit file) as suit angles, deg: each coordinate's URDF limits mapped by the suit
// file's sign and offset. Empty when `joint` is no joint of the suit file.
std::vector<std::pair<std::string, std::array<double, 2>>> suitAngleRanges_deg(const std::string& suitFile,
                                                                               const std::string& joint) {
  const emusim::CsvTable suit = emusim::CsvTable::readFile(suitFile);
  const emusim::UrdfDescription urdf = emusim::UrdfDescription::readFile(emusim::modelFile("astronaut/astronaut.urdf"));
  std::vector<std::pair<std::string, std::array<double, 2>>> ranges;
  const std::vector<std::string> names = suit.textColumn("suit_joint"), coords = suit.textColumn("coordinate");
  for (std::size_t r = 0; r < suit.rowCount(); ++r) {
    if (emusim::suitJointWithoutSide(names[r]) != joint || !urdf.hasJoint(coords[r]) || !urdf.joint(coords[r]).hasLimits) continue;
    const double sign = suit.value(r, suit.columnIndex("sign")), offset = suit.value(r, suit.columnIndex("offset_deg"));
    const double a = sign * urdf.joint(coords[r]).lower * emusim::kDegPerRad + offset,
                 b = sign * urdf.joint(coords[r]).upper * emusim::kDegPerRad + offset;
    ranges.push_back({coords[r], {std::min(a, b), std::max(a, b)}});
  }
  return ranges;
}

// A recording of a named suit joint must lie inside that joint's range of motion, within the
// passive stop's 5 deg allowance (as every simulated motion, JointRangeCheck.h), and sweep at
// least a tenth of it (a plausibility bound: a loop over less covers little of what a task
// moves through, and a loop in radians in the angle_deg column spans under 3 'deg'). A
// recording in radians, or of another joint, is refused before anything is identified or written.
void checkAnglesPlausible(const emusim::DynamometerRecording& rec, const std::string& joint, const std::string& suitFile) {
  constexpr double kAllowance_deg = 5.0, kMinSpanFraction = 0.1;
  double lo_deg = HUGE_VAL, hi_deg = -HUGE_VAL;
  for (double v : rec.angle_rad) lo_deg = std::min(lo_deg, v * emusim::kDegPerRad), hi_deg = std::max(hi_deg, v * emusim::kDegPerRad);
  for (const auto& [coordinate, range] : suitAngleRanges_deg(suitFile, joint)) {
    if (hi_deg - lo_deg < kMinSpanFraction * (range[1] - range[0])) {
      std::ostringstream m;
      m.precision(4);
      m << rec.source << ": the recording spans " << lo_deg << " .. " << hi_deg << " deg, less than a tenth of the "
        << joint << "'s range of motion [" << range[0] << ", " << range[1] << "] deg (suit angle on " << coordinate
        << "): implausible for a major loop of the " << joint
        << (hi_deg - lo_deg < 2 * emusim::kPi ? " (radians in the angle_deg column?)" : "");
      throw emusim::Error(m.str());
    }
    for (std::size_t i = 0; i < rec.size(); ++i) {
      const double a = rec.angle_rad[i] * emusim::kDegPerRad;
      if (a >= range[0] - kAllowance_deg && a <= range[1] + kAllowance_deg) continue;
      std::ostringstream m;
      m.precision(4);
      m << rec.where(i) << ": angle " << a << " deg is implausible for the " << joint << ": its suit angle on "
        << coordinate << " spans [" << range[0] << ", " << range[1] << "] deg (+ " << kAllowance_deg
        << " deg allowance; the shipped astronaut's range of motion)";
      throw emusim::Error(m.str());
    }
  }
}

int run(int argc, char** argv) {
  std::optional<int> exitNow;
  emusim::IdentificationOptions options;
  std::map<std::string, std::string> opt = parseOptions(argc, argv, exitNow, options);
  if (exitNow) return *exitNow;  // --help, --version
  if (!opt.count("--data")) throw Usage{"--data FILE is required"};
  if (!opt.count("--output")) throw Usage{"--output DIR is required"};
  const std::string joint = checkedJointName(opt.count("--joint") ? opt["--joint"] : "joint");
  const emusim::DynamometerRecording rec = emusim::DynamometerRecording::readFile(opt["--data"]);
  const std::string suitFile = opt.count("--suit") ? opt["--suit"] : emusim::modelFile("emu/suit.csv");
  checkAnglesPlausible(rec, joint, suitFile);
  const emusim::SuitJointIdentification id = emusim::SuitJointIdentification::fromRecording(rec, options);

  emusim::OutputFolder out(opt["--output"], "identify_suit_joint");
  out.refuseInputsInside({{"--data", opt["--data"]}, {"--suit", suitFile}});
  emusim::IdentificationReport report;
  report.joint = joint;
  report.dataFile = opt["--data"];
  report.majorLoopFile = joint + "_major_loop.csv";
  report.reversalCurveFile = joint + "_reversal_curves.csv";
  report.options = options;
  report.identification = &id;
  const std::string source = "# " + joint + " first-order reversal curves identified by identify_suit_joint from " +
                             report.dataFile + "\n# (" + report.modelSummary() + "; see report.md). Data provenance:\n" +
                             commentBlock(rec.provenance);
  emusim::writeFileAtomically(out.path(report.majorLoopFile), majorLoopText(id.majorLoop(), joint, report.dataFile, rec.provenance));
  emusim::writeFileAtomically(out.path(report.reversalCurveFile), curvesText(id.family().curves(), source));
  emusim::writeFileAtomically(out.path(joint + "_measured_curves.csv"),
                              curvesText(asCurves(id.measuredCurves()),
                                         "# measured reversal curves of " + report.dataFile +
                                             " averaged onto the grid (noisy; for inspection, not a model file)\n"));
  // The report is about the files as written: both are read back with the ordinary readers.
  emusim::MajorLoop::fromCsvFile(out.path(report.majorLoopFile));
  const emusim::PreisachModel model = emusim::PreisachModel::fromReversalCurveFile(out.path(report.reversalCurveFile));
  report.replay = emusim::RecordingReplay::run(model, rec, id.initialBranch());
  emusim::writeFileAtomically(out.path(joint + "_replay.csv"), replayText(rec, report.replay));
  emusim::writeFileAtomically(out.path("report.md"), report.markdown());
  emusim::writeFileAtomically(out.path("report.csv"), report.csv());
  const bool suitWritten = emusim::writeSuitFileWithIdentifiedJoint(suitFile, joint, report.majorLoopFile,
                                                                    report.reversalCurveFile, out.stagingFolder().string());
  if (!opt.count("--no-figure")) drawFigure(out.stagingFolder().string(), joint);
  out.commit();
  // The summary for people (ConsoleTable's rounding), from the report.csv just written.
  std::cout << joint << ": " << report.modelSummary() << "\n\n"
            << emusim::quantityTable(opt["--output"] + "/report.csv",
                                     {"samples", "reversals", "reversal_curves_used", "power_law_exponent", "loop_area_J",
                                      "replay_rms_error_Nm", "replay_max_error_Nm", "triangle_measured_fraction",
                                      "triangle_interpolated_fraction", "triangle_extrapolated_fraction"}).text()
            << "\n"
            << (suitWritten ? "  suit file with this joint: " + opt["--output"] + "/suit.csv (inverse_dynamics --suit-joints)\n"
                            : "  no suit.csv: '" + joint + "' is no joint of " + suitFile + "\n");
  std::cout << "wrote: " << opt["--output"] << "/\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return emusim::runToolMain(run, argc, argv); }
