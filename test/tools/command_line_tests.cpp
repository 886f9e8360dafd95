// The number rules of every program's command line (emusim/foundation/CommandLine.h), at their
// edges; each program's use of them is checked end to end by cli_test.sh.
#include "emusim/foundation/CommandLine.h"
#include "emusim/foundation/ToolMain.h"

#include <catch2/catch.hpp>

#include <optional>
#include <string>
#include <vector>

namespace {

// Parses `program VALUE` for one option --x under `rule`: the UsageError's message, or "" if accepted.
std::string refusal(const emusim::NumberRule& rule, const std::string& value, double* parsed = nullptr) {
  auto app = emusim::makeCommandLine("t", "t: a test");
  double x = -12345;
  emusim::addNumber(*app, "--x", x, rule, "U", "a value, U");
  std::vector<std::string> words{"t", "--x", value};
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  std::optional<int> exitNow;
  try {
    exitNow = emusim::parseCommandLine(*app, static_cast<int>(argv.size()), argv.data());
  } catch (const emusim::UsageError& e) {
    return e.message;
  }
  REQUIRE_FALSE(exitNow);  // accepted: the program is to run
  if (parsed) *parsed = x;
  return "";
}

}  // namespace

TEST_CASE("a number is finite and the whole text: nan, inf, 1e999, blanks and trailing text are refused") {
  double v = 0;
  CHECK(emusim::parseFiniteNumber("1.5", v));
  CHECK(v == 1.5);
  CHECK(emusim::parseFiniteNumber("-2e-3", v));
  CHECK(v == -2e-3);
  CHECK(emusim::parseFiniteNumber("1e-999", v));  // underflows to 0 (or a subnormal): finite
  for (const char* bad : {"nan", "NaN", "inf", "-inf", "infinity", "1e999", "-1e999", "abc", "", " 1", "1 ", "1,5", "2x"})
    CHECK_FALSE(emusim::parseFiniteNumber(bad, v));
  CHECK(refusal(emusim::finiteNumber(), "nan") == "--x: 'nan' is not a finite number");
  CHECK(refusal(emusim::finiteNumber(), "1e999") == "--x: '1e999' is not a finite number");
  double x = 0;
  CHECK(refusal(emusim::finiteNumber(), "-7.25", &x).empty());
  CHECK(x == -7.25);
}

TEST_CASE("an interval rule keeps its ends: open at 0 it refuses 0, closed at 0.01 it accepts 0.01") {
  const emusim::NumberRule r = emusim::numberIn(0, 0.01, true);
  CHECK(r.text == "in (0, 0.01]");
  CHECK(refusal(r, "0") == "--x: '0' is not in (0, 0.01]");
  CHECK(refusal(r, "0.0100001") == "--x: '0.0100001' is not in (0, 0.01]");
  CHECK(refusal(r, "0.01").empty());
  CHECK(refusal(r, "1e-300").empty());
  const emusim::NumberRule closed = emusim::numberIn(0, 90);
  CHECK(closed.text == "in [0, 90]");
  CHECK(refusal(closed, "0").empty());
  CHECK(refusal(closed, "90").empty());
  CHECK_FALSE(refusal(closed, "90.000001").empty());
  CHECK(refusal(emusim::positiveNumber(), "0") == "--x: '0' is not > 0");
  CHECK(refusal(emusim::atLeast(0), "0").empty());
  CHECK(refusal(emusim::atLeast(0), "-1e-300") == "--x: '-1e-300' is not >= 0");
}

TEST_CASE("an integer rule takes digits only, within its bounds") {
  const emusim::NumberRule r = emusim::integerIn(1, 64);
  CHECK(r.text == "in [1, 64]");
  double x = 0;
  CHECK(refusal(r, "1", &x).empty());
  CHECK(x == 1);
  CHECK(refusal(r, "64").empty());
  for (const char* bad : {"0", "65", "4.0", "1e1", "+", "-", "", "99999999999999999999", "nan", "inf"})
    CHECK(refusal(r, bad) == std::string("--x: '") + bad + "' is not an integer in [1, 64]");
}

TEST_CASE("usage errors come as UsageError in one wording, and --help and --version ask to exit 0") {
  auto app = emusim::makeCommandLine("t", "t: a test");
  std::string word;
  app->add_option("--word", word, "a word");
  const auto parse = [&](std::vector<std::string> words) {
    words.insert(words.begin(), "t");
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    return emusim::parseCommandLine(*app, static_cast<int>(argv.size()), argv.data());
  };
  try {
    parse({"--colour", "red"});
    FAIL("no error");
  } catch (const emusim::UsageError& e) {
    CHECK(e.message == "unknown option '--colour'");
  }
  try {
    parse({"stray"});
    FAIL("no error");
  } catch (const emusim::UsageError& e) {
    CHECK(e.message == "unexpected argument 'stray'");
  }
  CHECK(parse({"--version"}) == std::optional<int>(0));
  CHECK(parse({"--help"}) == std::optional<int>(0));
  CHECK(parse({"--word", "a", "--word", "b"}) == std::nullopt);
  CHECK(word == "b");  // the last one counts, as before CLI11
}
