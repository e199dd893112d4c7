#include "model/system/coupled_train_track.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/integrator/stability.hpp"
#include "model/system/dof_names.hpp"
#include "model/system/train_static.hpp"

namespace ttdyn::system {

namespace {

// One car's static solve from a starting state x (vehicle::solve_static_equilibrium always starts
// from zero, where the wheels hang above rails that the track has already lowered by ≈ 1 mm: no
// contact, a singular Jacobian). Same unknowns and bound as that solver (DESIGN §7.3): all but the
// car body's x and the wheelsets' spin; every body's residual ≤ bound·M·g (moments per 1 m).
// `before_eval(xs)` runs before every residual evaluation: the train sets the connection loads on
// the car body from the car's trial state xs with its neighbours held (the car body's x stays
// neutral: a longitudinal connection load shows in its residual, not in the bound).
// Debt (issue 5 note): this is a second Newton next to the car's own; the car's StaticOptions
// could take a start state and a hook instead.
vehicle::StaticResult car_static_from(vehicle::Car& car, Eigen::VectorXd x,
                                      const vehicle::StaticOptions& opt,
                                      const std::function<void(const Eigen::VectorXd&)>& before_eval,
                                      bool stop_at_floor) {
  using vehicle::Car;
  const Eigen::Index n = car.size();
  std::vector<Eigen::Index> unknowns;
  auto neutral = [](int body, int d) {
    return (body == Car::kCarBody && d == vehicle::kX) ||
           (body >= Car::wheelset(0) && d == vehicle::kPitch);
  };
  for (Eigen::Index j = 0; j < n; ++j) {
    const int body = static_cast<int>(j / vehicle::kDofPerBody), d = static_cast<int>(j % vehicle::kDofPerBody);
    if (j < Car::kBodyDofs && neutral(body, d)) continue;
    unknowns.push_back(j);
  }
  const Eigen::Index m = static_cast<Eigen::Index>(unknowns.size());
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd a(n), r(n), rp(n), rm(n), rf(m);
  Eigen::MatrixXd J(m, m);
  auto residual = [&](const Eigen::VectorXd& xs, Eigen::VectorXd& out) {
    before_eval(xs);
    car.accelerations(opt.t, xs, v, a);
    out = car.inertia().cwiseProduct(a);
  };
  const double g = car.parameters().gravity;
  vehicle::StaticResult res;
  res.bound = opt.relative_bound;
  auto measure = [&] {
    res.max_force_residual = res.max_moment_residual = res.max_relative_residual = 0.0;
    for (int b = 0; b < Car::kBodies; ++b)
      for (int d = 0; d < vehicle::kDofPerBody; ++d) {
        if (neutral(b, d)) continue;
        const double e = std::abs(r[Car::dof(b, d)]);
        (d < 3 ? res.max_force_residual : res.max_moment_residual) =
            std::max(d < 3 ? res.max_force_residual : res.max_moment_residual, e);
        res.max_relative_residual =
            std::max(res.max_relative_residual, e / (car.bodies()[b].inertia.mass * g));
      }
    // Maxwell states: their residual is a velocity mismatch, driven to round-off with the rest.
  };
  residual(x, r);
  double previous = std::numeric_limits<double>::infinity();
  for (int it = 0;; ++it) {
    measure();
    res.iterations = it;
    if (res.max_relative_residual <= opt.relative_bound * 1e-3 || it == opt.max_iterations) break;
    if (stop_at_floor && res.max_relative_residual <= opt.relative_bound &&
        res.max_relative_residual > 0.1 * previous)
      break;
    previous = res.max_relative_residual;
    const double h = 1e-7;  // m / rad, as the car's own solver: linear range, far above round-off
    Eigen::VectorXd xp = x;
    for (Eigen::Index c = 0; c < m; ++c) {
      const Eigen::Index j = unknowns[c];
      xp[j] = x[j] + h;
      residual(xp, rp);
      xp[j] = x[j] - h;
      residual(xp, rm);
      xp[j] = x[j];
      for (Eigen::Index q = 0; q < m; ++q) J(q, c) = (rp[unknowns[q]] - rm[unknowns[q]]) / (2 * h);
    }
    for (Eigen::Index q = 0; q < m; ++q) rf[q] = r[unknowns[q]];
    const Eigen::VectorXd dx = J.fullPivLu().solve(-rf);
    if (!stop_at_floor) {
      for (Eigen::Index c = 0; c < m; ++c) x[unknowns[c]] += dx[c];
      residual(x, r);
      continue;
    }
    // Damped Newton (with the floor stop only: the VTM goldens keep the plain steps): halve the
    // step while the residual grows — near a jump of the contact point (flange, two-point
    // contact on an irregular rail) the full step can leave the region where the tangent holds.
    const double current = res.max_relative_residual;
    const Eigen::VectorXd x_old = x;
    double lambda = 1.0;
    for (int half = 0; half <= 12; ++half, lambda *= 0.5) {
      x = x_old;
      for (Eigen::Index c = 0; c < m; ++c) x[unknowns[c]] += lambda * dx[c];
      residual(x, r);
      measure();
      if (res.max_relative_residual < current) break;
    }
  }
  res.converged = res.max_relative_residual <= opt.relative_bound;
  if (!res.converged) {
    char msg[200];
    std::snprintf(msg, sizeof msg,
                  "coupled static equilibrium: the car's Newton solve on the deflected rails did "
                  "not reach the bound %.3g (reached %.3g after %d iterations)",
                  opt.relative_bound, res.max_relative_residual, res.iterations);
    throw std::runtime_error(msg);
  }
  res.x = x;
  residual(x, r);
  for (int k = 0; k < 4; ++k)
    for (int s = 0; s < 2; ++s) {
      res.wheel_loads[k][s] = car.contact(k).wheel[s].P;
      res.wheel_load_sum += res.wheel_loads[k][s];
    }
  res.total_weight = car.weight();
  return res;
}

track::Rail rail_of(int side) { return side == vehicle::kLeft ? track::Rail::left : track::Rail::right; }
int point_of(int wheelset, int side) { return 2 * wheelset + side; }
}  // namespace

CoupledTrainTrack::CoupledTrainTrack(Train& train, ProfileWheelsetContact& contact,
                                     track::TrackModel& track, const CoupledPlacement& placement)
    : train_(train), contact_(contact), track_(track), nc_(train.size()) {
  const int n = wheelsets();
  xi_.assign(static_cast<std::size_t>(n), 0.0);
  rails_.assign(static_cast<std::size_t>(n), {});
  // Nominal wheelset positions in the window: car 1's leading wheelset front_clearance behind
  // the front, every other one behind it by its distance along the train at t = 0 (DESIGN §6
  // placement). Distances are formed from the offsets within each car plus the car-centre
  // difference, so that for one car they are exactly the offset differences (VTM goldens).
  const auto& lead_bodies = train.car(0).bodies();
  const double lead = lead_bodies[vehicle::Car::wheelset(0)].s_offset;
  const double front = placement.window_length - placement.front_clearance;
  for (int c = 0; c < train.cars(); ++c) {
    const auto& bodies = train.car(c).bodies();
    const double centre_gap = train.car(0).running().s0 - train.car(c).running().s0;
    for (int k = 0; k < 4; ++k)
      xi_[4 * c + k] = front - ((lead - bodies[vehicle::Car::wheelset(k)].s_offset) + centre_gap);
  }
  if (placement.window_length > 0.0) {
    const double rear_clearance = *std::min_element(xi_.begin(), xi_.end());
    if (placement.front_clearance < placement.min_front_clearance)
      throw std::invalid_argument(
          "coupled system: track.front_clearance = " + std::to_string(placement.front_clearance) +
          " m is below the " + std::to_string(placement.min_front_clearance) +
          " m the moving window needs ahead of the leading wheelset (DESIGN §6)");
    if (rear_clearance < placement.min_rear_clearance) {
      const double span = front - rear_clearance;  // leading to last wheelset
      throw std::invalid_argument(
          "coupled system: the last wheelset is " + std::to_string(rear_clearance) +
          " m ahead of the window rear, below the " +
          std::to_string(placement.min_rear_clearance) + " m required (DESIGN §6): the " +
          std::to_string(train.cars()) + "-car train spans " + std::to_string(span) +
          " m of wheelsets, so track.window_length must be at least " +
          std::to_string(placement.front_clearance + span + placement.min_rear_clearance) +
          " m with this track.front_clearance");
    }
  }
  if (contact.wheelsets() < n)
    throw std::invalid_argument("coupled system: the contact serves " +
                                std::to_string(contact.wheelsets()) + " wheelsets, the train has " +
                                std::to_string(n));
  std::vector<track::LoadPoint> points(static_cast<std::size_t>(2 * n));
  for (int w = 0; w < n; ++w)
    for (int s = 0; s < 2; ++s) points[point_of(w, s)] = {rail_of(s), xi_[w]};
  track_.set_load_points(points);
  nt_ = track_.dofs();  // the equivalent track's size follows its load points
  train_a_ = Vec::Zero(nc_);
}

void CoupledTrainTrack::push_rails(const Eigen::Ref<const Vec>& xt,
                                   const Eigen::Ref<const Vec>& vt) {
  const int n = wheelsets();
  for (int w = 0; w < n; ++w)
    for (int s = 0; s < 2; ++s) {
      const track::RailMotion m = track_.rail_motion(point_of(w, s), xt, vt);
      rails_[w][s] = m;
      contact_.set_rail_motion(w, s, RailAtWheel{m.y, m.z, m.phi, m.ydot, m.zdot, m.phidot});
    }
}

void CoupledTrainTrack::push_loads() {
  const int n = wheelsets();
  for (int w = 0; w < n; ++w)
    for (int s = 0; s < 2; ++s) {
      // RailLoad::force is the force ON the rail in track axes (y right, z down), the frame of
      // track::PointLoad; the torsion moment is about +x through the torsion centre, as Mx.
      const RailLoad& L = contact_.rail_load(w, s);
      track_.set_load(point_of(w, s), track::PointLoad{L.force[2], L.force[1], L.torsion_moment});
    }
}

bool CoupledTrainTrack::irregular_start(int c) const {
  const vehicle::Car& car = train_.car(c);
  for (int k = 0; k < 4; ++k) {
    const auto e =
        contact_.irregularity().at(car.body_track_position(vehicle::Car::wheelset(k), 0.0));
    for (const auto* r : {&e.left, &e.right})
      if (r->vertical != 0.0 || r->lateral != 0.0) return true;
  }
  return false;
}

WheelArray CoupledTrainTrack::car_wheel_loads(int c) const {
  WheelArray P{};
  for (int k = 0; k < 4; ++k)
    for (int s = 0; s < 2; ++s) P[k][s] = train_.car(c).contact(k).wheel[s].P;
  return P;
}

void CoupledTrainTrack::accelerations(double t, const Vec& x, const Vec& v, Vec& a) {
  push_rails(x.tail(nt_), v.tail(nt_));
  train_.accelerations(t, x.head(nc_), v.head(nc_), a.head(nc_));
  push_loads();
  track_.accelerations(t, x.tail(nt_), v.tail(nt_), a.tail(nt_));
}

void CoupledTrainTrack::after_step(double t0, double t1, Vec& x, Vec& v) {
  track_.after_step(t1, x.tail(nt_), v.tail(nt_));
  train_.apply_frame_velocity_jumps(t0, t1, v.head(nc_));
}

CoupledStaticResult CoupledTrainTrack::static_equilibrium(const CoupledStaticOptions& opt) {
  const int ncars = cars();
  const int nw = wheelsets();
  CoupledStaticResult r;
  r.x = Vec::Zero(size());
  r.cars.resize(static_cast<std::size_t>(ncars));
  const Vec v0 = Vec::Zero(size());
  double p0 = std::numeric_limits<double>::infinity();  // lightest car's mean wheel load
  double lightest = std::numeric_limits<double>::infinity();
  for (int c = 0; c < ncars; ++c) {
    p0 = std::min(p0, train_.car(c).weight() / 8.0);
    lightest = std::min(lightest, train_.car(c).weight());
  }
  std::vector<std::array<double, 2>> loads_prev(static_cast<std::size_t>(nw), {0.0, 0.0});
  std::vector<std::array<track::RailMotion, 2>> rails_prev(static_cast<std::size_t>(nw));
  bool any_irregular = false;
  for (int c = 0; c < ncars; ++c) any_irregular = any_irregular || irregular_start(c);
  // On irregular rails the static state is solved on the vertical irregularity only: with the
  // lateral one the wheelsets' weak lateral static stiffness puts Newton on the jumps of the
  // contact point (seen on V2-quick: a wheelset at y = 3.3 mm, stalled). The lateral
  // irregularity acts from t = 0 (a start transient of the run-in). Restored on every exit.
  struct LateralOff {
    ProfileWheelsetContact& k;
    bool on;
    ~LateralOff() { if (on) k.set_irregularity_scale(1.0, 1.0); }
  } lateral_off{contact_, any_irregular};
  if (any_irregular) contact_.set_irregularity_scale(1.0, 0.0);
  Vec x_train = Vec::Zero(nc_);  // the train's state during the car solves
  const Vec v_train = Vec::Zero(nc_);
  for (int it = 1; it <= opt.max_iterations; ++it) {
    r.iterations = it;
    // 1. Every car static on the rails of the current track state.
    push_rails(r.x.tail(nt_), v0.tail(nt_));
    for (int c = 0; c < ncars; ++c) {
      vehicle::Car& car = train_.car(c);
      const Eigen::Index o = train_.offset(c), n = car.size();
      if (it == 1) {
        // On undeflected rails with every car at its own zero state the connections carry
        // nothing (they are measured from the nominal configuration): the car alone.
        car.external_load(vehicle::Car::kCarBody).clear();
        if (!irregular_start(c)) {
          r.cars[c] = vehicle::solve_static_equilibrium(car, opt.car);
        } else {
          // Continuation in the vertical irregularity's size: 0 (the car's own solve), 1/32, …,
          // 1, each damped Newton from the previous state (a random track has ≈ 1 mm under the
          // wheels, the static Hertz approach is ≈ 0.1 mm: in 8 steps Newton diverged on
          // V2-quick). The connections are left to the later sweeps. Bound: as on moved rails.
          contact_.set_irregularity_scale(0.0, 0.0);
          vehicle::StaticResult sr = vehicle::solve_static_equilibrium(car, opt.car);
          vehicle::StaticOptions so = opt.car;
          so.relative_bound = std::max(so.relative_bound, opt.deflected_rail_bound);
          const auto alone = [](const Eigen::VectorXd&) {};
          const int steps = 32;
          for (int step = 1; step <= steps; ++step) {
            contact_.set_irregularity_scale(static_cast<double>(step) / steps, 0.0);
            sr = car_static_from(car, sr.x, so, alone, true);
          }
          r.cars[c] = sr;
        }
      } else {
        // Start from the previous car state heaved (every body) by the mean change of the rails'
        // vertical deflection under this car's wheels, which keeps every wheel in contact.
        double dz = 0.0;
        for (int k = 0; k < 4; ++k)
          for (int s = 0; s < 2; ++s)
            dz += (rails_[4 * c + k][s].z - rails_prev[4 * c + k][s].z) / 8.0;
        Vec xc = x_train.segment(o, n);
        for (int b = 0; b < vehicle::Car::kBodies; ++b) xc[vehicle::Car::dof(b, vehicle::kZ)] += dz;
        vehicle::StaticOptions so = opt.car;
        so.relative_bound = std::max(so.relative_bound, opt.deflected_rail_bound);
        // Block Gauss–Seidel: the neighbours ahead already hold this iteration's state.
        auto connections_live = [&](const Eigen::VectorXd& xs) {
          x_train.segment(o, n) = xs;
          train_.update_connections(opt.car.t, x_train, v_train);
        };
        r.cars[c] = car_static_from(car, xc, so, connections_live, opt.stop_at_residual_floor);
      }
      x_train.segment(o, n) = r.cars[c].x;
    }
    for (int w = 0; w < nw; ++w) rails_prev[w] = rails_[w];
    r.x.head(nc_) = x_train;
    // Re-evaluate at the solution so the contact's rail loads belong to it (the solver's last
    // evaluation may be a finite-difference probe).
    train_.accelerations(opt.car.t, r.x.head(nc_), v0.head(nc_), train_a_);
    push_loads();
    double dload = 0.0;
    for (int c = 0; c < ncars; ++c)
      for (int k = 0; k < 4; ++k)
        for (int s = 0; s < 2; ++s) {
          const double P = train_.car(c).contact(k).wheel[s].P;
          auto& prev = loads_prev[4 * c + k][s];
          dload = std::max(dload, std::abs(P - prev) / p0);
          prev = P;
        }
    // 2. Track static under those loads.
    r.track = track_.static_equilibrium(opt.car.t, r.x.tail(nt_));
    push_rails(r.x.tail(nt_), v0.tail(nt_));
    double ddefl = 0.0;
    for (int w = 0; w < nw; ++w)
      for (int s = 0; s < 2; ++s) {
        const auto& a = rails_[w][s];
        const auto& b = rails_prev[w][s];
        ddefl = std::max({ddefl, std::abs(a.z - b.z), std::abs(a.y - b.y),
                          std::abs(a.phi - b.phi) * 0.1});  // roll weighted by a 0.1 m lever
      }
    r.last_load_change = dload;
    r.last_deflection_change = ddefl;
    // The rails did not move in this pass: the cars' solves were on the final rails. With more
    // than one car the neighbours' connections must have settled too (their loads follow the
    // wheel loads).
    // Connections matter when the cars do not all stand at their own zero states: on moving
    // rails, or on irregular rails at t = 0. Then the Gauss–Seidel sweeps must have settled.
    const bool loads_settled = dload <= opt.load_tolerance;
    const bool connections_matter = ncars > 1 && (nt_ > 0 || any_irregular);
    if (ddefl <= opt.deflection_tolerance && (it > 1 || nt_ == 0 || loads_settled) &&
        (!connections_matter || (it > 1 && loads_settled))) {
      r.converged = true;
      break;
    }
  }
  if (!r.converged)
    throw std::runtime_error("coupled static equilibrium: no convergence in " +
                             std::to_string(opt.max_iterations) +
                             " iterations (last wheel-load change " +
                             std::to_string(r.last_load_change) + " of P0, rail deflection change " +
                             std::to_string(r.last_deflection_change) + " m)");
  // Final consistency: every car's residual on the final rails (which the last car solves used),
  // with the connections at the assembled state.
  push_rails(r.x.tail(nt_), v0.tail(nt_));
  train_.accelerations(opt.car.t, r.x.head(nc_), v0.head(nc_), train_a_);
  double worst = 0.0;
  const Vec& inertia = train_.inertia();
  for (int c = 0; c < ncars; ++c) {
    const Eigen::Index o = train_.offset(c);
    const double g = train_.car(c).parameters().gravity;
    for (int b = 0; b < vehicle::Car::kBodies; ++b) {
      const double mg = inertia[o + vehicle::Car::dof(b, 0)] * g;
      for (int d = 1; d < 3; ++d) {  // longitudinal: neutral (held at zero by the car's solver)
        const Eigen::Index i = o + vehicle::Car::dof(b, d);
        worst = std::max(worst, std::abs(inertia[i] * train_a_[i]) / mg);
      }
    }
  }
  r.car_relative_residual = worst;
  r.max_connection_force = max_connection_force(train_);
  r.max_connection_force_relative = r.max_connection_force / lightest;
  r.wheel_loads.resize(static_cast<std::size_t>(ncars));
  r.rails.resize(static_cast<std::size_t>(ncars));
  for (int c = 0; c < ncars; ++c) {
    r.wheel_loads[c] = car_wheel_loads(c);
    for (int k = 0; k < 4; ++k)
      for (int s = 0; s < 2; ++s) r.rails[c][k][s] = rails_[4 * c + k][s];
  }
  push_loads();
  return r;
}

CoupledStepLimit CoupledTrainTrack::step_limit(const Vec& x_static) {
  CoupledStepLimit lim;
  // Each car's limit is computed with the rails held at the static state; the inter-car
  // elements are soft next to the wheel–rail contact (diaphragm 0.5 MN/m, coupler 10 MN/m on a
  // 40 t body: below 3 Hz) and do not enter it.
  push_rails(x_static.tail(nt_), Vec::Zero(nt_));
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
    const auto l = car.step_limit(0.0, xc, vc);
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
  const double w = track_.highest_omega();
  lim.track_dt_limit =
      w > 0.0 ? integrator::stability_limit_omega_dt(track_.highest_mode_damping_ratio()) / w
              : std::numeric_limits<double>::infinity();
  if (!(lim.car_dt_limit > lim.track_dt_limit)) {
    lim.dt_limit = lim.car_dt_limit;
    lim.governed_by = "car: " + car_governed;
  } else {
    lim.dt_limit = lim.track_dt_limit;
    lim.governed_by = "track: " + track_.highest_mode_name();
  }
  return lim;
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
    return "is beyond the stability limit of the explicit Zhai method (" + lim.governed_by +
           "); use dt <= " + g(lim.dt_limit) + " s (car " + g(lim.car_dt_limit) + " s, track " +
           g(lim.track_dt_limit) + " s)" + (unstable.empty() ? "" : "; note: " + unstable);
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
