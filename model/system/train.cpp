#include "model/system/train.hpp"

#include <stdexcept>

#include "model/parallel/thread_count.hpp"

namespace ttdyn::system {

using vehicle::kWheelsetsPerCar;

using vehicle::Car;

Train::Train(const std::vector<vehicle::VehicleParameters>& cars, const line::Alignment& line,
             const std::vector<vehicle::WheelsetContact*>& contacts,
             const coupling::InterCarParameters& intercar, TrainRunning run)
    : line_(line) {
  if (cars.empty()) throw std::invalid_argument("train: the formation has no cars");
  if (contacts.size() != cars.size())
    throw std::invalid_argument("train: one contact model per car is required");
  // The spacing is needed only to place a second car (a one-car train has no connections).
  if (cars.size() > 1 && !(intercar.car_centre_spacing > 0.0))
    throw std::invalid_argument("train: intercar.geometry.car_centre_spacing must be > 0");
  const int n = static_cast<int>(cars.size());
  for (int k = 0; k < n; ++k) {
    if (!contacts[k]) throw std::invalid_argument("train: car contact model is null");
    vehicle::CarRunning r;
    r.speed = run.speed;
    r.s0 = run.s0_front - k * intercar.car_centre_spacing;  // car 1 in front (docs/model.md §3)
    r.first_wheelset_index = kWheelsetsPerCar * k;
    cars_.push_back(std::make_unique<Car>(cars[k], line_, *contacts[k], r));
    offset_.push_back(size_);
    size_ += cars_.back()->size();
  }
  for (int k = 0; k + 1 < n; ++k)
    connections_.emplace_back(intercar, cars[k].carbody_cg_height, cars[k + 1].carbody_cg_height);
  loads_.resize(connections_.size());
  energy_.resize(connections_.size());
  inertia_.resize(size_);
  for (int k = 0; k < n; ++k) inertia_.segment(offset_[k], cars_[k]->size()) = cars_[k]->inertia();
}

coupling::CarBodyMotion Train::body_motion(int car, Eigen::Ref<const Vec> x,
                                           Eigen::Ref<const Vec> v) const {
  const Eigen::Index o = offset_[car] + Car::dof(Car::kCarBody, 0);
  coupling::CarBodyMotion m;
  m.u = x.segment<3>(o);
  m.theta = x.segment<3>(o + 3);
  m.du = v.segment<3>(o);
  m.dtheta = v.segment<3>(o + 3);
  return m;
}

void Train::update_connections(double t, Eigen::Ref<const Vec> x, Eigen::Ref<const Vec> v) {
  // (1) Each connection reads two car bodies and writes only its own buffer.
  // Parallel over connections (OpenMP, schedule(static)): no shared writes, so the result does
  // not depend on the thread count (issue 5).
  // The car bodies' frames and chord references first (each car writes only its own cache).
  const int nc = connections(), threads = parallel::thread_count();
  if (nc > 0) {
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1 && nc > 1)
    for (int k = 0; k < cars(); ++k) cars_[k]->update_frames(t);
  }
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1 && nc > 1)
  for (int k = 0; k < nc; ++k) {
    const Car& front = *cars_[k];
    const Car& rear = *cars_[k + 1];
    const double s_front = car_centre(k, t), s_rear = car_centre(k + 1, t);
    const vehicle::TrackFramePose pose = vehicle::track_frame_pose(
        line_, s_front, front.frame(Car::kCarBody), s_rear, rear.frame(Car::kCarBody));
    const coupling::ConnectionFrame fr = coupling::connection_frame(
        pose, s_front, s_rear, front.running().speed, front.chord_reference(Car::kCarBody),
        rear.chord_reference(Car::kCarBody));
    connections_[k].evaluate(fr, body_motion(k, x, v), body_motion(k + 1, x, v), loads_[k]);
  }
  // (2) Each car body's external load from the connection ahead, then the one behind.
  for (int k = 0; k < cars(); ++k) {
    vehicle::BodyLoad& ext = cars_[k]->external_load(Car::kCarBody);
    ext.clear();
    if (k > 0) {
      ext.force += loads_[k - 1].rear.force;
      ext.moment += loads_[k - 1].rear.moment;
    }
    if (k < nc) {
      ext.force += loads_[k].front.force;
      ext.moment += loads_[k].front.moment;
    }
  }
}

void Train::accelerations(double t, Eigen::Ref<const Vec> x, Eigen::Ref<const Vec> v,
                          Eigen::Ref<Vec> a, std::span<const vehicle::CarRails> rails) {
  if (!rails.empty() && rails.size() != cars_.size())
    throw std::invalid_argument("train: the rails must be given for every car or for none");
  update_connections(t, x, v);
  // The energy ledgers (a few additions per connection, no allocation).
  for (int k = 0; k < connections(); ++k) energy_[k].sample(t, loads_[k]);
  // (3) Each car on its own segment, in parallel (OpenMP, schedule(static)): a car writes only
  // its own state segment, its own body loads and its own contact slots (wheelsets 4k..4k+3 of
  // a shared ProfileWheelsetContact) and reads only its own rails, so any thread count gives the
  // same bits.
  const int n = cars(), threads = parallel::thread_count();
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1 && n > 1)
  for (int k = 0; k < n; ++k) {
    const Eigen::Index o = offset_[k], n = cars_[k]->size();
    const vehicle::CarRails& under = rails.empty() ? vehicle::kStillRails : rails[k];
    cars_[k]->accelerations(t, x.segment(o, n), v.segment(o, n), a.segment(o, n), under);
  }
}

void Train::apply_frame_velocity_jumps(double t0, double t1, Eigen::Ref<Vec> v) const {
  for (int k = 0; k < cars(); ++k)
    cars_[k]->apply_frame_velocity_jumps(t0, t1, v.segment(offset_[k], cars_[k]->size()));
}

}  // namespace ttdyn::system
