#pragma once
// The console summary a program prints when it ends: an aligned plain-text table for people, the
// CSVs staying the full-precision record. The rounding rule, one for every program:
//  - a number is rounded to its column's significant digits (3 unless set);
//  - a number whose magnitude is below 1e-9 of its column's scale (the largest magnitude in the
//    column) or below the column's own zeroBelow prints as 0: at that size it is round-off of
//    the column's numbers, not a value (a rigid joint's 1e-15 J next to 4.31 J);
//  - fixed notation from 1e-4 to 1e6 (200 is "200", 0.225 "0.225", 1240 "1240", 1246 "1250"),
//    scientific outside it ("2.40e-10"); a cell may also be text (a condition, "valid", "n/a").
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace emusim {

class ConsoleTable {
public:
  // Values below this fraction of the column's scale print as 0.
  static constexpr double kZeroFractionOfScale = 1e-9;

  struct Cell {
    Cell(double v) : value(v), isNumber(true) {}  // NOLINT: a number cell from a double
    Cell(std::string t) : text(std::move(t)) {}   // NOLINT: a text cell
    Cell(const char* t) : text(t) {}              // NOLINT
    std::string text;
    double value = 0;
    bool isNumber = false;
  };

  // A column of text, or of numbers with `digits` significant digits; zeroBelow: magnitudes
  // below it print as 0 whatever the column's scale (0: only the relative rule).
  ConsoleTable& textColumn(const std::string& header);
  ConsoleTable& numberColumn(const std::string& header, int digits = 3, double zeroBelow = 0);
  // A column whose rows are different quantities (a quantity,value,unit report): no common
  // scale, so no relative zero rule; a whole number below 1e15 (a count) prints exactly.
  ConsoleTable& quantityColumn(const std::string& header, int digits = 3);

  // A row of one cell per column; throws emusim::Error naming the table otherwise.
  void addRow(std::vector<Cell> cells);

  // The table: the header line, then one line per row, columns two spaces apart, numbers right
  // aligned; each line ends with '\n'. Each line starts with `indent`.
  std::string text(const std::string& indent = "  ") const;

  // One number by the rule: rounded to `digits` significant digits, "0" if |value| < zeroBelow
  // (a non-finite value is "nan", "inf" or "-inf").
  static std::string formatNumber(double value, int digits, double zeroBelow = 0);

private:
  struct Column {
    std::string header;
    bool number = false;
    int digits = 3;
    double zeroBelow = 0;
    bool quantities = false;
  };
  std::vector<Column> columns_;
  std::vector<std::vector<Cell>> rows_;
};

}  // namespace emusim
