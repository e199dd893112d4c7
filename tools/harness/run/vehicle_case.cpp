// Runner of case.kind = "vehicle" (issues 4, 5, 8): a formation of N cars (VTM: N = 1) through the
// profile contact on the rigid, equivalent or flexible track, one coupled system
// (model/system/coupled_train_track.hpp). The case is read into its configuration
// (vehicle_config.hpp), the model built from it (vehicle_setup.hpp), recorded through its channel
// table (vehicle_channels.hpp) and reported (vehicle_run_report.hpp).
#include "tools/harness/run/vehicle_case.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "model/integrator/zhai_explicit.hpp"
#include "model/system/channel_recorder.hpp"
#include "model/system/coupled_train_track.hpp"
#include "model/parallel/thread_count.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/run/case_kinds.hpp"
#include "tools/harness/run/post_processing.hpp"
#include "tools/harness/run/progress.hpp"
#include "tools/harness/run/vehicle_channels.hpp"
#include "tools/harness/run/vehicle_config.hpp"
#include "tools/harness/run/vehicle_run_report.hpp"

namespace ttdyn::harness {

std::unique_ptr<VehicleSetup> build_vehicle_model(const LoadedCase& c) {
  return build_vehicle_setup(read_vehicle_config(c));
}

system::CoupledStaticOptions static_options(const VehicleSetup& s) {
  (void)s;  // one static solution for every formation
  return {};
}

system::CoupledStaticResult solve_static(VehicleSetup& s, const LoadedCase& c) {
  try {
    return s.system->static_equilibrium(static_options(s));
  } catch (const std::runtime_error& e) {
    throw InputError(fmt::format("{}: static equilibrium not found: {}", c.path, e.what()));
  }
}

namespace {

system::CoupledStepLimit check_step(VehicleSetup& s, const LoadedCase& c, const Eigen::VectorXd& xs) {
  const auto lim = s.system->step_limit(xs, s.config.scheme);
  if (s.config.dt <= lim.dt_limit) return lim;  // a NaN limit refuses too
  const std::string msg = fmt::format("{}: dt = {} s {}", c.tree.where("run.dt"), s.config.dt,
                                      system::describe_step_limit_violation(lim));
  if (s.config.dt_guard_refuses) throw InputError(msg);
  std::cerr << "ttdyn: warning (run.dt_guard = \"warn\"): " << msg << "\n";
  return lim;
}

}  // namespace

VehicleStaticReport static_vehicle_case(const LoadedCase& c) {
  auto s = build_vehicle_model(c);
  parallel::set_thread_count(s->config.threads);
  const auto st = solve_static(*s, c);
  VehicleStaticReport r;
  r.moving_rails = s->config.track_option != track::TrackOption::rigid;
  r.coupled_iterations = st.iterations;
  r.max_connection_force = st.max_connection_force;
  r.max_connection_force_relative = st.max_connection_force_relative;
  r.bound = 0.0;
  for (std::size_t k = 0; k < st.cars.size(); ++k) {
    const auto& car = st.cars[k];
    r.wheel_loads.push_back(st.wheel_loads[k]);
    r.total_weight += car.total_weight;
    r.wheel_load_sum += car.wheel_load_sum;
    r.max_residual = std::max(r.max_residual, car.max_force_residual);
    if (car.max_relative_residual >= r.max_relative_residual) {
      r.max_relative_residual = car.max_relative_residual;
      r.iterations = car.iterations;
    }
    r.bound = std::max(r.bound, car.bound);
    if (r.moving_rails) {
      std::array<std::array<double, 2>, 4> z{};
      for (int w = 0; w < 4; ++w)
        for (int side = 0; side < 2; ++side) z[w][side] = st.rails[k][w][side].pose.z;
      r.rail_deflection.push_back(z);
    }
  }
  return r;
}

void validate_vehicle_case(const LoadedCase& c) {
  auto s = build_vehicle_model(c);
  parallel::set_thread_count(s->config.threads);
  const auto st = solve_static(*s, c);
  check_step(*s, c, st.x);
}

namespace {

// Each state's row, from the channel table to the recorder (which filters and decimates it) and
// to the metrics taken from every solver step.
struct RowSink {
  const VehicleChannels& channels;
  system::ChannelRecorder& rec;
  FullRateMetrics& full_rate;
  std::vector<double> row;

  void first(const integrator::ZhaiExplicit& integ, long planned_steps) {
    channels.fill(integ, row.data());
    rec.start(row.data(), planned_steps);
    full_rate.observe(0, row.data());
  }
  void next(const integrator::ZhaiExplicit& integ, long step) {
    channels.fill(integ, row.data());
    rec.push(row.data());
    full_rate.observe(step, row.data());
  }
};

// Steps 1 … steps. The run-away guard (issue 15 item 7) checks after every step: on a trip the
// loop stops at once, and the rows recorded so far are returned with the report (RunAwayError in
// run_vehicle_case). A signal, or probe_steps (a cost probe), stops it after the step's row.
// Returns the steps done.
long step_and_record(system::CoupledTrainTrack& sys, integrator::ZhaiExplicit& integ,
                     system::RunAwayGuard& guard, RowSink& sink, Progress& progress, long steps,
                     long probe_steps) {
  for (long n = 1; n <= steps; ++n) {
    const double t0 = integ.time();
    integ.step(sys);
    sys.after_step(t0, integ.time(), integ.x_mut(), integ.v_mut());
    if (guard.check(integ.time(), integ.x(), integ.v())) return n;
    sink.next(integ, n);
    if (progress.stop_requested(n) || n == probe_steps) return n;  // SIGINT/SIGTERM: keep the rows
  }
  return steps;
}

// The rows recorded up to a run-away, with the report: complete = false, stopped = the report.
[[noreturn]] void throw_run_away(const LoadedCase& c, const system::RunAwayGuard& guard, long done,
                                 long steps, RunOutput out) {
  out.info.complete = false;
  out.info.stopped = "run-away at " + guard.report().message();
  const auto& t_rows = out.series.channels.at(0).values;
  std::string msg = fmt::format("{}: {} (step {} of {}; the rows recorded up to t = {:.6g} s "
                                "are kept, marked complete = false)",
                                c.path, out.info.stopped, done, steps,
                                t_rows.empty() ? 0.0 : t_rows.back());
  throw RunAwayError(msg, std::move(out));
}

}  // namespace

RunOutput run_vehicle_case(const LoadedCase& c, const RunOptions& opt) {
  const auto t_setup = std::chrono::steady_clock::now();
  auto s = build_vehicle_model(c);
  const VehicleConfig& cfg = s->config;
  parallel::set_thread_count(cfg.threads);
  system::CoupledTrainTrack& sys = *s->system;
  const bool moving_rails = cfg.track_option != track::TrackOption::rigid;
  const auto st = solve_static(*s, c);
  const auto lim = check_step(*s, c, st.x);

  const long steps = std::lround(cfg.distance / cfg.speed / cfg.dt);
  const long every = std::max(1L, std::lround(1.0 / (cfg.rate * cfg.dt)));
  const VehicleChannels channels(*s->train, sys, moving_rails, cfg.floor_height,
                                 st.x.head(sys.train_size()));
  system::ChannelRecorder rec(every);
  channels.add_to(rec);
  FullRateMetrics full_rate(c.tree, rec.table());
  RowSink sink{channels, rec, full_rate, std::vector<double>(rec.channels())};

  integrator::ZhaiExplicit integ(sys.size(), cfg.dt);
  integrator::ExactLinearModes exact(cfg.dt);
  if (cfg.scheme == system::StepScheme::modal_exact) {
    sys.add_exact_modes(exact);
    integ.set_exact_modes(&exact);
  }
  s->wheel_rail->reset_conformal_clamps();  // count the run's evaluations, not the static solve's
  integ.initialize(sys, 0.0, st.x, Eigen::VectorXd::Zero(sys.size()));
  sink.first(integ, steps);
  Progress progress(c.id.c_str(), steps, cfg.speed * cfg.dt);
  system::RunAwayGuard guard(sys, cfg.runaway);
  const auto t_loop = std::chrono::steady_clock::now();
  const long done = step_and_record(sys, integ, guard, sink, progress, steps, opt.probe_steps);
  const auto t_end = std::chrono::steady_clock::now();
  progress.finish();

  RunOutput out;
  out.series = std::move(rec.table());
  out.full_rate_safety = full_rate.safety_maxima();
  out.info.decimation = rec.describe(cfg.dt);
  out.info.dt = cfg.dt;
  out.info.scheme = cfg.scheme == system::StepScheme::zhai ? "zhai" : "modal-exact";
  out.info.steps = done;
  out.info.planned_steps = steps;
  out.info.simulated_s = integ.time();
  out.info.dofs = static_cast<long>(sys.size());
  out.info.setup_s = std::chrono::duration<double>(t_loop - t_setup).count();
  out.info.loop_s = std::chrono::duration<double>(t_end - t_loop).count();
  if (opt.probe_steps > 0 && !guard.report().detected) return out;  // a cost probe only
  add_contact_diagnostics(*s->wheel_rail, out.info);
  add_connection_energy_diagnostics(*s->train, out.info);
  add_static_metrics(st, lim, *s->wheel_rail, s->train->cars(), moving_rails, out.metrics);
  if (guard.report().detected) throw_run_away(c, guard, done, steps, std::move(out));
  progress.throw_if_stopped(out);  // run.toml: complete = false, stopped = "SIGINT at t = … s"
  return out;
}

}  // namespace ttdyn::harness
