// Runner of case.kind = "vehicle" (issues 4, 5, 8): a formation of N cars (VTM: N = 1) through the
// profile contact on the rigid, equivalent or flexible track, one coupled system
// (model/system/coupled_train_track.hpp). The case is read into its configuration
// (vehicle_config.hpp) and the model built from it (vehicle_setup.hpp).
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
#include "model/system/threads.hpp"
#include "model/vehicle/car_channels.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/run/case_kinds.hpp"
#include "tools/harness/run/post_processing.hpp"
#include "tools/harness/run/progress.hpp"
#include "tools/harness/run/vehicle_config.hpp"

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
  const auto lim = s.system->step_limit(xs);
  if (s.dt <= lim.dt_limit) return lim;  // a NaN limit refuses too
  const std::string msg = fmt::format("{}: dt = {} s {}", c.tree.where("run.dt"), s.dt,
                                      system::describe_step_limit_violation(lim));
  if (s.dt_guard_refuses) throw InputError(msg);
  std::cerr << "ttdyn: warning (run.dt_guard = \"warn\"): " << msg << "\n";
  return lim;
}

}  // namespace

VehicleStaticReport static_vehicle_case(const LoadedCase& c) {
  auto s = build_vehicle_model(c);
  system::set_thread_count(s->threads);
  const auto st = solve_static(*s, c);
  VehicleStaticReport r;
  r.moving_rails = s->track_option != track::TrackOption::rigid;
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
        for (int side = 0; side < 2; ++side) z[w][side] = st.rails[k][w][side].z;
      r.rail_deflection.push_back(z);
    }
  }
  return r;
}

void validate_vehicle_case(const LoadedCase& c) {
  auto s = build_vehicle_model(c);
  system::set_thread_count(s->threads);
  const auto st = solve_static(*s, c);
  check_step(*s, c, st.x);
}

namespace {

// run.toml [diagnostics]: how many wheel evaluations had two or more contact patches, and how
// often the conformal-contact clamp of the Hertz curvatures acted
// (patch evaluations, each wheel's each patch at each evaluation of the equations), the smallest
// B/A met before the clamp and when; 0 and no ratio when it never acted.
void add_contact_diagnostics(const system::ProfileWheelsetContact& contact, RunInfo& info) {
  info.diagnostics.emplace_back("multi_patch_wheel_evaluations",
                                std::to_string(contact.multi_patch_evaluations()));
  const auto c = contact.conformal_clamps();
  info.diagnostics.emplace_back("conformal_clamp_patches", std::to_string(c.patches));
  if (c.patches == 0) return;
  info.diagnostics.emplace_back("conformal_clamp_min_curvature_ratio",
                                fmt::format("{:.6e}", c.min_curvature_ratio));
  info.diagnostics.emplace_back("conformal_clamp_worst_time", fmt::format("{:.6e}", c.worst_time));
}

// run.toml [diagnostics]: the energy balance of each inter-car connection k over the run
// (docs/model.md §5), from the train's ledgers (trapezoidal rule on the step evaluations): the
// work of its loads on the car bodies and on the frames' relative motion (curves), the energy its
// dampers dissipated, the change and the maximum of its stored elastic energy, the balance
// residual W_cars + W_frames + dissipated + ΔE (J, and over dissipated + max stored: the
// integrator's O(Δt²) error, ~1e−5 at Δt = 1e−4 s), the smallest damper dissipation (W, ≥ 0 for
// passive dampers), the dampers' rms stroke rates, the mean dissipated power and the diaphragm's
// mean and maximum stored energy.
void add_connection_energy_diagnostics(const system::Train& train, RunInfo& info) {
  auto add = [&info](int k, const char* key, double value) {
    info.diagnostics.emplace_back(fmt::format("connection{}_{}", k + 1, key),
                                  fmt::format("{:.6e}", value));
  };
  for (int k = 0; k < train.connections(); ++k) {
    const coupling::ConnectionEnergyLedger& e = train.connection_energy(k);
    add(k, "work_on_cars_J", e.work_on_cars());
    add(k, "work_on_frames_J", e.work_on_frame());
    add(k, "dissipated_J", e.dissipated());
    add(k, "stored_change_J", e.stored_change());
    add(k, "max_stored_J", e.max_stored_energy());
    add(k, "balance_residual_J", e.residual());
    add(k, "balance_relative_residual", e.relative_residual());
    add(k, "min_damper_dissipation_W",
        std::min(e.min_damper_dissipation(0), e.min_damper_dissipation(1)));
    add(k, "damper_L_rms_stroke_rate_m_per_s", e.rms_damper_stroke_rate(0));
    add(k, "damper_R_rms_stroke_rate_m_per_s", e.rms_damper_stroke_rate(1));
    add(k, "mean_dissipated_power_W", e.mean_dissipated_power());
    add(k, "diaphragm_mean_stored_J", e.mean_diaphragm_energy());
    add(k, "diaphragm_max_stored_J", e.max_diaphragm_energy());
  }
}

}  // namespace

RunOutput run_vehicle_case(const LoadedCase& c, const RunOptions& opt) {
  const auto t_setup = std::chrono::steady_clock::now();
  auto s = build_vehicle_model(c);
  system::set_thread_count(s->threads);
  system::Train& train = *s->train;
  system::CoupledTrainTrack& sys = *s->system;
  const int ncars = train.cars();
  const bool moving_rails = s->track_option != track::TrackOption::rigid;
  const auto st = solve_static(*s, c);
  const auto lim = check_step(*s, c, st.x);
  const Eigen::VectorXd xs_train = st.x.head(sys.train_size());

  const long steps = std::lround(s->distance / s->speed / s->dt);
  const long every = std::max(1L, std::lround(1.0 / (s->rate * s->dt)));
  // Channels: car1 … carN with the car's own names (docs/model.md §3), then the rail motion under every
  // wheelset (numbered over the train: car k's wheelset j is ws 4(k−1)+j), then the inter-car
  // connections k = 1 … N−1 (between car k and car k+1).
  std::vector<vehicle::CarChannels> channels;
  channels.reserve(static_cast<std::size_t>(ncars));
  for (int k = 0; k < ncars; ++k)
    channels.emplace_back(train.car(k), fmt::format("car{}", k + 1), s->floor_height);
  system::ChannelRecorder rec(every);
  rec.add("t", "s", system::Sampling::point);
  rec.add("s", "m", system::Sampling::point);
  for (const auto& ch : channels)
    for (const auto& spec : ch.specs())
      rec.add(spec.name, spec.unit, spec.count ? system::Sampling::point : system::Sampling::filtered);
  // Rail motion under each wheel (only with a moving track: the rigid cases keep their columns).
  if (moving_rails)
    for (int w = 0; w < sys.wheelsets(); ++w)
      for (int side = 0; side < 2; ++side) {
        const std::string p = fmt::format("track.ws{}.{}.", w + 1, side ? "R" : "L");
        rec.add(p + "rail_z", "m");
        rec.add(p + "rail_y", "m");
        rec.add(p + "rail_roll", "rad");
      }
  for (int k = 0; k < train.connections(); ++k) {
    const std::string p = fmt::format("coupler{}.", k + 1);
    rec.add(p + "F", "N");       // axial, > 0 tension
    rec.add(p + "dx", "m");      // elongation from the nominal length
    rec.add(fmt::format("damper{}.L.F", k + 1), "N");
    rec.add(fmt::format("damper{}.R.F", k + 1), "N");
    rec.add(fmt::format("diaphragm{}.Fy", k + 1), "N");  // on the front body, its frame
    rec.add(fmt::format("diaphragm{}.Fz", k + 1), "N");
  }
  std::vector<double> row(rec.channels());
  FullRateMetrics full_rate(c.tree, rec.table());

  integrator::ZhaiExplicit integ(sys.size(), s->dt);
  s->wheel_rail->reset_conformal_clamps();  // count the run's evaluations, not the static solve's
  integ.initialize(sys, 0.0, st.x, Eigen::VectorXd::Zero(sys.size()));
  auto fill_row = [&] {
    // Every step's row (the recorder filters and decimates it). The car's diagnostics (contact,
    // elements) belong to this state: the integrator's last evaluation was at exactly it.
    row[0] = integ.time();
    row[1] = train.car(0).body_track_position(vehicle::Car::kCarBody, integ.time());
    std::size_t col = 2;
    for (int k = 0; k < ncars; ++k) {
      const Eigen::Index o = train.offset(k), n = train.car(k).size();
      channels[k].values(train.car(k), integ.x().segment(o, n), integ.v().segment(o, n),
                         integ.a().segment(o, n), xs_train.segment(o, n), row.data() + col);
      col += channels[k].size();
    }
    if (moving_rails)
      for (int w = 0; w < sys.wheelsets(); ++w)
        for (int side = 0; side < 2; ++side) {
          const auto& r = sys.rail_at_wheel(w, side);
          row[col++] = r.z;
          row[col++] = r.y;
          row[col++] = r.phi;
        }
    for (int k = 0; k < train.connections(); ++k) {
      const auto& L = train.connection_loads(k);
      row[col++] = L.coupler.force;
      row[col++] = L.coupler.elongation;
      row[col++] = L.damper[0].force;
      row[col++] = L.damper[1].force;
      row[col++] = L.diaphragm.force[1];
      row[col++] = L.diaphragm.force[2];
    }
  };
  fill_row();
  rec.start(row.data(), steps);
  full_rate.observe(0, row.data());
  Progress progress(c.id.c_str(), steps, s->speed * s->dt);
  // Run-away guard (issue 15 item 7): after every step; on a trip the loop stops at once and the
  // rows recorded so far are returned with the report (RunAwayError below).
  system::RunAwayGuard guard(sys, s->runaway);
  long done = steps;
  const auto t_loop = std::chrono::steady_clock::now();
  for (long n = 1; n <= steps; ++n) {
    const double t0 = integ.time();
    integ.step(sys);
    sys.after_step(t0, integ.time(), integ.x_mut(), integ.v_mut());
    if (guard.check(integ.time(), integ.x(), integ.v())) {
      done = n;
      break;
    }
    fill_row();
    rec.push(row.data());
    full_rate.observe(n, row.data());
    if (progress.stop_requested(n) || n == opt.probe_steps) {  // SIGINT/SIGTERM: keep the rows
      done = n;
      break;
    }
  }
  rec.finish();
  const auto t_end = std::chrono::steady_clock::now();
  progress.finish();

  RunOutput out;
  out.series = std::move(rec.table());
  out.full_rate_safety = full_rate.safety_maxima();
  out.info.decimation = rec.describe(s->dt);
  out.info.dt = s->dt;
  out.info.steps = done;
  out.info.planned_steps = steps;
  out.info.simulated_s = integ.time();
  out.info.dofs = static_cast<long>(sys.size());
  out.info.setup_s = std::chrono::duration<double>(t_loop - t_setup).count();
  out.info.loop_s = std::chrono::duration<double>(t_end - t_loop).count();
  if (opt.probe_steps > 0 && !guard.report().detected) return out;  // a cost probe only
  add_contact_diagnostics(*s->wheel_rail, out.info);
  add_connection_energy_diagnostics(train, out.info);
  double load_sum = 0.0, weight = 0.0;
  for (const auto& car : st.cars) {
    load_sum += car.wheel_load_sum;
    weight += car.total_weight;
  }
  add_metric(out.metrics, "static.wheel_load_sum", "N", load_sum);
  add_metric(out.metrics, "static.total_weight", "N", weight);
  add_metric(out.metrics, "static.contact_height_offset", "m", s->wheel_rail->static_height_offset());
  for (int k = 0; k < ncars; ++k)
    for (int w = 0; w < 4; ++w)
      for (int side = 0; side < 2; ++side)
        add_metric(out.metrics, fmt::format("static.car{}.ws{}.{}.P", k + 1, w + 1, side ? "R" : "L"),
                   "N", st.wheel_loads[k][w][side]);
  if (moving_rails) {
    add_metric(out.metrics, "static.coupled_iterations", "1", st.iterations);
    add_metric(out.metrics, "static.car_relative_residual", "1", st.car_relative_residual);
    add_metric(out.metrics, "static.track_relative_residual", "1", st.track.relative_residual);
    for (int k = 0; k < ncars; ++k)
      for (int w = 0; w < 4; ++w)
        for (int side = 0; side < 2; ++side)
          add_metric(out.metrics,
                     fmt::format("static.car{}.ws{}.{}.rail_z", k + 1, w + 1, side ? "R" : "L"), "m",
                     st.rails[k][w][side].z);
    add_metric(out.metrics, "dt_limit", "s", lim.dt_limit);
  }
  if (ncars > 1)
    add_metric(out.metrics, "static.max_connection_force", "N", st.max_connection_force);
  if (guard.report().detected) {
    out.info.complete = false;
    out.info.stopped = "run-away at " + guard.report().message();
    const auto& t_rows = out.series.channels.at(0).values;
    std::string msg = fmt::format("{}: {} (step {} of {}; the rows recorded up to t = {:.6g} s "
                                  "are kept, marked complete = false)",
                                  c.path, out.info.stopped, done, steps,
                                  t_rows.empty() ? 0.0 : t_rows.back());
    throw RunAwayError(msg, std::move(out));
  }
  progress.throw_if_stopped(out);  // run.toml: complete = false, stopped = "SIGINT at t = … s"
  return out;
}

}  // namespace ttdyn::harness
