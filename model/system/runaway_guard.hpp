#pragma once
// Run-away detection for the time loop of the coupled train–track system (issue 15 item 7).
// After every step the guard checks that the state is finite and that no wheel–rail contact has
// left the physical range; the first violation stops the run, naming the time, the car, the body
// or wheelset and the degree of freedom.
//
// The bounds are far outside anything a running train produces, so they only trip on a numerical
// run-away (a step beyond the stability limit, a model made unstable by its parameters) or on a
// derailing wheel driven into the rail:
//  * wheel–rail force: a normal force P or a lateral force |Q| beyond force_factor·P0 (P0 the
//    car's static wheel load). On the flexible track the 10 mm / 20 m sine dip at 300 km/h peaks
//    at 1.9·P0 (V1v golden series); the hardest case shipped is the same dip on RIGID track, whose
//    slope kink (a 0.26 m/s vertical velocity step straight into the Hertz spring) peaks at
//    11·P0 (VTM-rigid-tangent-quick). 20·P0 keeps a factor 1.8 above that.
//  * vertical penetration of a wheel into its rail beyond max_penetration. Hertz (paper Eq. (21))
//    gives the normal approach δ = G·N^{2/3}: with G ≈ 5e−8 m/N^{2/3} (0.43 m wheel) a wheel
//    pressed with 20·P0 = 1.3 MN approaches by ≈ 0.6 mm, ≈ 1.7 mm of vertical penetration in
//    flange contact (δ = −Δz·cos δ, contact angle ≈ 1.2 rad). A 5 mm penetration is a wheel
//    that has gone through its rail (or off the profiles' range), not a contact.
// No allocation in check() while nothing is found.
#include <Eigen/Core>
#include <string>

#include "model/system/coupled_train_track.hpp"

namespace ttdyn::system {

struct RunAwayBounds {
  static constexpr double kDefaultForceFactor = 20.0;   // × P0, see above
  static constexpr double kDefaultPenetration = 5e-3;   // m, see above
  double force_factor = kDefaultForceFactor;
  double max_penetration = kDefaultPenetration;
  void validate() const;  // throws std::invalid_argument naming the field
};

struct RunAway {
  bool detected = false;
  double t = 0.0;     // s, time of the state that failed
  std::string where;  // e.g. "car1 ws2 z" or "track coordinate 1234 of 20480"
  std::string what;   // e.g. "not finite (nan)" or "wheel R normal force P = … N beyond 20·P0 = … N"
  std::string message() const;  // "t = … s: car1 ws2 z: …"
};

class RunAwayGuard {
 public:
  using Vec = Eigen::VectorXd;
  RunAwayGuard(const CoupledTrainTrack& system, const RunAwayBounds& bounds);

  // State (x, v) at time t, after the integrator's step (whose last evaluation was at this state,
  // so the cars' contact outputs belong to it). Returns true on a run-away; report() then says
  // where. Allocates only then.
  bool check(double t, const Vec& x, const Vec& v);
  const RunAway& report() const { return report_; }

  // "car2 bogie1 roll", "car1 ws3 spin", "car1 <damper name> Maxwell state" or
  // "track coordinate i of n" for index i of the coupled state.
  std::string describe(Eigen::Index i) const;

 private:
  bool check_finite(double t, const Vec& x, const Vec& v);
  bool check_contacts(double t);

  const CoupledTrainTrack& sys_;
  RunAwayBounds bounds_;
  RunAway report_;
};

}  // namespace ttdyn::system
