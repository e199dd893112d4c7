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
  // What the case file says (vehicle_config.hpp): parameters, irregularity, line, run settings.
  // The members below reference it (the pairs, the contact and the train hold references to
  // config.line and config.irregularity), so it is built first and never replaced.
  VehicleConfig config;
  std::unique_ptr<contact::WheelRailPair> left, right;
  std::unique_ptr<system::ProfileWheelsetContact> wheel_rail;  // serves all 4N wheelsets
  std::unique_ptr<system::Train> train;
  std::unique_ptr<track::TrackModel> track;
  std::unique_ptr<system::CoupledTrainTrack> system;
  vehicle::Car& car(int k = 0) { return train->car(k); }
};

// Builds the model objects; the model's own checks (std::invalid_argument) become InputError
// naming the case file, or the key that sets the track window when the train does not fit in it.
std::unique_ptr<VehicleSetup> build_vehicle_setup(VehicleConfig cfg);

}  // namespace ttdyn::harness
