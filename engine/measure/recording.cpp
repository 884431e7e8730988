#include "engine/measure/recording.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string_view>
#include <system_error>
#include <unistd.h>

#include "engine/core/errors.hpp"

namespace triaxcal::engine {
namespace {

// The columns docs/design.md section 6 defines, in the order they are written.
constexpr std::string_view kAxial = "axial_strain";
constexpr std::string_view kDeviator = "deviator_stress_kPa";
constexpr std::string_view kVolumetric = "volumetric_strain";
constexpr std::string_view kRadial = "radial_strain";
constexpr std::string_view kConfining = "confining_pressure_kPa";
constexpr std::string_view kMeasurement = "measurement";

// Header keys written first, in the order of the format's example; any
// other key follows in alphabetical order.
constexpr std::array<std::string_view, 12> kHeaderOrder = {
    "recording",          "material",           "source",           "confining_pressure_kPa",
    "measurement",        "initial_void_ratio", "specimen_shape",   "specimen_diameter_mm",
    "specimen_height_mm", "specimen_width_mm",  "specimen_depth_mm", "drainage"};

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}

// The whole cell must be one number; a leading '+' is allowed.
std::optional<double> parse_number(std::string_view s) {
  if (!s.empty() && s.front() == '+') {
    s.remove_prefix(1);
    if (!s.empty() && (s.front() == '+' || s.front() == '-')) return std::nullopt;
  }
  if (s.empty()) return std::nullopt;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::string format_number(double v) {
  if (std::isnan(v)) return {};
  std::array<char, 64> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  (void)ec;  // 64 characters always hold the shortest form of a double
  return std::string(buf.data(), end);
}

class LineError {
 public:
  explicit LineError(const std::string& source) : source_(source) {}
  [[noreturn]] void operator()(int line, const std::string& why) const {
    throw InputError(source_ + ":" + std::to_string(line) + ": " + why);
  }

 private:
  const std::string& source_;
};

// Where each defined column sits in the file (-1: absent).
struct ColumnMap {
  int axial = -1, deviator = -1, volumetric = -1, radial = -1;
  std::vector<int> extra;  // file positions of the other columns
};

ColumnMap map_columns(const std::vector<std::string_view>& names, int line, const LineError& fail) {
  ColumnMap map;
  for (std::size_t c = 0; c < names.size(); ++c) {
    const auto name = names[c];
    const int pos = static_cast<int>(c);
    if (name.empty()) fail(line, "column " + std::to_string(c + 1) + " of the column header has no name");
    for (std::size_t k = 0; k < c; ++k)
      if (names[k] == name) fail(line, "column '" + std::string(name) + "' appears twice");
    if (name == kAxial) map.axial = pos;
    else if (name == kDeviator) map.deviator = pos;
    else if (name == kVolumetric) map.volumetric = pos;
    else if (name == kRadial) map.radial = pos;
    else map.extra.push_back(pos);
  }
  for (const auto& [pos, name] : {std::pair{map.axial, kAxial}, std::pair{map.deviator, kDeviator},
                                  std::pair{map.volumetric, kVolumetric}})
    if (pos < 0)
      fail(line, "the column header has no '" + std::string(name) +
                     "' column (required: axial_strain, deviator_stress_kPa, volumetric_strain; "
                     "cells separated by commas)");
  return map;
}

void apply_header_key(Recording& rec, const std::string& key, const std::string& value, int line,
                      const LineError& fail) {
  if (key == kConfining) {
    const auto v = parse_number(value);
    if (!v || !std::isfinite(*v)) fail(line, "confining_pressure_kPa: '" + value + "' is not a number");
    if (!(*v > 0.0)) fail(line, "confining_pressure_kPa must be positive, got " + value);
    rec.curve.confining_pressure_kPa = *v;
  } else if (key == kMeasurement) {
    if (value != "global" && value != "middle_layers")
      fail(line, "measurement must be 'global' or 'middle_layers', got '" + value + "'");
    rec.curve.measurement = value;
  } else {
    rec.header.emplace(key, value);
  }
}

}  // namespace

Recording parse_recording(const std::string& text, const std::string& source) {
  const LineError fail(source);
  std::vector<std::string_view> lines;
  {
    std::string_view rest(text);
    if (rest.starts_with("\xEF\xBB\xBF")) rest.remove_prefix(3);  // UTF-8 byte-order mark
    while (!rest.empty()) {
      const auto nl = rest.find('\n');
      lines.push_back(rest.substr(0, nl));
      if (nl == std::string_view::npos) break;
      rest.remove_prefix(nl + 1);
    }
  }
  Recording rec;
  std::map<std::string, int> key_line;  // first line of each header key, for duplicates
  std::size_t k = 0;
  int header_line = 0;
  std::vector<std::string_view> names;

  // Header lines, up to the first line that is neither blank nor '#'.
  for (; k < lines.size(); ++k) {
    const int line = static_cast<int>(k + 1);
    const auto s = trim(lines[k]);
    if (s.empty()) continue;
    if (s.front() != '#') {
      header_line = line;
      names = split_commas(s);
      ++k;
      break;
    }
    const auto body = trim(s.substr(1));
    const auto colon = body.find(':');
    if (colon == std::string_view::npos) continue;  // a free comment, not a key
    const std::string key(trim(body.substr(0, colon)));
    const std::string value(trim(body.substr(colon + 1)));
    if (key.empty()) fail(line, "header line has an empty key before ':'");
    if (const auto it = key_line.find(key); it != key_line.end())
      fail(line, "header key '" + key + "' appears twice (first on line " + std::to_string(it->second) + ")");
    key_line.emplace(key, line);
    apply_header_key(rec, key, value, line, fail);
  }
  if (header_line == 0) {
    if (key_line.empty()) fail(1, "empty file: no header, column header or rows");
    fail(static_cast<int>(lines.size()), "no column header after the header lines");
  }
  const ColumnMap cols = map_columns(names, header_line, fail);
  if (!key_line.contains(std::string(kConfining)))
    fail(header_line, "no 'confining_pressure_kPa' header line before the column header");

  for (int pos : cols.extra) rec.extra_columns.push_back({std::string(names[pos]), {}});
  auto& curve = rec.curve;
  for (; k < lines.size(); ++k) {
    const int line = static_cast<int>(k + 1);
    const auto s = trim(lines[k]);
    if (s.empty()) continue;
    if (s.front() == '#') fail(line, "'#' line after the column header (header lines come first)");
    const auto cells = split_commas(s);
    if (cells.size() != names.size())
      fail(line, std::to_string(cells.size()) + " cells, the column header has " + std::to_string(names.size()));
    auto required = [&](int pos) {
      const auto cell = cells[pos];
      const auto v = parse_number(cell);
      if (!v || !std::isfinite(*v))
        fail(line, std::string(names[pos]) + ": '" + std::string(cell) + "' is not a finite number");
      return *v;
    };
    curve.axial_strain.push_back(required(cols.axial));
    curve.deviator_stress_kPa.push_back(required(cols.deviator));
    curve.volumetric_strain.push_back(required(cols.volumetric));
    if (cols.radial >= 0) {
      const auto cell = cells[cols.radial];
      const auto v = cell.empty() ? std::optional<double>(std::nan("")) : parse_number(cell);
      if (!v) fail(line, "radial_strain: '" + std::string(cell) + "' is not a number");
      curve.radial_strain.push_back(*v);
    }
    for (std::size_t e = 0; e < cols.extra.size(); ++e)
      rec.extra_columns[e].cells.emplace_back(cells[cols.extra[e]]);
  }
  if (curve.size() == 0) fail(header_line, "no data rows after the column header");
  return rec;
}

Recording read_recording(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open recording");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": read failed");
  return parse_recording(text.str(), path);
}

void add_column(Recording& recording, std::string name, const std::vector<double>& values) {
  ExtraColumn column{std::move(name), {}};
  column.cells.reserve(values.size());
  for (double v : values) column.cells.push_back(format_number(v));
  recording.extra_columns.push_back(std::move(column));
}

namespace {

void check_writable(const std::string& path, const Recording& rec) {
  auto fail = [&](const std::string& why) { throw InputError(path + ": " + why); };
  const auto& c = rec.curve;
  const std::size_t n = c.size();
  if (n == 0) fail("recording has no rows");
  if (c.deviator_stress_kPa.size() != n || c.volumetric_strain.size() != n)
    fail("curve columns differ in length");
  if (!c.radial_strain.empty() && c.radial_strain.size() != n) fail("radial_strain differs in length");
  if (!(c.confining_pressure_kPa > 0.0) || !std::isfinite(c.confining_pressure_kPa))
    fail("confining_pressure_kPa must be positive");
  if (c.measurement != "global" && c.measurement != "middle_layers")
    fail("measurement must be 'global' or 'middle_layers', got '" + c.measurement + "'");
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(c.axial_strain[i]) || !std::isfinite(c.deviator_stress_kPa[i]) ||
        !std::isfinite(c.volumetric_strain[i]))
      fail("row " + std::to_string(i + 1) + " has a value that is not finite");
  for (const auto& [key, value] : rec.header) {
    if (key.empty() || key.find_first_of(":\n\r") != std::string::npos || key != trim(key))
      fail("header key '" + key + "' is empty, padded or holds ':' or a newline");
    if (value.find_first_of("\n\r") != std::string::npos) fail("header value of '" + key + "' holds a newline");
    if (key == kConfining || key == kMeasurement)
      fail("header key '" + key + "' belongs in the curve, not the header map");
  }
  for (const auto& col : rec.extra_columns) {
    if (col.name.empty() || col.name.find_first_of(",\n\r#") != std::string::npos)
      fail("extra column name '" + col.name + "' is empty or holds ',', '#' or a newline");
    if (col.name == kAxial || col.name == kDeviator || col.name == kVolumetric || col.name == kRadial)
      fail("extra column '" + col.name + "' repeats a defined column");
    if (col.cells.size() != n) fail("extra column '" + col.name + "' differs in length");
    for (const auto& cell : col.cells)
      if (cell.find_first_of(",\n\r") != std::string::npos)
        fail("a cell of extra column '" + col.name + "' holds ',' or a newline");
  }
}

std::string render(const Recording& rec) {
  std::string out;
  auto header_line = [&](std::string_view key, const std::string& value) {
    out += "# ";
    out += key;
    out += ": ";
    out += value;
    out += '\n';
  };
  const auto& c = rec.curve;
  for (const auto key : kHeaderOrder) {
    if (key == kConfining) header_line(key, format_number(c.confining_pressure_kPa));
    else if (key == kMeasurement) header_line(key, c.measurement);
    else if (const auto it = rec.header.find(std::string(key)); it != rec.header.end())
      header_line(key, it->second);
  }
  for (const auto& [key, value] : rec.header) {
    bool listed = false;
    for (const auto k : kHeaderOrder) listed = listed || k == key;
    if (!listed) header_line(key, value);
  }
  const bool radial = !c.radial_strain.empty();
  // Appends rather than `"," + name`: clearer, and it keeps GCC 12 from a
  // false -Wrestrict on operator+(const char*, std::string).
  auto cell = [&](std::string_view text) {
    out += ',';
    out += text;
  };
  out += kAxial;
  cell(kDeviator);
  cell(kVolumetric);
  if (radial) cell(kRadial);
  for (const auto& col : rec.extra_columns) cell(col.name);
  out += '\n';
  for (std::size_t i = 0; i < c.size(); ++i) {
    out += format_number(c.axial_strain[i]);
    cell(format_number(c.deviator_stress_kPa[i]));
    cell(format_number(c.volumetric_strain[i]));
    if (radial) cell(format_number(c.radial_strain[i]));
    for (const auto& col : rec.extra_columns) cell(col.cells[i]);
    out += '\n';
  }
  return out;
}

}  // namespace

void write_recording(const std::string& path, const Recording& recording) {
  check_writable(path, recording);
  const std::string text = render(recording);
  // Same folder as the target, so the rename cannot cross file systems;
  // the process id keeps two writers of one path from sharing a temp file.
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path + ": cannot write recording (temporary file " + tmp + ")");
    out << text;
    out.flush();
    if (!out) {
      std::error_code ignore;
      std::filesystem::remove(tmp, ignore);
      throw InputError(path + ": write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignore;
    std::filesystem::remove(tmp, ignore);
    throw InputError(path + ": cannot replace file: " + ec.message());
  }
}

}  // namespace triaxcal::engine
