#include "tools/harness/profiles/profile_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "tools/harness/input_error.hpp"

namespace ttdyn::harness {
namespace {

// A point every 0.01 mm over a 200 mm wide profile; the shipped profiles have ≈ 500. The bound keeps
// the self-intersection check's worst case (quadratic) to a fraction of a second on any input.
constexpr std::size_t kMaxProfilePoints = 20000;

struct NumberedPoint {
  contact::ProfilePoint p;
  long line = 0;
};

[[noreturn]] void fail(const std::string& file, long line, const std::string& what) {
  // Formatted here rather than with where(): g++ 12 -O2 emits a false -Wrestrict for the string
  // concatenation in input_error.hpp when it is inlined into this file.
  throw InputError(line > 0 ? fmt::format("{}:{}: {}", file, line, what)
                            : fmt::format("{}: {}", file, what));
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

// Parses a number the way the files write it; "nan"/"inf" parse but are refused as not finite.
bool parse_number(const std::string& tok, double& out) {
  if (tok.empty()) return false;
  char* end = nullptr;
  out = std::strtod(tok.c_str(), &end);
  return end != tok.c_str() && *end == '\0';
}

std::vector<std::string> split_ws(const std::string& s) {
  std::istringstream is(s);
  std::vector<std::string> out;
  std::string t;
  while (is >> t) out.push_back(t);
  return out;
}

// Sign of the turn a → b → c: +1 left, −1 right, 0 collinear.
int orientation(const contact::ProfilePoint& a, const contact::ProfilePoint& b,
                const contact::ProfilePoint& c) {
  const double cross = (b.y - a.y) * (c.z - a.z) - (b.z - a.z) * (c.y - a.y);
  return (cross > 0.0) - (cross < 0.0);
}

bool within_box(const contact::ProfilePoint& a, const contact::ProfilePoint& b,
                const contact::ProfilePoint& p) {
  return std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y) && std::min(a.z, b.z) <= p.z &&
         p.z <= std::max(a.z, b.z);
}

// Whether segments pq and rs share a point (crossing, touching or overlapping): the orientation
// test of computational geometry (Cormen et al., Introduction to Algorithms, §33.1).
bool segments_meet(const contact::ProfilePoint& p, const contact::ProfilePoint& q,
                   const contact::ProfilePoint& r, const contact::ProfilePoint& s) {
  const int o1 = orientation(p, q, r), o2 = orientation(p, q, s);
  const int o3 = orientation(r, s, p), o4 = orientation(r, s, q);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;  // proper crossing
  return (o1 == 0 && within_box(p, q, r)) || (o2 == 0 && within_box(p, q, s)) ||
         (o3 == 0 && within_box(r, s, p)) || (o4 == 0 && within_box(r, s, q));
}

// A profile is a simple curve: no two non-adjacent segments may meet (a loop would give two
// surface points at one lateral position, which the contact search cannot order). Sweep over y:
// only segments whose y ranges overlap are compared, so a real profile costs O(n·k) with k the
// few segments stacked at one y (the flange's two flanks).
void require_simple_curve(const std::string& file, const std::vector<NumberedPoint>& pts) {
  const std::size_t segs = pts.size() - 1;
  auto y_lo = [&](std::size_t i) { return std::min(pts[i].p.y, pts[i + 1].p.y); };
  auto y_hi = [&](std::size_t i) { return std::max(pts[i].p.y, pts[i + 1].p.y); };
  std::vector<std::size_t> order(segs), active;
  for (std::size_t i = 0; i < segs; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return y_lo(a) < y_lo(b); });
  for (const std::size_t i : order) {
    active.erase(std::remove_if(active.begin(), active.end(),
                                [&](std::size_t j) { return y_hi(j) < y_lo(i); }),
                 active.end());
    for (const std::size_t j : active) {
      if (i + 1 == j || j + 1 == i) continue;  // neighbours share their common point
      if (segments_meet(pts[i].p, pts[i + 1].p, pts[j].p, pts[j + 1].p)) {
        const std::size_t a = std::min(i, j), b = std::max(i, j);
        fail(file, pts[b + 1].line,
             fmt::format("profile intersects itself: the segment ending here meets the segment "
                         "from line {} to line {}", pts[a].line, pts[a + 1].line));
      }
    }
    active.push_back(i);
  }
}

// The checks every reader applies after its own transformations, naming the offending line.
void validate(const std::string& file, const std::vector<NumberedPoint>& pts, long last_line) {
  if (pts.size() < 10)
    fail(file, last_line, fmt::format("{} profile points, at least 10 are needed", pts.size()));
  if (pts.size() > kMaxProfilePoints)
    fail(file, last_line, fmt::format("{} profile points, at most {} are accepted", pts.size(),
                                      kMaxProfilePoints));
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const double dy = pts[i].p.y - pts[i - 1].p.y, dz = pts[i].p.z - pts[i - 1].p.z;
    if (!(std::hypot(dy, dz) > 0.0)) fail(file, pts[i].line, "point repeats the previous point");
    if (i >= 2) {
      const double py = pts[i - 1].p.y - pts[i - 2].p.y, pz = pts[i - 1].p.z - pts[i - 2].p.z;
      if (py * dy + pz * dz <= 0.0)
        fail(file, pts[i].line,
             "profile is not monotonic along its arc (the point turns back by 90° or more)");
    }
  }
  require_simple_curve(file, pts);
}

ProfileFile finish(const std::string& path, std::vector<NumberedPoint> pts, long last_line) {
  validate(path, pts, last_line);
  ProfileFile out;
  out.path = path;
  out.points.reserve(pts.size());
  for (const auto& np : pts) out.points.push_back(np.p);
  return out;
}

// What a SIMPACK profile file holds: its `key = value` settings (value and line) and its points
// as written (before shift, bounds, mirroring and units).
struct SimpackContent {
  std::map<std::string, std::pair<std::string, long>> keys;  // key -> (value, line)
  std::vector<NumberedPoint> points;
  long end_line = 0;  // the line of point.end
};

// One line of the point.begin … point.end block: "y z [weight]", a trailing comment allowed.
NumberedPoint point_line(const std::string& path, long line_no, std::string s) {
  const auto bang = s.find('!');
  if (bang != std::string::npos) s = trim(s.substr(0, bang));
  const auto tok = split_ws(s);
  double y = 0, z = 0;
  if (tok.size() < 2 || tok.size() > 3 || !parse_number(tok[0], y) || !parse_number(tok[1], z))
    fail(path, line_no, "expected 'y z [weight]', got '" + s + "'");
  if (!std::isfinite(y) || !std::isfinite(z)) fail(path, line_no, "coordinate is not a finite number");
  return {{y, z}, line_no};
}

// The value of a `key = value` line (s from the '=' on): a trailing comment outside quotes and
// the quotes of a quoted value stripped.
std::string setting_value(std::string value) {
  bool quoted = false;
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (value[i] == '\'') quoted = !quoted;
    if (value[i] == '!' && !quoted) {
      value = value.substr(0, i);
      break;
    }
  }
  value = trim(value);
  if (value.size() >= 2 && value.front() == '\'' && value.back() == '\'')
    value = value.substr(1, value.size() - 2);
  return value;
}

SimpackContent read_simpack_content(const std::string& path, std::istream& in) {
  SimpackContent f;
  bool in_points = false, saw_points = false, in_header = false;
  long line_no = 0;
  std::string line;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string s = trim(line);
    if (s.empty() || s[0] == '!') continue;
    if (in_points) {
      if (s.rfind("point.end", 0) == 0) {
        in_points = false;
        f.end_line = line_no;
        continue;
      }
      f.points.push_back(point_line(path, line_no, s));
      continue;
    }
    if (s.rfind("header.begin", 0) == 0) in_header = true;
    if (s.rfind("header.end", 0) == 0) in_header = false;
    if (s.rfind("point.begin", 0) == 0) {
      in_points = saw_points = true;
      continue;
    }
    const auto eq = s.find('=');
    if (eq == std::string::npos) continue;  // section markers (header.begin, spline.end, ...)
    // The header's `type` (0 rail, 1 wheel) and the spline block's `type` (data file type) share a
    // name: keep the header's under "header.".
    f.keys[(in_header ? "header." : "") + trim(s.substr(0, eq))] = {setting_value(s.substr(eq + 1)),
                                                                    line_no};
  }
  if (!saw_points) fail(path, line_no, "no point.begin … point.end block");
  if (in_points) fail(path, line_no, "point.begin without point.end");
  return f;
}

// The settings of one file, read as numbers with the line of the key in messages.
struct SimpackKeys {
  const std::string& path;
  const std::map<std::string, std::pair<std::string, long>>& keys;

  double number(const std::string& key, double fallback) const {
    const auto it = keys.find(key);
    if (it == keys.end()) return fallback;
    double v = 0;
    if (!parse_number(it->second.first, v) || !std::isfinite(v))
      fail(path, it->second.second, key + ": not a number: '" + it->second.first + "'");
    return v;
  }
  long line_of(const std::string& key) const {
    const auto it = keys.find(key);
    return it == keys.end() ? 0L : it->second.second;
  }
};

// Refuses the settings this reader does not implement.
void refuse_unsupported_settings(const SimpackKeys& k) {
  if (k.number("rotate", 0.0) != 0.0)
    fail(k.path, k.line_of("rotate"), "rotate: a rotated profile is not supported; rotate the points");
  if (k.number("point.dist.min", 0.0) != 0.0)
    fail(k.path, k.line_of("point.dist.min"), "point.dist.min: point thinning is not supported");
}

// units.len.f (l[user] / l[m]), checked against units.len when both are given.
double length_unit_factor(const SimpackKeys& k) {
  const std::string& path = k.path;
  const auto units = k.keys.find("units.len");
  if (units != k.keys.end()) {
    const std::string u = units->second.first;
    if (u != "mm" && u != "m") fail(path, k.line_of("units.len"), "units.len: unknown unit '" + u + "'");
  }
  const double unit_factor = k.number("units.len.f", 1.0);  // l[user] / l[m]
  if (!(unit_factor > 0.0))
    fail(path, k.line_of("units.len.f"), "units.len.f: unit factor must be positive");
  if (units != k.keys.end() && units->second.first == "mm" && unit_factor != 1000.0)
    fail(path, k.line_of("units.len.f"), "units.len.f: contradicts units.len = 'mm'");
  return unit_factor;
}

// The points as the file's settings place them: shifted, cut to the bounds, mirrored, in metres
// and, with inversion, in reverse order.
std::vector<NumberedPoint> transformed_points(const SimpackKeys& k,
                                              const std::vector<NumberedPoint>& pts,
                                              double unit_factor) {
  const double shift_y = k.number("shift.y", 0.0), shift_z = k.number("shift.z", 0.0);
  const double by0 = k.number("bound.y.min", 1.0), by1 = k.number("bound.y.max", 0.0);
  const double bz0 = k.number("bound.z.min", 1.0), bz1 = k.number("bound.z.max", 0.0);
  const bool mirror_y = k.number("mirror.y", 0.0) != 0.0, mirror_z = k.number("mirror.z", 0.0) != 0.0;
  const bool invert = k.number("inversion", 0.0) != 0.0;

  std::vector<NumberedPoint> kept;
  kept.reserve(pts.size());
  for (auto np : pts) {
    np.p.y += shift_y;
    np.p.z += shift_z;
    if (by0 < by1 && (np.p.y < by0 || np.p.y > by1)) continue;
    if (bz0 < bz1 && (np.p.z < bz0 || np.p.z > bz1)) continue;
    if (mirror_y) np.p.y = -np.p.y;
    if (mirror_z) np.p.z = -np.p.z;
    np.p.y /= unit_factor;
    np.p.z /= unit_factor;
    kept.push_back(np);
  }
  if (invert) std::reverse(kept.begin(), kept.end());
  return kept;
}

std::string extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos) return "";
  std::string e = path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

}  // namespace

ProfileFile read_simpack_profile(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, 0, "cannot open profile file");
  const SimpackContent f = read_simpack_content(path, in);
  const SimpackKeys keys{path, f.keys};
  refuse_unsupported_settings(keys);
  const double unit_factor = length_unit_factor(keys);
  ProfileFile out = finish(path, transformed_points(keys, f.points, unit_factor), f.end_line);
  out.simpack_type = static_cast<int>(keys.number("header.type", -1.0));
  if (f.keys.count("comment")) out.comment = f.keys.at("comment").first;
  return out;
}

ProfileFile read_csv_profile(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, 0, "cannot open profile file");
  std::string line;
  long line_no = 0;
  bool have_header = false;
  double unit_y = 1.0, unit_z = 1.0, sign_y = 1.0, sign_z = 1.0;
  std::vector<NumberedPoint> pts;
  auto parse_column = [&](std::string col, char axis, double& unit, double& sign) {
    col = trim(col);
    const auto lb = col.find('['), rb = col.find(']');
    if (lb == std::string::npos || rb == std::string::npos || rb < lb)
      fail(path, line_no, "header column '" + col + "' has no [unit]");
    const std::string name = trim(col.substr(0, lb)), u = col.substr(lb + 1, rb - lb - 1);
    if (u == "mm") unit = 1e-3;
    else if (u == "m") unit = 1.0;
    else fail(path, line_no, "header column '" + col + "': unknown unit '" + u + "'");
    if (axis == 'y' && name == "y_out") sign = 1.0;
    else if (axis == 'y' && name == "y_in") sign = -1.0;
    else if (axis == 'z' && name == "z_down") sign = 1.0;
    else if (axis == 'z' && name == "z_up") sign = -1.0;
    else
      fail(path, line_no,
           std::string("header column '") + col + "': expected " +
               (axis == 'y' ? "y_out or y_in" : "z_down or z_up") + " naming the convention");
  };
  while (std::getline(in, line)) {
    ++line_no;
    const std::string s = trim(line);
    if (s.empty() || s[0] == '#') continue;
    const auto comma = s.find(',');
    if (comma == std::string::npos || s.find(',', comma + 1) != std::string::npos)
      fail(path, line_no, "expected two comma-separated columns");
    const std::string a = trim(s.substr(0, comma)), b = trim(s.substr(comma + 1));
    if (!have_header) {
      parse_column(a, 'y', unit_y, sign_y);
      parse_column(b, 'z', unit_z, sign_z);
      have_header = true;
      continue;
    }
    double y = 0, z = 0;
    if (!parse_number(a, y) || !parse_number(b, z))
      fail(path, line_no, "not a number: '" + s + "'");
    if (!std::isfinite(y) || !std::isfinite(z)) fail(path, line_no, "coordinate is not a finite number");
    pts.push_back({{sign_y * y * unit_y, sign_z * z * unit_z}, line_no});
  }
  if (!have_header) fail(path, line_no, "no header line (e.g. 'y_out[mm],z_down[mm]')");
  return finish(path, std::move(pts), line_no);
}

ProfileFile read_profile_file(const std::string& path) {
  const std::string ext = extension(path);
  if (ext == "prw" || ext == "prr") return read_simpack_profile(path);
  if (ext == "csv") return read_csv_profile(path);
  fail(path, 0, "unknown profile format '." + ext + "' (expected .prw, .prr or .csv)");
}

contact::Profile load_profile(const std::string& path) {
  ProfileFile f = read_profile_file(path);
  return contact::Profile(std::move(f.points), path);
}

}  // namespace ttdyn::harness
