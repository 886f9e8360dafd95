#pragma once
// A task file (models/tasks/*.csv): CSV `parameter,value,unit,source`, one parameter a row, each
// with its unit ("-" for text) and its source. Which parameters a task type takes is declared
// once (ParameterSpec); validate() then rejects unknown, repeated or missing parameters and
// wrong units, naming the file, line and value.
#include <string>
#include <vector>

namespace emusim {

struct ParameterSpec {
  enum class Bound { Any, Positive, NonNegative, NonZero };
  const char* name;
  const char* unit;  // "-": text; otherwise the unit a number must be given in
  bool required;
  Bound bound = Bound::Any;  // numbers only
  // Physical bounds, inclusive, in `unit` (numbers only): what the model can stand for. Every
  // length, mass, angle and duration has both, so that no product of them can overflow.
  double min = -1e300, max = 1e300;
};

class TaskFile {
public:
  // Reads the rows; throws emusim::Error naming the file (and line) if it cannot be read or a
  // column is missing.
  static TaskFile read(const std::string& path);

  const std::string& path() const { return path_; }
  // Throws for the first row whose parameter is not in `specs` or is repeated, has the wrong
  // unit, or is a number that does not parse, is not finite or is outside its bound; then for
  // a missing required one.
  void validate(const std::vector<ParameterSpec>& specs) const;

  bool has(const std::string& name) const;
  // The text value; throws if absent.
  std::string text(const std::string& name) const;
  // The numeric value (validate() checked unit and parse); `fallback` when absent.
  double number(const std::string& name) const;
  double number(const std::string& name, double fallback) const;
  // A space-separated list ("none" or absent: empty).
  std::vector<std::string> list(const std::string& name) const;
  // A file named by a text value, relative to the task file's folder unless absolute.
  std::string filePath(const std::string& name) const;
  // "FILE:LINE: parameter 'NAME' = 'VALUE'" for messages about a value.
  std::string where(const std::string& name) const;

private:
  struct Row {
    std::string name, value, unit;
    int line = 0;
  };
  const Row& row(const std::string& name) const;
  std::string path_;
  std::vector<Row> rows_;
};

}  // namespace emusim
