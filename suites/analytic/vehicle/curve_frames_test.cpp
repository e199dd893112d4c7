// The curve's geometry loads the suspension: every body sits in the track frame at its own s,
// the element deflections are measured from their free geometry on straight track, and only the
// chord offsets are a choice of coordinates (model/vehicle/track_frame_pose.hpp). Closed forms in
// reference/analytic/curve_suspension_loads.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "model/integrator/zhai_explicit.hpp"
#include "model/vehicle/car.hpp"
#include "reference/analytic/curve_suspension_loads.hpp"
#include "suites/unit/vehicle/vehicle_fixture.hpp"

namespace {

using namespace ttdyn;
using namespace ttdyn::vehicle;

// Holds each wheelset on its track frame: a vertical spring per wheel at ±b0 (carrying P0 at the
// zero state) and stiff, damped springs on x, y and yaw acting at the wheelset's CG, so that the
// wheel-load difference is the suspension's roll moment alone (no lateral force at rail level).
class ClampedWheelsets : public WheelsetContact {
 public:
  ClampedWheelsets(double P0, double b0) : P0_(P0), b0_(b0) {}
  static constexpr double kWheel = 1e9;      // N/m per wheel (order of a Hertz contact)
  static constexpr double kWheelDamp = 2e5;  // N·s/m per wheel
  static constexpr double kHold = 1e8, kHoldDamp = 1e5;  // x, y (N/m, N·s/m); yaw per m²
  void evaluate(double, const WheelsetMotion& m, const WheelsetRails&,
                WheelsetContactForces& out) override {
    // Left wheel at y = −b0: it moves down by z − b0·φ (z down).
    const double zl = m.pose.z - b0_ * m.pose.roll, zr = m.pose.z + b0_ * m.pose.roll;
    const double dzl = m.rate.z - b0_ * m.rate.roll, dzr = m.rate.z + b0_ * m.rate.roll;
    const double nl = P0_ + kWheel * zl + kWheelDamp * dzl;
    const double nr = P0_ + kWheel * zr + kWheelDamp * dzr;
    out.force = {-kHold * m.pose.x - kHoldDamp * m.rate.x, -kHold * m.pose.y - kHoldDamp * m.rate.y,
                 -(nl + nr)};
    out.moment = {b0_ * (nl - nr), 0.0, -kHold * m.pose.yaw - kHoldDamp * m.rate.yaw};
    out.wheel[kLeft].P = nl;
    out.wheel[kRight].P = nr;
  }
  double vertical_stiffness_bound() const override { return kWheel; }

 private:
  double P0_, b0_;
};

// V5's curve: R = 600 m, 100 mm cant, right hand, after a 100 m half-cosine transition that
// starts at s = 50 m.
constexpr double kR = 600.0, kCant = 0.1, kTransitionStart = 50.0, kTransitionLength = 100.0;
line::Alignment v5_line() {
  return line::Alignment({{line::SegmentKind::tangent, kTransitionStart},
                           {line::SegmentKind::transition, kTransitionLength},
                           {line::SegmentKind::circle, 3000.0, kR, kCant}});
}
// Closed-form cant angle and curvature of that line.
double ramp_at(double s) {
  return reference::half_cosine_ramp((s - kTransitionStart) / kTransitionLength);
}
double cant_at(double s) { return std::asin(kCant * ramp_at(s) / line::Alignment::kCantBase); }
double curvature_at(double s) { return ramp_at(s) / kR; }

TEST(CurveFrames, RigidBogieWheelsetsDifferInYawByTwoAOverR) {
  // Primary x and y stiffness ×1000: the bogie is nearly rigid in plan, so its wheelsets stay
  // parallel and their yaw angles in their own track frames differ by 2a/R (4.17 mrad). Steady
  // curving at the balance speed (no net lateral load on the flangeless conical contact).
  auto p = vtest::crh380a();
  p.primary_kx *= 1000.0;
  p.primary_ky *= 1000.0;
  LinearConicalContact contact(vtest::conical_contact(p));
  const line::Alignment line({{line::SegmentKind::circle, 3000.0, kR, kCant}});
  const double vb = std::sqrt(p.gravity * kR * std::tan(std::asin(kCant / 1.5)));
  Car car(p, line, contact, {vb, 100.0, 0});
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(car.size());
  const double dt = 0.5 * car.step_limit(0.0, zero, zero).dt_limit;  // half the stable limit
  integrator::ZhaiExplicit z(car.size(), dt);
  z.initialize(car, 0.0, zero, zero);
  const double t_end = 6.0, t_avg = 4.0;  // creep transients (≈ 0.1 s) long gone by 4 s
  double d_front = 0.0, d_rear = 0.0;
  long n = 0;
  while (z.time() < t_end) {
    z.step(car);
    if (z.time() < t_avg) continue;
    d_front += z.x()[Car::dof(Car::wheelset(1), kYaw)] - z.x()[Car::dof(Car::wheelset(0), kYaw)];
    d_rear += z.x()[Car::dof(Car::wheelset(3), kYaw)] - z.x()[Car::dof(Car::wheelset(2), kYaw)];
    ++n;
  }
  d_front /= n;
  d_rear /= n;
  const double expected = reference::rigid_bogie_yaw_difference(p.half_wheelbase, kR);
  std::printf("dt %.2e s: ψ2 − ψ1 = %.4f mrad, ψ4 − ψ3 = %.4f mrad, 2a/R = %.4f mrad\n", dt,
              1e3 * d_front, 1e3 * d_rear, 1e3 * expected);
  // 2 %: the creep yaw moments bend the ×1000 primary by ~0.1 % of aκ; the rest is margin.
  constexpr double kTolerance = 0.02;
  EXPECT_NEAR(d_front, expected, kTolerance * expected);
  EXPECT_NEAR(d_rear, expected, kTolerance * expected);
}

TEST(CurveFrames, PrimaryYawMomentOfARadialWheelsetOnAHeldBogie) {
  // Bogie at zero yaw (on its chord), wheelsets radial (zero yaw in their own frames), on the
  // circle: the primary springs carry 2·k_x·b²·a/R per wheelset (≈ 61 kN·m on R = 600 m).
  const auto p = vtest::crh380a();
  ClampedWheelsets clamp(p.static_wheel_load(), p.contact_half_distance());
  const line::Alignment line({{line::SegmentKind::circle, 3000.0, kR, kCant}});
  Car car(p, line, clamp, {30.0, 1000.0, 0});
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(car.size());
  Eigen::VectorXd a(car.size());
  car.accelerations(0.0, zero, zero, a);
  const double expected =
      reference::primary_yaw_moment(p.primary_kx, p.primary_half_span, p.half_wheelbase, kR);
  std::printf("primary yaw moment: closed form %.1f N·m\n", expected);
  // 0.5 %: the closed form is the small-angle couple; the exact pose differs by O((a/R)²) and
  // the cant's tilt of the yaw axis by 1 − cos φ_se = 0.2 %.
  constexpr double kTolerance = 0.005;
  for (int k = 0; k < 4; ++k) {
    const double mz = car.body_load(Car::wheelset(k)).moment[2];
    std::printf("  ws%d: %.1f N·m\n", k + 1, mz);
    // The leading wheelset of each bogie (turned right, toward the curve's centre, relative to
    // the bogie) is pulled back to the left: negative; the trailing one the other way.
    const double sign = (k % 2 == 0) ? -1.0 : 1.0;
    EXPECT_NEAR(mz, sign * expected, kTolerance * expected) << "wheelset " << k + 1;
  }
}

TEST(CurveFrames, TrackTwistInsideTheBogieUnloadsTheWheels) {
  // A car at 2 m/s (7.2 km/h, quasi-static) through V5's transition, wheelsets held on their
  // track frames. When the front bogie's centre is at the transition's middle the cant gradient
  // there is dh/ds = (π/2)·h/L = 1.57 mm/m and the wheelsets' frames differ in roll by
  // α1 − α2 = φ_se(s + a) − φ_se(s − a) (closed form of the ramp); the bogie frame is rigid, so
  //   ½·[(P_L − P_R)_ws1 − (P_L − P_R)_ws2] = k_eff·(α1 − α2)/(2·b0),
  // k_eff = 2·k_z·b_p² in series with the wheels' 2·k_w·b0² (≈ 2.35 MN·m/rad): ≈ 2.1 kN, i.e.
  // each wheel of ws1 is loaded or unloaded by ≈ 1 kN (the leading wheelset's high-rail wheel
  // heavier). The part common to both wheelsets (cant deficiency, the car-level twist) cancels.
  const auto p = vtest::crh380a();
  ClampedWheelsets clamp(p.static_wheel_load(), p.contact_half_distance());
  const line::Alignment line = v5_line();
  const double v = 2.0, s_mid = kTransitionStart + 0.5 * kTransitionLength;
  const double s_start = 20.0;  // the whole car on the tangent: the zero state is static
  const double s_bogie = s_mid;
  const double s_car = s_bogie - p.half_bogie_distance;
  Car car(p, line, clamp, {v, s_start, 0});
  const double dt = 2e-4;
  integrator::ZhaiExplicit z(car.size(), dt);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(car.size());
  z.initialize(car, 0.0, zero, zero);
  const long n = std::lround((s_car - s_start) / v / dt);
  for (long i = 0; i < n; ++i) z.step(car);
  const double s_now = s_start + v * z.time() + p.half_bogie_distance;  // front bogie centre
  const double d1 = car.contact(0).wheel[kLeft].P - car.contact(0).wheel[kRight].P;
  const double d2 = car.contact(1).wheel[kLeft].P - car.contact(1).wheel[kRight].P;
  const double dalpha = cant_at(s_now + p.half_wheelbase) - cant_at(s_now - p.half_wheelbase);
  const double expected = reference::in_bogie_twist_load_difference(
      p.primary_kz, p.primary_half_span, ClampedWheelsets::kWheel, p.contact_half_distance(),
      dalpha);
  std::printf("twist: α1 − α2 = %.4f mrad; D1 = %.1f N, D2 = %.1f N; ½(D1 − D2) = %.1f N, "
              "closed form %.1f N\n", 1e3 * dalpha, d1, d2, 0.5 * (d1 - d2), expected);
  // 2 %: the primary dampers see the twist rate a·v·φ'' ≈ 0 at the middle of the ramp, the
  // wheelsets' gyroscopic roll moments (≈ 1 N·m at 2 m/s) are common to both.
  constexpr double kTolerance = 0.02;
  EXPECT_NEAR(0.5 * (d1 - d2), expected, kTolerance * expected);
  EXPECT_GT(d1 - d2, 0.0);
}

double damper_velocity(const BilinearDamperParameters& d, double force) {
  // Inverse of the bilinear law (paper Eq. (4)), written out here independently.
  const double knee = d.c1 * d.v0, a = std::abs(force);
  const double v = a <= knee ? a / d.c1 : d.v0 + (a - knee) / d.c2;
  return force < 0.0 ? -v : v;
}

TEST(CurveFrames, YawDamperStrokeRateInTheTransitionIsTheFrameRate) {
  // Car at 120 km/h in V5's transition with every body at rest on its reference: the yaw
  // dampers stroke only through the frames' turning, at the closed-form rate
  //   v·[(κ_b sin φ_b − κ_c sin φ_c)·(−h) − (κ_b cos φ_b − κ_c cos φ_c)·y]
  // (≈ −y·v·Δκ, Δκ = κ(s_bogie) − κ(s_body)), several mm/s, past the 4 mm/s knee. Without the
  // series spring the damper force is its law at that rate, so the rate is read back through
  // the law's inverse.
  auto p = vtest::crh380a();
  p.maxwell_dampers = false;
  ClampedWheelsets clamp(p.static_wheel_load(), p.contact_half_distance());
  const line::Alignment line = v5_line();
  const double v = 120.0 / 3.6;
  const double s_car = kTransitionStart + 0.5 * kTransitionLength;
  Car car(p, line, clamp, {v, s_car, 0});
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(car.size());
  Eigen::VectorXd a(car.size());
  car.accelerations(0.0, zero, zero, a);
  // Per bogie [L, R]: the model's stroke rate and the closed form.
  double rate[2][2] = {}, expected[2][2] = {};
  for (const auto& e : car.element_forces()) {
    if (e.name.find("yaw_damper") == std::string::npos) continue;
    const int kb = e.name.rfind("bogie1", 0) == 0 ? 0 : 1;
    const int side = e.name.back() == 'L' ? 0 : 1;
    const double s_b = s_car + (kb == 0 ? 1.0 : -1.0) * p.half_bogie_distance;
    const double y = (side == 0 ? -1.0 : 1.0) * p.yaw_damper_half_span;
    expected[kb][side] = reference::yaw_damper_stroke_rate(
        y, p.yaw_damper_height, v, curvature_at(s_car), cant_at(s_car), curvature_at(s_b),
        cant_at(s_b));
    rate[kb][side] = damper_velocity(p.yaw_damper, e.value[0]);
    std::printf("%s: stroke rate %.3f mm/s, closed form %.3f mm/s\n", e.name.c_str(),
                1e3 * rate[kb][side], 1e3 * expected[kb][side]);
  }
  // The dampers' yaw stroke is the antisymmetric part ½(R − L). Both ends also share a small
  // longitudinal rate (≈ 0.15 mm/s here): the car body, resting between its bogies, moves along
  // x relative to its own track point as the chord's length changes with curvature, O(l³·κ·κ'·v)
  // — second order, not part of the closed form. 1 %: the closed form is first order in the
  // frames' relative rotation (≈ 15 mrad).
  constexpr double kTolerance = 0.01;
  for (int kb = 0; kb < 2; ++kb) {
    const double yaw_rate = 0.5 * (rate[kb][1] - rate[kb][0]);
    const double yaw_expected = 0.5 * (expected[kb][1] - expected[kb][0]);
    EXPECT_NEAR(yaw_rate, yaw_expected, kTolerance * std::abs(yaw_expected)) << "bogie " << kb + 1;
    EXPECT_GT(std::abs(yaw_expected), p.yaw_damper.v0);  // past the knee: a real damper load
    const double common = 0.5 * (rate[kb][1] + rate[kb][0]);
    EXPECT_LT(std::abs(common), 0.05 * std::abs(yaw_rate)) << "bogie " << kb + 1;
  }
}

}  // namespace
