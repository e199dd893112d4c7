#include "tools/harness/params/vehicle_case_checks.hpp"

#include <cmath>

#include <fmt/format.h>

#include "tools/harness/input_error.hpp"
#include "tools/harness/params/critical_speed.hpp"
#include "tools/harness/params/track_params.hpp"

namespace ttdyn::harness {
namespace {

// A segment's `start` must equal the previous segment's end to this accuracy [m]: chainage tables
// give metres to the millimetre; 1 µm is far below that and far above the round-off of summing a
// few lengths (≈ 1e-13 m).
constexpr double kChainageTolerance = 1e-6;

void check_start(const ParamTree& t, const std::string& key, double expected, std::size_t i) {
  const double s = t.number(key, Range::along_line());
  if (std::abs(s - expected) <= kChainageTolerance) return;
  if (i == 0)
    throw InputError(fmt::format("{}: segment 0 starts at {} m but the line starts at line.start = "
                                 "{} m", t.where(key), s, expected));
  if (s < expected)
    throw InputError(fmt::format("{}: segment {} starts at {} m and overlaps the previous one, "
                                 "which ends at {} m",
                                 t.where(key), i, s, expected));
  throw InputError(fmt::format("{}: segment {} starts at {} m, leaving a gap after {} m: the line "
                               "must be continuous",
                               t.where(key), i, s, expected));
}

}  // namespace

void check_line_segments(const ParamTree& t) {
  const std::size_t n = t.count_elements("line.segment");
  // Order first: a list out of order would otherwise be reported as a gap at its first swap.
  for (std::size_t i = 1; i < n; ++i) {
    const std::string k = fmt::format("line.segment.{}.start", i);
    const std::string prev = fmt::format("line.segment.{}.start", i - 1);
    if (t.has(k) && t.has(prev) && t.number(k, Range::along_line()) < t.number(prev, Range::along_line()))
      throw InputError(fmt::format("{}: segment {} starts at {} m, before segment {} (at {} m): "
                                   "segments must be listed rear to front",
                                   t.where(k), i, t.number(k, Range::along_line()), i - 1,
                                   t.number(prev, Range::along_line())));
  }
  double end = t.number_or("line.start", 0.0, Range::along_line());
  for (std::size_t i = 0; i < n; ++i) {
    const std::string k = fmt::format("line.segment.{}", i);
    const std::string kind = t.text(k + ".kind", {"tangent", "transition", "circle"});
    if (kind == "transition") {
      const auto neighbour = [&](std::size_t j) {
        return j < n && t.text_or(fmt::format("line.segment.{}.kind", j), "") != "transition";
      };
      if (i == 0 || !neighbour(i - 1) || !neighbour(i + 1))
        throw InputError(fmt::format("{}: a transition needs a tangent or a circle on both sides "
                                     "(it ramps from one to the other)",
                                     t.where(k + ".kind")));
    }
    if (t.has(k + ".start")) check_start(t, k + ".start", end, i);
    end += t.number(k + ".length", Range::positive());
  }
}

void check_speed_bound(const ParamTree& t) {
  if (t.keys_under("track_structure").empty()) return;  // rigid track without a structure
  const double v = t.number("run.speed_kmh", Range::positive()) / 3.6;
  const CriticalSpeed c = track_critical_speed(load_track_parameters(t));
  if (v < c.speed) return;
  throw InputError(fmt::format(
      "{}: {} km/h is at or beyond the track's critical speed {:.0f} km/h ({} bending waves of the "
      "rail on its foundation, c = (4·EI·k/m²)^(1/4) with EI = {:.4g} N·m², k = {:.4g} N/m², m = "
      "{:.4g} kg/m from the track_structure set): there the rail's deflection under a moving load "
      "has no steady state and outgrows the moving window, so the model does not apply; use "
      "run.speed_kmh < {:.0f}",
      t.where("run.speed_kmh"), v * 3.6, c.speed * 3.6, c.direction, c.bending_stiffness,
      c.foundation, c.mass, c.speed * 3.6));
}

void check_vehicle_case_inputs(const ParamTree& t) {
  check_line_segments(t);
  check_speed_bound(t);
}

}  // namespace ttdyn::harness
