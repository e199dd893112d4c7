#include "model/vehicle/static_equilibrium.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <utility>

namespace ttdyn::vehicle {
namespace {

double largest(const std::vector<BodyResidual>& b, int* worst = nullptr) {
  double m = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i)
    if (b[i].relative >= m) {
      m = b[i].relative;
      if (worst) *worst = static_cast<int>(i);
    }
  return m;
}

// Groups of unknowns probed together: with a block structure, unknown number k of every block
// whose index is ≡ q (mod 2·reach + 1) — their residual footprints do not overlap — else one
// unknown per group.
std::vector<std::vector<Eigen::Index>> probe_groups(const StaticProblem& p) {
  std::vector<std::vector<Eigen::Index>> groups;
  const Eigen::Index m = static_cast<Eigen::Index>(p.unknowns.size());
  if (p.block.empty()) {
    for (Eigen::Index c = 0; c < m; ++c) groups.push_back({c});
    return groups;
  }
  const int period = 2 * p.reach + 1;
  std::map<int, int> count;  // unknowns seen so far per block
  std::map<std::pair<int, int>, std::size_t> group_of;  // (block mod period, k) → group
  for (Eigen::Index c = 0; c < m; ++c) {
    const int b = p.block[p.unknowns[c]];
    const auto key = std::make_pair(b % period, count[b]++);
    auto it = group_of.find(key);
    if (it == group_of.end()) {
      it = group_of.emplace(key, groups.size()).first;
      groups.emplace_back();
    }
    groups[it->second].push_back(c);
  }
  return groups;
}

// Central-difference Jacobian over the unknowns, by probe groups: row q takes the column of the
// group's unknown whose block is within reach of q's block (at most one by construction).
void jacobian(const StaticProblem& p, const NewtonOptions& opt,
              const std::vector<std::vector<Eigen::Index>>& groups, const Eigen::VectorXd& x,
              Eigen::MatrixXd& J) {
  const Eigen::Index m = static_cast<Eigen::Index>(p.unknowns.size());
  J.setZero(m, m);
  Eigen::VectorXd xp = x, rp(x.size()), rm(x.size());
  const double h = opt.probe;
  for (const auto& g : groups) {
    for (Eigen::Index c : g) xp[p.unknowns[c]] = x[p.unknowns[c]] + h;
    p.residual(xp, rp);
    for (Eigen::Index c : g) xp[p.unknowns[c]] = x[p.unknowns[c]] - h;
    p.residual(xp, rm);
    for (Eigen::Index c : g) xp[p.unknowns[c]] = x[p.unknowns[c]];
    for (Eigen::Index q = 0; q < m; ++q) {
      const Eigen::Index row = p.unknowns[q];
      for (Eigen::Index c : g) {
        if (!p.block.empty() && std::abs(p.block[row] - p.block[p.unknowns[c]]) > p.reach) continue;
        J(q, c) = (rp[row] - rm[row]) / (2.0 * h);
      }
    }
  }
}

}  // namespace

std::vector<BodyResidual> body_residuals(const StaticProblem& p, const Eigen::VectorXd& r) {
  std::vector<BodyResidual> out(p.bodies.size());
  for (std::size_t i = 0; i < p.bodies.size(); ++i) {
    const StaticBody& b = p.bodies[i];
    out[i].name = b.name;
    for (int d = 0; d < kDofPerBody; ++d) {
      if (!b.bounded[d]) continue;
      const double e = std::abs(r[b.first + d]);
      (d < 3 ? out[i].force : out[i].moment) = std::max(d < 3 ? out[i].force : out[i].moment, e);
    }
    out[i].relative = std::max(out[i].force, out[i].moment / 1.0) / b.weight;  // moments per 1 m
  }
  return out;
}

NewtonResult solve_static(const StaticProblem& p, const NewtonOptions& opt) {
  const Eigen::Index m = static_cast<Eigen::Index>(p.unknowns.size());
  const auto groups = probe_groups(p);
  NewtonResult res;
  res.bound = opt.relative_bound;
  res.x = p.start;
  res.r.resize(p.start.size());
  p.residual(res.x, res.r);
  res.bodies = body_residuals(p, res.r);
  res.max_relative = largest(res.bodies, &res.worst_body);
  Eigen::MatrixXd J;
  Eigen::VectorXd rf(m);
  double previous = std::numeric_limits<double>::infinity();
  for (res.iterations = 0;; ++res.iterations) {
    const double now = res.max_relative;
    if (now <= opt.relative_bound * opt.floor_fraction) break;
    if (now <= opt.relative_bound && now > 0.1 * previous) break;  // the residual floor
    // A start already within the bound is a solution (a train whose cars stand at their own
    // static states with unloaded connections, rails that moved by round-off): steps from there
    // would only chase round-off.
    if (res.iterations == 0 && now <= opt.relative_bound) break;
    if (res.iterations == opt.max_iterations) break;
    previous = now;
    jacobian(p, opt, groups, res.x, J);
    for (Eigen::Index q = 0; q < m; ++q) rf[q] = res.r[p.unknowns[q]];
    const Eigen::VectorXd dx = J.fullPivLu().solve(-rf);
    const Eigen::VectorXd x_old = res.x;
    double lambda = 1.0;
    for (int half = 0; half <= opt.max_step_halvings; ++half, lambda *= 0.5) {
      res.x = x_old;
      for (Eigen::Index c = 0; c < m; ++c) res.x[p.unknowns[c]] += lambda * dx[c];
      p.residual(res.x, res.r);
      res.bodies = body_residuals(p, res.r);
      res.max_relative = largest(res.bodies, &res.worst_body);
      if (res.max_relative < now) break;
    }
  }
  res.converged = res.max_relative <= opt.relative_bound;
  return res;
}

std::string residual_report(const std::vector<BodyResidual>& bodies, double bound, int max_bodies) {
  std::vector<const BodyResidual*> order;
  for (const auto& b : bodies) order.push_back(&b);
  std::stable_sort(order.begin(), order.end(),
                   [](const BodyResidual* a, const BodyResidual* b) { return a->relative > b->relative; });
  char buf[256];
  std::string s;
  if (order.empty()) return "no bodies";
  const BodyResidual& w = *order.front();
  std::snprintf(buf, sizeof buf,
                "largest residual %.3e of a body's weight (bound %.3e) on %s: force %.3e N, "
                "moment %.3e N·m",
                w.relative, bound, w.name.c_str(), w.force, w.moment);
  s = buf;
  int shown = 0, above = 0;
  for (const BodyResidual* b : order) {
    if (b->relative <= bound) break;
    ++above;
    if (shown == max_bodies) continue;
    std::snprintf(buf, sizeof buf, "%s %s %.3e N, %.3e N·m (%.3e of its weight)",
                  shown ? ";" : "; bodies above the bound:", b->name.c_str(), b->force,
                  b->moment, b->relative);
    s += buf;
    ++shown;
  }
  if (above > shown) s += "; and " + std::to_string(above - shown) + " more bodies above the bound";
  return s;
}

StaticNotConverged::StaticNotConverged(const std::string& context, NewtonResult result)
    : std::runtime_error(context + " did not reach the residual bound after " +
                         std::to_string(result.iterations) + " Newton iterations: " +
                         residual_report(result.bodies, result.bound)),
      result_(std::move(result)) {}

void add_car(const Car& car, Eigen::Index offset, const std::string& prefix, int block,
             StaticProblem& p) {
  const double g = car.parameters().gravity;
  for (Eigen::Index j = 0; j < car.size(); ++j) {
    const bool body_dof = j < Car::kBodyDofs;
    const int b = static_cast<int>(j / kDofPerBody), d = static_cast<int>(j % kDofPerBody);
    const bool neutral = body_dof && ((b == Car::kCarBody && d == kX) ||
                                      (car.bodies()[b].spins && d == kPitch));
    if (!neutral) p.unknowns.push_back(offset + j);
  }
  for (int b = 0; b < Car::kBodies; ++b) {
    StaticBody sb;
    sb.name = prefix + car.bodies()[b].name;
    sb.first = offset + Car::dof(b, 0);
    sb.weight = car.bodies()[b].inertia.mass * g;
    sb.bounded.fill(true);
    if (b == Car::kCarBody) sb.bounded[kX] = false;
    if (car.bodies()[b].spins) sb.bounded[kPitch] = false;
    p.bodies.push_back(sb);
  }
  if (block >= 0) {
    if (p.block.size() < static_cast<std::size_t>(offset + car.size()))
      p.block.resize(static_cast<std::size_t>(offset + car.size()), -1);
    for (Eigen::Index j = 0; j < car.size(); ++j) p.block[offset + j] = block;
  }
}

StaticResult summarize_car(const Car& car, const Eigen::VectorXd& x, const Eigen::VectorXd& r,
                           double bound) {
  StaticProblem p;
  add_car(car, 0, "", -1, p);
  StaticResult res;
  res.x = x;
  res.bound = bound;
  res.bodies = body_residuals(p, r);
  for (const auto& b : res.bodies) {
    res.max_force_residual = std::max(res.max_force_residual, b.force);
    res.max_moment_residual = std::max(res.max_moment_residual, b.moment);
    res.max_relative_residual = std::max(res.max_relative_residual, b.relative);
  }
  res.converged = res.max_relative_residual <= bound;
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 2; ++j) {
      res.wheel_loads[k][j] = car.contact(k).wheel[j].P;
      res.wheel_load_sum += res.wheel_loads[k][j];
    }
  res.total_weight = car.weight();
  for (int i = 0; i < Car::kBodies; ++i) res.longitudinal_residual += r[Car::dof(i, kX)];
  for (int k = 0; k < 4; ++k)
    res.max_spin_residual =
        std::max(res.max_spin_residual, std::abs(r[Car::dof(Car::wheelset(k), kPitch)]));
  return res;
}

StaticResult solve_static_equilibrium(Car& car, const StaticOptions& opt) {
  const Eigen::Index n = car.size();
  StaticProblem p;
  p.start = opt.start.size() == n ? opt.start : Eigen::VectorXd::Zero(n);
  add_car(car, 0, "", -1, p);
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd a(n);
  p.residual = [&](const Eigen::VectorXd& xs, Eigen::VectorXd& out) {
    car.accelerations(opt.t, xs, v, a, opt.rails);
    out = car.inertia().cwiseProduct(a);
  };
  NewtonResult nr = solve_static(p, opt.newton);
  if (!nr.converged) throw StaticNotConverged("static equilibrium of the car", std::move(nr));
  // The last evaluation was at the accepted iterate: the contact outputs belong to it.
  StaticResult res = summarize_car(car, nr.x, nr.r, opt.newton.relative_bound);
  res.iterations = nr.iterations;
  return res;
}

}  // namespace ttdyn::vehicle
