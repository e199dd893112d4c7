#pragma once
// The model objects of a vehicle case, built from its configuration (vehicle_config.hpp): the
// wheel–rail pairs and the contact serving every wheelset, the train, the track model and the
// coupled system (model/system/coupled_train_track.hpp).
#include <memory>

#include "model/contact/contact_parameters.hpp"
#include "model/contact/wheel_rail_pair.hpp"
#include "model/excitation/irregularity.hpp"
#include "model/coupling/intercar_parameters.hpp"
#include "model/system/coupled_train_track.hpp"
#include "model/system/profile_wheelset_contact.hpp"
#include "model/system/runaway_guard.hpp"
#include "model/system/train.hpp"
#include "model/line/alignment.hpp"
#include "model/track/equivalent_track.hpp"
#include "model/vehicle/car.hpp"
#include "model/vehicle/vehicle_parameters.hpp"

#include "tools/harness/run/vehicle_config.hpp"

namespace ttdyn::harness {

// Everything a vehicle case builds, in dependency order (members reference earlier members).
struct VehicleSetup {
  vehicle::VehicleParameters vehicle;
  contact::ContactParameters contact;
  std::unique_ptr<contact::WheelRailPair> left, right;
  std::unique_ptr<excitation::Irregularity> irregularity;
  line::Alignment line;
  coupling::InterCarParameters intercar;  // from the `intercar` slot (needed for cars > 1)
  int cars = 1;                           // formation.cars
  int threads = 1;                        // run.threads (or OMP_NUM_THREADS), car-loop threads
  std::unique_ptr<system::ProfileWheelsetContact> wheel_rail;  // serves all 4N wheelsets
  std::unique_ptr<system::Train> train;
  std::unique_ptr<track::TrackModel> track;
  std::unique_ptr<system::CoupledTrainTrack> system;
  track::TrackOption track_option = track::TrackOption::rigid;
  double speed = 0, distance = 0, dt = 0, rate = 0, floor_height = 0, s0 = 0;
  // run.dt_guard: "refuse" (default) a Δt beyond the stability limit with exit 2, or "warn" and
  // run anyway (to measure where a case really runs away); run.runaway_force_factor and
  // run.runaway_penetration: the run-away guard's bounds (model/system/runaway_guard.hpp).
  bool dt_guard_refuses = true;
  system::RunAwayBounds runaway;
  vehicle::Car& car(int k = 0) { return train->car(k); }
};

// Builds the model objects; the model's own checks (std::invalid_argument) become InputError
// naming the case file, or the key that sets the track window when the train does not fit in it.
std::unique_ptr<VehicleSetup> build_vehicle_setup(VehicleConfig cfg);

}  // namespace ttdyn::harness
