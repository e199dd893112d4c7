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

ConnectionFrame connection_frame(const track::Alignment& line, double s_front, double s_rear) {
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
  const Mat3& R = fr.R;
  // Accumulated in the front frame: forces on each body and moments about each CG. The arms are
  // the nominal offsets ρ (the rear one rotated into the front frame), the ones conjugate to the
  // small-rotation kinematics u + θ×ρ, u̇ + θ̇×ρ the elements' lengths and rates use: then the
  // loads are exactly the gradient of the elastic energy and the damper forces exactly dissipate
  // (ConnectionPower). The rotated arm ρ + θ×ρ added a non-conservative couple (θ×ρ)×f of
  // second order; the price of the consistent arm is a pair moment imbalance of the same order,
  // (θ_a×ρ_a − θ_b×ρ_b)×f, which the small-rotation model cannot avoid either way.
  Vec3 f_front = Vec3::Zero(), m_front = Vec3::Zero();
  Vec3 f_rear = Vec3::Zero(), m_rear = Vec3::Zero();
  ConnectionPower& pw = out.power;
  pw = ConnectionPower{};

  // Free geometry: the rear point relative to the front one on straight, level track.
  auto free_gap = [&](const Vec3& rho_a, const Vec3& rho_b) -> Vec3 {
    return Vec3(fr.separation, 0.0, 0.0) + nominal_point(h_rear_, rho_b) - nominal_point(h_front_, rho_a);
  };
  // Velocity of the rear point relative to the front one, split into the bodies' share and the
  // frames' share (the rear frame turning and moving in the front one, the chord references'
  // rates); the element rates include both (computed as in the axial elements below, so the
  // bookkeeping leaves their bits unchanged).
  struct RelativeVelocity {
    Vec3 body, frame;
  };
  auto relative_velocity = [&](const Vec3& rho_a, const Vec3& rho_b, const Vec3& pb_local) {
    RelativeVelocity w;
    w.body = R * point_velocity(Vec3::Zero(), rho_b, rear) - point_velocity(Vec3::Zero(), rho_a, front);
    w.frame = fr.dorigin_dt + fr.dR_dt * pb_local + R * fr.rear_reference_rate - fr.front_reference_rate;
    return w;
  };
  // Returns the element rate's frame share (m/s).
  auto axial = [&](const Vec3& rho_a, const Vec3& rho_b, AxialElementState& st, auto&& law) {
    const Vec3 pa = point(h_front_, fr.front_reference, rho_a, front);
    const Vec3 pb_local = point(h_rear_, fr.rear_reference, rho_b, rear);
    const Vec3 pb = fr.origin + R * pb_local;
    const Vec3 va = point_velocity(fr.front_reference_rate, rho_a, front);
    // The frame rates: the rear frame turns and moves relative to the front one as both advance.
    const Vec3 vb = fr.dorigin_dt + fr.dR_dt * pb_local +
                    R * point_velocity(fr.rear_reference_rate, rho_b, rear);
    const AxialGeometry g = axial_geometry(pa, pb, va, vb);
    st.length = g.length;
    st.nominal = free_gap(rho_a, rho_b).norm();
    st.elongation = g.length - st.nominal;
    st.rate = g.rate;
    st.force = law(st.elongation, st.rate);
    const AxialLoads L = resolve_axial_force(st.force, g, rho_a, Vec3(R * rho_b));
    f_front += L.on1.force;
    m_front += L.on1.moment;
    f_rear += L.on2.force;
    m_rear += L.on2.moment;
    element_angles(g.unit, front, -1.0, st.lateral_angle_front, st.vertical_angle_front);
    element_angles(R.transpose() * (-g.unit), rear, 1.0, st.lateral_angle_rear,
                   st.vertical_angle_rear);
    return g.unit.dot(relative_velocity(rho_a, rho_b, pb_local).frame);
  };

  const double coupler_frame_rate =
      axial(coupler_[0], coupler_[1], out.coupler,
            [this](double dx, double) { return coupler_force(dx, p_.coupler); });
  pw.stored_rate += out.coupler.force * out.coupler.rate;
  pw.frame -= out.coupler.force * coupler_frame_rate;
  pw.stored_energy += coupler_energy(out.coupler.elongation, p_.coupler);
  for (int j = 0; j < 2; ++j) {
    AxialElementState& d = out.damper[j];
    const double frame_rate =
        axial(damper_[j][0], damper_[j][1], d,
              [this](double dx, double dv) { return intercar_damper_force(dx, dv, p_.damper); });
    pw.stored_rate += intercar_damper_stop_force(d.elongation, p_.damper) * d.rate;
    pw.damper_dissipation[j] = intercar_damper_damping_force(d.rate, p_.damper) * d.rate;
    pw.frame -= d.force * frame_rate;
    pw.stored_energy += intercar_damper_stop_energy(d.elongation, p_.damper);
  }

  // Diaphragm: deflection of the rear point relative to the front point from the free geometry
  // on straight track, and the rear body's rotation relative to the front body's including the
  // frames' rotation (the 25·κ yaw of a curve is a real deflection).
  {
    const Vec3 pa = point(h_front_, fr.front_reference, diaphragm_[0], front);
    const Vec3 pb_local = point(h_rear_, fr.rear_reference, diaphragm_[1], rear);
    const Vec3 pb = fr.origin + R * pb_local;
    out.diaphragm_deflection = (pb - pa) - free_gap(diaphragm_[0], diaphragm_[1]);
    out.diaphragm_rotation = fr.rotation + R * rear.theta - front.theta;
    out.diaphragm = diaphragm_load(out.diaphragm_deflection, out.diaphragm_rotation, p_.diaphragm);
    const Vec3& arm_a = diaphragm_[0];
    const Vec3 arm_b = R * diaphragm_[1];
    f_front += out.diaphragm.force;
    m_front += arm_a.cross(out.diaphragm.force) + out.diaphragm.moment;
    f_rear -= out.diaphragm.force;
    m_rear -= arm_b.cross(out.diaphragm.force) + out.diaphragm.moment;
    // Rates of the deflection and of the relative rotation, bodies' and frames' shares.
    const RelativeVelocity w = relative_velocity(diaphragm_[0], diaphragm_[1], pb_local);
    const Vec3 spin_body = R * rear.dtheta - front.dtheta;
    const Vec3 spin_frame = fr.rotation_rate + fr.dR_dt * rear.theta;
    const Vec3& f = out.diaphragm.force;
    const Vec3& m = out.diaphragm.moment;
    pw.stored_rate += f.dot(w.body + w.frame) + m.dot(spin_body + spin_frame);
    pw.frame -= f.dot(w.frame) + m.dot(spin_frame);
    pw.diaphragm_energy =
        diaphragm_energy(out.diaphragm_deflection, out.diaphragm_rotation, p_.diaphragm);
    pw.stored_energy += pw.diaphragm_energy;
  }

  out.front.force = f_front;
  out.front.moment = m_front;
  // The rear body's loads into its own frame (Rᵀ); moments about its CG rotate like vectors.
  out.rear.force = R.transpose() * f_rear;
  out.rear.moment = R.transpose() * m_rear;
  // The power of the applied loads on each body, in its own frame.
  pw.front = out.front.force.dot(front.du) + out.front.moment.dot(front.dtheta);
  pw.rear = out.rear.force.dot(rear.du) + out.rear.moment.dot(rear.dtheta);
}

}  // namespace ttdyn::coupling
