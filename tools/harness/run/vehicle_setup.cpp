#include "tools/harness/run/vehicle_setup.hpp"

#include <stdexcept>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "tools/harness/input_error.hpp"

namespace ttdyn::harness {
namespace {

// The configuration's values the model objects reference or the runner reads.
void take_values(VehicleConfig& cfg, VehicleSetup& s) {
  s.vehicle = std::move(cfg.vehicle);
  s.contact = std::move(cfg.contact);
  s.track_option = cfg.track_option;
  s.irregularity = std::move(cfg.irregularity);
  s.line = std::move(cfg.line);
  s.speed = cfg.speed;
  s.distance = cfg.distance;
  s.dt = cfg.dt;
  s.dt_guard_refuses = cfg.dt_guard_refuses;
  s.runaway = cfg.runaway;
  s.s0 = cfg.s0;
  s.rate = cfg.rate;
  s.floor_height = cfg.floor_height;
  s.cars = cfg.cars;
  s.intercar = std::move(cfg.intercar);
  s.threads = cfg.threads;
}

// Both sides' wheel–rail pairs and the one contact serving all 4N wheelsets.
void build_contact(const ContactProfiles& profiles, VehicleSetup& s) {
  s.left = std::make_unique<contact::WheelRailPair>(
      profiles.wheel, profiles.rail, s.contact.profile_mounting(), contact::Side::left,
      s.contact.material, s.contact.search);
  s.right = std::make_unique<contact::WheelRailPair>(
      profiles.wheel, profiles.rail, s.contact.profile_mounting(), contact::Side::right,
      s.contact.material, s.contact.search);
  s.wheel_rail = std::make_unique<system::ProfileWheelsetContact>(
      *s.left, *s.right, s.line, *s.irregularity, 4 * s.cars, s.vehicle.static_wheel_load());
}

void build_train(VehicleSetup& s) {
  const std::vector<vehicle::VehicleParameters> formation(static_cast<std::size_t>(s.cars),
                                                          s.vehicle);
  const std::vector<vehicle::WheelsetContact*> contacts(static_cast<std::size_t>(s.cars),
                                                        s.wheel_rail.get());
  s.train = std::make_unique<system::Train>(formation, s.line, contacts, s.intercar,
                                            system::TrainRunning{s.speed, s.s0});
}

void build_track_and_system(const VehicleConfig& cfg, VehicleSetup& s) {
  track::FlexibleTrackOptions flex;
  flex.speed = s.speed;
  system::CoupledPlacement place = cfg.place;
  if (s.track_option != track::TrackOption::rigid) {
    cfg.disc.validate(cfg.structure);
    place.window_length = cfg.disc.window_length;
  }
  s.track = track::make_track(s.track_option, cfg.structure, cfg.disc, flex);
  try {
    s.system = std::make_unique<system::CoupledTrainTrack>(*s.train, *s.wheel_rail, *s.track,
                                                           place);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{}: {}", cfg.placement_where, e.what()));
  }
}

}  // namespace

std::unique_ptr<VehicleSetup> build_vehicle_setup(VehicleConfig cfg) {
  auto s = std::make_unique<VehicleSetup>();
  take_values(cfg, *s);
  try {
    build_contact(*cfg.profiles, *s);
    build_train(*s);
    build_track_and_system(cfg, *s);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{}: {}", cfg.case_path, e.what()));
  }
  return s;
}

}  // namespace ttdyn::harness
