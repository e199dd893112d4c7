#pragma once
// Static equilibrium by one damped Newton method, for a car, a train of cars or any system whose
// residual is r = inertia ⊙ a(x, v = 0) (forces in N, moments in N·m, and for Maxwell dampers
// the velocity mismatch of their internal state). The solver knows nothing of cars: the caller
// gives a start state, the unknowns, the residual as an evaluation hook, the bodies that set the
// bound, and (optionally) the block structure of the Jacobian (a train: car c's residual depends
// on cars c − 1 … c + 1 only, through the inter-car connections).
//
// Method: Newton with a central-difference Jacobian; each step is halved while it does not lower
// the largest relative residual (near a jump of the contact point — flange, two-point contact on
// an irregular rail — the full step can leave the region where the tangent holds). Scaling: every
// body's residual is measured relative to its weight M·g (moments per 1 m of lever), so the stop
// rule and the bound are in the same units for a 1.9 t wheelset and a 41 t car body.
// Stop: the largest relative residual is below bound·floor_fraction (round-off is ≈ 1e−15 of the
// weights), or it is below the bound and the last step no longer reduced it tenfold (the residual
// floor of the profile contact on moved rails, ≈ 2e−9 of the weights), or the start is already
// within the bound, or the iteration cap.
//
// The car's neutral DOFs (no static stiffness: the car body's longitudinal position and the
// wheelsets' spin angles) are held at their start values; their residuals are not in the bound
// but are reported: on a curve they are the curving resistance (net longitudinal force) and the
// spin torques that a constant-speed run assumes balanced by traction (paper: M_TB = 0).
#include <Eigen/Core>
#include <array>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/vehicle/car.hpp"

namespace ttdyn::vehicle {

struct NewtonOptions {
  double relative_bound = 1e-9;  // of every body's weight (moments per 1 m)
  int max_iterations = 30;
  // Iterate to this fraction of the bound when the residual keeps falling: then the bound holds
  // with margin and further steps would only chase round-off.
  double floor_fraction = 1e-3;
  // Central-difference probe, m / rad: well inside the linear range, far above round-off.
  double probe = 1e-7;
  int max_step_halvings = 12;  // λ down to 2.4e−4 before the step is taken as it is
};

// A body whose residual enters the bound: its six DOFs start at state index `first`.
struct StaticBody {
  std::string name;           // e.g. "car2 ws3"
  Eigen::Index first = 0;
  double weight = 0.0;        // M·g, N
  std::array<bool, kDofPerBody> bounded{};  // false for neutral DOFs
};

struct StaticProblem {
  Eigen::VectorXd start;               // full state; entries that are not unknowns stay there
  std::vector<Eigen::Index> unknowns;  // state indices solved for
  std::vector<StaticBody> bodies;
  // Evaluation hook: the residual r (same size as the state) at state x, velocities zero.
  std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& r)> residual;
  // Optional Jacobian structure: block[i] of every state index i; the residual rows of block b
  // depend only on unknowns of blocks b − reach … b + reach. Empty: dense (every unknown probed
  // on its own). With it, unknowns 2·reach + 1 blocks apart are probed together.
  std::vector<int> block;
  int reach = 0;
};

struct BodyResidual {
  std::string name;
  double force = 0.0;     // largest bounded force component, N
  double moment = 0.0;    // largest bounded moment component, N·m
  double relative = 0.0;  // largest of both over the weight (moments per 1 m)
};

struct NewtonResult {
  Eigen::VectorXd x;  // the last iterate
  Eigen::VectorXd r;  // its residual
  bool converged = false;
  int iterations = 0;
  double bound = 0.0;
  std::vector<BodyResidual> bodies;  // at x, in the problem's body order
  double max_relative = 0.0;         // over the bodies
  int worst_body = 0;
};

// Never throws for non-convergence: see `converged` (and StaticNotConverged below).
NewtonResult solve_static(const StaticProblem& problem, const NewtonOptions& opt);

// Per-body residuals of r (bounded DOFs only).
std::vector<BodyResidual> body_residuals(const StaticProblem& problem, const Eigen::VectorXd& r);

// "largest residual: <body> 1.234e+01 N (6.789e-04 of its weight); by body: …" — every body above
// the bound, worst first (at most `max_bodies`), each in N, N·m and as a fraction of its weight.
std::string residual_report(const std::vector<BodyResidual>& bodies, double bound,
                            int max_bodies = 12);

// Thrown by the solvers built on solve_static when the bound is not reached; what() carries the
// residual report, result() the figures.
class StaticNotConverged : public std::runtime_error {
 public:
  StaticNotConverged(const std::string& context, NewtonResult result);
  const NewtonResult& result() const { return result_; }

 private:
  NewtonResult result_;
};

// The car's unknowns and bodies, with its state starting at `offset` of a larger state and its
// bodies named "<prefix><body name>"; the residual hook is the caller's.
void add_car(const Car& car, Eigen::Index offset, const std::string& prefix, int block,
             StaticProblem& problem);

// ---- One car on its own (external loads as set; velocities zero; on the given rails) ----

struct StaticOptions {
  NewtonOptions newton{};
  double t = 0.0;                // time at which the car's track positions are taken
  Eigen::VectorXd start{};       // empty: the zero state
  CarRails rails = kStillRails;  // the rails under the wheelsets
};

struct StaticResult {
  Eigen::VectorXd x;        // static state (velocities zero)
  bool converged = false;
  int iterations = 0;
  double max_force_residual = 0.0;   // N, over bodies and axes
  double max_moment_residual = 0.0;  // N·m
  double max_relative_residual = 0.0;  // max over bodies of residual/(M·g) (moments per 1 m)
  double bound = 0.0;                  // the relative bound used
  std::vector<BodyResidual> bodies;    // per body
  std::array<std::array<double, 2>, 4> wheel_loads{};  // [wheelset][kLeft/kRight], N
  double wheel_load_sum = 0.0;
  double longitudinal_residual = 0.0;  // N, net x force on the car (curving resistance)
  double max_spin_residual = 0.0;      // N·m, largest torque about a wheelset axle
  double total_weight = 0.0;  // (Mc + 2Mb + 4Mw)·g
};

// The car's figures at state x with residual r (its last evaluation must have been at x).
StaticResult summarize_car(const Car& car, const Eigen::VectorXd& x, const Eigen::VectorXd& r,
                           double bound);

// Throws StaticNotConverged when Newton does not reach the bound.
StaticResult solve_static_equilibrium(Car& car, const StaticOptions& opt = {});

}  // namespace ttdyn::vehicle
