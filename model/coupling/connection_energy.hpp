#pragma once
// Energy ledger of one inter-car connection over a run (docs/model.md §5, energy balance): the
// work its loads do on the two car bodies, the work into the frames' relative motion (curves
// only), the energy its dampers dissipate and the change of its stored elastic energy, each the
// trapezoidal integral of the powers sampled at the evaluations. The balance
//   W_cars + W_frame + ∫D dt + ΔE = 0
// holds to the quadrature's error: the instantaneous powers balance to round-off (ConnectionPower)
// and ΔE is the closed-form energy's change, so the residual measures only how well the samples
// integrate dE/dt, O(Δt²) on a smooth motion.
//
// Sampling rule, for an integrator that evaluates once per step time (the explicit Zhai scheme):
// a sample at a later time closes a trapezoid; a sample at the same time replaces the last one
// (a static solve's and the integrator's initial evaluations at the start time: the run starts
// from the last of them); an earlier time starts afresh. An integrator with stages at
// intermediate times would need its own ledger.
// Allocation-free.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "model/coupling/intercar_connection.hpp"

namespace ttdyn::coupling {

class ConnectionEnergyLedger {
 public:
  void sample(double t, const ConnectionLoads& L) {
    const ConnectionPower& p = L.power;
    if (!started_ || t < last_t_) {
      *this = ConnectionEnergyLedger{};
      started_ = true;
      first_t_ = t;
    } else if (t > last_t_) {
      const double h = 0.5 * (t - last_t_);
      work_on_cars_ += h * (last_.front + last_.rear + p.front + p.rear);
      work_on_frame_ += h * (last_.frame + p.frame);
      dissipated_ += h * (last_.dissipation() + p.dissipation());
      for (int j = 0; j < 2; ++j) stroke_rate_square_[j] += h * (last_rate_[j] + sq(L.damper[j].rate));
      diaphragm_energy_integral_ += h * (last_.diaphragm_energy + p.diaphragm_energy);
      ++steps_;
    }
    if (steps_ == 0) {  // (re)started or replaced at the first time: the run starts here
      initial_energy_ = p.stored_energy;
      max_energy_ = max_diaphragm_energy_ = 0.0;
      min_dissipation_ = {kInf, kInf};
    }
    for (int j = 0; j < 2; ++j) {
      min_dissipation_[j] = std::min(min_dissipation_[j], p.damper_dissipation[j]);
      last_rate_[j] = sq(L.damper[j].rate);
    }
    max_energy_ = std::max(max_energy_, p.stored_energy);
    max_diaphragm_energy_ = std::max(max_diaphragm_energy_, p.diaphragm_energy);
    last_ = p;
    last_t_ = t;
  }

  double duration() const { return last_t_ - first_t_; }
  long steps() const { return steps_; }
  double work_on_cars() const { return work_on_cars_; }    // J
  double work_on_frame() const { return work_on_frame_; }  // J, zero on tangent track
  double dissipated() const { return dissipated_; }        // J, ≥ 0
  double stored_change() const { return last_.stored_energy - initial_energy_; }  // J
  double max_stored_energy() const { return max_energy_; }                        // J
  double residual() const { return work_on_cars_ + work_on_frame_ + dissipated_ + stored_change(); }
  // |residual| over the energy scale ∫D + max E (0 when nothing moved).
  double relative_residual() const {
    const double scale = dissipated_ + max_energy_;
    return scale > 0.0 ? std::abs(residual()) / scale : 0.0;
  }
  // Smallest dissipation of each damper over the samples (W): ≥ 0 for a passive damper.
  double min_damper_dissipation(int side) const { return min_dissipation_[side]; }
  double rms_damper_stroke_rate(int side) const {  // m/s
    return duration() > 0.0 ? std::sqrt(stroke_rate_square_[side] / duration()) : 0.0;
  }
  double mean_dissipated_power() const { return duration() > 0.0 ? dissipated_ / duration() : 0.0; }
  double mean_diaphragm_energy() const {  // J
    return duration() > 0.0 ? diaphragm_energy_integral_ / duration() : last_.diaphragm_energy;
  }
  double max_diaphragm_energy() const { return max_diaphragm_energy_; }  // J

 private:
  static double sq(double x) { return x * x; }
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  bool started_ = false;
  double first_t_ = 0.0, last_t_ = 0.0;
  long steps_ = 0;
  ConnectionPower last_;
  std::array<double, 2> last_rate_{};  // squared damper rates of the last sample
  double work_on_cars_ = 0.0, work_on_frame_ = 0.0, dissipated_ = 0.0;
  double initial_energy_ = 0.0, max_energy_ = 0.0, max_diaphragm_energy_ = 0.0;
  std::array<double, 2> stroke_rate_square_{};
  double diaphragm_energy_integral_ = 0.0;
  std::array<double, 2> min_dissipation_{kInf, kInf};
};

}  // namespace ttdyn::coupling
