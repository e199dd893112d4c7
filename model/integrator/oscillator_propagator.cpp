#include "model/integrator/oscillator_propagator.hpp"

#include <cmath>
#include <stdexcept>

#include "model/integrator/symmetric_2x2.hpp"

namespace ttdyn::integrator {
namespace {

// The unit impulse response h(t) of x'' + c·x' + k·x (h(0) = 0, h'(0) = 1) at t = Δt, its rate,
// and its first and second integrals H1 = ∫h, H2 = ∫H1 from 0 to Δt. Every coefficient of a step
// follows from these four (scalar_oscillator_step).
struct Impulse {
  double h, hd, H1, H2;
};

// Below this |c|·Δt and √k·Δt the Taylor series of h is summed: the closed forms of H1 and H2
// below divide a difference of O(1) terms by k and would lose digits as (ω·Δt)² and (ω·Δt)³.
constexpr double kSeriesBound = 1.0;
// Terms of the series: at the bound the n-th term is below 1/n!, 1/30! ≈ 4e-33.
constexpr int kSeriesTerms = 30;

Impulse impulse_series(double k, double c, double dt) {
  // t_n = a_n·Δt^n with h = Σ a_n·t^n, a_0 = 0, a_1 = 1 and, from the equation,
  // a_{n+1} = −(c·n·a_n + k·a_{n−1})/((n+1)·n).
  double t_prev = 0.0, t_cur = dt;  // t_0, t_1
  Impulse r{0.0, 0.0, 0.0, 0.0};
  for (int n = 1; n < kSeriesTerms; ++n) {
    r.h += t_cur;
    r.hd += n * t_cur / dt;
    r.H1 += t_cur * dt / (n + 1);
    r.H2 += t_cur * dt * dt / ((n + 1.0) * (n + 2.0));
    const double t_next = -(c * dt * n * t_cur + k * dt * dt * t_prev) / (n * (n + 1.0));
    t_prev = t_cur;
    t_cur = t_next;
  }
  return r;
}

Impulse impulse_closed_form(double k, double c, double dt) {
  const double alpha = 0.5 * c, d = k - alpha * alpha;
  Impulse r{};
  if (d > 0.0) {
    const double wd = std::sqrt(d), e = std::exp(-alpha * dt);
    const double s = std::sin(wd * dt) / wd;
    r.h = e * s;
    r.hd = e * (std::cos(wd * dt) - alpha * s);
  } else if (d < 0.0) {
    // e^{−αt}·sinh(st) and e^{−αt}·cosh(st) as differences of decaying exponentials (s < α).
    const double s = std::sqrt(-d);
    const double ep = std::exp((s - alpha) * dt), em = std::exp(-(s + alpha) * dt);
    r.h = 0.5 * (ep - em) / s;
    r.hd = 0.5 * (ep + em) - alpha * r.h;
  } else {
    const double e = std::exp(-alpha * dt);
    r.h = dt * e;
    r.hd = e * (1.0 - alpha * dt);
  }
  // Integrating h'' + c·h' + k·h = 0 once and twice from 0 (h(0) = 0, h'(0) = 1).
  r.H1 = (1.0 - r.hd - c * r.h) / k;
  r.H2 = (dt - r.h - c * r.H1) / k;
  return r;
}

}  // namespace

OscillatorStep scalar_oscillator_step(double k, double c, double dt) {
  if (!(k > 0.0) || !std::isfinite(k) || !(c >= 0.0) || !std::isfinite(c) || !(dt > 0.0) ||
      !std::isfinite(dt))
    throw std::invalid_argument("oscillator step: needs k > 0, c >= 0, dt > 0 (finite)");
  const bool small = c * dt <= kSeriesBound && std::sqrt(k) * dt <= kSeriesBound;
  const Impulse g = small ? impulse_series(k, c, dt) : impulse_closed_form(k, c, dt);
  // x(t) = x0·(h' + c·h) + v0·h + ∫_0^t h(t − s)·f(s) ds (Duhamel).
  OscillatorStep s;
  s.xx = g.hd + c * g.h;
  s.xv = g.h;
  s.xf = g.H1;
  s.xr = g.H2 / dt;
  s.vx = -k * g.h;
  s.vv = g.hd;
  s.vf = g.h;
  s.vr = g.H1 / dt;
  return s;
}

PairStep undamped_pair_step(double a, double b, double c, double dt) {
  if (!(a > 0.0) || !(b > 0.0) || !std::isfinite(a) || !std::isfinite(b) || !std::isfinite(c))
    throw std::invalid_argument("pair step: needs a, b > 0 (finite)");
  const TwoByTwoEigen ev = symmetric_2x2_eigenvalues(a, b, c);
  if (!(ev.low > 0.0)) throw std::invalid_argument("pair step: stiffness not positive definite");
  // Eigenvector of [[a, −c], [−c, b]] for the low root: (b − λ1, c) or (c, a − λ1), whichever has
  // no cancellation (b − λ1 = (b − a)/2 + hypot((a − b)/2, c)); e2 ⟂ e1.
  const double e1q = b >= a ? b - ev.low : c, e1w = b >= a ? c : a - ev.low;
  const double n = std::hypot(e1q, e1w);
  const double C = e1q / n, S = e1w / n;
  const OscillatorStep s1 = scalar_oscillator_step(ev.low, 0.0, dt);
  const OscillatorStep s2 = scalar_oscillator_step(ev.high, 0.0, dt);
  // R·diag(d1, d2)·Rᵀ with R = [e1 e2] = [[C, −S], [S, C]], row-major.
  auto rotate = [&](double d1, double d2, double* m) {
    m[0] = C * C * d1 + S * S * d2;
    m[1] = m[2] = C * S * (d1 - d2);
    m[3] = S * S * d1 + C * C * d2;
  };
  // The load's column: R·diag(g1, g2)·Rᵀ·(1, 0).
  auto column = [&](double g1, double g2, double* col) {
    col[0] = C * C * g1 + S * S * g2;
    col[1] = C * S * (g1 - g2);
  };
  PairStep p;
  rotate(s1.xx, s2.xx, p.xx);
  rotate(s1.xv, s2.xv, p.xv);
  rotate(s1.vx, s2.vx, p.vx);
  rotate(s1.vv, s2.vv, p.vv);
  column(s1.xf, s2.xf, p.xf);
  column(s1.xr, s2.xr, p.xr);
  column(s1.vf, s2.vf, p.vf);
  column(s1.vr, s2.vr, p.vr);
  return p;
}

}  // namespace ttdyn::integrator
