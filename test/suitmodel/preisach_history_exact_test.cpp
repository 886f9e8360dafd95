// The Preisach history's turning points, element by element (issue 25): wiping-out when the
// input returns EXACTLY to a stored extremum (rising to a maximum, falling to a minimum), over
// many oscillations, and the smallest allowed capacity (3 turning points). Everything is compared
// exactly: the history copies the angles it is given (the same rad() expression gives the same
// double every time), and a torque recorded at a turning point is the same expression on the
// same history, so it is the same double too.
#include "emusim/foundation/Error.h"
#include "emusim/suitmodel/PreisachModel.h"
#include "test_support.h"

#include <catch2/catch.hpp>

#include <vector>

using namespace emusim;
using emusim::test::rad;

namespace {

using Points = std::vector<double>;

PreisachModel elbow(std::size_t capacity = HistoryOptions{}.capacity) {
  HistoryOptions o;
  o.capacity = capacity;
  return test::modelFor("elbow", SurfaceInterpolation::Bilinear, 2.0, o);
}

}  // namespace

TEST_CASE("Wiping-out at equality, rising: returning exactly to a stored maximum erases the pair, cycle after cycle") {
  const PreisachModel m = elbow();
  const double mn = m.surface().minAngle_rad();
  PreisachHistory h = m.makeHistory(InitialBranch::Ascending, rad(30));
  for (double a : {80.0, 40.0, 70.0, 50.0}) m.advance(h, rad(a));
  REQUIRE(h.turningPoints_rad() == Points{mn, rad(80), rad(40), rad(70)});  // falling from 70 at 50
  const PreisachHistory before = h;
  double torqueAt70 = 0, torqueAt50 = 0;
  PreisachHistory afterOne;
  for (int cycle = 0; cycle < 50; ++cycle) {
    INFO("cycle " << cycle);
    // Up to exactly 70: the minimum 50 recorded, then the pair (70, 50) wiped out.
    const double up = m.advance(h, rad(70));
    REQUIRE(h.turningPoints_rad() == Points{mn, rad(80), rad(40)});
    REQUIRE(h.turningTorques_Nm() == Points(before.turningTorques_Nm().begin(), before.turningTorques_Nm().begin() + 3));
    REQUIRE(h.rising());
    // Down to exactly 50: 70 recorded again, with the torque it had the first time.
    const double down = m.advance(h, rad(50));
    REQUIRE(h.turningPoints_rad() == Points{mn, rad(80), rad(40), rad(70)});
    REQUIRE(h.turningTorques_Nm() == before.turningTorques_Nm());
    if (cycle == 0) {
      torqueAt70 = up;
      torqueAt50 = down;
      afterOne = h;
    }
    REQUIRE(up == torqueAt70);
    REQUIRE(down == torqueAt50);
  }
  CHECK(h == afterOne);  // 50 cycles leave the history 1 cycle left (points, torques, input)
  CHECK(h == before);
  // Up to exactly the outer maximum 80: every pair inside it goes, back on the major branch.
  m.advance(h, rad(80));
  CHECK(h.turningPoints_rad() == Points{mn});
  CHECK(h.turningTorques_Nm() == Points{m.surface().negativeSaturation_Nm()});
}

TEST_CASE("Wiping-out at equality, falling: returning exactly to a stored minimum erases the pair, cycle after cycle") {
  const PreisachModel m = elbow();
  const double mn = m.surface().minAngle_rad(), mx = m.surface().maxAngle_rad();
  PreisachHistory h = m.makeHistory(InitialBranch::Descending, rad(90));
  REQUIRE(h.turningPoints_rad() == Points{mn, mx});
  for (double a : {30.0, 80.0, 50.0, 70.0}) m.advance(h, rad(a));
  REQUIRE(h.turningPoints_rad() == Points{mn, mx, rad(30), rad(80), rad(50)});  // rising from 50 at 70
  const PreisachHistory before = h;
  double torqueAt50 = 0, torqueAt70 = 0;
  PreisachHistory afterOne;
  for (int cycle = 0; cycle < 50; ++cycle) {
    INFO("cycle " << cycle);
    // Down to exactly 50: the maximum 70 recorded, then the pair (50, 70) wiped out.
    const double down = m.advance(h, rad(50));
    REQUIRE(h.turningPoints_rad() == Points{mn, mx, rad(30), rad(80)});
    REQUIRE(h.turningTorques_Nm() == Points(before.turningTorques_Nm().begin(), before.turningTorques_Nm().begin() + 4));
    REQUIRE_FALSE(h.rising());
    // Up to exactly 70: 50 recorded again, with the torque it had the first time.
    const double up = m.advance(h, rad(70));
    REQUIRE(h.turningPoints_rad() == Points{mn, mx, rad(30), rad(80), rad(50)});
    REQUIRE(h.turningTorques_Nm() == before.turningTorques_Nm());
    if (cycle == 0) {
      torqueAt50 = down;
      torqueAt70 = up;
      afterOne = h;
    }
    REQUIRE(down == torqueAt50);
    REQUIRE(up == torqueAt70);
  }
  CHECK(h == afterOne);
  CHECK(h == before);
  // Down to exactly the outer minimum 30: every pair inside it goes ...
  m.advance(h, rad(30));
  CHECK(h.turningPoints_rad() == Points{mn, mx});
  CHECK(h.turningTorques_Nm() == Points(before.turningTorques_Nm().begin(), before.turningTorques_Nm().begin() + 2));
  // ... and down to exactly the minimum angle: negative saturation, nothing left to remember.
  m.advance(h, mn);
  CHECK(h.turningPoints_rad() == Points{mn});
}

TEST_CASE("Wiping-out at equality: one small loop between the same extrema, 1 cycle and 50 cycles, both directions") {
  const PreisachModel m = elbow();
  const double mn = m.surface().minAngle_rad();
  for (InitialBranch branch : {InitialBranch::Ascending, InitialBranch::Descending}) {
    const PreisachHistory start = m.makeHistory(branch, rad(60));
    auto cycles = [&](int n) {
      PreisachHistory h = start;
      for (int k = 0; k < n; ++k) {
        m.advance(h, rad(62));
        m.advance(h, rad(58));
      }
      return h;
    };
    const PreisachHistory one = cycles(1), fifty = cycles(50);
    CHECK(fifty == one);
    // Ascending: falling from 62 after every cycle. Descending: every fall to 58 wipes the pair
    // (58 or the start 60, 62) out, back on the initial falling branch.
    const Points expected = branch == InitialBranch::Ascending ? Points{mn, rad(62)}
                                                               : Points{mn, m.surface().maxAngle_rad()};
    CHECK(one.turningPoints_rad() == expected);
    CHECK(fifty.turningPoints_rad() == expected);
    CHECK(fifty.turningTorques_Nm() == one.turningTorques_Nm());
  }
}

TEST_CASE("Capacity 3, the smallest allowed: recording a 4th turning point forgets the pair before the current leg") {
  CHECK_THROWS_WITH(elbow(2), "history options: capacity must be >= 3 turning points, got 2");
  const PreisachModel m = elbow(3);
  REQUIRE(m.historyOptions().capacity == 3);
  const double mn = m.surface().minAngle_rad(), mx = m.surface().maxAngle_rad();
  // The same moves on an unbounded history (capacity 64) show what is forgotten.
  const PreisachModel big = elbow();

  SECTION("Ascending start") {
    PreisachHistory h = m.makeHistory(InitialBranch::Ascending, rad(30));
    REQUIRE(h.capacity() == 3);
    m.advance(h, rad(90));
    m.advance(h, rad(40));
    m.advance(h, rad(80));
    CHECK(h.turningPoints_rad() == Points{mn, rad(90), rad(40)});  // full: 3 points, nothing forgotten
    m.advance(h, rad(50));  // the reversal at 80 would be the 4th: the pair (90, 40) is forgotten
    CHECK(h.turningPoints_rad() == Points{mn, rad(80)});
    // As if the input had gone straight up from 30 to 80 and down: same points, torques, input.
    PreisachHistory straight = m.makeHistory(InitialBranch::Ascending, rad(30));
    m.advance(straight, rad(80));
    m.advance(straight, rad(50));
    CHECK(h.turningTorques_Nm() == straight.turningTorques_Nm());
    CHECK(h == straight);
    // Again: 50 is the 3rd point (kept), 70 would be the 4th, so (80, 50) goes.
    m.advance(h, rad(70));
    CHECK(h.turningPoints_rad() == Points{mn, rad(80), rad(50)});
    m.advance(h, rad(60));
    CHECK(h.turningPoints_rad() == Points{mn, rad(70)});
    PreisachHistory unbounded = big.makeHistory(InitialBranch::Ascending, rad(30));
    for (double a : {90.0, 40.0, 80.0, 50.0, 70.0, 60.0}) big.advance(unbounded, rad(a));
    CHECK(unbounded.turningPoints_rad() == Points{mn, rad(90), rad(40), rad(80), rad(50), rad(70)});
  }
  SECTION("Descending start: the initial maximum is one of the pair") {
    PreisachHistory h = m.makeHistory(InitialBranch::Descending, rad(90));
    m.advance(h, rad(40));
    m.advance(h, rad(80));
    CHECK(h.turningPoints_rad() == Points{mn, mx, rad(40)});
    m.advance(h, rad(50));
    CHECK(h.turningPoints_rad() == Points{mn, rad(80)});
    CHECK(h.size() <= h.capacity());
  }
}

TEST_CASE("Capacity 5: the innermost pair is forgotten, the outer loop kept") {
  const PreisachModel m = elbow(5);
  const double mn = m.surface().minAngle_rad();
  PreisachHistory h = m.makeHistory(InitialBranch::Ascending, rad(30));
  for (double a : {90.0, 40.0, 80.0, 50.0, 70.0}) m.advance(h, rad(a));
  CHECK(h.turningPoints_rad() == Points{mn, rad(90), rad(40), rad(80), rad(50)});  // 5: full
  m.advance(h, rad(60));
  CHECK(h.turningPoints_rad() == Points{mn, rad(90), rad(40), rad(70)});  // (80, 50) forgotten
  PreisachHistory without = m.makeHistory(InitialBranch::Ascending, rad(30));
  for (double a : {90.0, 40.0, 70.0, 60.0}) m.advance(without, rad(a));
  CHECK(h == without);
}

// The instant of the thesis's Figure 4.2, which until now only the elbow example's script checked
// (interface_t60.csv is (0, 74, 45) deg): the elbow's history after 35 -> 74 -> 45 -> rising
// through 64 deg is exactly its minimum angle (0 deg: the loop file's first angle), 74 and 45;
// going on past 74 wipes the pair out.
TEST_CASE("Figure 4.2 interface: minimum angle, 74 and 45 deg exactly, rising, and past 74 only the minimum") {
  const PreisachModel m = elbow();
  CHECK(m.surface().minAngle_rad() == 0.0);
  PreisachHistory h = m.makeHistory(InitialBranch::Ascending, rad(35));
  for (double a : {74.0, 45.0, 64.0}) m.advance(h, rad(a));
  CHECK(h.turningPoints_rad() == Points{0.0, rad(74), rad(45)});
  CHECK(h.rising());
  CHECK(h.input_rad() == rad(64));
  m.advance(h, rad(90));
  CHECK(h.turningPoints_rad() == Points{0.0});
  m.advance(h, rad(35));
  CHECK(h.turningPoints_rad() == Points{0.0, rad(90)});
}
