#include "tools/harness/run/vehicle_setup.hpp"

#include <stdexcept>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "tools/harness/input_error.hpp"

namespace ttdyn::harness {
namespace {

// Both sides' wheel–rail pairs and the one contact serving all 4N wheelsets.
void build_contact(VehicleSetup& s) {
  const VehicleConfig& c = s.config;
  const ContactProfiles& profiles = *c.profiles;
  s.left = std::make_unique<contact::WheelRailPair>(profiles.wheel, profiles.rail,
                                                    c.contact.profile_mounting(),
                                                    contact::Side::left, c.contact.material,
                                                    c.contact.search);
  s.right = std::make_unique<contact::WheelRailPair>(profiles.wheel, profiles.rail,
                                                     c.contact.profile_mounting(),
                                                     contact::Side::right, c.contact.material,
                                                     c.contact.search);
  s.wheel_rail = std::make_unique<system::ProfileWheelsetContact>(
      *s.left, *s.right, c.line, *c.irregularity, 4 * c.cars, c.vehicle.static_wheel_load());
}

void build_train(VehicleSetup& s) {
  const VehicleConfig& c = s.config;
  const std::vector<vehicle::VehicleParameters> formation(static_cast<std::size_t>(c.cars),
                                                          c.vehicle);
  const std::vector<vehicle::WheelsetContact*> contacts(static_cast<std::size_t>(c.cars),
                                                        s.wheel_rail.get());
  s.train = std::make_unique<system::Train>(formation, c.line, contacts, c.intercar,
                                            system::TrainRunning{c.speed, c.s0});
}

void build_track_and_system(VehicleSetup& s) {
  const VehicleConfig& cfg = s.config;
  track::FlexibleTrackOptions flex;
  flex.speed = cfg.speed;
  system::CoupledPlacement place = cfg.place;
  if (cfg.track_option != track::TrackOption::rigid) {
    cfg.disc.validate(cfg.structure);
    place.window_length = cfg.disc.window_length;
  }
  s.track = track::make_track(cfg.track_option, cfg.structure, cfg.disc, flex);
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
  s->config = std::move(cfg);
  try {
    build_contact(*s);
    build_train(*s);
    build_track_and_system(*s);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{}: {}", s->config.case_path, e.what()));
  }
  return s;
}

}  // namespace ttdyn::harness
