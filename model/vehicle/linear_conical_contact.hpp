#pragma once
// A linearised conical-wheel contact for tests and analytic checks (not the profile contact of
// model/contact/). Each wheel is a cone of conicity λ running on a knife-edge rail:
//  - rolling radius r = r0 ± λ·y_rel (larger on the side the wheelset moved to);
//  - normal load N = max(0, P0 + k_H·δ) with δ the vertical compression at the wheel (wheelset
//    z, roll, the cone's radius change and the rail's vertical irregularity) and k_H the Hertz
//    tangent stiffness at the static load P0: N = (δ_n/G)^{3/2} ⇒ k_H = 1.5·P0^{1/3}/G;
//  - the normal is tilted by the cone angle and the wheelset roll, which gives the gravitational
//    stiffness W·λ/b0 (Wickens, Fundamentals of Rail Vehicle Dynamics, 2003, §2) without a
//    separate parameter;
//  - Kalker's linear creep law with given coefficients f11, f22, f23, f33 (N, N·m, N·m²) at the
//    static load, scaled by (N/P0)^{2/3} as the contact area ab ∝ N^{2/3} (Hertz), so a lifted
//    wheel carries no creep force:
//      Fx = −f11·ξx,  Fy = −f22·ξy − f23·ξsp,  Mz = f23·ξy − f33·ξsp,
//    with creepages (docs/model.md §7.2; frame yaw rate v·κ included, cant rate neglected)
//      ξx = ẋ/v ∓ λ·y_rel/r0 + r0·β̇/v ∓ b0·(ψ̇/v + κ)   (upper sign right wheel),
//      ξy = (ẏ_rel − r0·φ̇)/v − ψ,   ξsp = (ψ̇ + v·κ)/v ∓ λ/r0.
// All forces act at the contact points (knife-edge rails at ±b0 in the track frame). The rails are
// fixed (a rigid track with the geometry of RailIrregularity): the rails' motion passed to
// evaluate() is not read, and the loads on the rails (WheelContact::on_rail) stay zero.
#include "model/vehicle/wheelset_contact.hpp"

namespace ttdyn::vehicle {

// Rail geometry at a track position: vertical (z, down = dip) and lateral (y, right) offsets of
// each rail and their derivatives along s. The default is a perfect rigid track.
class RailIrregularity {
 public:
  virtual ~RailIrregularity() = default;
  struct Rails {
    double z[2] = {0.0, 0.0}, dz_ds[2] = {0.0, 0.0};  // [kLeft], [kRight]
    double y[2] = {0.0, 0.0}, dy_ds[2] = {0.0, 0.0};
  };
  virtual void at(double s, Rails& r) const = 0;
};

struct LinearConicalContactParameters {
  double conicity = 0.05;        // λ
  double wheel_radius = 0.43;    // r0, m
  double half_distance = 0.7465; // b0, m (half the distance between the contact points)
  double static_load = 64.7e3;   // P0, N per wheel, the linearisation point
  double hertz_G = 5.19e-8;      // m/N^{2/3}; Zhai's conical-tread 4.57e-8·R^−0.149 for R = 0.43
  double f11 = 0.0, f22 = 0.0;   // N
  double f23 = 0.0;              // N·m
  double f33 = 0.0;              // N·m²
  void validate() const;         // throws std::invalid_argument naming the field
  double hertz_stiffness() const;  // k_H = 1.5·P0^{1/3}/G
};

class LinearConicalContact final : public WheelsetContact {
 public:
  explicit LinearConicalContact(const LinearConicalContactParameters& p,
                                const RailIrregularity* rails = nullptr);
  void evaluate(double t, const WheelsetMotion& m, const WheelsetRails& rails,
                WheelsetContactForces& out) override;
  double vertical_stiffness_bound() const override { return k_h_; }
  const LinearConicalContactParameters& parameters() const { return p_; }

 private:
  LinearConicalContactParameters p_;
  const RailIrregularity* rails_;
  double k_h_;
};

}  // namespace ttdyn::vehicle
