#pragma once
// The train (paper §2.2, docs/model.md §5, §9): N cars in one state vector, car 1 in front, each car
// at its own track position (car centres `car_centre_spacing` apart), neighbours joined by the
// inter-car connection set (coupler, L/R inter-vehicle dampers, vestibule diaphragm). VTM is the
// one-car train of the same code path.
//
// Evaluation order, chosen so that the car loop can run in parallel with bit-identical results
// for any thread count: (1) every connection's loads are computed into its own buffer from the
// two car bodies' states (connections read the state only); (2) each car's car-body external
// load is set from its two neighbouring connections in a fixed order (the one ahead, then the
// one behind) — no shared accumulator; (3) each car evaluates its own equations of motion on its
// own segment of the state. Steps (1) and (3) are independent loops over connections and cars.
//
// Satisfies the System concept of model/integrator/zhai_explicit.hpp; accelerations() does not
// allocate.
#include <Eigen/Core>
#include <memory>
#include <span>
#include <vector>

#include "model/coupling/connection_energy.hpp"
#include "model/coupling/intercar_connection.hpp"
#include "model/coupling/intercar_parameters.hpp"
#include "model/line/alignment.hpp"
#include "model/vehicle/car.hpp"
#include "model/vehicle/vehicle_parameters.hpp"
#include "model/vehicle/wheelset_contact.hpp"

namespace ttdyn::system {

struct TrainRunning {
  double speed = 0.0;    // m/s, constant
  double s0_front = 0.0; // track position of car 1's centre at t = 0, m
};

class Train {
 public:
  using Vec = Eigen::VectorXd;

  // One parameter set and one contact model per car (car 1 first); the alignment and contacts
  // must outlive the train. Car k's wheelsets get contact indices 4k..4k+3. Throws
  // std::invalid_argument when the lists differ in length or are empty.
  Train(const std::vector<vehicle::VehicleParameters>& cars, const line::Alignment& line,
        const std::vector<vehicle::WheelsetContact*>& contacts,
        const coupling::InterCarParameters& intercar, TrainRunning run);
  Train(const std::vector<vehicle::VehicleParameters>&, line::Alignment&&,
        const std::vector<vehicle::WheelsetContact*>&, const coupling::InterCarParameters&,
        TrainRunning) = delete;

  int cars() const { return static_cast<int>(cars_.size()); }
  int connections() const { return static_cast<int>(connections_.size()); }
  Eigen::Index size() const { return size_; }
  Eigen::Index offset(int car) const { return offset_[car]; }
  vehicle::Car& car(int k) { return *cars_[k]; }
  const vehicle::Car& car(int k) const { return *cars_[k]; }
  const coupling::InterCarConnection& connection(int k) const { return connections_[k]; }
  // Loads and element states of connection k (between cars k and k+1, 0-based) from the last
  // evaluation.
  const coupling::ConnectionLoads& connection_loads(int k) const { return loads_[k]; }
  // Energy ledger of connection k over the run: sampled by every accelerations() call (see its
  // sampling rule: a static solve's evaluations at the start time are replaced by the run's).
  const coupling::ConnectionEnergyLedger& connection_energy(int k) const { return energy_[k]; }
  // Generalised inertia of every state entry (the cars' inertia vectors in order).
  const Vec& inertia() const { return inertia_; }
  double car_centre(int k, double t) const { return cars_[k]->body_track_position(0, t); }

  // Every car on its rails: rails[k] under car k (one entry per car), or all still when empty.
  void accelerations(double t, Eigen::Ref<const Vec> x, Eigen::Ref<const Vec> v, Eigen::Ref<Vec> a,
                     std::span<const vehicle::CarRails> rails);
  // On still rails: the System concept.
  void accelerations(double t, Eigen::Ref<const Vec> x, Eigen::Ref<const Vec> v, Eigen::Ref<Vec> a) {
    accelerations(t, x, v, a, {});
  }

  // Steps (1) and (2) only: connection loads at (t, x, v) into the buffers and the cars'
  // external loads. Used by accelerations() and by the static solver.
  void update_connections(double t, Eigen::Ref<const Vec> x, Eigen::Ref<const Vec> v);

  // Linear ramp only: the frames' cant-rate jumps of every car (Car::apply_frame_velocity_jumps).
  void apply_frame_velocity_jumps(double t0, double t1, Eigen::Ref<Vec> v) const;

 private:
  coupling::CarBodyMotion body_motion(int car, Eigen::Ref<const Vec> x,
                                      Eigen::Ref<const Vec> v) const;

  const line::Alignment& line_;
  std::vector<std::unique_ptr<vehicle::Car>> cars_;
  std::vector<coupling::InterCarConnection> connections_;
  std::vector<coupling::ConnectionLoads> loads_;  // one buffer per connection
  std::vector<coupling::ConnectionEnergyLedger> energy_;  // one ledger per connection
  std::vector<Eigen::Index> offset_;
  Eigen::Index size_ = 0;
  Vec inertia_;
};

}  // namespace ttdyn::system
