#include "emusim/foundation/CommandLine.h"

#include "emusim/foundation/Error.h"
#include "emusim/foundation/UsageError.h"
#include "emusim/foundation/Version.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace emusim {
namespace {

// "--x PLACEHOLDER   what it is, unit, bounds (default D)": the default in words, not CLI11's
// "=D" beside the placeholder, and no type names (FLOAT, TEXT) that say nothing of units.
class HelpFormatter : public CLI::Formatter {
public:
  HelpFormatter() { column_width(28); }
  std::string make_option_opts(const CLI::Option* opt) const override {
    if (opt->get_type_size() == 0) return "";
    return " " + opt->get_type_name() + (opt->get_required() ? " (required)" : "");
  }
  std::string make_option_desc(const CLI::Option* opt) const override {
    const std::string d = opt->get_default_str();
    return wrap(opt->get_description() + (d.empty() ? "" : " (default " + d + ")"));
  }

private:
  // Lines of at most 72 characters (CLI11 indents each continuation line to the column): with
  // the 28-character option column, the help fits 100 columns.
  static std::string wrap(const std::string& text) {
    std::string out, line, word;
    std::istringstream words(text);
    while (words >> word) {
      if (!line.empty() && line.size() + 1 + word.size() > 72) {
        out += line + "\n";
        line.clear();
      }
      line += (line.empty() ? "" : " ") + word;
    }
    return out + line;
  }
};

// A bound as written in the help: 0.01, 90, 1e+07.
std::string bound(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// A rule from a test of the number; `text` completes "'VALUE' is not ...".
NumberRule rule(std::function<bool(double)> ok, const std::string& text) {
  CLI::Validator v(
      [ok, text](std::string& s) -> std::string {
        double x = 0;
        if (!parseFiniteNumber(s, x)) return "'" + printable(s) + "' is not a finite number";
        if (!ok(x)) return "'" + printable(s) + "' is not " + text;
        return "";
      },
      "");  // no description: the help shows rule.text in the option's description instead
  return {v, text};
}

}  // namespace

bool parseFiniteNumber(const std::string& text, double& value) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return false;
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(x)) return false;  // nan, inf, 1e999 (HUGE_VAL)
  value = x;
  return true;
}

NumberRule finiteNumber() {
  return rule([](double) { return true; }, "a finite number");
}

NumberRule positiveNumber() {
  return rule([](double x) { return x > 0; }, "> 0");
}

NumberRule atLeast(double lo) {
  return rule([lo](double x) { return x >= lo; }, ">= " + bound(lo));
}

NumberRule numberIn(double lo, double hi, bool lowOpen) {
  return rule([=](double x) { return (lowOpen ? x > lo : x >= lo) && x <= hi; },
              std::string("in ") + (lowOpen ? "(" : "[") + bound(lo) + ", " + bound(hi) + "]");
}

NumberRule integerIn(long long lo, long long hi) {
  const std::string text = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  CLI::Validator v(
      [lo, hi, text](std::string& s) -> std::string {
        std::size_t digits = s.size() && (s[0] == '-' || s[0] == '+') ? 1 : 0;
        bool whole = digits < s.size();
        for (std::size_t i = digits; i < s.size(); ++i) whole = whole && std::isdigit(static_cast<unsigned char>(s[i]));
        if (!whole) return "'" + printable(s) + "' is not " + text;
        errno = 0;
        const long long n = std::strtoll(s.c_str(), nullptr, 10);
        if (errno == ERANGE || n < lo || n > hi) return "'" + printable(s) + "' is not " + text;
        return "";
      },
      "");
  return {v, "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]"};
}

std::unique_ptr<CLI::App> makeCommandLine(const std::string& program, const std::string& description,
                                          const std::string& footer) {
  auto app = std::make_unique<CLI::App>(description, program);
  app->formatter(std::make_shared<HelpFormatter>());
  app->set_help_flag("-h,--help", "print this help and exit");
  app->set_version_flag("--version", program + " " + libraryVersion(), "print \"" + program + " <version>\" and exit");
  if (!footer.empty()) app->footer(footer);
  app->allow_extras();  // reported by parseCommandLine
  // A value option given twice: the last one counts (as the hand-rolled loops did). Repeatable
  // options (--plugin) say so with multi_option_policy(TakeAll).
  app->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  return app;
}

std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::CallForVersion& v) {
    std::cout << v.what() << "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    throw UsageError{e.what()};
  }
  // Extras are allowed only to name the first one in the words of every emusim program.
  for (const std::string& extra : app.remaining()) {
    if (extra.size() > 1 && extra[0] == '-') throw UsageError{"unknown option '" + printable(extra) + "'"};
    throw UsageError{"unexpected argument '" + printable(extra) + "'"};
  }
  return std::nullopt;
}

}  // namespace emusim
