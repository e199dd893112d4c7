#include "model/system/coupled_train_track.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/integrator/stability.hpp"
#include "model/system/contact_on_rail.hpp"
#include "model/system/dof_names.hpp"

namespace ttdyn::system {

using vehicle::kWheelsetsPerCar;

namespace {

track::Rail rail_of(int side) { return side == vehicle::kLeft ? track::Rail::left : track::Rail::right; }
int point_of(int wheelset, int side) { return 2 * wheelset + side; }
}  // namespace

CoupledTrainTrack::CoupledTrainTrack(Train& train, ProfileWheelsetContact& contact,
                                     track::TrackModel& track, const CoupledPlacement& placement)
    : train_(train), contact_(contact), track_(track), nc_(train.size()) {
  const int n = wheelsets();
  xi_ = wheelset_load_points(train, placement);
  rails_.assign(static_cast<std::size_t>(train.cars()), vehicle::kStillRails);
  if (contact.wheelsets() < n)
    throw std::invalid_argument("coupled system: the contact serves " +
                                std::to_string(contact.wheelsets()) + " wheelsets, the train has " +
                                std::to_string(n));
  std::vector<track::LoadPoint> points(static_cast<std::size_t>(2 * n));
  for (int w = 0; w < n; ++w)
    for (int s = 0; s < 2; ++s) points[point_of(w, s)] = {rail_of(s), xi_[w]};
  track_.set_load_points(points);
  motions_.assign(points.size(), kinematics::Motion{});
  nt_ = track_.dofs();  // the equivalent track's size follows its load points
}

void CoupledTrainTrack::rails_from_track(const Eigen::Ref<const Vec>& xt,
                                         const Eigen::Ref<const Vec>& vt) {
  // All wheels in one pass of the track (its points are the wheels, numbered point_of).
  track_.rail_motions(xt, vt, motions_.data());
  const int n = wheelsets();
  for (int w = 0; w < n; ++w)
    for (int s = 0; s < 2; ++s) rails_[car_of(w)][in_car(w)][s] = motions_[point_of(w, s)];
}

void CoupledTrainTrack::push_loads() {
  const int n = wheelsets();
  for (int w = 0; w < n; ++w)
    for (int s = 0; s < 2; ++s) {
      // RailLoad::force is the force ON the rail in track axes (y right, z down), the frame of
      // track::PointLoad; the torsion moment is about +x through the torsion centre, as Mx.
      const vehicle::RailLoad& L = train_.car(car_of(w)).contact(in_car(w)).wheel[s].on_rail;
      track_.set_load(point_of(w, s), track::PointLoad{L.force[2], L.force[1], L.torsion_moment});
    }
}

void CoupledTrainTrack::accelerations(double t, const Vec& x, const Vec& v, Vec& a) {
  rails_from_track(x.tail(nt_), v.tail(nt_));
  train_.accelerations(t, x.head(nc_), v.head(nc_), a.head(nc_), rails_);
  push_loads();
  track_.accelerations(t, x.tail(nt_), v.tail(nt_), a.tail(nt_));
}

void CoupledTrainTrack::after_step(double t0, double t1, Vec& x, Vec& v) {
  track_.after_step(t1, x.tail(nt_), v.tail(nt_));
  train_.apply_frame_velocity_jumps(t0, t1, v.head(nc_));
}

CoupledStepLimit CoupledTrainTrack::step_limit(const Vec& x_static, StepScheme scheme) {
  CoupledStepLimit lim;
  lim.scheme = scheme;
  // Each car's limit is computed with the rails held at the static state; the inter-car
  // elements are soft next to the wheel–rail contact (diaphragm 0.5 MN/m, coupler 10 MN/m on a
  // 40 t body: below 3 Hz) and do not enter it.
  rails_from_track(x_static.tail(nt_), Vec::Zero(nt_));
  lim.car_dt_limit = std::numeric_limits<double>::infinity();
  std::string car_governed;
  // The harness's formations are identical cars of one parameter set, differing only in the µm of rail deflection
  // under them: the leading and the last car (the two ends of that variation) stand for all
  // (each linearisation costs seconds).
  for (int c : {0, cars() - 1}) {
    if (c == cars() - 1 && c == 0 && lim.car_dt_limit < std::numeric_limits<double>::infinity())
      break;
    vehicle::Car& car = train_.car(c);
    const Vec xc = x_static.segment(train_.offset(c), car.size());
    const Vec vc = Vec::Zero(car.size());
    const auto l = car.step_limit(0.0, xc, vc, rails_[c]);
    if (l.growing_dof >= 0 && l.growth > lim.car_growth) {
      lim.car_growth = l.growth;
      lim.car_growth_frequency = l.growth_omega / (2.0 * M_PI);
      lim.car_growing = "car" + std::to_string(c + 1) + " " + car_dof_name(car, l.growing_dof);
    }
    if (!(l.dt_limit >= lim.car_dt_limit)) {  // also takes a NaN limit (reported as such)
      lim.car_dt_limit = l.dt_limit;
      car_governed = cars() == 1 ? l.governed_by : "car" + std::to_string(c + 1) + " " + l.governed_by;
    }
  }
  const track::TrackModel::ModeBound mode =
      scheme == StepScheme::zhai
          ? track::TrackModel::ModeBound{track_.highest_omega(), track_.highest_mode_damping_ratio(),
                                         track_.highest_mode_name()}
          : track_.highest_explicit_mode_with_exact_rails();
  lim.track_dt_limit = mode.omega > 0.0
                           ? integrator::stability_limit_omega_dt(mode.zeta) / mode.omega
                           : std::numeric_limits<double>::infinity();
  contact_on_rail_step_limit(x_static, lim);
  if (scheme == StepScheme::modal_exact) exact_modes_under_contact_limit(lim);
  if (!(lim.car_dt_limit > std::min(lim.track_dt_limit, lim.contact_dt_limit))) {
    lim.dt_limit = lim.car_dt_limit;
    lim.governed_by = "car: " + car_governed;
  } else if (lim.track_dt_limit <= lim.contact_dt_limit) {
    lim.dt_limit = lim.track_dt_limit;
    lim.governed_by = "track: " + mode.name;
  } else {
    lim.dt_limit = lim.contact_dt_limit;
    lim.governed_by = "contact on the rail: " + lim.contact_governed_by;
  }
  return lim;
}

void CoupledTrainTrack::exact_modes_under_contact_limit(CoupledStepLimit& lim) const {
  // The wheel loads are taken from the step and held (extrapolated) over it; on an exact mode
  // with ω·Δt > π their effect reverses, and the creep damping then feeds that mode (the onset of
  // this creep chatter, measured on V1v-quick, is in docs/model.md §8).
  const track::TrackModel::ModeBound m = track_.highest_exact_loaded_mode();
  if (!(m.omega > 0.0)) return;
  const double model = M_PI / m.omega, guard = kContactGuardMargin * model;
  if (guard >= lim.contact_dt_limit) return;
  lim.contact_dt_limit = guard;
  lim.contact_model_limit = model;
  char tail[128];
  std::snprintf(tail, sizeof tail, ": the wheels' loads, held over the step, must keep ω·Δt < π "
                "(%.4g s, guard %.2g× it)", model, kContactGuardMargin);
  lim.contact_governed_by = m.name + tail;
}

void CoupledTrainTrack::contact_on_rail_step_limit(const Vec& x_static, CoupledStepLimit& lim) {
  // Per car and rail, its four wheels together: they share the rail's modes, and the transfer
  // inverse mass between a bogie's two wheels (2.5 m) is ~5–15 % of the point's own; the next
  // car's wheels (≥ 5 m away) add less and are left out.
  lim.contact_dt_limit = std::numeric_limits<double>::infinity();
  const Vec v0 = Vec::Zero(nc_);
  for (int c = 0; c < cars(); ++c) {
    vehicle::Car& car = train_.car(c);
    const auto xc = x_static.segment(train_.offset(c), car.size());
    const auto vc = v0.segment(train_.offset(c), car.size());
    for (int s = 0; s < 2; ++s) {
      std::vector<ContactOnRail> wheels(kWheelsetsPerCar);
      Eigen::MatrixXd W(3 * kWheelsetsPerCar, 3 * kWheelsetsPerCar);
      for (int i = 0; i < kWheelsetsPerCar; ++i) {
        const vehicle::WheelsetMotion m = car.wheelset_motion(i, 0.0, xc, vc);
        wheels[i] = linearise_contact_on_rail(contact_, 0.0, m, rails_[c][i], s);
        for (int l = 0; l < kWheelsetsPerCar; ++l)
          W.block<3, 3>(3 * i, 3 * l) = track_.point_inverse_mass(
              point_of(kWheelsetsPerCar * c + i, s), point_of(kWheelsetsPerCar * c + l, s));
      }
      if (W.isZero(0.0)) continue;  // the rigid track: nothing moves under the contact
      const ContactOnRailLimit l = contact_on_rail_limit(wheels, W);
      if (!(l.dt_limit >= lim.contact_dt_limit)) {
        lim.contact_dt_limit = l.dt_limit;
        lim.contact_model_limit = l.model_limit;
        char tail[96];
        std::snprintf(tail, sizeof tail, " (the car's 4 wheels on that rail: %.4g s, guard %.2g× it)",
                      l.model_limit, kContactGuardMargin);
        lim.contact_governed_by = "car" + std::to_string(c + 1) + " ws" +
                                  std::to_string(l.dominant_wheel + 1) +
                                  (s == vehicle::kLeft ? " L: " : " R: ") + l.dominant + tail;
      }
    }
  }
}

}  // namespace ttdyn::system

namespace ttdyn::system {

std::string describe_step_limit_violation(const CoupledStepLimit& lim) {
  auto g = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v);
    return std::string(b);
  };
  const std::string unstable =
      lim.car_growing.empty()
          ? std::string()
          : "the linearised car is itself unstable at its static state: a mode grows at " +
                g(lim.car_growth) + " 1/s (f = " + g(lim.car_growth_frequency) + " Hz), mostly " +
                lim.car_growing;
  if (lim.dt_limit > 0.0 && std::isfinite(lim.dt_limit))
    return std::string(lim.scheme == StepScheme::zhai
                           ? "is beyond the stability limit of the explicit Zhai method ("
                           : "is beyond the stability limit of the modal-exact scheme (rail modes "
                             "exact, the rest by Zhai's method; ") +
           lim.governed_by +
           "); use dt <= " + g(lim.dt_limit) + " s (car " + g(lim.car_dt_limit) + " s, track " +
           g(lim.track_dt_limit) + " s, contact on the rail " + g(lim.contact_dt_limit) + " s)" +
           (unstable.empty() ? "" : "; note: " + unstable);
  // No Δt > 0 passed (or the estimate is not a number).
  std::string why = !unstable.empty()
                        ? unstable
                        : "no growing mode: the estimate failed numerically (linearisation or "
                          "eigenvalues), not a property of the car";
  return "cannot be checked: the stability limit of the " +
         std::string(lim.car_dt_limit > 0.0 && std::isfinite(lim.car_dt_limit) ? "track" : "linearised car") +
         " could not be computed (limit " + g(lim.dt_limit) + " s; car " + g(lim.car_dt_limit) +
         " s, track " + g(lim.track_dt_limit) + " s); " + why;
}

}  // namespace ttdyn::system
