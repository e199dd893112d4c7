#include "tools/harness/run/vehicle_config.hpp"

#include <cstdlib>
#include <vector>

#include <fmt/format.h>

#include "tools/harness/excitation/irregularity_loader.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/params/intercar_params.hpp"
#include "tools/harness/params/track_params.hpp"
#include "tools/harness/params/vehicle_case_checks.hpp"
#include "tools/harness/params/vehicle_params.hpp"

namespace ttdyn::harness {
namespace {

line::Alignment load_line(const ParamTree& t) {
  std::vector<line::AlignmentSegment> segs;
  const std::size_t n = t.count_elements("line.segment");
  for (std::size_t i = 0; i < n; ++i) {
    const std::string k = fmt::format("line.segment.{}", i);
    line::AlignmentSegment s;
    const std::string kind = t.text(k + ".kind", {"tangent", "transition", "circle"});
    s.kind = kind == "tangent"      ? line::SegmentKind::tangent
             : kind == "transition" ? line::SegmentKind::transition
                                    : line::SegmentKind::circle;
    s.length = t.number(k + ".length", Range::positive());
    if (s.kind == line::SegmentKind::circle) {
      s.radius = t.number(k + ".radius", Range::positive());
      s.cant = t.number_or(k + ".cant", 0.0, Range::between(0.0, 0.2,
          "m over the 1.5 m gauge base; EN 13803 limits cant to about 0.18–0.20 m"));
      s.hand = t.text(k + ".hand", {"left", "right"}) == "left" ? line::CurveHand::left
                                                                : line::CurveHand::right;
    }
    segs.push_back(s);
  }
  const auto ramp = t.text_or("line.ramp", "half-cosine", {"half-cosine", "linear"}) == "linear"
                        ? line::RampShape::linear
                        : line::RampShape::half_cosine;
  const double start = t.number_or("line.start", 0.0, Range::along_line());
  try {
    return segs.empty() ? line::Alignment() : line::Alignment(segs, ramp, start);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{}: {}", t.where("line.segment.0.kind"), e.what()));
  }
}

// Track keys are read whatever the model, so that `--set track.model=rigid` on a flexible case
// does not leave them unread. Defaults: docs/model.md §6 (paper window and modes, placement).
void read_track(const ParamTree& t, VehicleConfig& cfg) {
  const std::string track_model = t.text("track.model", {"rigid", "equivalent", "flexible"});
  cfg.track_option = track::parse_track_option(track_model, "track.model");
  track::TrackDiscretization& disc = cfg.disc;
  disc.window_length = t.number_or("track.window_length", disc.window_length, Range::positive());
  disc.modes_lateral = static_cast<int>(t.integer_or("track.modes_lateral", disc.modes_lateral, Range::positive()));
  disc.modes_vertical = static_cast<int>(t.integer_or("track.modes_vertical", disc.modes_vertical, Range::positive()));
  disc.modes_torsion = static_cast<int>(t.integer_or("track.modes_torsion", disc.modes_torsion, Range::positive()));
  disc.sleeper_modes = static_cast<int>(t.integer_or(
      "track.sleeper_modes", disc.sleeper_modes,
      Range::between(2, 40,
                     "rigid heave and roll at least; beyond 40 the sleeper's beam modes lie far "
                     "above what the rail modes resolve")));
  disc.ballast_shear = t.flag_or("track.ballast_shear", disc.ballast_shear);
  cfg.place.front_clearance = t.number_or("track.front_clearance", 60.0, Range::positive());
  cfg.placement_where = t.where(t.has("track.window_length")     ? "track.window_length"
                                : t.has("track.front_clearance") ? "track.front_clearance"
                                                                 : "track.model");
  // The track structure set is needed by the flexible and equivalent tracks only; when present it
  // is read (every key of a set must be read) whatever the model.
  const bool has_structure = !t.keys_under("track_structure").empty();
  if (cfg.track_option != track::TrackOption::rigid && !has_structure)
    throw InputError(fmt::format("{}: track.model = \"{}\" needs the track structure: add "
                                 "track_structure = \"ballast-track-chn60\" to [parameter_sets]",
                                 t.where("track.model"), track_model));
  if (has_structure) cfg.structure = load_track_parameters(t);
}

void read_run_and_output(const ParamTree& t, VehicleConfig& cfg) {
  cfg.speed = t.number("run.speed_kmh", Range::positive()) / 3.6;
  cfg.distance = t.number("run.distance", Range::positive());
  cfg.dt = t.number("run.dt", Range::positive());
  cfg.dt_guard_refuses = t.text_or("run.dt_guard", "refuse", {"refuse", "warn"}) == "refuse";
  cfg.scheme = t.text_or("run.scheme", "zhai", {"zhai", "modal-exact"}) == "zhai"
                   ? system::StepScheme::zhai
                   : system::StepScheme::modal_exact;
  cfg.runaway.force_factor = t.number_or("run.runaway_force_factor",
                                         system::RunAwayBounds::kDefaultForceFactor,
                                         Range{1.0, std::nullopt, true, false,
                                               "a multiple of the static wheel load, above 1"});
  cfg.runaway.max_penetration = t.number_or(
      "run.runaway_penetration", system::RunAwayBounds::kDefaultPenetration, Range::positive());
  cfg.s0 = t.number_or("run.start", 0.0, Range::along_line());
  cfg.rate = t.number("output.rate_hz", Range::positive());
  cfg.floor_height = t.number("output.floor_height", Range::positive());
}

// Formation (issue 5): formation.cars identical cars of the `vehicle` set, joined by the
// `intercar` set (car-centre spacing from it). No [formation]: one car (VTM). The intercar set
// is read whenever its slot is present, so `--set formation.cars=1` on a train case leaves no
// key unread.
void read_formation(const ParamTree& t, VehicleConfig& cfg) {
  cfg.cars = static_cast<int>(t.integer_or("formation.cars", 1, Range::between(1, 64,
      "one car to 64: the longest trains in service couple 16–20")));
  const bool has_intercar = !t.keys_under("intercar").empty();
  if (has_intercar) cfg.intercar = load_intercar_parameters(t);
  if (cfg.cars > 1 && !has_intercar)
    throw InputError(fmt::format("{}: a formation of {} cars needs the inter-car connections: add "
                                 "intercar = \"crh380a-intercar\" to [parameter_sets]",
                                 t.where("formation.cars"), cfg.cars));
}

// Car-loop threads (OpenMP; results do not depend on it): run.threads, else OMP_NUM_THREADS,
// else 1 (the machine may be shared; docs/model.md §13 asks for one-core numbers).
int thread_count(const ParamTree& t) {
  if (t.has("run.threads"))
    return static_cast<int>(t.integer("run.threads", Range::between(1, 256,
        "one thread per core of any machine this runs on")));
  if (const char* env = std::getenv("OMP_NUM_THREADS"); env && std::atoi(env) > 0)
    return std::atoi(env);
  return 1;
}

}  // namespace

VehicleConfig read_vehicle_config(const LoadedCase& c) {
  const ParamTree& t = c.tree;
  check_vehicle_case_inputs(t);  // line continuity, speed below the track's critical speed
  VehicleConfig cfg;
  cfg.case_path = c.path;
  cfg.vehicle = load_vehicle_parameters(t);
  cfg.contact = load_contact_parameters(t);
  cfg.profiles = load_contact_profiles(cfg.contact, reference_data_dir() + "/profiles");
  read_track(t, cfg);
  cfg.irregularity = load_irregularity(t);
  cfg.line = load_line(t);
  read_run_and_output(t, cfg);
  read_formation(t, cfg);
  cfg.threads = thread_count(t);
  return cfg;
}

}  // namespace ttdyn::harness
