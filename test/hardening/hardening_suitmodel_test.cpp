// Hardening regressions of the Preisach core (issue 10): inputs that crashed, hung or gave a
// silent wrong answer. Each test failed (crashed, timed out or asserted) on the code before
// the fix; the CTest TIMEOUT of this executable is the guard of the hang tests.
#include "emusim/foundation/Error.h"
#include "emusim/foundation/CsvTable.h"
#include "emusim/suitmodel/MajorLoop.h"
#include "emusim/suitmodel/PreisachModel.h"
#include "emusim/suitmodel/SuitDefinition.h"
#include "emusim/suitmodel/TransitionFamily.h"
#include "emusim/foundation/Units.h"

#include "../suitmodel/test_support.h"
#include "HardeningSupport.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <string>

using namespace emusim;
using emusim::test::messageOf;
using emusim::test::TempFile;

namespace {

// A major loop from 0 to max_deg: increasing 0 -> 5 -> 10 N m, decreasing 0 -> 3 -> 10 N m.
std::string loopCsv(double max_deg) {
  char text[256];
  std::snprintf(text, sizeof text,
                "angle_deg,torque_increasing_Nm,torque_decreasing_Nm\n0,0,0\n%.17g,5,3\n%.17g,10,10\n",
                max_deg / 2, max_deg);
  return text;
}

PreisachModel modelOf(const std::string& loopFile, double spacing_deg,
                      FamilyConstruction construction = FamilyConstruction::PowerLaw) {
  FamilyOptions f;
  f.construction = construction;
  f.curveSpacing_deg = spacing_deg;
  SurfaceOptions s;
  s.nodeSpacing_deg = spacing_deg;
  return PreisachModel::fromMajorLoopFile(loopFile, f, s);
}

}  // namespace

TEST_CASE("Hardening: a loop spanning almost no angle is rejected, not dereferenced", "[hardening]") {
  // Before: uniformGridNodes gave one node, the family was empty and generate() read
  // curves.back() (segfault).
  const TempFile loop("tiny_range.csv", loopCsv(1e-9));
  CHECK_THAT(messageOf([&] { modelOf(loop.path(), 2.0); }), Catch::Contains("too short for a grid"));
  CHECK_THAT(messageOf([&] { modelOf(loop.path(), 1e-12); }), Catch::Contains("too short for a grid"));
  // The same loop named by a suit definition.
  const TempFile suit("tiny_suit.csv",
                      "suit_joint,coordinate,major_loop_file,initial_branch,sign,offset_deg,damping_Nms_per_rad\n"
                      "elbow,r_elbow,emusim_test_" + std::to_string(::getpid()) + "_tiny_range.csv,ascending,1,0,10\n");
  CHECK_THAT(messageOf([&] { SuitDefinition::readFile(suit.path()); }), Catch::Contains("too short for a grid"));
}

TEST_CASE("Hardening: a node spacing larger than the range gives one cell", "[hardening]") {
  // Before: a spacing of 1e300 deg left one node (segfault); now the grid is the loop's two ends.
  const PreisachModel m = modelOf(emusim::test::shippedLoop("elbow"), 1e300);
  REQUIRE(m.surface().nodeCount() == 2);
  PreisachHistory h = m.makeHistory(InitialBranch::Ascending, m.surface().minAngle_rad());
  CHECK(std::isfinite(m.advance(h, m.surface().maxAngle_rad())));
  CHECK(m.advance(h, m.surface().maxAngle_rad()) == Approx(m.surface().positiveSaturation_Nm()));
}

TEST_CASE("Hardening: last two grid nodes closer than 1e-12 rad", "[hardening]") {
  // 0.05-degree nodes on a range 9.5e-13 rad longer than 100 of them. Before: the curve at the
  // maximum angle was skipped as "not reaching" the node below it, the surface read past its
  // anchor array (AddressSanitizer: heap-buffer-overflow) and a valid loop was rejected as
  // "negative Preisach density". Now the short remainder joins the last cell.
  const double spacing_deg = 0.05;
  const double max_deg = 100 * spacing_deg + 9.5e-13 * kDegPerRad;
  const TempFile loop("close_nodes.csv", loopCsv(max_deg));
  const PreisachModel m = modelOf(loop.path(), spacing_deg);
  const MajorLoop major = MajorLoop::fromCsvFile(loop.path());
  PreisachHistory h = m.makeHistory(InitialBranch::Ascending, 0.0);
  for (double a_deg : {1.0, 2.5, 4.0, max_deg})
    CHECK(m.advance(h, a_deg * kRadPerDeg) == Approx(major.increasingTorque_Nm(a_deg * kRadPerDeg)).margin(1e-3));
  // No two nodes closer than a millionth of the spacing.
  const auto& nodes = m.surface().nodes_rad();
  for (std::size_t i = 1; i < nodes.size(); ++i) CHECK(nodes[i] - nodes[i - 1] > 1e-6 * spacing_deg * kRadPerDeg);
}

TEST_CASE("Hardening: the thesis construction checks the loop's range before allocating", "[hardening]") {
  // Before: a loop spanning 1e9 deg allocated 1-degree steps for every curve (tens of GB) before
  // the grid check; 1e12 deg overflowed the step count's int.
  for (double range : {1e9, 1e12, 1e300}) {
    const TempFile loop("huge_range.csv", loopCsv(range));
    CHECK_THAT(messageOf([&] { modelOf(loop.path(), 2.0, FamilyConstruction::ThesisAppendixA); }),
               Catch::Contains("thesis construction") || Catch::Contains("too fine"));
  }
}

TEST_CASE("Hardening: the CSV splitter is linear in a quoted line's length", "[hardening]") {
  // A 4 MB field of quotes after a letter (each quote used to copy the field so far: minutes).
  const std::string quotes(4u << 20, '"');
  const CsvTable t = CsvTable::parse("a,b\nx" + quotes + ",1\n", "quotes.csv");
  REQUIRE(t.rowCount() == 1);
  CHECK(t.text(0, 0).size() == quotes.size() + 1);
  // A quoted field of 4 MB with doubled quotes inside, and 1 M short quoted fields.
  std::string quoted = "\"";
  for (int i = 0; i < (1 << 20); ++i) quoted += "a\"\"b";
  quoted += "\"";
  CHECK(CsvTable::parse("a\n" + quoted + "\n", "q.csv").text(0, 0).size() == 3u << 20);
  // 256 k columns: distinct names in the header (duplicates were looked for in n^2), quoted
  // fields in the row.
  std::string header = "c0", row = "\"0\"";
  for (int i = 1; i < (1 << 18); ++i) {
    header += ",c" + std::to_string(i);
    row += ",\" \"";
  }
  CHECK(CsvTable::parse(header + "\n" + row + "\n", "m.csv").header().size() == 1u << 18);
  CHECK_THAT(messageOf([&] { CsvTable::parse(header + ",c7\n" + row + ",1\n", "d.csv"); }),
             Catch::Contains("duplicate column 'c7'"));
}

TEST_CASE("Hardening: a data row starting with # is a row, not a comment", "[hardening]") {
  // Before: the row was dropped silently and the output had fewer rows than the input.
  const CsvTable t = CsvTable::parse("# provenance\nname,angle_deg\n#1,10\nb,20\n", "hash.csv");
  CHECK(t.comments().size() == 1);
  REQUIRE(t.rowCount() == 2);
  CHECK(t.text(0, 0) == "#1");
  const CsvTable n = CsvTable::parse("angle_deg\n10\n#20\n30\n", "hash2.csv");
  CHECK(n.rowCount() == 3);
  CHECK_THAT(messageOf([&] { n.column("angle_deg"); }), Catch::Contains("hash2.csv:3") && Catch::Contains("not a number"));
}

TEST_CASE("Hardening: a UTF-8 byte-order mark is stripped, and shown where it is not leading", "[hardening]") {
  const CsvTable t = CsvTable::parse("\xEF\xBB\xBF" "angle_deg,x\n1,2\n", "bom.csv");
  CHECK(t.hasColumn("angle_deg"));
  CHECK(t.column("angle_deg").front() == 1.0);
  const CsvTable u = CsvTable::parse("x,\xEF\xBB\xBF" "angle_deg\n1,2\n", "bom2.csv");
  CHECK_THAT(messageOf([&] { u.column("angle_deg"); }), Catch::Contains("\\xEF\\xBB\\xBFangle_deg"));
}

TEST_CASE("Hardening: a huge bad field is not echoed whole", "[hardening]") {
  const std::string big(10u << 20, 'x');
  const CsvTable t = CsvTable::parse("angle_deg\n" + big + "\n", "big.csv");
  const std::string m = messageOf([&] { t.column("angle_deg"); });
  CHECK_THAT(m, Catch::Contains("big.csv:2") && Catch::Contains("not a number") && Catch::Contains("10485760 bytes"));
  CHECK(m.size() < 300);
}

TEST_CASE("Hardening: echoed input shows invisible bytes and is cut on a character boundary", "[hardening]") {
  CHECK(printable("\xEF\xBB\xBF" "x\tq") == "\\xEF\\xBB\\xBFx\\x09q");
  CHECK(printable("angle_deg") == "angle_deg");
  std::string degrees;
  for (int i = 0; i < 50; ++i) degrees += "\xC2\xB0";  // 100 bytes of degree signs
  const std::string cut = printable("a" + degrees);   // a cut at byte 80 would split one
  CHECK(cut == "a" + degrees.substr(0, 78) + "... (101 bytes)");
}
