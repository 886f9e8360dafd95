#pragma once
// A small CSV reader for emusim's data files: leading '#' lines are provenance comments
// (kept), the first other line is the header, every later line is a row of fields. Fields
// are converted to numbers when a numeric column is asked for. Errors name the file, the
// line and the offending field.
#include <cstddef>
#include <string>
#include <vector>

namespace emusim {

class CsvTable {
public:
  // Reads and parses `path`; throws emusim::Error if it is unreadable or malformed
  // (ragged row, unnamed or duplicate column, empty table).
  static CsvTable readFile(const std::string& path);
  // Parses CSV text; `sourceName` is used in error messages in place of a file name.
  static CsvTable parse(const std::string& text, const std::string& sourceName);

  const std::string& sourceName() const { return sourceName_; }
  const std::vector<std::string>& header() const { return header_; }
  const std::vector<std::string>& comments() const { return comments_; }
  std::size_t rowCount() const { return lines_.size(); }

  bool hasColumn(const std::string& name) const;
  // Index of a column; throws emusim::Error naming the file and the columns it has.
  std::size_t columnIndex(const std::string& name) const;
  // All values of one numeric column, in row order; throws emusim::Error naming the line of a
  // field that is not a finite number.
  std::vector<double> column(const std::string& name) const;
  double value(std::size_t row, std::size_t col) const;
  // The raw text of one column, in row order.
  std::vector<std::string> textColumn(const std::string& name) const;
  // The raw text of one field (a copy: the fields are kept in one buffer, not one string each).
  std::string text(std::size_t row, std::size_t col) const;
  // 1-based line number of a data row in the source, for error messages.
  std::size_t lineOfRow(std::size_t row) const { return lines_[row]; }

private:
  std::string sourceName_;
  std::vector<std::string> comments_;
  std::vector<std::string> header_;
  // The fields of every data row, one after another in one buffer (a string per field cost an
  // allocation per number on large files): field k of the table is
  // cells_[cellStart_[k], cellStart_[k + 1]), row by row, header_.size() fields a row.
  std::string cells_;
  std::vector<std::size_t> cellStart_;
  std::vector<std::size_t> lines_;
  const char* cell(std::size_t row, std::size_t col, std::size_t& length) const;
};

}  // namespace emusim
