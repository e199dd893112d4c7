#pragma once
// A train of N cars (model/system/train.hpp) coupled to one track model through the profile
// wheel–rail contact (docs/model.md §5, §6, §7.2, §8; paper Eqs. (8)–(12)): one state vector
// [train segment (car 1 … car N) | track segment] integrated by Zhai's method (the System concept
// of model/integrator/zhai_explicit.hpp). VTM is the one-car formation of this same class
// (issue 5: VTM and TTM differ only in the formation).
//
// One ProfileWheelsetContact serves all 4N wheelsets (car c's wheelset k has contact index
// w = 4c + k, as model/system/train.hpp numbers them); wheel (w, side s) is track load point
// j = 2w + s. Per evaluation:
//   1. the rail's motion at every wheel's load point (track.rail_motion), as plain
//      kinematics data per car (vehicle::CarRails);
//   2. the train's accelerations on those rails: connection loads, then every car (the car loop
//      may run in parallel, Train::accelerations), each passing its rails to its contact;
//   3. the load ON each rail that the contact returned to the car (WheelContact::on_rail:
//      action = −reaction, docs/model.md §14 last item), in track axes (z down, y right), and its
//      torsion moment about the rail's torsion centre → track.set_load;
//   4. the track's accelerations under those loads.
// The wheels' load points are fixed in the moving window (the train's nominal positions; the
// sleepers travel backward, docs/model.md §6): the leading wheelset of car 1 sits front_clearance behind
// the window front, every other wheelset behind it by its nominal distance along the train (car
// spacing plus the offset in its car). The contact point's small longitudinal offset from the axle
// (RailLoad::x, ≈ mm at yaw) is not used for the load position.
// The same code path serves track.model = flexible | equivalent | rigid (the rigid track has no
// coordinates and returns zero rail motion, so the train then runs exactly as on its own).
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "model/system/coupled_placement.hpp"
#include "model/system/coupled_static.hpp"
#include "model/system/profile_wheelset_contact.hpp"
#include "model/system/step_scheme.hpp"
#include "model/system/train.hpp"
#include "model/track/track_model.hpp"

namespace ttdyn::system {

struct CoupledStepLimit {
  StepScheme scheme = StepScheme::zhai;
  double dt_limit = 0.0;         // the smaller of the two limits
  double car_dt_limit = 0.0;     // the cars' (rails fixed), smallest Car::step_limit
  double track_dt_limit = 0.0;   // the track's highest mode (∞ for the rigid track)
  // The contact's stiffness and creep damping on the rail point under each wheel
  // (model/system/contact_on_rail.hpp; ∞ for the rigid track), the smallest over the wheels,
  // and what sets it ("car1 ws1 L: lateral creep damping … on a … kg rail point").
  double contact_dt_limit = 0.0;
  double contact_model_limit = 0.0;  // the linear model's limit before the guard's margin
  std::string contact_governed_by;
  std::string governed_by;
  // The linearised cars' fastest-growing pole: rate (1/s), frequency (Hz) and the state entry
  // dominating its mode ("car1 ws2 yaw"); car_growing is empty unless the growth exceeds
  // vehicle::kUnstableGrowthRate, i.e. a car is itself unstable at its static state.
  double car_growth = 0.0, car_growth_frequency = 0.0;
  std::string car_growing;
};

// What is wrong with a Δt above lim.dt_limit, as the rest of a sentence "dt = … s …": beyond the
// limit, with the Δt to use; or, when no limit could be computed (0 or not finite), that it could
// not, and whether a linearised car is itself unstable (then named).
std::string describe_step_limit_violation(const CoupledStepLimit& lim);

class CoupledTrainTrack {
 public:
  using Vec = Eigen::VectorXd;

  // Sets the track's load points (two per wheelset); may allocate. The train, contact and track
  // must outlive this object; the contact must serve the train's 4N wheelsets (indices 0..4N−1).
  // Throws std::invalid_argument when the window cannot hold the train with its clearances.
  CoupledTrainTrack(Train& train, ProfileWheelsetContact& contact, track::TrackModel& track,
                    const CoupledPlacement& placement);

  Eigen::Index size() const { return nc_ + nt_; }
  Eigen::Index train_size() const { return nc_; }
  Eigen::Index track_size() const { return nt_; }
  int cars() const { return train_.cars(); }
  int wheelsets() const { return vehicle::kWheelsetsPerCar * train_.cars(); }
  // Wheelset w of the train (0-based) is wheelset in_car(w) of car car_of(w).
  static int car_of(int w) { return w / vehicle::kWheelsetsPerCar; }
  static int in_car(int w) { return w % vehicle::kWheelsetsPerCar; }

  // System concept. No allocation.
  void accelerations(double t, const Vec& x, const Vec& v, Vec& a);
  // After every accepted integrator step (moving-window events, cant-rate jumps of a linear ramp).
  void after_step(double t0, double t1, Vec& x, Vec& v);

  // Static equilibrium before t = 0, in the named steps of model/system/coupled_static.hpp.
  // Throws vehicle::StaticNotConverged (a std::runtime_error whose message lists the largest
  // residuals per body) when it does not converge.
  CoupledStaticResult static_equilibrium(const CoupledStaticOptions& opt = {});

  // Largest stable Δt: min of the cars' (at the static state, rails held), the track's highest
  // mode (modal_exact: of what stays explicit), and the contact acting on the rail point under
  // each wheel.
  CoupledStepLimit step_limit(const Vec& x_static, StepScheme scheme = StepScheme::zhai);
  // The coordinates the modal-exact scheme propagates exactly (the track's rail modes).
  void add_exact_modes(integrator::ExactLinearModes& modes) const {
    track_.add_exact_modes(modes, nc_);
  }

  // Window coordinate of wheelset w (0-based over the train: car c's wheelset k is 4c + k).
  double load_point(int wheelset) const { return xi_[wheelset]; }
  // The rails' motion under every wheel from the last evaluation (outputs).
  const kinematics::Motion& rail_at_wheel(int wheelset, int side) const {
    return rails_[car_of(wheelset)][in_car(wheelset)][side];
  }
  Train& train() { return train_; }
  const Train& train() const { return train_; }
  track::TrackModel& track() { return track_; }

 private:
  // Rail motion at every wheel from the track segment, into rails_.
  void rails_from_track(const Eigen::Ref<const Vec>& xt, const Eigen::Ref<const Vec>& vt);
  // The loads on the rails that the cars' contacts returned in their last evaluation, into the
  // track.
  void push_loads();
  // CoupledStepLimit::contact_dt_limit and contact_governed_by, rails_ at the static state.
  void contact_on_rail_step_limit(const Vec& x_static, CoupledStepLimit& lim);
  // The modal-exact scheme: the contact's loads on the highest exactly propagated rail mode.
  void exact_modes_under_contact_limit(CoupledStepLimit& lim) const;
  friend class CoupledStaticSolver;  // the static solution's steps (coupled_static.cpp)

  Train& train_;
  ProfileWheelsetContact& contact_;
  track::TrackModel& track_;
  Eigen::Index nc_ = 0, nt_ = 0;
  std::vector<double> xi_;
  std::vector<vehicle::CarRails> rails_;  // [car][wheelset in the car][side]
  std::vector<kinematics::Motion> motions_;  // the track's reads, by load point
};

}  // namespace ttdyn::system
