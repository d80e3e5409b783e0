// Writing numbers the way DESIGN.md §4 asks: full precision (%.17g, so a value survives a round
// trip exactly) and "NaN" for a missing value, as MATLAB writes it.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace hoverlab {

std::string FormatNumber(double value);

// Writes one CSV line: the cells joined by commas, then '\n'.
void WriteCsvRow(std::ostream& out, const std::vector<double>& cells);
void WriteCsvHeader(std::ostream& out, const std::vector<std::string>& names);

}  // namespace hoverlab
