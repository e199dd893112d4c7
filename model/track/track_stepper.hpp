#pragma once
// Time stepping of a track on its own (analyses such as the receptance, and track-only runs)
// behind one interface, so that the explicit Zhai step could later be replaced by an exact
// (exponential) propagation of the linear modal track without touching the callers. The coupled
// train–track system instead integrates the track's state as part of its own state vector
// through TrackModel::accelerations (the System concept) and calls TrackModel::after_step.
#include <memory>

#include "model/integrator/zhai_explicit.hpp"
#include "model/track/track_model.hpp"

namespace ttdyn::track {

class TrackStepper {
 public:
  virtual ~TrackStepper() = default;
  virtual void initialize(double t0, const Vec& x0, const Vec& v0) = 0;
  // Advances by one time step under the loads currently set on the track. No allocation.
  virtual void step() = 0;
  virtual double time() const = 0;
  virtual double dt() const = 0;
  virtual const Vec& x() const = 0;
  virtual const Vec& v() const = 0;
};

// Zhai's explicit method (docs/model.md §8) with the moving-window events after each step.
class ZhaiTrackStepper final : public TrackStepper {
 public:
  ZhaiTrackStepper(TrackModel& track, double dt, integrator::ZhaiParameters p = {})
      : track_(track), integ_(track.dofs(), dt, p) {
    track.check_time_step(dt);
  }
  void initialize(double t0, const Vec& x0, const Vec& v0) override {
    integ_.initialize(track_, t0, x0, v0);
  }
  void step() override {
    integ_.step(track_);
    track_.after_step(integ_.time(), integ_.x_mut(), integ_.v_mut());
  }
  double time() const override { return integ_.time(); }
  double dt() const override { return integ_.dt(); }
  const Vec& x() const override { return integ_.x(); }
  const Vec& v() const override { return integ_.v(); }

 private:
  TrackModel& track_;
  integrator::ZhaiExplicit integ_;
};

}  // namespace ttdyn::track
