#include "model/track/flexible_track.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ttdyn::track {
namespace {

Vec wavenumbers(int modes, double length) {
  Vec l(modes);
  for (int k = 1; k <= modes; ++k) l[k - 1] = k * M_PI / length;
  return l;
}

}  // namespace

FlexibleTrack::FlexibleTrack(const TrackParameters& p, const TrackDiscretization& d,
                             FlexibleTrackOptions options)
    : p_(p), d_(d), opt_(options) {
  p_.validate();
  d_.validate(p_);
  if (!(opt_.speed >= 0.0) || !std::isfinite(opt_.speed))
    throw std::invalid_argument("track.speed: must be finite and >= 0");
  if (!(opt_.initial_offset >= 0.0) || !(opt_.initial_offset < p_.sleeper.spacing))
    throw std::invalid_argument("track.initial_offset: must lie in [0, sleeper spacing)");
  n_ = d_.sleeper_count(p_);
  my_ = d_.modes_lateral;
  mz_ = d_.modes_vertical;
  mt_ = d_.modes_torsion;
  ns_ = d_.sleeper_modes;
  const double L = n_ * p_.sleeper.spacing;  // exactly a whole number of spacings
  const auto& r = p_.rail;
  // docs/model.md §14, Eq. (10): the lateral w-equation uses I_rz (lateral bending), not I_rx.
  lat_ = TimoshenkoModalFamily(r.E, r.G, r.rho, r.A, r.I_lateral, r.kappa_lateral, L, my_);
  ver_ = TimoshenkoModalFamily(r.E, r.G, r.rho, r.A, r.I_vertical, r.kappa_vertical, L, mz_);
  tor_ = TorsionModalFamily(r.G, r.K_torsion, r.rho, r.I_polar, L, mt_);
  mmax_ = std::max({my_, mz_, mt_});
  lambda_ = wavenumbers(mmax_, L);
  tr_ = ShiftedSineTransform(n_, mmax_, L);
  sm_ = SleeperModal(p_.sleeper, ns_);
  window_ = MovingWindow(n_, p_.sleeper.spacing, opt_.initial_offset, opt_.speed);
  last_wraps_ = window_.at(0.0).wraps;

  rail_size_ = 2 * my_ + 2 * mz_ + mt_;
  sleeper_base_ = 2 * rail_size_;
  slot_size_ = ns_ + 3;
  dofs_ = sleeper_base_ + Eigen::Index(n_) * slot_size_;

  // Rail seats at l_s/2 ∓ offset from the sleeper's left end.
  const double ls = p_.sleeper.length;
  const double y_seat[2] = {0.5 * ls - p_.sleeper.rail_seat_offset,
                            0.5 * ls + p_.sleeper.rail_seat_offset};
  for (int h = 0; h < 2; ++h) {
    seat_shape_[h].resize(ns_);
    for (int m = 0; m < ns_; ++m) seat_shape_[h][m] = sm_.shape(m, y_seat[h]);
  }
  // Uniform support under each half: K_b (per block) spread over l_s/2, i.e. k' = K_b/(l_s/2)
  // per metre; projecting ∫ k'(Σ Z_m q_m − Z_b)² dy/2 on the modes gives these matrices.
  const double kp = p_.ballast.K_sleeper / (0.5 * ls), cp = p_.ballast.C_sleeper / (0.5 * ls);
  kb_ss_ = kp * (sm_.half_gram(0) + sm_.half_gram(1));
  cb_ss_ = cp * (sm_.half_gram(0) + sm_.half_gram(1));
  for (int h = 0; h < 2; ++h) {
    kb_int_[h] = kp * sm_.half_integral(h);
    cb_int_[h] = cp * sm_.half_integral(h);
  }
  // Row-major sleeper matrices for the per-step kernel: the modal stiffness joins the ballast's.
  sleeper_k_.assign(std::size_t(ns_) * ns_, 0.0);
  sleeper_c_.assign(std::size_t(ns_) * ns_, 0.0);
  for (int i = 0; i < ns_; ++i)
    for (int j = 0; j < ns_; ++j) {
      sleeper_k_[i * ns_ + j] = kb_ss_(i, j) + (i == j ? sm_.stiffness()[i] : 0.0);
      sleeper_c_[i * ns_ + j] = cb_ss_(i, j);
    }
  k_shear_ = d_.ballast_shear ? p_.ballast.K_shear : 0.0;
  c_shear_ = d_.ballast_shear ? p_.ballast.C_shear : 0.0;

  mass_ = Vec::Ones(dofs_);
  for (int s = 0; s < n_; ++s) {
    mass_[slot_base(s) + ns_] = p_.sleeper.mass;
    mass_[slot_base(s) + ns_ + 1] = p_.ballast.block_mass;
    mass_[slot_base(s) + ns_ + 2] = p_.ballast.block_mass;
  }
  // A product per coordinate instead of a division (exact for the unit modal masses).
  inv_mass_ = mass_.cwiseInverse();

  for (int h = 0; h < 2; ++h) {
    for (auto* v : {&vz_[h], &vy_[h], &vt_[h], &rz_[h], &ry_[h], &rt_[h]}) v->assign(n_, 0.0);
    for (int fam = 0; fam < 3; ++fam) {
      coef_s_[fam][h].assign(mmax_, 0.0);
      coef_c_[fam][h].assign(mmax_, 0.0);
    }
    modal_f_[h].assign(mmax_, 0.0);
  }
  build_preconditioner();
}

void FlexibleTrack::set_load_points(const std::vector<LoadPoint>& points) {
  const double L = window_.length();
  for (const LoadPoint& p : points)
    if (!(p.xi >= 0.0 && p.xi <= L))
      throw std::invalid_argument("track load point: xi must lie in the window [0, l_r]");
  points_ = points;
  loads_.assign(points.size(), PointLoad{});
  // Room for one station per point, so that move_load_point can always give a point its own.
  const int n = static_cast<int>(points.size());
  basis_.reset(mmax_, n);
  station_of_.assign(points.size(), -1);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < j && station_of_[j] < 0; ++i)
      if (points[i].xi == points[j].xi) station_of_[j] = station_of_[i];
    if (station_of_[j] < 0) {
      station_of_[j] = basis_.stations();
      basis_.set_station(station_of_[j], points[j].xi, L);
    }
  }
  read_panel_.assign(std::size_t(mmax_) * StationSineBasis::kReadColumns, 0.0);
  read_out_.assign(std::size_t(n) * StationSineBasis::kReadColumns, 0.0);
  load_in_.assign(std::size_t(n) * StationSineBasis::kLoadColumns, 0.0);
  load_out_.assign(std::size_t(mmax_) * StationSineBasis::kLoadColumns, 0.0);
}

void FlexibleTrack::move_load_point(int j, double xi) {
  const double L = window_.length();
  if (!(xi >= 0.0 && xi <= L))
    throw std::invalid_argument("track load point: xi must lie in the window [0, l_r]");
  points_[j].xi = xi;
  // Every active station keeps at least one point, so a fresh one is within the capacity.
  int s = station_of_[j];
  for (std::size_t i = 0; i < points_.size(); ++i)
    if (static_cast<int>(i) != j && station_of_[i] == s) {
      s = basis_.stations();
      station_of_[j] = s;
      break;
    }
  basis_.set_station(s, xi, L);
}

namespace {
// Column of the reads' panel: family (0 lateral y, 1 vertical z, 2 torsion φ), rail, x or v.
constexpr int read_column(int family, int rail, int rate) { return 4 * family + 2 * rail + rate; }
// Column of the loads' panel: family as above, rail.
constexpr int load_column(int family, int rail) { return 2 * family + rail; }
}  // namespace

void FlexibleTrack::gather_read_panel(const ConstVecRef& x, const ConstVecRef& v) {
  double* panel = read_panel_.data();
  for (Rail r : {Rail::left, Rail::right}) {
    const int h = idx(r);
    const auto base = family_bases(r);
    const auto count = family_modes();
    for (int f = 0; f < 3; ++f)
      for (int k = 0; k < mmax_; ++k) {
        double* row = panel + std::size_t(k) * StationSineBasis::kReadColumns;
        row[read_column(f, h, 0)] = k < count[f] ? x[base[f] + k] : 0.0;
        row[read_column(f, h, 1)] = k < count[f] ? v[base[f] + k] : 0.0;
      }
  }
}

kinematics::Motion FlexibleTrack::rail_motion(int j, const ConstVecRef& x,
                                              const ConstVecRef& v) const {
  // The sums of StationSineBasis::read, over k ascending from 0 (the zero rows beyond a family's
  // modes add nothing), then the family's amplitude.
  const Rail r = points_[j].rail;
  const double* b = basis_.station(station_of_[j]);
  auto sum = [&](const ConstVecRef& q, Eigen::Index base, int modes) {
    double acc = 0.0;
    for (int k = 0; k < modes; ++k) acc += b[k] * q[base + k];
    return acc;
  };
  kinematics::Motion m;
  m.pose.y = lat_.shape_amplitude() * sum(x, lateral_q(r), my_);
  m.rate.y = lat_.shape_amplitude() * sum(v, lateral_q(r), my_);
  m.pose.z = ver_.shape_amplitude() * sum(x, vertical_q(r), mz_);
  m.rate.z = ver_.shape_amplitude() * sum(v, vertical_q(r), mz_);
  m.pose.roll = tor_.shape_amplitude() * sum(x, torsion_q(r), mt_);
  m.rate.roll = tor_.shape_amplitude() * sum(v, torsion_q(r), mt_);
  return m;
}

void FlexibleTrack::rail_motions(const ConstVecRef& x, const ConstVecRef& v,
                                 kinematics::Motion* out) {
  gather_read_panel(x, v);
  basis_.read(read_panel_.data(), read_out_.data());
  const auto amp = family_amplitudes();
  for (std::size_t j = 0; j < points_.size(); ++j) {
    const int h = idx(points_[j].rail);
    const double* o = read_out_.data() + std::size_t(station_of_[j]) * StationSineBasis::kReadColumns;
    kinematics::Motion& m = out[j];
    m = kinematics::Motion{};
    m.pose.y = amp[0] * o[read_column(0, h, 0)];
    m.rate.y = amp[0] * o[read_column(0, h, 1)];
    m.pose.z = amp[1] * o[read_column(1, h, 0)];
    m.rate.z = amp[1] * o[read_column(1, h, 1)];
    m.pose.roll = amp[2] * o[read_column(2, h, 0)];
    m.rate.roll = amp[2] * o[read_column(2, h, 1)];
  }
}

void FlexibleTrack::add_point_loads(VecRef f) {
  // Point loads on the rail modes (Eqs. (10)–(12), right-hand sides; docs/model.md §14: the
  // vertical equation takes the vertical force): amp·load per point, summed per station and rail.
  constexpr int kL = StationSineBasis::kLoadColumns;
  std::fill(load_in_.begin(), load_in_.end(), 0.0);
  const auto amp = family_amplitudes();
  for (std::size_t j = 0; j < points_.size(); ++j) {
    const int h = idx(points_[j].rail);
    double* p = load_in_.data() + std::size_t(station_of_[j]) * kL;
    p[load_column(0, h)] += amp[0] * loads_[j].Fy;
    p[load_column(1, h)] += amp[1] * loads_[j].Fz;
    p[load_column(2, h)] += amp[2] * loads_[j].Mx;
  }
  basis_.scatter(load_in_.data(), load_out_.data());
  for (Rail r : {Rail::left, Rail::right}) {
    const int h = idx(r);
    const auto base = family_bases(r);
    const auto count = family_modes();
    for (int fam = 0; fam < 3; ++fam)
      for (int k = 0; k < count[fam]; ++k)
        f[base[fam] + k] += load_out_[std::size_t(k) * kL + load_column(fam, h)];
  }
}

Eigen::Matrix3d FlexibleTrack::point_inverse_mass(int j, int l) const {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  if (points_[j].rail != points_[l].rail) return m;
  // Rows (y, z, φ) as the PointLoad's (F_y, F_z, M_x) in the interface; families 0, 1, 2. The
  // mass-normalized shapes amp_f·b_k(ξ) from the stations' sine basis (std::sin at set-up).
  const auto amp = family_amplitudes();
  const auto count = family_modes();
  const double* bj = basis_.station(station_of_[j]);
  const double* bl = basis_.station(station_of_[l]);
  for (int f = 0; f < 3; ++f) {
    const Eigen::Map<const Vec> sj(bj, count[f]), sl(bl, count[f]);
    m(f, f) = (amp[f] * sj).dot(amp[f] * sl);
  }
  return m;
}

kinematics::Motion FlexibleTrack::rail_motion_at(Rail r, double xi, const ConstVecRef& x,
                                         const ConstVecRef& v) const {
  const double L = window_.length();
  kinematics::Motion m;
  for (int k = 1; k <= my_; ++k) {
    const double s = lat_.shape_amplitude() * std::sin(k * M_PI * xi / L);
    m.pose.y += s * x[lateral_q(r) + k - 1];
    m.rate.y += s * v[lateral_q(r) + k - 1];
  }
  for (int k = 1; k <= mz_; ++k) {
    const double s = ver_.shape_amplitude() * std::sin(k * M_PI * xi / L);
    m.pose.z += s * x[vertical_q(r) + k - 1];
    m.rate.z += s * v[vertical_q(r) + k - 1];
  }
  for (int k = 1; k <= mt_; ++k) {
    const double s = tor_.shape_amplitude() * std::sin(k * M_PI * xi / L);
    m.pose.roll += s * x[torsion_q(r) + k - 1];
    m.rate.roll += s * v[torsion_q(r) + k - 1];
  }
  return m;
}

void FlexibleTrack::synthesize_pad_fields(const ConstVecRef& x, const ConstVecRef& v, double speed,
                                          double offset) {
  // Every pad force is linear in the rail's deflection and rate at the seat, so the combinations
  // are formed on the modal coefficients (same sine basis for all three families) and only three
  // fields per rail are synthesized instead of six (z, ż, y, ẏ, φ, φ̇): three transforms per step
  // for both rails instead of six. Modes beyond a family's count have zero coefficients.
  const auto& fp = p_.fastener;
  const double kv = fp.K_vertical, cv = fp.C_vertical, kl = fp.K_lateral, cl = fp.C_lateral;
  const double e2 = fp.pad_half_spacing * fp.pad_half_spacing, lever = fp.lateral_lever;
  const double az = ver_.shape_amplitude(), ay = lat_.shape_amplitude(),
               at = tor_.shape_amplitude();
  for (Rail r : {Rail::left, Rail::right}) {
    const int h = idx(r);
    const double* qz = x.data() + vertical_q(r);
    const double* qzd = v.data() + vertical_q(r);
    const double* qy = x.data() + lateral_q(r);
    const double* qyd = v.data() + lateral_q(r);
    const double* qt = x.data() + torsion_q(r);
    const double* qtd = v.data() + torsion_q(r);
    double* sz = coef_s_[0][h].data();
    double* cz = coef_c_[0][h].data();
    double* sy = coef_s_[1][h].data();
    double* cy = coef_c_[1][h].data();
    double* st = coef_s_[2][h].data();
    double* ct = coef_c_[2][h].data();
    for (int k = 0; k < mmax_; ++k) {
      // Mode k's deflection and rate amplitudes at the seat (rate without the convective part).
      const double z = k < mz_ ? az * qz[k] : 0.0, zd = k < mz_ ? az * qzd[k] : 0.0;
      const double y = k < my_ ? ay * qy[k] : 0.0, yd = k < my_ ? ay * qyd[k] : 0.0;
      const double p = k < mt_ ? at * qt[k] : 0.0, pd = k < mt_ ? at * qtd[k] : 0.0;
      // ∂w/∂t − v·∂w/∂ξ with ∂/∂ξ sin(λξ) = λ·cos(λξ) (docs/model.md §6: the convective part is kept).
      const double conv = -speed * lambda_[k];
      const double stretch = y - lever * p, stretch_d = yd - lever * pd;  // y − h·φ (docs/model.md §6)
      sz[k] = kv * z + cv * zd;
      cz[k] = cv * conv * z;
      sy[k] = kl * stretch + cl * stretch_d;
      cy[k] = cl * conv * stretch;
      st[k] = e2 * (kv * p + cv * pd);
      ct[k] = e2 * cv * conv * p;
    }
  }
  const bool moving = speed != 0.0;
  auto synth = [&](int fam, std::vector<double>* out) {
    tr_.synthesize_pair(coef_s_[fam][0].data(), moving ? coef_c_[fam][0].data() : nullptr,
                        coef_s_[fam][1].data(), moving ? coef_c_[fam][1].data() : nullptr, offset,
                        out[0].data(), out[1].data(), opt_.transform);
  };
  synth(0, vz_);
  synth(1, vy_);
  synth(2, vt_);
}

template <int NS>
void FlexibleTrack::sleeper_forces(const MovingWindow::Geometry& g, const ConstVecRef& x,
                                   const ConstVecRef& v, VecRef f) {
  // NS > 0: the mode count known at compile time (loops unrolled); NS = 0: ns_ at run time.
  const int ns = NS > 0 ? NS : ns_;
  const auto& fp = p_.fastener;
  const auto& bp = p_.ballast;
  const double lever = fp.lateral_lever;
  const double* K = sleeper_k_.data();  // row-major ns × ns, see the constructor
  const double* C = sleeper_c_.data();
  const double* seat[2] = {seat_shape_[0].data(), seat_shape_[1].data()};
  const double* kbi[2] = {kb_int_[0].data(), kb_int_[1].data()};
  const double* cbi[2] = {cb_int_[0].data(), cb_int_[1].data()};
  const double* X = x.data();
  const double* V = v.data();
  double* F = f.data();
  int s_next = window_.slot(g, 0), s_prev = -1;
  for (int n = 0; n < n_; ++n) {
    const int s = s_next;
    s_next = n < n_ - 1 ? window_.slot(g, n + 1) : -1;
    const Eigen::Index b = slot_base(s);
    const double* qs = X + b;
    const double* qsd = V + b;
    const double Ys = X[b + ns], Ysd = V[b + ns];
    const double Zb[2] = {X[b + ns + 1], X[b + ns + 2]};
    const double Zbd[2] = {V[b + ns + 1], V[b + ns + 2]};
    // Modal displacements and rates at the seats and the half-support integrals.
    double zs[2] = {0.0, 0.0}, zsd[2] = {0.0, 0.0}, ks[2] = {0.0, 0.0}, cs[2] = {0.0, 0.0};
    for (int j = 0; j < ns; ++j)
      for (int h = 0; h < 2; ++h) {
        zs[h] += seat[h][j] * qs[j];
        zsd[h] += seat[h][j] * qsd[j];
        ks[h] += kbi[h][j] * qs[j];
        cs[h] += cbi[h][j] * qsd[j];
      }
    double Rz[2];
    double fY = -p_.sleeper.K_lateral_ballast * Ys - p_.sleeper.C_lateral_ballast * Ysd;
    for (int h = 0; h < 2; ++h) {
      // Fastener, vertical: the pair moves with the rail at the seat (vz_, the rail-side part
      // from synthesize_pad_fields), the sleeper at the seat.
      Rz[h] = vz_[h][n] - fp.K_vertical * zs[h] - fp.C_vertical * zsd[h];
      // The pair at ±e restrains roll: moment K_pv·e²·φ + C_pv·e²·φ̇ (two springs of K_pv/2).
      const double Mpair = vt_[h][n];
      // Fastener, lateral, h below the torsion centre: stretch y − h·φ − Y_s (docs/model.md §6).
      const double Fy = vy_[h][n] - fp.K_lateral * Ys - fp.C_lateral * Ysd;
      fY += Fy;
      rz_[h][n] = -Rz[h];
      ry_[h][n] = -Fy;
      rt_[h][n] = -Mpair + lever * Fy;
    }
    // Sleeper modes: elastic modal stiffness and distributed ballast support (Eq. (16)), the
    // blocks under both halves and the two pads.
    for (int i = 0; i < ns; ++i) {
      double fi = 0.0;
      for (int j = 0; j < ns; ++j) fi -= K[i * ns + j] * qs[j] + C[i * ns + j] * qsd[j];
      for (int h = 0; h < 2; ++h) fi += kbi[h][i] * Zb[h] + cbi[h][i] * Zbd[h] + Rz[h] * seat[h][i];
      F[b + i] = fi;
    }
    F[b + ns] = fY;
    // Ballast blocks (Eqs. (19)–(20)): support from the sleeper half, subgrade, shear to the
    // neighbours along the track (a fixed block beyond each window end) and across.
    for (int h = 0; h < 2; ++h) {
      double fb = ks[h] - bp.K_sleeper * Zb[h] + cs[h] - bp.C_sleeper * Zbd[h];
      fb -= bp.K_subgrade * Zb[h] + bp.C_subgrade * Zbd[h];
      const double zr = s_prev >= 0 ? X[slot_base(s_prev) + ns + 1 + h] : 0.0;
      const double zrd = s_prev >= 0 ? V[slot_base(s_prev) + ns + 1 + h] : 0.0;
      const double zf = s_next >= 0 ? X[slot_base(s_next) + ns + 1 + h] : 0.0;
      const double zfd = s_next >= 0 ? V[slot_base(s_next) + ns + 1 + h] : 0.0;
      fb -= k_shear_ * ((Zb[h] - zr) + (Zb[h] - zf) + (Zb[h] - Zb[1 - h]));
      fb -= c_shear_ * ((Zbd[h] - zrd) + (Zbd[h] - zfd) + (Zbd[h] - Zbd[1 - h]));
      F[b + ns + 1 + h] = fb;
    }
    s_prev = s;
  }
}

void FlexibleTrack::generalized_forces(double t, const ConstVecRef& x, const ConstVecRef& v,
                                       double speed, bool with_loads, VecRef f) {
  const MovingWindow::Geometry g = window_.at(t);
  // Rails: internal modal stiffness (unit modal mass). Bending: [[a, −c], [−c, b]] on (q, w).
  for (Rail r : {Rail::left, Rail::right}) {
    f.segment(lateral_q(r), my_) = -lat_.a_all().cwiseProduct(x.segment(lateral_q(r), my_)) +
                                   lat_.c_all().cwiseProduct(x.segment(lateral_w(r), my_));
    f.segment(lateral_w(r), my_) = lat_.c_all().cwiseProduct(x.segment(lateral_q(r), my_)) -
                                   lat_.b_all().cwiseProduct(x.segment(lateral_w(r), my_));
    f.segment(vertical_q(r), mz_) = -ver_.a_all().cwiseProduct(x.segment(vertical_q(r), mz_)) +
                                    ver_.c_all().cwiseProduct(x.segment(vertical_w(r), mz_));
    f.segment(vertical_w(r), mz_) = ver_.c_all().cwiseProduct(x.segment(vertical_q(r), mz_)) -
                                    ver_.b_all().cwiseProduct(x.segment(vertical_w(r), mz_));
    f.segment(torsion_q(r), mt_) = -tor_.stiffness_all().cwiseProduct(x.segment(torsion_q(r), mt_));
  }

  if (opt_.supported) {
    synthesize_pad_fields(x, v, speed, g.offset);
    // The six sleeper modes of the default discretization get an unrolled kernel.
    if (ns_ == 6) sleeper_forces<6>(g, x, v, f);
    else sleeper_forces<0>(g, x, v, f);
    // Pad reactions back onto the rail modes: the transposed transform.
    auto add = [&](std::vector<double>* rr, double amp, Eigen::Index iL, Eigen::Index iR, int m) {
      tr_.adjoint_pair(rr[0].data(), rr[1].data(), g.offset, modal_f_[0].data(), modal_f_[1].data(),
                      opt_.transform);
      for (int k = 0; k < m; ++k) {
        f[iL + k] += amp * modal_f_[0][k];
        f[iR + k] += amp * modal_f_[1][k];
      }
    };
    add(rz_, ver_.shape_amplitude(), vertical_q(Rail::left), vertical_q(Rail::right), mz_);
    add(ry_, lat_.shape_amplitude(), lateral_q(Rail::left), lateral_q(Rail::right), my_);
    add(rt_, tor_.shape_amplitude(), torsion_q(Rail::left), torsion_q(Rail::right), mt_);
  } else {
    // Rails alone: the sleeper coordinates are inert (they stay in their initial state).
    f.segment(sleeper_base_, dofs_ - sleeper_base_).setZero();
  }

  if (with_loads) add_point_loads(f);
}

void FlexibleTrack::accelerations(double t, const ConstVecRef& x, const ConstVecRef& v, VecRef a) {
  generalized_forces(t, x, v, opt_.speed, true, a);
  a.array() *= inv_mass_.array();
}

void FlexibleTrack::after_step(double t, VecRef x, VecRef v) {
  const long w = window_.at(t).wraps;
  while (last_wraps_ > w) {
    --last_wraps_;
    // The sleeper now at the front (index N−1) has just left the rear: static (zero) state.
    // (The integrator's stored A_n, A_{n−1} of that slot are not reset; they belong to a sleeper
    // under the hinged rear end, ≈ 0, and are overwritten after one step.)
    long head = (-last_wraps_) % n_;
    if (head < 0) head += n_;
    const int s = static_cast<int>((head + n_ - 1) % n_);
    x.segment(slot_base(s), slot_size_).setZero();
    v.segment(slot_base(s), slot_size_).setZero();
  }
}

namespace {
struct Candidate {
  double omega2;
  double zeta;
  std::string name;
};
}  // namespace

// Safe estimates of the highest mode of each part with its supports added (the pads act on a
// rail mode with K/(ρA·d) on average; ×2 covers the aliased modes k ≈ N, 2N, …).
// exact_rails (the modal-exact scheme): the rail modes' own stiffness is propagated exactly, so
// what bounds Δt on them is the pads' stiffness and damping, taken explicitly from the step.
static std::vector<Candidate> frequency_candidates(const FlexibleTrack& t, bool exact_rails = false) {
  const auto& p = t.parameters();
  const double d = p.sleeper.spacing;
  const double rhoA = p.rail.rho * p.rail.A, rhoI0 = p.rail.rho * p.rail.I_polar;
  std::vector<Candidate> c;
  auto bending = [&](const TimoshenkoModalFamily& fam, double Kpad, double Cpad, const char* what) {
    const int k = fam.modes();
    const double add = 2.0 * Kpad / (rhoA * d);
    const auto ev = symmetric_2x2_eigenvalues(fam.a(k) + add, fam.b(k), fam.c(k));
    const double w = std::sqrt(ev.high);
    std::ostringstream n;
    n << "rail " << what << " shear branch, k = " << k;
    c.push_back({ev.high, 2.0 * Cpad / (rhoA * d) / (2.0 * w), n.str()});
  };
  auto pads = [&](double Kpad, double Cpad, const char* what) {
    const double w2 = 2.0 * Kpad / (rhoA * d);
    std::ostringstream n;
    n << "rail pads on the " << what << " rail modes";
    c.push_back({w2, 2.0 * Cpad / (rhoA * d) / (2.0 * std::sqrt(w2)), n.str()});
  };
  const double e2 = p.fastener.pad_half_spacing * p.fastener.pad_half_spacing;
  const double h2 = p.fastener.lateral_lever * p.fastener.lateral_lever;
  const double kt = 2.0 * (p.fastener.K_vertical * e2 + p.fastener.K_lateral * h2) / (rhoI0 * d);
  const double ct = 2.0 * (p.fastener.C_vertical * e2 + p.fastener.C_lateral * h2) / (rhoI0 * d);
  auto pads_torsion = [&](double w2, double cz) {
    std::ostringstream n;
    n << "rail pads on the torsion rail modes";
    c.push_back({w2, cz / (2.0 * std::sqrt(w2)), n.str()});
  };
  if (exact_rails) {
    pads(p.fastener.K_lateral, p.fastener.C_lateral, "lateral");
    pads(p.fastener.K_vertical, p.fastener.C_vertical, "vertical");
    pads_torsion(kt, ct);
  } else {
    bending(t.lateral_bending(), p.fastener.K_lateral, p.fastener.C_lateral, "lateral");
    bending(t.vertical_bending(), p.fastener.K_vertical, p.fastener.C_vertical, "vertical");
    const int k = t.torsion().modes();
    const double w2 = t.torsion().stiffness(k) + kt;
    c.push_back({w2, ct / (2.0 * std::sqrt(w2)), "rail torsion, k = " + std::to_string(k)});
  }
  {
    const auto& sm = t.sleeper_modes();
    const int m = sm.modes() - 1;
    const double ls = p.sleeper.length;
    double seat2 = 0.0;
    for (double y : {0.5 * ls - p.sleeper.rail_seat_offset, 0.5 * ls + p.sleeper.rail_seat_offset})
      seat2 += sm.shape(m, y) * sm.shape(m, y);
    const double grams = sm.half_gram(0)(m, m) + sm.half_gram(1)(m, m);
    const double w2 = sm.stiffness()[m] + p.fastener.K_vertical * seat2 +
                      p.ballast.K_sleeper / (0.5 * ls) * grams;
    const double cz = p.fastener.C_vertical * seat2 + p.ballast.C_sleeper / (0.5 * ls) * grams;
    c.push_back({w2, cz / (2.0 * std::sqrt(w2)), "sleeper mode " + std::to_string(m + 1)});
  }
  {
    const auto& b = p.ballast;
    const double w2 = (b.K_sleeper + b.K_subgrade + 3.0 * b.K_shear) / b.block_mass;
    const double cz = (b.C_sleeper + b.C_subgrade + 3.0 * b.C_shear) / b.block_mass;
    c.push_back({w2, cz / (2.0 * std::sqrt(w2)), "ballast block"});
  }
  return c;
}

static const Candidate& top(const std::vector<Candidate>& c) {
  return *std::max_element(c.begin(), c.end(),
                           [](const Candidate& a, const Candidate& b) { return a.omega2 < b.omega2; });
}

double FlexibleTrack::highest_omega() const {
  return std::sqrt(top(frequency_candidates(*this)).omega2);
}
std::string FlexibleTrack::highest_mode_name() const { return top(frequency_candidates(*this)).name; }
double FlexibleTrack::highest_mode_damping_ratio() const {
  return opt_.supported ? top(frequency_candidates(*this)).zeta : 0.0;
}

}  // namespace ttdyn::track

namespace ttdyn::track {

void FlexibleTrack::add_exact_modes(integrator::ExactLinearModes& modes, Eigen::Index offset) const {
  for (Rail r : {Rail::left, Rail::right}) {
    for (int k = 1; k <= my_; ++k)
      modes.add_pair(offset + lateral_q(r) + k - 1, offset + lateral_w(r) + k - 1, lat_.a(k),
                     lat_.b(k), lat_.c(k));
    for (int k = 1; k <= mz_; ++k)
      modes.add_pair(offset + vertical_q(r) + k - 1, offset + vertical_w(r) + k - 1, ver_.a(k),
                     ver_.b(k), ver_.c(k));
    for (int k = 1; k <= mt_; ++k) modes.add_scalar(offset + torsion_q(r) + k - 1, tor_.stiffness(k));
  }
}

TrackModel::ModeBound FlexibleTrack::highest_explicit_mode_with_exact_rails() const {
  if (!opt_.supported) return {0.0, 0.0, "none (rails alone, stepped exactly)"};
  // A copy: top() returns a reference into the temporary list, which dies with this statement.
  const Candidate c = top(frequency_candidates(*this, true));
  return {std::sqrt(c.omega2), c.zeta, c.name};
}

TrackModel::ModeBound FlexibleTrack::highest_exact_loaded_mode() const {
  ModeBound top;
  auto consider = [&](double omega, const char* what, int k) {
    if (omega <= top.omega) return;
    std::ostringstream n;
    n << "rail " << what << ", k = " << k << " (" << omega / (2.0 * M_PI) << " Hz)";
    top = {omega, 0.0, n.str()};
  };
  consider(lat_.omega_shear(my_), "lateral shear branch", my_);
  consider(ver_.omega_shear(mz_), "vertical shear branch", mz_);
  consider(tor_.omega(mt_), "torsion", mt_);
  return top;
}

}  // namespace ttdyn::track
