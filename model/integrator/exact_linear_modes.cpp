#include "model/integrator/exact_linear_modes.hpp"

#include <stdexcept>

namespace ttdyn::integrator {

ExactLinearModes::ExactLinearModes(double dt, LoadOverStep load) : dt_(dt), load_(load) {
  if (!(dt > 0.0)) throw std::invalid_argument("exact modes: time step dt must be > 0");
}

void ExactLinearModes::add_pair(Index iq, Index iw, double a, double b, double c) {
  Pair p{iq, iw, a, c, undamped_pair_step(a, b, c, dt_)};
  pairs_.push_back(p);
}

void ExactLinearModes::add_scalar(Index i, double k) {
  Scalar s{i, k, scalar_oscillator_step(k, 0.0, dt_)};
  scalars_.push_back(s);
}

void ExactLinearModes::propagate(const Vec& x, const Vec& v, const Vec& a, bool first) {
  const bool ramp = load_ == LoadOverStep::linear && !first;
  for (Pair& p : pairs_) {
    const double q = x[p.iq], w = x[p.iw], qd = v[p.iq], wd = v[p.iw];
    const double f = a[p.iq] + p.a * q - p.c * w;
    const double r = ramp ? f - p.f_prev : 0.0;
    p.f_prev = f;
    const PairStep& s = p.step;
    p.q1 = s.xx[0] * q + s.xx[1] * w + s.xv[0] * qd + s.xv[1] * wd + s.xf[0] * f + s.xr[0] * r;
    p.w1 = s.xx[2] * q + s.xx[3] * w + s.xv[2] * qd + s.xv[3] * wd + s.xf[1] * f + s.xr[1] * r;
    p.qd1 = s.vx[0] * q + s.vx[1] * w + s.vv[0] * qd + s.vv[1] * wd + s.vf[0] * f + s.vr[0] * r;
    p.wd1 = s.vx[2] * q + s.vx[3] * w + s.vv[2] * qd + s.vv[3] * wd + s.vf[1] * f + s.vr[1] * r;
  }
  for (Scalar& m : scalars_) {
    const double x0 = x[m.i], v0 = v[m.i];
    const double f = a[m.i] + m.k * x0;
    const double r = ramp ? f - m.f_prev : 0.0;
    m.f_prev = f;
    const OscillatorStep& s = m.step;
    m.x1 = s.xx * x0 + s.xv * v0 + s.xf * f + s.xr * r;
    m.v1 = s.vx * x0 + s.vv * v0 + s.vf * f + s.vr * r;
  }
}

void ExactLinearModes::scatter(Vec& x, Vec& v) const {
  for (const Pair& p : pairs_) {
    x[p.iq] = p.q1;
    x[p.iw] = p.w1;
    v[p.iq] = p.qd1;
    v[p.iw] = p.wd1;
  }
  for (const Scalar& m : scalars_) {
    x[m.i] = m.x1;
    v[m.i] = m.v1;
  }
}

}  // namespace ttdyn::integrator
