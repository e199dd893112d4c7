#pragma once
// Zhai's explicit two-step integration ("new fast explicit integration", W. Zhai, Int. J. Numer.
// Meth. Engng 39 (1996) 4199–4214), docs/model.md §8:
//   X_{n+1} = X_n + V_n·Δt + (1/2 + ψ)·A_n·Δt² − ψ·A_{n−1}·Δt²
//   V_{n+1} = V_n + (1 + φ)·A_n·Δt − φ·A_{n−1}·Δt
// then A_{n+1} from the equations of motion at (t_{n+1}, X_{n+1}, V_{n+1}).
// ψ = φ = 1/2 by default (second order, no numerical damping); ψ = φ = 0 on the first step,
// where no A_{n−1} exists.
//
// The System concept: `void accelerations(double t, const Vec& x, const Vec& v, Vec& a)`, which
// fills a (already sized) and must not allocate. The integrator itself allocates only in its
// constructor.
#include <Eigen/Core>
#include <stdexcept>

#include "model/integrator/exact_linear_modes.hpp"

namespace ttdyn::integrator {

struct ZhaiParameters {
  double psi = 0.5;
  double phi = 0.5;
};

class ZhaiExplicit {
 public:
  using Vec = Eigen::VectorXd;

  ZhaiExplicit(Eigen::Index n, double dt, ZhaiParameters p = {})
      : dt_(dt), p_(p), x_(Vec::Zero(n)), v_(Vec::Zero(n)), a_(Vec::Zero(n)),
        a_prev_(Vec::Zero(n)) {
    if (!(dt > 0.0)) throw std::invalid_argument("integrator: time step dt must be > 0");
    if (p.psi < 0.0 || p.phi < 0.0)
      throw std::invalid_argument("integrator: Zhai parameters psi, phi must be >= 0");
  }

  // Sets the state at t0 and evaluates A_0.
  template <class System>
  void initialize(System& sys, double t0, const Vec& x0, const Vec& v0) {
    if (x0.size() != x_.size() || v0.size() != v_.size())
      throw std::invalid_argument("integrator: initial state has the wrong size");
    t_ = t0;
    x_ = x0;
    v_ = v0;
    sys.accelerations(t_, x_, v_, a_);
    a_prev_ = a_;
    steps_ = 0;
  }

  // Advances one step of dt. Allocation-free.
  template <class System>
  void step(System& sys) {
    const double psi = steps_ == 0 ? 0.0 : p_.psi;
    const double phi = steps_ == 0 ? 0.0 : p_.phi;
    const double dt2 = dt_ * dt_;
    if (exact_) exact_->propagate(x_, v_, a_, steps_ == 0);
    // X and V updates use A_n and A_{n-1}; evaluate in place without temporaries.
    x_.noalias() += dt_ * v_ + ((0.5 + psi) * dt2) * a_ - (psi * dt2) * a_prev_;
    v_.noalias() += ((1.0 + phi) * dt_) * a_ - (phi * dt_) * a_prev_;
    if (exact_) exact_->scatter(x_, v_);
    a_prev_.swap(a_);
    t_ += dt_;
    ++steps_;
    sys.accelerations(t_, x_, v_, a_);
  }

  // The modal-exact scheme (docs/model.md §8): these coordinates are propagated exactly under
  // their loads of the step instead of by the update above. nullptr (the default): Zhai's method
  // for every coordinate. `modes` must outlive the integrator and share its Δt.
  void set_exact_modes(ExactLinearModes* modes) {
    if (modes && modes->dt() != dt_)
      throw std::invalid_argument("integrator: the exact modes' dt differs from the step's");
    exact_ = modes;
  }

  double time() const { return t_; }
  double dt() const { return dt_; }
  long steps() const { return steps_; }
  const Vec& x() const { return x_; }
  const Vec& v() const { return v_; }
  const Vec& a() const { return a_; }
  // Direct state access for systems that re-initialise part of the state (e.g. sleepers
  // re-entering the moving window in their static state).
  Vec& x_mut() { return x_; }
  Vec& v_mut() { return v_; }

 private:
  double dt_;
  ZhaiParameters p_;
  Vec x_, v_, a_, a_prev_;
  double t_ = 0.0;
  long steps_ = 0;
  ExactLinearModes* exact_ = nullptr;
};

}  // namespace ttdyn::integrator
