#include "model/coupling/intercar_connection.hpp"

#include <cmath>

#include "model/coupling/draft_gear.hpp"

namespace ttdyn::coupling {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

namespace {

// Position of a body point relative to its track frame's origin: CG at height h above rail
// (z down: −h) shifted by the body's chord reference c, offset rho, small rotations as in the car
// (u_P = u + θ × ρ).
Vec3 point(double h, const Vec3& c, const Vec3& rho, const CarBodyMotion& m) {
  return Vec3(0.0, 0.0, -h) + rho + (c + m.u + m.theta.cross(rho));
}
Vec3 nominal_point(double h, const Vec3& rho) { return Vec3(0.0, 0.0, -h) + rho; }
Vec3 point_velocity(const Vec3& dc, const Vec3& rho, const CarBodyMotion& m) {
  return dc + m.du + m.dtheta.cross(rho);
}

// Angle of direction d (body frame) from the body's axis e (unit, along ±x rotated by the body's
// yaw and pitch), in the horizontal and vertical planes of the body.
void element_angles(const Vec3& d, const CarBodyMotion& m, double axis_sign, double& lateral,
                    double& vertical) {
  // Body axis pointing at the other car: axis_sign·x̂ rotated by θ (small): ±(1, ψ, −β).
  const Vec3 e = axis_sign * (Vec3::UnitX() + m.theta.cross(Vec3::UnitX()));
  lateral = std::atan2(d.y(), axis_sign * d.x()) - std::atan2(e.y(), axis_sign * e.x());
  vertical = std::atan2(d.z(), axis_sign * d.x()) - std::atan2(e.z(), axis_sign * e.x());
}

// What one evaluation of the elements needs: the frames and the two bodies' motions.
struct PairContext {
  const ConnectionFrame& fr;
  const CarBodyMotion& front;
  const CarBodyMotion& rear;
  double h_front, h_rear;  // CG heights above rail
};

// Loads accumulated in the front frame: forces on each body and moments about each CG. The arms
// are the nominal offsets ρ (the rear one rotated into the front frame), the ones conjugate to the
// small-rotation kinematics u + θ×ρ, u̇ + θ̇×ρ the elements' lengths and rates use: then the loads
// are exactly the gradient of the elastic energy and the damper forces exactly dissipate
// (ConnectionPower). The rotated arm ρ + θ×ρ added a non-conservative couple (θ×ρ)×f of second
// order; the price of the consistent arm is a pair moment imbalance of the same order,
// (θ_a×ρ_a − θ_b×ρ_b)×f, which the small-rotation model cannot avoid either way.
struct PairLoads {
  Vec3 f_front = Vec3::Zero(), m_front = Vec3::Zero();
  Vec3 f_rear = Vec3::Zero(), m_rear = Vec3::Zero();
};

// Free geometry: the rear point relative to the front one on straight, level track.
Vec3 free_gap(const PairContext& c, const Vec3& rho_a, const Vec3& rho_b) {
  return Vec3(c.fr.separation, 0.0, 0.0) + nominal_point(c.h_rear, rho_b) -
         nominal_point(c.h_front, rho_a);
}

// The frames' share of the rear point's velocity relative to the front one: the rear frame
// turning and moving in the front one, the chord references' rates (pb_local: the rear point in
// its own frame).
Vec3 frame_velocity(const PairContext& c, const Vec3& pb_local) {
  return c.fr.dorigin_dt + c.fr.dR_dt * pb_local + c.fr.R * c.fr.rear_reference_rate -
         c.fr.front_reference_rate;
}

// One axial element between ρ_a on the front body and ρ_b on the rear body with force law
// law(elongation, rate): its state into st, its loads added to acc; returns the frames' share of
// its rate (m/s).
template <class Law>
double axial_element(const PairContext& c, const Vec3& rho_a, const Vec3& rho_b,
                     AxialElementState& st, Law&& law, PairLoads& acc) {
  const Mat3& R = c.fr.R;
  const Vec3 pa = point(c.h_front, c.fr.front_reference, rho_a, c.front);
  const Vec3 pb_local = point(c.h_rear, c.fr.rear_reference, rho_b, c.rear);
  const Vec3 pb = c.fr.origin + R * pb_local;
  const Vec3 va = point_velocity(c.fr.front_reference_rate, rho_a, c.front);
  // The frame rates: the rear frame turns and moves relative to the front one as both advance.
  const Vec3 vb = c.fr.dorigin_dt + c.fr.dR_dt * pb_local +
                  R * point_velocity(c.fr.rear_reference_rate, rho_b, c.rear);
  const AxialGeometry g = axial_geometry(pa, pb, va, vb);
  st.length = g.length;
  st.nominal = free_gap(c, rho_a, rho_b).norm();
  st.elongation = g.length - st.nominal;
  st.rate = g.rate;
  st.force = law(st.elongation, st.rate);
  const AxialLoads L = resolve_axial_force(st.force, g, rho_a, Vec3(R * rho_b));
  acc.f_front += L.on1.force;
  acc.m_front += L.on1.moment;
  acc.f_rear += L.on2.force;
  acc.m_rear += L.on2.moment;
  element_angles(g.unit, c.front, -1.0, st.lateral_angle_front, st.vertical_angle_front);
  element_angles(R.transpose() * (-g.unit), c.rear, 1.0, st.lateral_angle_rear,
                 st.vertical_angle_rear);
  return g.unit.dot(frame_velocity(c, pb_local));
}

// Diaphragm between ρ_a and ρ_b: deflection of the rear point relative to the front point from
// the free geometry on straight track, and the rear body's rotation relative to the front body's
// including the frames' rotation (the 25·κ yaw of a curve is a real deflection). Its loads are
// added to acc, its state and powers written into out.
void diaphragm_element(const PairContext& c, const Vec3& rho_a, const Vec3& rho_b,
                       const DiaphragmParameters& p, ConnectionLoads& out, PairLoads& acc) {
  const Mat3& R = c.fr.R;
  const Vec3 pa = point(c.h_front, c.fr.front_reference, rho_a, c.front);
  const Vec3 pb_local = point(c.h_rear, c.fr.rear_reference, rho_b, c.rear);
  const Vec3 pb = c.fr.origin + R * pb_local;
  out.diaphragm_deflection = (pb - pa) - free_gap(c, rho_a, rho_b);
  out.diaphragm_rotation = c.fr.rotation + R * c.rear.theta - c.front.theta;
  out.diaphragm = diaphragm_load(out.diaphragm_deflection, out.diaphragm_rotation, p);
  const Vec3& f = out.diaphragm.force;
  const Vec3& m = out.diaphragm.moment;
  const Vec3 arm_b = R * rho_b;
  acc.f_front += f;
  acc.m_front += rho_a.cross(f) + m;
  acc.f_rear -= f;
  acc.m_rear -= arm_b.cross(f) + m;
  // Rates of the deflection and of the relative rotation, the bodies' and the frames' shares.
  const Vec3 v_body = R * point_velocity(Vec3::Zero(), rho_b, c.rear) -
                      point_velocity(Vec3::Zero(), rho_a, c.front);
  const Vec3 v_frame = frame_velocity(c, pb_local);
  const Vec3 spin_body = R * c.rear.dtheta - c.front.dtheta;
  const Vec3 spin_frame = c.fr.rotation_rate + c.fr.dR_dt * c.rear.theta;
  ConnectionPower& pw = out.power;
  pw.stored_rate += f.dot(v_body + v_frame) + m.dot(spin_body + spin_frame);
  pw.frame -= f.dot(v_frame) + m.dot(spin_frame);
  pw.diaphragm_energy = diaphragm_energy(out.diaphragm_deflection, out.diaphragm_rotation, p);
  pw.stored_energy += pw.diaphragm_energy;
}

}  // namespace

ConnectionFrame connection_frame(const vehicle::TrackFramePose& pose, double s_front, double s_rear,
                                 double speed, const vehicle::ChordOffset& front_reference,
                                 const vehicle::ChordOffset& rear_reference) {
  ConnectionFrame f;
  f.separation = s_rear - s_front;
  f.R = pose.R;
  f.origin = pose.offset + Vec3(f.separation, 0.0, 0.0);
  f.dR_dt = speed * pose.dR_ds;
  f.dorigin_dt = speed * pose.doffset_ds;
  f.rotation = pose.rotation();
  f.rotation_rate = speed * pose.drotation_ds();
  f.front_reference = front_reference.offset;
  f.front_reference_rate = speed * front_reference.d_ds;
  f.rear_reference = rear_reference.offset;
  f.rear_reference_rate = speed * rear_reference.d_ds;
  return f;
}

ConnectionFrame connection_frame(const line::Alignment& line, double s_front, double s_rear) {
  const auto pose = vehicle::track_frame_pose(line, s_front, line.at(s_front), s_rear, line.at(s_rear));
  return connection_frame(pose, s_front, s_rear, 0.0, {}, {});
}

InterCarConnection::InterCarConnection(const InterCarParameters& p, double front_cg_height,
                                       double rear_cg_height)
    : InterCarConnection(p, front_cg_height, rear_cg_height, front_cg_height) {}

InterCarConnection::InterCarConnection(const InterCarParameters& p, double front_cg_height,
                                       double rear_cg_height, double diaphragm_height)
    : p_(p), h_front_(front_cg_height), h_rear_(rear_cg_height) {
  const double half = 0.5 * p.car_body_length;
  const double xc = half - p.coupler.pivot_inset;
  // z offsets are CG height minus point height (z down), as in the car.
  coupler_[0] = Vec3(-xc, 0.0, h_front_ - p.coupler.pivot_height);
  coupler_[1] = Vec3(xc, 0.0, h_rear_ - p.coupler.pivot_height);
  const double side[2] = {-1.0, 1.0};  // left is y < 0
  for (int j = 0; j < 2; ++j) {
    const double y = side[j] * p.damper.lateral_offset;
    damper_[j][0] = Vec3(-half, y, h_front_ - p.damper.height);
    damper_[j][1] = Vec3(half, y, h_rear_ - p.damper.height);
  }
  const double xg = 0.5 * p.car_centre_spacing;
  diaphragm_[0] = Vec3(-xg, 0.0, h_front_ - diaphragm_height);
  diaphragm_[1] = Vec3(xg, 0.0, h_rear_ - diaphragm_height);
}

void InterCarConnection::evaluate(const ConnectionFrame& fr, const CarBodyMotion& front,
                                  const CarBodyMotion& rear, ConnectionLoads& out) const {
  const PairContext c{fr, front, rear, h_front_, h_rear_};
  PairLoads acc;
  ConnectionPower& pw = out.power;
  pw = ConnectionPower{};

  // Coupler: a spring (stored energy); its force's power on the frames' motion apart.
  const double coupler_frame_rate =
      axial_element(c, coupler_[0], coupler_[1], out.coupler,
                    [this](double dx, double) { return coupler_force(dx, p_.coupler); }, acc);
  pw.stored_rate += out.coupler.force * out.coupler.rate;
  pw.frame -= out.coupler.force * coupler_frame_rate;
  pw.stored_energy += coupler_energy(out.coupler.elongation, p_.coupler);
  // Dampers: the damping part dissipates, the end stop stores.
  for (int j = 0; j < 2; ++j) {
    AxialElementState& d = out.damper[j];
    const double frame_rate = axial_element(
        c, damper_[j][0], damper_[j][1], d,
        [this](double dx, double dv) { return intercar_damper_force(dx, dv, p_.damper); }, acc);
    pw.stored_rate += intercar_damper_stop_force(d.elongation, p_.damper) * d.rate;
    pw.damper_dissipation[j] = intercar_damper_damping_force(d.rate, p_.damper) * d.rate;
    pw.frame -= d.force * frame_rate;
    pw.stored_energy += intercar_damper_stop_energy(d.elongation, p_.damper);
  }
  diaphragm_element(c, diaphragm_[0], diaphragm_[1], p_.diaphragm, out, acc);

  out.front.force = acc.f_front;
  out.front.moment = acc.m_front;
  // The rear body's loads into its own frame (Rᵀ); moments about its CG rotate like vectors.
  out.rear.force = fr.R.transpose() * acc.f_rear;
  out.rear.moment = fr.R.transpose() * acc.m_rear;
  // The power of the applied loads on each body, in its own frame.
  pw.front = out.front.force.dot(front.du) + out.front.moment.dot(front.dtheta);
  pw.rear = out.rear.force.dot(rear.du) + out.rear.moment.dot(rear.dtheta);
}

}  // namespace ttdyn::coupling
