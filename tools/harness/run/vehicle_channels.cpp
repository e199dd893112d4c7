#include "tools/harness/run/vehicle_channels.hpp"

#include <string>
#include <utility>

#include <fmt/format.h>

namespace ttdyn::harness {

VehicleChannels::VehicleChannels(const system::Train& train, const system::CoupledTrainTrack& sys,
                                 bool moving_rails, double floor_height,
                                 Eigen::VectorXd x_static_train)
    : train_(train), sys_(sys), moving_rails_(moving_rails),
      x_static_train_(std::move(x_static_train)) {
  cars_.reserve(static_cast<std::size_t>(train.cars()));
  for (int k = 0; k < train.cars(); ++k)
    cars_.emplace_back(train.car(k), fmt::format("car{}", k + 1), floor_height);
}

void VehicleChannels::add_to(system::ChannelRecorder& rec) const {
  rec.add("t", "s", system::Sampling::point);
  rec.add("s", "m", system::Sampling::point);
  for (const auto& ch : cars_)
    for (const auto& spec : ch.specs())
      rec.add(spec.name, spec.unit, spec.count ? system::Sampling::point : system::Sampling::filtered);
  // Rail motion under each wheel (only with a moving track: the rigid cases keep their columns).
  if (moving_rails_)
    for (int w = 0; w < sys_.wheelsets(); ++w)
      for (int side = 0; side < 2; ++side) {
        const std::string p = fmt::format("track.ws{}.{}.", w + 1, side ? "R" : "L");
        rec.add(p + "rail_z", "m");
        rec.add(p + "rail_y", "m");
        rec.add(p + "rail_roll", "rad");
      }
  for (int k = 0; k < train_.connections(); ++k) {
    const std::string p = fmt::format("coupler{}.", k + 1);
    rec.add(p + "F", "N");       // axial, > 0 tension
    rec.add(p + "dx", "m");      // elongation from the nominal length
    rec.add(fmt::format("damper{}.L.F", k + 1), "N");
    rec.add(fmt::format("damper{}.R.F", k + 1), "N");
    rec.add(fmt::format("diaphragm{}.Fy", k + 1), "N");  // on the front body, its frame
    rec.add(fmt::format("diaphragm{}.Fz", k + 1), "N");
  }
}

void VehicleChannels::fill(const integrator::ZhaiExplicit& integ, double* row) const {
  // Every step's row (the recorder filters and decimates it). The car's diagnostics (contact,
  // elements) belong to this state: the integrator's last evaluation was at exactly it.
  row[0] = integ.time();
  row[1] = train_.car(0).body_track_position(vehicle::Car::kCarBody, integ.time());
  std::size_t col = 2;
  for (int k = 0; k < train_.cars(); ++k) {
    const Eigen::Index o = train_.offset(k), n = train_.car(k).size();
    cars_[k].values(train_.car(k), integ.x().segment(o, n), integ.v().segment(o, n),
                    integ.a().segment(o, n), x_static_train_.segment(o, n), row + col);
    col += cars_[k].size();
  }
  if (moving_rails_)
    for (int w = 0; w < sys_.wheelsets(); ++w)
      for (int side = 0; side < 2; ++side) {
        const auto& r = sys_.rail_at_wheel(w, side);
        row[col++] = r.z;
        row[col++] = r.y;
        row[col++] = r.phi;
      }
  for (int k = 0; k < train_.connections(); ++k) {
    const auto& L = train_.connection_loads(k);
    row[col++] = L.coupler.force;
    row[col++] = L.coupler.elongation;
    row[col++] = L.damper[0].force;
    row[col++] = L.damper[1].force;
    row[col++] = L.diaphragm.force[1];
    row[col++] = L.diaphragm.force[2];
  }
}

}  // namespace ttdyn::harness
