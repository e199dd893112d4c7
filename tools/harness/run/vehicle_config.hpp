#pragma once
// A vehicle case's inputs (case.kind = "vehicle"), read from its resolved parameter tree into plain
// values; vehicle_setup.hpp builds the model objects from them. Keys: suites/cases/README.md,
// sections "vehicle" and "formation".
#include <memory>
#include <optional>
#include <string>

#include "model/contact/contact_parameters.hpp"
#include "model/coupling/intercar_parameters.hpp"
#include "model/excitation/irregularity.hpp"
#include "model/system/coupled_placement.hpp"
#include "model/system/runaway_guard.hpp"
#include "model/system/step_scheme.hpp"
#include "model/line/alignment.hpp"
#include "model/track/equivalent_track.hpp"
#include "model/track/track_parameters.hpp"
#include "model/vehicle/vehicle_parameters.hpp"

#include "tools/harness/case/case_file.hpp"
#include "tools/harness/params/contact_params.hpp"

namespace ttdyn::harness {

struct VehicleConfig {
  std::string case_path;  // named by the messages of the model's own checks
  vehicle::VehicleParameters vehicle;
  contact::ContactParameters contact;
  // The wheel and rail profiles the contact set names (optional only because a profile has no
  // empty state). The pairs copy them (contact_geometry.hpp): the configuration need not outlive
  // the setup built from it.
  std::optional<ContactProfiles> profiles;
  track::TrackOption track_option = track::TrackOption::rigid;
  track::TrackDiscretization disc;
  system::CoupledPlacement place;    // window_length: set by the build, once disc is validated
  // "file:line: key" a window too short for the train is reported at: track.window_length if the
  // case sets it, else track.front_clearance if it sets that, else track.model.
  std::string placement_where;
  track::TrackParameters structure;  // the `track_structure` set; defaults when there is none
  std::unique_ptr<excitation::Irregularity> irregularity;
  line::Alignment line;
  double speed = 0, distance = 0, dt = 0, s0 = 0, rate = 0, floor_height = 0;
  // run.dt_guard: "refuse" (default) a Δt beyond the stability limit with exit 2, or "warn" and
  // run anyway (to measure where a case really runs away); run.runaway_force_factor and
  // run.runaway_penetration: the run-away guard's bounds (model/system/runaway_guard.hpp).
  bool dt_guard_refuses = true;
  // run.scheme: "zhai" (default, the paper's explicit method) or "modal-exact" (the rail modes
  // propagated exactly; docs/model.md §8).
  system::StepScheme scheme = system::StepScheme::zhai;
  system::RunAwayBounds runaway;
  int cars = 1;                           // formation.cars
  coupling::InterCarParameters intercar;  // from the `intercar` slot (needed for cars > 1)
  int threads = 1;                        // run.threads (or OMP_NUM_THREADS), car-loop threads
};

// Reads every key a vehicle case uses; InputError naming file:line and the key on bad input. With
// several bad keys the message names the first in a fixed order: the multi-key checks
// (vehicle_case_checks.hpp), vehicle, contact and profiles, track, irregularity, line, run and
// output, formation, threads.
VehicleConfig read_vehicle_config(const LoadedCase& c);

}  // namespace ttdyn::harness
