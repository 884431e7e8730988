#pragma once
// CSV cells and rows as RFC 4180 writes them: the one CSV quoting of the
// report tables and of `triaxcal query --format csv`.
#include <string>
#include <string_view>
#include <vector>

namespace triaxcal::reports {

// A cell holding a comma, a double quote, a CR or an LF is put in double
// quotes with its double quotes doubled; any other cell is written as is.
std::string csv_cell(std::string_view text);

// The cells joined by commas, each through csv_cell, without a line end.
std::string csv_row(const std::vector<std::string>& cells);

}  // namespace triaxcal::reports
