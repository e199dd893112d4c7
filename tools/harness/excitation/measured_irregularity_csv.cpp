#include "tools/harness/excitation/measured_irregularity_csv.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>
// fast-cpp-csv-parser triggers a GCC 12 -Wstringop-truncation false positive in its own code.
// (clang, which builds the fuzz preset, has no such warning and would warn about the name.)
#pragma GCC diagnostic push
#if !defined(__clang__)
#pragma GCC diagnostic ignored "-Wstringop-truncation"
#endif
#include <libfccp/csv.h>
#pragma GCC diagnostic pop

#include "tools/harness/input_error.hpp"
#include "tools/harness/io/channel_csv.hpp"

namespace ttdyn::harness {
namespace {

void trim(std::string& f) {
  const auto b = f.find_first_not_of(" \t");
  const auto e = f.find_last_not_of(" \t");
  f = b == std::string::npos ? std::string() : f.substr(b, e - b + 1);
}

std::vector<std::string> split_fields(const char* line) {
  std::vector<std::string> out(1);
  for (const char* p = line; *p; ++p) {
    if (*p == ',') out.emplace_back();
    else if (*p != '\r') out.back().push_back(*p);
  }
  for (auto& f : out) trim(f);
  return out;
}

constexpr std::array<const char*, 5> kRequired = {"s", "left_vertical", "right_vertical",
                                                  "left_lateral", "right_lateral"};
constexpr std::array<const char*, 4> kIgnored = {"vertical_profile", "alignment", "cross_level",
                                                 "gauge"};

// "file:line: column" (the InputError format). Built with fmt rather than input_error.hpp's
// where(): GCC 12 reports a -Wrestrict false positive for that string concatenation when inlined.
std::string place(const std::string& path, long line, const std::string& column) {
  return fmt::format("{}:{}: {}", path, line, column);
}

// A step in s this many times the file's median step is a dropout of the recording, not a sample:
// track recording cars sample at a constant spacing (typically 0.25 m), and the Hermite
// interpolation across a gap would invent track where none was measured. Ten median steps allow an
// uneven spacing (or a few lost samples) and still catch a missing stretch.
constexpr double kGapFactor = 10.0;

void require_no_gaps(const std::string& path, const std::vector<double>& s,
                     const std::vector<long>& lines, const std::string& s_header) {
  if (s.size() < 3) return;
  std::vector<double> steps(s.size() - 1);
  for (std::size_t i = 1; i < s.size(); ++i) steps[i - 1] = s[i] - s[i - 1];
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  for (std::size_t i = 0; i < steps.size(); ++i)
    if (steps[i] > kGapFactor * median)
      throw InputError(fmt::format(
          "{}: gap of {} m after s = {} m ({} × the median step {} m): the recording is missing "
          "there; split the file or fill the gap",
          place(path, lines[i + 1], s_header), steps[i], s[i], steps[i] / median, median));
}

// Per file column: which required field it fills (−1 = ignored), its unit factor to m and its
// header field as written.
struct Columns {
  std::vector<int> target;
  std::vector<double> factor;
  std::vector<std::string> header;
  long header_line = 0;
};

Columns header_columns(const std::string& path, long line_no,
                       const std::vector<std::string>& fields) {
  Columns cols;
  cols.header_line = line_no;
  std::array<bool, 5> seen{};
  for (const auto& f : fields) {
    std::string name, unit;
    split_header(f, name, unit);
    trim(name);  // "s [m]" and "s[ m ]" mean s[m]
    trim(unit);
    int t = -1;
    for (std::size_t i = 0; i < kRequired.size(); ++i)
      if (name == kRequired[i]) t = static_cast<int>(i);
    bool ignored = false;
    for (const char* k : kIgnored) ignored = ignored || name == k;
    if (t < 0 && !ignored)
      throw InputError(fmt::format(
          "{}: unknown column '{}' (expected s[m], left_vertical, right_vertical, "
          "left_lateral, right_lateral in [m] or [mm])",
          place(path, line_no, f), name));
    if (t >= 0 && seen[static_cast<std::size_t>(t)])
      throw InputError(fmt::format("{}: duplicate column", place(path, line_no, f)));
    double k = 0.0;
    if (unit == "m") k = 1.0;
    else if (unit == "mm" && t != 0) k = 1e-3;
    else
      throw InputError(fmt::format("{}: unit '{}' not accepted ({})",
                                   place(path, line_no, f), unit,
                                   t == 0 ? "distance must be [m]" : "use [m] or [mm]"));
    if (t >= 0) seen[static_cast<std::size_t>(t)] = true;
    cols.target.push_back(t);
    cols.factor.push_back(k);
    cols.header.push_back(f);
  }
  for (std::size_t i = 0; i < kRequired.size(); ++i)
    if (!seen[i])
      throw InputError(fmt::format("{}: missing column", place(path, line_no, kRequired[i])));
  return cols;
}

// One data row into the required fields' columns (dst, in kRequired order), in metres.
void read_row(const std::string& path, long line_no, const std::vector<std::string>& fields,
              const Columns& cols, const std::array<std::vector<double>*, 5>& dst) {
  if (fields.size() != cols.header.size())
    throw InputError(fmt::format("{}:{}: expected {} fields (as the header on line {}), found {}",
                                 path, line_no, cols.header.size(), cols.header_line,
                                 fields.size()));
  for (std::size_t c = 0; c < fields.size(); ++c) {
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(fields[c].c_str(), &end);
    if (fields[c].empty() || *end != '\0' || errno == ERANGE)
      throw InputError(fmt::format("{}: '{}' is not a number", place(path, line_no, cols.header[c]),
                                   fields[c]));
    if (!std::isfinite(v))
      throw InputError(fmt::format("{}: value is not finite ({})",
                                   place(path, line_no, cols.header[c]), fields[c]));
    if (cols.target[c] < 0) continue;
    auto& col = *dst[static_cast<std::size_t>(cols.target[c])];
    if (cols.target[c] == 0 && !col.empty() && !(v * cols.factor[c] > col.back()))
      throw InputError(fmt::format("{}: distance {} does not increase (previous row {} m)",
                                   place(path, line_no, cols.header[c]), fields[c], col.back()));
    col.push_back(v * cols.factor[c]);
  }
}

}  // namespace

excitation::MeasuredIrregularityData read_measured_irregularity_csv(const std::string& path) {
  excitation::MeasuredIrregularityData d;
  std::array<std::vector<double>*, 5> dst = {&d.s, &d.left_vertical, &d.right_vertical,
                                             &d.left_lateral, &d.right_lateral};
  Columns columns;
  std::vector<long> row_lines;  // file line of each data row
  try {
    io::LineReader in(path);
    long line_no = 0;
    while (char* line = in.next_line()) {
      ++line_no;
      if (line[0] == '#' || line[0] == '\0') continue;
      const auto fields = split_fields(line);
      if (columns.header.empty()) {
        columns = header_columns(path, line_no, fields);
        continue;
      }
      row_lines.push_back(line_no);
      read_row(path, line_no, fields, columns, dst);
    }
  } catch (const io::error::base& e) {
    throw InputError(fmt::format("{}: {}", path, e.what()));
  }
  if (columns.header.empty()) throw InputError(fmt::format("{}: empty file (no header line)", path));
  if (d.s.size() < 2)
    throw InputError(fmt::format("{}: need at least 2 data rows, found {}", path, d.s.size()));
  std::string s_header = "s[m]";
  for (std::size_t c = 0; c < columns.header.size(); ++c)
    if (columns.target[c] == 0) s_header = columns.header[c];
  require_no_gaps(path, d.s, row_lines, s_header);
  d.validate();  // cannot fail after the checks above; keeps the model's invariant explicit
  return d;
}

}  // namespace ttdyn::harness
