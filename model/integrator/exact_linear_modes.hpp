#pragma once
// The coordinates of a state vector that are stepped exactly instead of by Zhai's explicit update
// (docs/model.md §8, run.scheme = "modal-exact"): linear oscillators of unit mass and constant
// stiffness — a rail mode's bending/shear pair, a torsion mode — whose other loads (the pads, the
// wheels) are taken from the step's equations of motion and held, or extrapolated linearly from
// the previous step, over the step (oscillator_propagator.hpp). Such a coordinate's load follows
// from its acceleration: f = a + K·x.
#include <Eigen/Core>
#include <vector>

#include "model/integrator/oscillator_propagator.hpp"

namespace ttdyn::integrator {

// How the load of an exact coordinate varies over the step t_n … t_n + Δt.
enum class LoadOverStep {
  held,    // f(t) = f_n: first order in the coupling
  linear,  // f(t) = f_n + (f_n − f_{n−1})·(t − t_n)/Δt: second order, like Zhai's ψ = φ = 1/2
};

class ExactLinearModes {
 public:
  using Vec = Eigen::VectorXd;
  using Index = Eigen::Index;

  explicit ExactLinearModes(double dt, LoadOverStep load = LoadOverStep::linear);

  // x_q, x_w: the pair's coordinates (stiffness [[a, −c], [−c, b]], loaded on q only).
  void add_pair(Index iq, Index iw, double a, double b, double c);
  // A scalar mode of stiffness k (undamped).
  void add_scalar(Index i, double k);

  double dt() const { return dt_; }
  LoadOverStep load_over_step() const { return load_; }
  std::size_t coordinates() const { return 2 * pairs_.size() + scalars_.size(); }

  // From the state (x, v) at t_n and its accelerations a: the exact coordinates' state at
  // t_n + Δt, kept until scatter(). first: no previous step (the load is then held). No allocation.
  void propagate(const Vec& x, const Vec& v, const Vec& a, bool first);
  // Writes the propagated coordinates into x, v (after the explicit update of the others).
  void scatter(Vec& x, Vec& v) const;

 private:
  struct Pair {
    Index iq, iw;
    double a, c;  // for the load f = a_q + a·q − c·w
    PairStep step;
    double f_prev = 0.0;
    double q1 = 0.0, w1 = 0.0, qd1 = 0.0, wd1 = 0.0;
  };
  struct Scalar {
    Index i;
    double k;
    OscillatorStep step;
    double f_prev = 0.0;
    double x1 = 0.0, v1 = 0.0;
  };
  double dt_;
  LoadOverStep load_;
  std::vector<Pair> pairs_;
  std::vector<Scalar> scalars_;
};

}  // namespace ttdyn::integrator
