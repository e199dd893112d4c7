#include "model/system/coupled_placement.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ttdyn::system {

using vehicle::kWheelsetsPerCar;

std::vector<double> wheelset_load_points(const Train& train, const CoupledPlacement& placement) {
  std::vector<double> xi(static_cast<std::size_t>(kWheelsetsPerCar * train.cars()), 0.0);
  // Distance along the train = the wheelset's offset difference within the cars plus the
  // car-centre difference.
  const double lead = train.car(0).bodies()[vehicle::Car::wheelset(0)].s_offset;
  const double front = placement.window_length - placement.front_clearance;
  for (int c = 0; c < train.cars(); ++c) {
    const auto& bodies = train.car(c).bodies();
    const double centre_gap = train.car(0).running().s0 - train.car(c).running().s0;
    for (int k = 0; k < kWheelsetsPerCar; ++k)
      xi[kWheelsetsPerCar * c + k] =
          front - ((lead - bodies[vehicle::Car::wheelset(k)].s_offset) + centre_gap);
  }
  if (placement.window_length <= 0.0) return xi;  // the rigid track has no window
  const double rear_clearance = *std::min_element(xi.begin(), xi.end());
  if (placement.front_clearance < placement.min_front_clearance)
    throw std::invalid_argument(
        "coupled system: track.front_clearance = " + std::to_string(placement.front_clearance) +
        " m is below the " + std::to_string(placement.min_front_clearance) +
        " m the moving window needs ahead of the leading wheelset");
  if (rear_clearance < placement.min_rear_clearance) {
    const double span = front - rear_clearance;  // leading to last wheelset
    throw std::invalid_argument(
        "coupled system: the last wheelset is " + std::to_string(rear_clearance) +
        " m ahead of the window rear, below the " + std::to_string(placement.min_rear_clearance) +
        " m required: the " + std::to_string(train.cars()) + "-car train spans " +
        std::to_string(span) + " m of wheelsets, so track.window_length must be at least " +
        std::to_string(placement.front_clearance + span + placement.min_rear_clearance) +
        " m with this track.front_clearance");
  }
  return xi;
}

}  // namespace ttdyn::system
