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
  using integrator::ZhaiExplicit;
  head_.push_back({"t", "s", system::Sampling::point,
                   [](const ZhaiExplicit& integ) { return integ.time(); }});
  head_.push_back({"s", "m", system::Sampling::point, [this](const ZhaiExplicit& integ) {
                     return train_.car(0).body_track_position(vehicle::Car::kCarBody, integ.time());
                   }});
  cars_.reserve(static_cast<std::size_t>(train.cars()));
  for (int k = 0; k < train.cars(); ++k)
    cars_.emplace_back(train.car(k), fmt::format("car{}", k + 1), floor_height);
  // Rail motion under each wheel (only with a moving track: the rigid cases keep their columns).
  if (moving_rails_) add_rail_columns();
  add_connection_columns();
}

void VehicleChannels::add_rail_columns() {
  for (int w = 0; w < sys_.wheelsets(); ++w)
    for (int side = 0; side < 2; ++side) {
      const std::string p = fmt::format("track.ws{}.{}.", w + 1, side ? "R" : "L");
      auto rail = [this, w, side]() -> const kinematics::Pose& {
        return sys_.rail_at_wheel(w, side).pose;
      };
      const auto f = system::Sampling::filtered;
      tail_.push_back({p + "rail_z", "m", f, [rail](const auto&) { return rail().z; }});
      tail_.push_back({p + "rail_y", "m", f, [rail](const auto&) { return rail().y; }});
      tail_.push_back({p + "rail_roll", "rad", f, [rail](const auto&) { return rail().roll; }});
    }
}

// Connection k joins car k and car k + 1; the diaphragm's force acts on the front body, in its frame.
void VehicleChannels::add_connection_columns() {
  const auto f = system::Sampling::filtered;
  for (int k = 0; k < train_.connections(); ++k) {
    auto loads = [this, k]() -> const coupling::ConnectionLoads& { return train_.connection_loads(k); };
    const int n = k + 1;
    tail_.push_back({fmt::format("coupler{}.F", n), "N", f,  // axial, > 0 tension
                     [loads](const auto&) { return loads().coupler.force; }});
    tail_.push_back({fmt::format("coupler{}.dx", n), "m", f,  // elongation from the nominal length
                     [loads](const auto&) { return loads().coupler.elongation; }});
    tail_.push_back({fmt::format("damper{}.L.F", n), "N", f,
                     [loads](const auto&) { return loads().damper[0].force; }});
    tail_.push_back({fmt::format("damper{}.R.F", n), "N", f,
                     [loads](const auto&) { return loads().damper[1].force; }});
    tail_.push_back({fmt::format("diaphragm{}.Fy", n), "N", f,
                     [loads](const auto&) { return loads().diaphragm.force[1]; }});
    tail_.push_back({fmt::format("diaphragm{}.Fz", n), "N", f,
                     [loads](const auto&) { return loads().diaphragm.force[2]; }});
  }
}

void VehicleChannels::add_to(system::ChannelRecorder& rec) const {
  for (const auto& c : head_) rec.add(c.name, c.unit, c.sampling);
  for (const auto& ch : cars_)
    for (const auto& spec : ch.specs())
      rec.add(spec.name, spec.unit, spec.count ? system::Sampling::point : system::Sampling::filtered);
  for (const auto& c : tail_) rec.add(c.name, c.unit, c.sampling);
}

void VehicleChannels::fill(const integrator::ZhaiExplicit& integ, double* row) const {
  // Every step's row (the recorder filters and decimates it). The car's diagnostics (contact,
  // elements) belong to this state: the integrator's last evaluation was at exactly it.
  std::size_t col = 0;
  for (const auto& c : head_) row[col++] = c.value(integ);
  for (int k = 0; k < train_.cars(); ++k) {
    const Eigen::Index o = train_.offset(k), n = train_.car(k).size();
    cars_[k].values(train_.car(k), integ.x().segment(o, n), integ.v().segment(o, n),
                    integ.a().segment(o, n), x_static_train_.segment(o, n), row + col);
    col += cars_[k].size();
  }
  for (const auto& c : tail_) row[col++] = c.value(integ);
}

}  // namespace ttdyn::harness
