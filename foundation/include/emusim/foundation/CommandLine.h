#pragma once
// The one command line of every emusim program (CLI11, Debian's libcli11-dev): the same --help
// (what the program does, then each option with its unit, bounds and default), the same
// --version ("<program> <version>"), the same number rules and the same errors. A usage error
// becomes emusim::UsageError, which runToolMain (ToolMain.h) reports as one
// `error: ... (see --help)` line and exit status 2.
//
// Number rules: every numeric option is finite (nan, inf and overflowing text such as 1e999 are
// refused, naming the option and the value); an option with physical bounds checks them with
// one of the rules below, whose text ("in (0, 0.01]") is also shown in --help.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace emusim {

// A check of an option's text and its description for --help (e.g. "in [1, 64]").
struct NumberRule {
  CLI::Validator check;
  std::string text;
};

// Any finite number.
NumberRule finiteNumber();
// A finite number > 0.
NumberRule positiveNumber();
// A finite number >= lo.
NumberRule atLeast(double lo);
// A finite number in [lo, hi], or (lo, hi] with lowOpen.
NumberRule numberIn(double lo, double hi, bool lowOpen = false);
// A whole number (digits only, optional sign) in [lo, hi].
NumberRule integerIn(long long lo, long long hi);

// Whether `text` is a finite number, all of it (used by the rules; also for numbers inside a
// list such as --gravity GX,GY,GZ). On success sets `value`.
bool parseFiniteNumber(const std::string& text, double& value);

// A program's command line: `description` is the one line of what it does; `footer` (may be
// empty) follows the options (modes, outputs, exit statuses). Has --help/-h and --version.
std::unique_ptr<CLI::App> makeCommandLine(const std::string& program, const std::string& description,
                                          const std::string& footer = "");

// A numeric option: `placeholder` names its unit where it has one (S, DEG, N), `description`
// says what it is and its unit; the rule's text and the default (the variable's value now, or
// `defaultText` if given) are added to the help.
template <class T>
CLI::Option* addNumber(CLI::App& app, const std::string& name, T& value, const NumberRule& rule,
                       const std::string& placeholder, const std::string& description,
                       const std::string& defaultText = "") {
  CLI::Option* o = app.add_option(name, value, description + ", " + rule.text)->check(rule.check)->type_name(placeholder);
  if (defaultText.empty()) o->capture_default_str();
  else o->default_str(defaultText);
  return o;
}

// Parses the command line. Returns 0 after printing --help or --version (the program then exits
// 0), nothing when the program is to run; throws UsageError for any usage error.
std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv);

}  // namespace emusim
