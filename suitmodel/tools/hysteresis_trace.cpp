// hysteresis_trace: runs a suit joint's Preisach model along a recorded angle sequence, or
// writes its Everett surface on a grid. See --help.
#include "emusim/foundation/CommandLine.h"
#include "emusim/foundation/Error.h"
#include "emusim/foundation/ToolMain.h"
#include "emusim/foundation/CsvTable.h"
#include "emusim/foundation/FileOutput.h"
#include "emusim/foundation/NumberFormat.h"
#include "emusim/suitmodel/MajorLoopFile.h"
#include "emusim/suitmodel/PreisachModel.h"
#include "emusim/foundation/Units.h"

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>

namespace {

const char* kSignature = "written by emusim hysteresis_trace";
const char* kWhat = "hysteresis_trace: runs a suit joint's Preisach model along a recorded angle sequence, or writes "
                    "its Everett surface on a grid";
const char* kNotes =
    "Modes:\n"
    "  hysteresis_trace --joint elbow|shoulder|knee|ankle|PATH --input FILE --output FILE\n"
    "                   [--initial ascending|descending] [model options]\n"
    "  hysteresis_trace --joint J --everett STEP_DEG --output FILE [model options]\n"
    "Trace mode: FILE is a CSV with a column angle_deg (other columns ignored). The output CSV\n"
    "has angle_deg,torque_Nm, one row per input row, in order, at full double precision. The\n"
    "model starts on the given initial branch (ascending: came up from the minimum angle) at the\n"
    "first row's angle; every change of direction is a reversal.\n"
    "Everett mode: writes alpha_deg,beta_deg,everett_Nm on a STEP_DEG grid over the triangle\n"
    "min <= beta <= alpha <= max (thesis Figure 4.2).\n"
    "Both outputs start with the line '# written by emusim hysteresis_trace'; an existing FILE\n"
    "without it, or FILE equal to an input, is not overwritten.\n"
    "Torque: N m, positive when the suit pushes the joint toward smaller angles.\n";

using Usage = emusim::UsageError;

// A number the command line has checked (CommandLine.h's rules).
double parseNumber(const std::string& text) {
  double v = 0;
  emusim::parseFiniteNumber(text, v);
  return v;
}

// The options given, by name; exitNow set after --help or --version.
std::map<std::string, std::string> parseOptions(int argc, char** argv, std::optional<int>& exitNow) {
  auto app = emusim::makeCommandLine("hysteresis_trace", kWhat, kNotes);
  std::map<std::string, std::string> given;
  std::map<std::string, std::string> value;  // bound to CLI11; copied into `given` if given
  app->add_option("--joint", value["--joint"], "a shipped suit joint (elbow, shoulder, knee, ankle) or a major-loop file")
      ->type_name("NAME|PATH");
  app->add_option("--input", value["--input"], "trace mode: the angle sequence (CSV with a column angle_deg)")->type_name("FILE");
  app->add_option("--output", value["--output"], "the CSV to write; required")->type_name("FILE");
  app->add_option("--initial", value["--initial"], "trace mode: the branch the model starts on")
      ->type_name("ascending|descending")->default_str("ascending");
  emusim::addNumber(*app, "--everett", value["--everett"], emusim::positiveNumber(), "STEP_DEG",
                    "Everett mode: the grid step, deg");
  app->add_option("--reversal-curves", value["--reversal-curves"],
                  "measured first-order reversal curves (reversal_angle_deg,angle_deg,torque_Nm) instead of --joint")
      ->type_name("FILE");
  app->add_option("--family", value["--family"], "reversal curves generated from the major loop")
      ->type_name("powerlaw|thesis")->default_str("powerlaw");
  app->add_option("--interpolation", value["--interpolation"], "Everett cells (bilinear: as the thesis)")
      ->type_name("bilinear|smooth")->default_str("bilinear");
  emusim::addNumber(*app, "--node-spacing", value["--node-spacing"], emusim::positiveNumber(), "DEG",
                    "Everett node spacing, and for a generated family the spacing of its reversal curves, deg (2: the "
                    "thesis grid); at least range/2000", "2");
  if ((exitNow = emusim::parseCommandLine(*app, argc, argv))) return given;
  for (const auto& [name, v] : value)
    if (app->count(name)) given[name] = v;
  return given;
}

int run(int argc, char** argv) {
  std::optional<int> exitNow;
  std::map<std::string, std::string> opt = parseOptions(argc, argv, exitNow);
  if (exitNow) return *exitNow;  // --help, --version
  if (!opt.count("--output")) throw Usage{"--output FILE is required"};
  emusim::requireReplaceableFile("--output", opt["--output"], kSignature,
                                 {{"--input", opt.count("--input") ? opt["--input"] : ""},
                                  {"--joint", opt.count("--joint") ? opt["--joint"] : ""},
                                  {"--reversal-curves", opt.count("--reversal-curves") ? opt["--reversal-curves"] : ""}});
  if (opt.count("--joint") == opt.count("--reversal-curves"))
    throw Usage{"give exactly one of --joint and --reversal-curves"};
  if (opt.count("--everett") == opt.count("--input"))
    throw Usage{"give exactly one of --input FILE (trace) and --everett STEP_DEG (surface)"};

  emusim::FamilyOptions family;
  if (opt.count("--family")) {
    if (opt["--family"] == "thesis") family.construction = emusim::FamilyConstruction::ThesisAppendixA;
    else if (opt["--family"] != "powerlaw") throw Usage{"--family must be powerlaw or thesis"};
  }
  emusim::SurfaceOptions surface;
  if (opt.count("--interpolation")) {
    if (opt["--interpolation"] == "smooth") surface.interpolation = emusim::SurfaceInterpolation::SmoothMonotone;
    else if (opt["--interpolation"] != "bilinear") throw Usage{"--interpolation must be bilinear or smooth"};
  }
  if (opt.count("--node-spacing")) {
    // Both grids: nodes finer than the curves would only interpolate linearly between curves.
    surface.nodeSpacing_deg = parseNumber(opt["--node-spacing"]);
    family.curveSpacing_deg = surface.nodeSpacing_deg;
  }
  emusim::InitialBranch initial = emusim::InitialBranch::Ascending;
  if (opt.count("--initial")) {
    if (opt["--initial"] == "descending") initial = emusim::InitialBranch::Descending;
    else if (opt["--initial"] != "ascending") throw Usage{"--initial must be ascending or descending"};
  }

  const emusim::PreisachModel model =
      opt.count("--joint")
          ? emusim::PreisachModel::fromMajorLoopFile(emusim::majorLoopFileForJoint(opt["--joint"]), family, surface)
          : emusim::PreisachModel::fromReversalCurveFile(opt["--reversal-curves"], surface);

  std::string out;
  if (opt.count("--everett")) {
    const double step_deg = parseNumber(opt["--everett"]);
    const emusim::EverettSurface& s = model.surface();
    const double lo = s.minAngle_rad() * emusim::kDegPerRad, hi = s.maxAngle_rad() * emusim::kDegPerRad;
    // Counted in double and checked before any conversion to an integer: a tiny step gives a
    // count far beyond every integer type.
    const double intervals = std::floor((hi - lo) / step_deg + 1e-9);
    if (!(intervals <= 2000)) {  // the triangle has (n + 1)(n + 2) / 2 rows: at most about 2 million
      std::ostringstream count;
      if (intervals < 1e15) count << std::fixed << std::setprecision(0) << intervals + 1;
      else count << std::setprecision(3) << intervals + 1;
      throw Usage{"--everett " + emusim::printable(opt["--everett"]) + " deg gives " + count.str() +
                  " angles over the " + std::to_string(hi - lo) + " deg range; at most 2001 are allowed"};
    }
    const long n = static_cast<long>(intervals);
    out = "alpha_deg,beta_deg,everett_Nm\n";
    for (long i = 0; i <= n; ++i)
      for (long j = 0; j <= i; ++j) {
        const double a = lo + i * step_deg, b = lo + j * step_deg;
        out += emusim::formatFullPrecision(a) + "," + emusim::formatFullPrecision(b) + "," +
               emusim::formatResult(s.everett_Nm(a * emusim::kRadPerDeg, b * emusim::kRadPerDeg), "everett_Nm",
                                    static_cast<std::size_t>(i * (i + 1) / 2 + j + 1)) + "\n";
      }
  } else {
    const emusim::CsvTable input = emusim::CsvTable::readFile(opt["--input"]);
    const std::vector<double> angle_deg = input.column("angle_deg");
    emusim::PreisachHistory history = model.makeHistory(initial, angle_deg.front() * emusim::kRadPerDeg);
    out = "angle_deg,torque_Nm\n";
    for (std::size_t r = 0; r < angle_deg.size(); ++r) {
      const double torque = model.advance(history, angle_deg[r] * emusim::kRadPerDeg);
      out += emusim::formatFullPrecision(angle_deg[r]) + "," + emusim::formatResult(torque, "torque_Nm", r + 1) + "\n";
    }
  }
  // The first line names the writer: an existing --output without it is not overwritten.
  emusim::writeFileAtomically(opt["--output"], std::string("# ") + kSignature + "\n" + out);
  std::cout << "wrote: " << opt["--output"] << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return emusim::runToolMain(run, argc, argv); }
