#include "csv_table.hpp"

#include <charconv>
#include <cmath>
#include <optional>
#include <string>

#include "number_fields.hpp"
#include "swingfree/api/input_error.hpp"

namespace swingfree::api::detail {

namespace {

std::string_view trim(std::string_view s) {
  const std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const std::size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string_view> split_cells(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}

std::string cell_path(std::size_t line, std::string_view column) {
  return "line " + std::to_string(line) + ", column " + std::string(column);
}

double parse_cell(std::string_view cell, std::size_t line, std::string_view column) {
  if (cell.empty()) {
    throw InputError(error_code::wrong_type, "empty cell, expected a number",
                     cell_path(line, column));
  }
  double v = 0.0;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (ec == std::errc::result_out_of_range) {
    throw InputError(error_code::not_finite,
                     "number '" + std::string(cell) + "' is out of the range of a double",
                     cell_path(line, column));
  }
  if (ec != std::errc() || end != cell.data() + cell.size()) {
    throw InputError(error_code::wrong_type,
                     "expected a number, got '" + std::string(cell) + "'", cell_path(line, column));
  }
  if (!std::isfinite(v)) {
    throw InputError(error_code::not_finite,
                     "expected a finite number, got '" + std::string(cell) + "'",
                     cell_path(line, column));
  }
  return v;
}

// Reads the next non-blank line; false at the end of the input.
bool next_line(std::istream& in, std::string& line, std::size_t& line_number) {
  while (std::getline(in, line)) {
    ++line_number;
    if (!trim(line).empty()) return true;
  }
  return false;
}

std::string column_list(std::span<const std::string_view> columns) {
  std::string list;
  for (std::string_view c : columns) list += (list.empty() ? "" : ", ") + std::string(c);
  return list;
}

}  // namespace

std::vector<std::vector<double>> read_timed_csv(std::istream& in,
                                                std::span<const std::string_view> columns,
                                                std::string_view what, bool steps) {
  std::string line;
  std::size_t line_number = 0;
  if (!next_line(in, line, line_number)) {
    throw InputError(error_code::invalid_csv,
                     "empty " + std::string(what) + ": expected a header line with the columns " +
                         column_list(columns),
                     "line 1");
  }

  // Header: where each wanted column is.
  const std::size_t header_line = line_number;
  const std::vector<std::string_view> header = split_cells(line);
  std::vector<std::size_t> index(columns.size());
  for (std::size_t c = 0; c < columns.size(); ++c) {
    std::optional<std::size_t> found;
    for (std::size_t h = 0; h < header.size(); ++h) {
      if (header[h] != columns[c]) continue;
      if (found) {
        throw InputError(error_code::invalid_csv,
                         "column '" + std::string(columns[c]) + "' appears twice in the header",
                         cell_path(header_line, columns[c]));
      }
      found = h;
    }
    if (!found) {
      throw InputError(error_code::missing_field,
                       "missing column '" + std::string(columns[c]) + "' in the header (a " +
                           std::string(what) + " needs " + column_list(columns) + ")",
                       "line " + std::to_string(header_line));
    }
    index[c] = *found;
  }
  std::size_t t_column = 0;
  while (columns[t_column] != "t") ++t_column;

  // Rows.
  std::vector<std::vector<double>> values(columns.size());
  while (next_line(in, line, line_number)) {
    const std::vector<std::string_view> cells = split_cells(line);
    if (cells.size() != header.size()) {
      throw InputError(error_code::invalid_csv,
                       std::to_string(cells.size()) + " cells, expected " +
                           std::to_string(header.size()) + " (one per header column)",
                       "line " + std::to_string(line_number));
    }
    for (std::size_t c = 0; c < columns.size(); ++c) {
      values[c].push_back(parse_cell(cells[index[c]], line_number, columns[c]));
    }
    const std::vector<double>& t = values[t_column];
    const double t_now = t.back();
    if (t.size() == 1 && t_now < 0.0) {
      throw InputError(error_code::out_of_range,
                       "time must be >= 0 s, got " + format_number(t_now),
                       cell_path(line_number, "t"));
    }
    const std::size_t n = t.size();
    if (steps && n > 1 && t_now == t[n - 2]) {
      if (n > 2 && t[n - 3] == t_now) {
        throw InputError(error_code::invalid_csv,
                         "a third row at " + format_number(t_now) +
                             " s: two rows at one time make a step, a third has no meaning",
                         cell_path(line_number, "t"));
      }
      continue;
    }
    if (t.size() > 1 && !(t_now > t[t.size() - 2])) {
      throw InputError(error_code::invalid_csv,
                       "time must increase from row to row: " + format_number(t_now) +
                           " s follows " + format_number(t[t.size() - 2]) + " s",
                       cell_path(line_number, "t"));
    }
  }
  if (values[t_column].empty()) {
    throw InputError(error_code::invalid_csv,
                     std::string(what) + " has a header but no data rows",
                     "line " + std::to_string(line_number + 1));
  }
  return values;
}

}  // namespace swingfree::api::detail
