#include "model/vehicle/car.hpp"

#include "model/integrator/stability.hpp"
#include "model/vehicle/linearization.hpp"

#include <cmath>
#include <stdexcept>

namespace ttdyn::vehicle {

Car::Car(const VehicleParameters& p, const line::Alignment& line, WheelsetContact& contact,
         CarRunning run)
    : p_(p), line_(line), contact_(contact), run_(run) {
  p_.validate();
  if (!(run_.speed > 0.0)) throw std::invalid_argument("car: speed must be > 0");
  build();
}

void Car::build() {
  add_bodies();
  for (int kb = 0; kb < 2; ++kb) {
    add_secondary_suspension(kb);
    for (int kw = 0; kw < 2; ++kw) add_primary_suspension(kb, kw);
  }
  connect_pairs();
  add_maxwell_states();
  fill_inertia();
  for (const auto& s : springs_) element_out_.push_back({s.name, Vec3::Zero()});
  for (const auto& s : dampers_) element_out_.push_back({s.name, Vec3::Zero()});
  for (const auto& s : stops_) element_out_.push_back({s.name, Vec3::Zero()});
  for (const auto& s : bars_) element_out_.push_back({s.name, Vec3::Zero()});
}

namespace {
// Sides: left is y < 0.
constexpr const char* kSideName[2] = {"L", "R"};
constexpr double kSideSign[2] = {-1.0, 1.0};
}  // namespace

void Car::add_bodies() {
  const double hc = p_.carbody_cg_height, hb = p_.bogie_cg_height, hw = p_.wheel_radius;
  const double lb = p_.half_bogie_distance, lw = p_.half_wheelbase;
  bodies_.push_back({"body", p_.carbody, 0.0, hc, false});
  bodies_.push_back({"bogie1", p_.bogie, lb, hb, false});
  bodies_.push_back({"bogie2", p_.bogie, -lb, hb, false});
  const double ws_x[4] = {lb + lw, lb - lw, -lb + lw, -lb - lw};
  for (int k = 0; k < 4; ++k)
    bodies_.push_back({"ws" + std::to_string(k + 1), p_.wheelset, ws_x[k], hw, true});
}

// The elements between the car body and bogie kb. Attachment z offsets are the CG height minus
// the point's height (z down).
void Car::add_secondary_suspension(int kb) {
  const double hc = p_.carbody_cg_height, hb = p_.bogie_cg_height;
  const int B = bogie(kb);
  const double xb = bodies_[B].s_offset;
  const double inward = xb > 0.0 ? -1.0 : 1.0;  // toward the car centre
  const std::string bn = bodies_[B].name;
  for (int j = 0; j < 2; ++j) {
    const double sy = kSideSign[j];
    SpringDamper air;
    air.name = bn + ".air_spring." + kSideName[j];
    air.at = {kCarBody, B, Vec3(xb, sy * p_.air_spring_half_span, hc - p_.air_spring_upper_height),
              Vec3(0.0, sy * p_.air_spring_half_span, hb - p_.air_spring_lower_height)};
    air.k = Vec3(p_.air_spring_kx, p_.air_spring_ky, p_.air_spring_kz);
    air.c = Vec3(0.0, 0.0, p_.air_spring_cz);
    air.preload = Vec3(0.0, 0.0, -p_.carbody.mass * p_.gravity / 4.0);  // a quarter car body
    springs_.push_back(air);

    BilinearDamper yd;
    yd.name = bn + ".yaw_damper." + kSideName[j];
    yd.at = {kCarBody, B, Vec3(xb, sy * p_.yaw_damper_half_span, hc - p_.yaw_damper_height),
             Vec3(0.0, sy * p_.yaw_damper_half_span, hb - p_.yaw_damper_height)};
    yd.axis = kX;
    yd.law = p_.yaw_damper;
    dampers_.push_back(yd);
  }
  BilinearDamper ld;
  ld.name = bn + ".lateral_damper";
  ld.at = {kCarBody, B,
           Vec3(xb + inward * p_.lateral_damper_distance, 0.0, hc - p_.lateral_damper_body_height),
           Vec3(inward * p_.lateral_damper_distance, 0.0, hb - p_.lateral_damper_bogie_height)};
  ld.axis = kY;
  ld.law = p_.lateral_damper;
  dampers_.push_back(ld);

  BumpStop st;
  st.name = bn + ".bump_stop";
  st.at = {kCarBody, B, Vec3(xb, 0.0, hc - p_.bump_stop_height),
           Vec3(0.0, 0.0, hb - p_.bump_stop_height)};
  st.axis = kY;
  st.law = p_.bump_stop;
  stops_.push_back(st);

  SpringDamper rod;
  rod.name = bn + ".traction_rod";
  rod.at = {kCarBody, B, Vec3(xb, 0.0, hc - p_.traction_rod_body_height),
            Vec3(0.0, 0.0, hb - p_.traction_rod_bogie_height)};
  rod.k = Vec3(p_.traction_rod_stiffness, 0.0, 0.0);
  springs_.push_back(rod);

  AntiRollBar bar;
  bar.name = bn + ".anti_roll_bar";
  bar.at = {kCarBody, B, Vec3::Zero(), Vec3::Zero()};
  bar.stiffness = p_.anti_roll_stiffness;
  bars_.push_back(bar);
}

// The primary suspension between bogie kb and its wheelset kw (0 leading, 1 trailing): the v1
// stiffness totals (coil + rotary-arm node) lumped at the axle box, on the wheelset's centre line
// height; bearings carry no moment about the axle.
void Car::add_primary_suspension(int kb, int kw) {
  const double hb = p_.bogie_cg_height, hw = p_.wheel_radius;
  const int B = bogie(kb);
  const double xb = bodies_[B].s_offset;
  const int W = wheelset(2 * kb + kw);
  const double xw = bodies_[W].s_offset - xb;  // ±half wheelbase from the bogie centre
  const double out = xw > 0.0 ? 1.0 : -1.0;
  const std::string wn = bodies_[W].name;
  for (int j = 0; j < 2; ++j) {
    const double sy = kSideSign[j];
    SpringDamper ps;
    ps.name = wn + ".primary." + kSideName[j];
    ps.at = {B, W, Vec3(xw, sy * p_.primary_half_span, hb - hw),
             Vec3(0.0, sy * p_.primary_half_span, 0.0)};
    ps.k = Vec3(p_.primary_kx, p_.primary_ky, p_.primary_kz);
    ps.preload = Vec3(0.0, 0.0, -(0.5 * p_.carbody.mass + p_.bogie.mass) * p_.gravity / 4.0);
    springs_.push_back(ps);

    BilinearDamper vd;
    vd.name = wn + ".primary_damper." + kSideName[j];
    vd.at = {B, W, Vec3(out * p_.primary_damper_distance, sy * p_.primary_damper_half_span, hb - hw),
             Vec3(out * p_.primary_damper_distance - xw, sy * p_.primary_damper_half_span, 0.0)};
    vd.axis = kZ;
    vd.law = p_.primary_vertical_damper;
    dampers_.push_back(vd);
  }
}

// Connected pairs, parent first: every element joins one of them.
void Car::connect_pairs() {
  for (auto& row : pair_index_) row.fill(-1);
  const std::array<std::array<int, 2>, kPairs> pairs = {{{kCarBody, bogie(0)},
                                                         {kCarBody, bogie(1)},
                                                         {bogie(0), wheelset(0)},
                                                         {bogie(0), wheelset(1)},
                                                         {bogie(1), wheelset(2)},
                                                         {bogie(1), wheelset(3)}}};
  for (int k = 0; k < kPairs; ++k) {
    pair_bodies_[k] = pairs[k];
    pair_index_[pairs[k][0]][pairs[k][1]] = k;
  }
}

// A damper with a series stiffness (Maxwell element) gets an internal state after the body DOFs.
void Car::add_maxwell_states() {
  for (std::size_t k = 0; k < dampers_.size(); ++k) {
    if (p_.maxwell_dampers && dampers_[k].law.series_stiffness > 0.0) {
      dampers_[k].state = kBodyDofs + static_cast<int>(maxwell_.size());
      maxwell_.push_back(static_cast<int>(k));
    }
  }
}

// The diagonal mass matrix; a Maxwell state's entry is c1/k_series, the coefficient of its
// first-order equation.
void Car::fill_inertia() {
  inertia_ = Vec::Zero(size());
  for (int i = 0; i < kBodies; ++i)
    for (int d = 0; d < kDofPerBody; ++d) inertia_[dof(i, d)] = bodies_[i].mass_of(d);
  for (int k : maxwell_) {
    const auto& dm = dampers_[k];
    inertia_[dm.state] = dm.law.c1 / dm.law.series_stiffness;
  }
}

double Car::fastest_maxwell_rate() const {
  double r = 0.0;
  for (int k : maxwell_) r = std::max(r, dampers_[k].fastest_rate());
  return r;
}

namespace {
// The car on given rails as a System (linearization.hpp).
struct CarOnRails {
  Car& car;
  const CarRails& rails;
  void accelerations(double t, const Car::Vec& x, const Car::Vec& v, Car::Vec& a) {
    car.accelerations(t, x, v, a, rails);
  }
};
}  // namespace

Car::StepLimit Car::step_limit(double t, const Vec& x, const Vec& v, const CarRails& rails) {
  Eigen::MatrixXd Jx, Jv;
  CarOnRails on_rails{*this, rails};
  linearize(on_rails, t, x, v, Jx, Jv);
  const TimeStepEstimate e = time_step_estimate(Jx, Jv);
  StepLimit s;
  s.dt_limit = e.dt_limit;
  s.omega_max = e.omega_max;
  s.zeta = e.zeta;
  s.governed_by = "linearised car";
  s.growth = e.growth;
  s.growth_omega = e.growth_omega;
  s.growing_dof = e.growing_dof;
  s.maxwell_dt_limit = std::numeric_limits<double>::infinity();
  const double zeta1 = integrator::stability_limit_omega_dt(1.0);  // critically damped pole
  for (int k : maxwell_) {
    const double r = dampers_[k].fastest_rate();
    if (r > s.maxwell_rate) {
      s.maxwell_rate = r;
      s.maxwell_dt_limit = zeta1 / r;
      if (s.maxwell_dt_limit < s.dt_limit) {
        s.dt_limit = s.maxwell_dt_limit;
        s.governed_by = dampers_[k].name + " (Maxwell, C2 branch)";
      }
    }
  }
  return s;
}

void Car::update_frames(double t) {
  if (t == frames_time_) return;
  frames_time_ = t;
  for (int i = 0; i < kBodies; ++i) frame_[i] = line_.at(body_track_position(i, t));
  for (int k = 0; k < kPairs; ++k) {
    const int a = pair_bodies_[k][0], b = pair_bodies_[k][1];
    pairs_[k].pose = track_frame_pose(line_, body_track_position(a, t), frame_[a],
                                      body_track_position(b, t), frame_[b]);
    pairs_[k].speed = run_.speed;
  }
  // Chord references: wheelsets have none; each bogie rests on its wheelsets' chord, the car
  // body on the chord between the bogies' references.
  for (int i = 0; i < kBodies; ++i) chord_[i] = ChordOffset{};
  for (int kb = 0; kb < 2; ++kb) {
    const int B = bogie(kb), wf = wheelset(2 * kb), wr = wheelset(2 * kb + 1);
    chord_[B] = chord_offset(frame_[B], frame_pair(B, wf).pose, chord_[wf], frame_[wf].curvature,
                             frame_pair(B, wr).pose, chord_[wr], frame_[wr].curvature);
  }
  const int b1 = bogie(0), b2 = bogie(1);
  chord_[kCarBody] =
      chord_offset(frame_[kCarBody], frame_pair(kCarBody, b1).pose, chord_[b1], frame_[b1].curvature,
                   frame_pair(kCarBody, b2).pose, chord_[b2], frame_[b2].curvature);
}

void Car::accelerations(double t, Eigen::Ref<const Vec> x, Eigen::Ref<const Vec> v,
                        Eigen::Ref<Vec> a, const CarRails& rails) {
  update_frames(t);
  gather_kinematics(x, v);
  apply_suspension(x, v, a);
  apply_contact(t, x, v, rails);
  newton_euler(v, a);
}

// Each body's displacement and rate in its track frame, and its chord reference; the loads start
// from the external ones (a train's connections).
void Car::gather_kinematics(Eigen::Ref<const Vec> x, Eigen::Ref<const Vec> v) {
  const double speed = run_.speed;
  for (int i = 0; i < kBodies; ++i) {
    BodyKinematics& k = kin_[i];
    const int o = dof(i, 0);
    k.u = Vec3(x[o], x[o + 1], x[o + 2]);
    k.theta = Vec3(x[o + 3], bodies_[i].spins ? 0.0 : x[o + 4], x[o + 5]);
    k.du = Vec3(v[o], v[o + 1], v[o + 2]);
    k.dtheta = Vec3(v[o + 3], bodies_[i].spins ? 0.0 : v[o + 4], v[o + 5]);
    k.cg_height = bodies_[i].cg_height;
    k.reference = chord_[i].offset;
    k.dreference = speed * chord_[i].d_ds;
    loads_[i] = external_[i];
  }
}

// The suspension elements' forces on both bodies they join, in the order of element_out_.
void Car::apply_suspension(Eigen::Ref<const Vec> x, Eigen::Ref<const Vec> v, Eigen::Ref<Vec> a) {
  std::size_t out = 0;
  for (const auto& s : springs_) {
    const Deflection d = deflection(s.at, frame_pair(s.at.body_a, s.at.body_b),
                                    kin_[s.at.body_a], kin_[s.at.body_b]);
    const Vec3 f = s.force(d);
    apply_force(s.at, d, f, kin_[s.at.body_a], kin_[s.at.body_b], loads_[s.at.body_a],
                loads_[s.at.body_b], bodies_[s.at.body_a].spins, bodies_[s.at.body_b].spins);
    element_out_[out++].value = f;
  }
  for (const auto& dm : dampers_) {
    const Deflection d = deflection(dm.at, frame_pair(dm.at.body_a, dm.at.body_b),
                                    kin_[dm.at.body_a], kin_[dm.at.body_b]);
    double dde = 0.0;
    const double e = dm.maxwell() ? x[dm.state] : 0.0, de = dm.maxwell() ? v[dm.state] : 0.0;
    Vec3 f = Vec3::Zero();
    f[dm.axis] = dm.force(d, e, de, &dde);
    if (dm.maxwell()) a[dm.state] = dde;
    apply_force(dm.at, d, f, kin_[dm.at.body_a], kin_[dm.at.body_b], loads_[dm.at.body_a],
                loads_[dm.at.body_b], bodies_[dm.at.body_a].spins, bodies_[dm.at.body_b].spins);
    element_out_[out++].value = f;
  }
  for (const auto& st : stops_) {
    const Deflection d = deflection(st.at, frame_pair(st.at.body_a, st.at.body_b),
                                    kin_[st.at.body_a], kin_[st.at.body_b]);
    Vec3 f = Vec3::Zero();
    f[st.axis] = st.force(d);
    apply_force(st.at, d, f, kin_[st.at.body_a], kin_[st.at.body_b], loads_[st.at.body_a],
                loads_[st.at.body_b], false, false);
    element_out_[out++].value = f;
  }
  for (const auto& b : bars_) {
    const Deflection d = deflection(b.at, frame_pair(b.at.body_a, b.at.body_b),
                                    kin_[b.at.body_a], kin_[b.at.body_b]);
    const double m = b.moment(d);
    loads_[b.at.body_a].moment[0] += m;
    loads_[b.at.body_b].moment -= d.R.transpose() * Vec3(m, 0.0, 0.0);
    element_out_[out++].value = Vec3(m, 0.0, 0.0);
  }
}

// Wheel–rail contact: the four wheelsets' contact forces and moments.
void Car::apply_contact(double t, Eigen::Ref<const Vec> x, Eigen::Ref<const Vec> v,
                        const CarRails& rails) {
  for (int k = 0; k < 4; ++k) {
    const int W = wheelset(k);
    WheelsetContactForces& c = contact_out_[k];
    contact_.evaluate(t, wheelset_motion(k, t, x, v), rails[k], c);
    loads_[W].force += Vec3(c.force[0], c.force[1], c.force[2]);
    loads_[W].moment += Vec3(c.moment[0], c.moment[1], c.moment[2]);
  }
}

// Newton–Euler per body in its track frame, with the frame loads of curves: gravity and the
// centripetal term through the cant, the cant and curvature rates, and the wheelsets' gyroscopic
// moments.
void Car::newton_euler(Eigen::Ref<const Vec> v, Eigen::Ref<Vec> a) const {
  const double speed = run_.speed, v2 = speed * speed, g = p_.gravity;
  for (int i = 0; i < kBodies; ++i) {
    const RigidBody& b = bodies_[i];
    const line::AlignmentState& f = frame_[i];
    const double M = b.inertia.mass;
    const double sc = std::sin(f.cant_angle), cc = std::cos(f.cant_angle);
    const double cant_acc = v2 * f.d2cant_ds2;  // φ̈_se at constant speed
    const BodyLoad& L = loads_[i];
    const int o = dof(i, 0);
    // The chord reference's own acceleration v²·c'' (zero for wheelsets and in a circle).
    const Vec3& ref_acc = chord_[i].d2_ds2;
    a[o + kX] = L.force[0] / M - v2 * ref_acc[0];
    a[o + kY] = (L.force[1] + M * (g * sc - v2 * f.curvature * cc) - M * b.cg_height * cant_acc) / M -
                v2 * ref_acc[1];
    a[o + kZ] = (L.force[2] + M * (g * cc + v2 * f.curvature * sc)) / M - v2 * ref_acc[2];
    double mx = L.moment[0] - b.inertia.Ix * cant_acc;
    const double my = L.moment[1];
    double mz = L.moment[2] - b.inertia.Iz * v2 * f.dcurvature_ds;
    if (b.spins) {
      const double omega_y = -speed / p_.wheel_radius + v[o + kPitch];
      mx += b.inertia.Iy * omega_y * (v[o + kYaw] + speed * f.curvature);
      mz -= b.inertia.Iy * omega_y * (v[o + kRoll] + speed * f.dcant_ds);
    }
    a[o + kRoll] = mx / b.inertia.Ix;
    a[o + kPitch] = my / b.inertia.Iy;
    a[o + kYaw] = mz / b.inertia.Iz;
  }
}

WheelsetMotion Car::wheelset_motion(int k, double t, Eigen::Ref<const Vec> x,
                                    Eigen::Ref<const Vec> v) {
  update_frames(t);
  const int W = wheelset(k), o = dof(W, 0);
  WheelsetMotion m;
  m.index = run_.first_wheelset_index + k;
  m.s = body_track_position(W, t);
  m.speed = run_.speed;
  m.curvature = frame_[W].curvature;
  m.cant_angle = frame_[W].cant_angle;
  m.pose.x = x[o];
  m.pose.y = x[o + kY];
  m.pose.z = x[o + kZ];
  m.pose.roll = x[o + kRoll];
  m.pose.yaw = x[o + kYaw];
  m.rate.x = v[o];
  m.rate.y = v[o + kY];
  m.rate.z = v[o + kZ];
  m.rate.roll = v[o + kRoll];
  m.rate.yaw = v[o + kYaw];
  m.spin_rate_perturbation = v[o + kPitch];
  return m;
}

void Car::apply_frame_velocity_jumps(double t0, double t1, Eigen::Ref<Vec> v) const {
  if (line_.ramp() != line::RampShape::linear) return;
  for (int i = 0; i < kBodies; ++i) {
    const double jump = line_.cant_rate_jumps(body_track_position(i, t0), body_track_position(i, t1));
    if (jump == 0.0) continue;
    const double dw = run_.speed * jump;  // jump of the frame's roll rate, rad/s
    v[dof(i, kRoll)] -= dw;
    v[dof(i, kY)] -= bodies_[i].cg_height * dw;
  }
}

}  // namespace ttdyn::vehicle
