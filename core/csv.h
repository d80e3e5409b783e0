// Reading the numeric CSV files of DLTdv, easyWand and Argus: one optional header line, then rows
// of numbers, "NaN" (any case) or an empty cell for a missing value. Every error names the file,
// the 1-based line and, where it applies, the 1-based column.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace hoverlab {

struct CsvReadOptions {
  bool has_header = true;
  // Cells that are empty count as missing (NaN) when true, as an error otherwise.
  bool empty_is_nan = true;
  // Also accept runs of spaces or tabs as separators (camera profiles are space separated).
  bool whitespace_separates = false;
};

struct CsvTable {
  std::string path;                 // as given, for messages
  std::vector<std::string> header;  // empty when the file has no header line
  std::vector<std::vector<double>> rows;
  std::vector<long> line_of_row;  // 1-based line in the file of each row

  std::size_t columns() const { return header.empty() ? (rows.empty() ? 0 : rows[0].size()) : header.size(); }
};

// Throws InputError for a missing or unreadable file, a ragged row, or a cell that is not a number.
// Blank lines (also at the end) are skipped.
CsvTable ReadCsv(const std::string& path, const CsvReadOptions& options = {});

// Splits one line on commas, trimming spaces and a trailing '\r'. Exposed for tests.
std::vector<std::string_view> SplitCsvLine(std::string_view line, bool whitespace_separates);

// Parses one cell; returns false when it is not a number. "NaN"/"nan" and (if allowed) "" give NaN.
bool ParseCsvNumber(std::string_view cell, bool empty_is_nan, double* value);

}  // namespace hoverlab
