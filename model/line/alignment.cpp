#include "model/line/alignment.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ttdyn::line {
namespace {

// Ramp r(u), its integral ∫0^u r, and derivatives dr/du, d²r/du².
struct Ramp {
  double r, integral, dr, d2r;
};
Ramp ramp_at(RampShape shape, double u) {
  if (shape == RampShape::linear) return {u, 0.5 * u * u, 1.0, 0.0};
  const double c = std::cos(M_PI * u), sn = std::sin(M_PI * u);
  return {0.5 * (1.0 - c), 0.5 * (u - sn / M_PI), 0.5 * M_PI * sn, 0.5 * M_PI * M_PI * c};
}

std::string where(std::size_t i, const char* field) {
  return "alignment segment " + std::to_string(i) + ": " + field;
}

}  // namespace

Alignment::Alignment(std::vector<AlignmentSegment> segs, RampShape ramp, double start_s)
    : ramp_(ramp), start_s_(start_s) {
  const std::size_t n = segs.size();
  // End values (curvature, signed cant) of the constant segments.
  std::vector<double> kc(n, 0.0), hc(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& g = segs[i];
    if (!(g.length > 0.0) || !std::isfinite(g.length))
      throw std::invalid_argument(where(i, "length") + " must be > 0");
    if (g.kind == SegmentKind::circle) {
      if (!(g.radius > 0.0)) throw std::invalid_argument(where(i, "radius") + " must be > 0");
      if (!(g.cant >= 0.0) || g.cant >= kCantBase)
        throw std::invalid_argument(where(i, "cant") + " must be in [0, 1.5) m");
      const double sign = g.hand == CurveHand::right ? 1.0 : -1.0;
      kc[i] = sign / g.radius;
      hc[i] = sign * g.cant;
    }
  }
  double s = start_s, heading = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& g = segs[i];
    Piece p{s, g.length, kc[i], kc[i], hc[i], hc[i], false, heading};
    if (g.kind == SegmentKind::transition) {
      const bool prev_ok = i > 0 && segs[i - 1].kind != SegmentKind::transition;
      const bool next_ok = i + 1 < n && segs[i + 1].kind != SegmentKind::transition;
      if (!prev_ok || !next_ok)
        throw std::invalid_argument(where(i, "kind") +
                                    ": a transition needs a tangent or circle on both sides");
      p.k0 = kc[i - 1];
      p.k1 = kc[i + 1];
      p.h0 = hc[i - 1];
      p.h1 = hc[i + 1];
      p.ramp = true;
    }
    pieces_.push_back(p);
    // Heading at the piece end: ∫κ = k0·L + (k1 − k0)·L·∫0^1 r.
    const double r_int = p.ramp ? ramp_at(ramp_, 1.0).integral : 0.0;
    heading += p.k0 * p.length + (p.k1 - p.k0) * p.length * r_int;
    s += g.length;
  }
}

double Alignment::end() const {
  return pieces_.empty() ? start_s_ : pieces_.back().s0 + pieces_.back().length;
}

AlignmentState Alignment::at(double s) const {
  AlignmentState st;
  if (pieces_.empty()) return st;
  // Find the piece (linear scan is fine: lines have a handful of segments).
  const Piece* p = &pieces_.front();
  for (const auto& q : pieces_)
    if (s >= q.s0) p = &q;
  double h, dh = 0.0, d2h = 0.0;
  if (s < p->s0) {  // before the line: continue with the start values
    st.curvature = p->k0;
    st.heading = p->k0 * (s - p->s0);
    h = p->h0;
  } else if (s > p->s0 + p->length) {  // after the line: continue with the end values
    const Piece& last = pieces_.back();
    const double r_int = last.ramp ? ramp_at(ramp_, 1.0).integral : 0.0;
    st.curvature = last.k1;
    st.heading = last.heading0 + last.k0 * last.length +
                 (last.k1 - last.k0) * last.length * r_int + last.k1 * (s - last.s0 - last.length);
    h = last.h1;
  } else {
    const double ds = s - p->s0;
    if (p->ramp) {
      const double L = p->length, u = ds / L;
      const Ramp r = ramp_at(ramp_, u);
      st.curvature = p->k0 + (p->k1 - p->k0) * r.r;
      st.dcurvature_ds = (p->k1 - p->k0) * r.dr / L;
      st.heading = p->heading0 + p->k0 * ds + (p->k1 - p->k0) * L * r.integral;
      h = p->h0 + (p->h1 - p->h0) * r.r;
      dh = (p->h1 - p->h0) * r.dr / L;
      d2h = (p->h1 - p->h0) * r.d2r / (L * L);
    } else {
      st.curvature = p->k0;
      st.heading = p->heading0 + p->k0 * ds;
      h = p->h0;
    }
  }
  // φ = asin(S), S = h/1.5: φ' = S'/√(1−S²), φ'' = S''/√(1−S²) + S·S'²/(1−S²)^{3/2}.
  const double S = h / kCantBase, dS = dh / kCantBase, d2S = d2h / kCantBase;
  const double c2 = 1.0 - S * S, c = std::sqrt(c2);
  st.cant_angle = std::asin(S);
  st.dcant_ds = dS / c;
  st.d2cant_ds2 = d2S / c + S * dS * dS / (c2 * c);
  return st;
}

RelativeFrame Alignment::relative(double s_from, double s_to) const {
  RelativeFrame r;
  const AlignmentState a = at(s_from), b = at(s_to);
  r.yaw = b.heading - a.heading;
  r.roll = b.cant_angle - a.cant_angle;
  // Origin of s_to in the s_from frame: ∫ (cos, sin)(ψ_t(σ) − ψ_t(s_from)) dσ, Simpson's rule
  // with 64 panels (the heading is smooth within a few metres; used outside the time loop).
  const int n = 64;
  const double h = (s_to - s_from) / n;
  double sx = 0.0, sy = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    const double d = heading(s_from + i * h) - a.heading;
    sx += w * std::cos(d);
    sy += w * std::sin(d);
  }
  r.dx = sx * h / 3.0;
  r.dy = sy * h / 3.0;
  return r;
}

double Alignment::linear_cant_slope(const Piece& p) const {
  if (!p.ramp || ramp_ != RampShape::linear) return 0.0;
  return (p.h1 - p.h0) / p.length;
}

double Alignment::cant_rate_jumps(double s0, double s1) const {
  if (ramp_ != RampShape::linear) return 0.0;
  double jump = 0.0;
  for (const auto& p : pieces_) {
    if (!p.ramp) continue;
    const double a = p.s0, b = p.s0 + p.length;
    // dφ/ds ≈ dh/ds / (1.5·cos φ) jumps from 0 to the ramp slope at a and back at b.
    const double ca = std::sqrt(1.0 - (p.h0 / kCantBase) * (p.h0 / kCantBase));
    const double cb = std::sqrt(1.0 - (p.h1 / kCantBase) * (p.h1 / kCantBase));
    if (a > s0 && a <= s1) jump += linear_cant_slope(p) / (kCantBase * ca);
    if (b > s0 && b <= s1) jump -= linear_cant_slope(p) / (kCantBase * cb);
  }
  return jump;
}

}  // namespace ttdyn::line
