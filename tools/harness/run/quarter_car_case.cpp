// Runner of case.kind = "quarter-car" (H0, the harness's smoke test; suites/cases/README.md).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "model/integrator/stability.hpp"
#include "model/integrator/zhai_explicit.hpp"
#include "model/system/channel_recorder.hpp"
#include "model/vehicle/quarter_car.hpp"
#include "model/vehicle/quarter_car_parameter_fields.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/params/field_reader.hpp"
#include "tools/harness/run/case_kinds.hpp"
#include "tools/harness/run/post_processing.hpp"
#include "tools/harness/run/progress.hpp"

namespace ttdyn::harness {
namespace {

// The rows of model/vehicle/quarter_car_parameter_fields.hpp under the slot quarter_car.
vehicle::QuarterCarParameters load_quarter_car(const ParamTree& t) {
  return read_validated(t, "quarter_car", vehicle::quarter_car_parameter_fields());
}

// Least-squares fit y ≈ c0 + a·cos(ωt) + b·sin(ωt) over rows [first, n); returns sqrt(a² + b²).
double harmonic_amplitude(const std::vector<double>& t, const std::vector<double>& y,
                          std::size_t first, double omega) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  for (std::size_t i = first; i < t.size(); ++i) {
    const Eigen::Vector3d phi(1.0, std::cos(omega * t[i]), std::sin(omega * t[i]));
    A += phi * phi.transpose();
    r += phi * y[i];
  }
  const Eigen::Vector3d c = A.ldlt().solve(r);
  return std::hypot(c[1], c[2]);
}

struct QuarterCarSetup {
  vehicle::QuarterCarParameters params;
  excitation::HarmonicIrregularity irr{1.0, 0.0};
  double speed = 0, duration = 0, dt = 0, rate = 0, steady_from = 0;
};

QuarterCarSetup read_setup(const LoadedCase& c) {
  const ParamTree& t = c.tree;
  QuarterCarSetup s;
  s.params = load_quarter_car(t);
  t.text("irregularity.kind", {"periodic-sine"});
  s.irr = excitation::HarmonicIrregularity(t.number("irregularity.wavelength", Range::positive()),
                                           t.number("irregularity.amplitude", Range::irregularity_amplitude()));
  s.speed = t.number("run.speed_kmh", Range::positive()) / 3.6;
  s.duration = t.number("run.duration", Range::positive());
  s.dt = t.number("run.dt", Range::positive());
  s.rate = t.number("output.rate_hz", Range::positive());
  s.steady_from = t.number("metrics.steady_state_from", Range::non_negative());
  if (s.steady_from >= s.duration)
    throw InputError(fmt::format("{}: must be less than run.duration ({} s)",
                                 t.where("metrics.steady_state_from"), s.duration));
  const vehicle::QuarterCar model(s.params, s.irr, s.speed);
  try {
    integrator::require_stable_time_step(s.dt, model.highest_circular_frequency(),
                                         model.unsprung_damping_ratio(),
                                         "quarter car wheel-hop mode");
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{}: {}", t.where("run.dt"), e.what()));
  }
  return s;
}

void add_quarter_car_channels(system::ChannelRecorder& rec) {
  rec.add("t", "s", system::Sampling::point);
  rec.add("body.z", "m");
  rec.add("body.az", "m/s2");
  rec.add("wheel.z", "m");
  rec.add("wheel.az", "m/s2");
  rec.add("contact.P", "N");
  rec.add("irregularity.z", "m");
}

// The row of the channels above at the integrator's state, and the contact force's extremes over
// every row filled: the recorded series is anti-aliased.
struct QuarterCarRow {
  QuarterCarRow(const vehicle::QuarterCar& m, const excitation::HarmonicIrregularity& i, double v)
      : model(m), irr(i), speed(v) {}
  void fill(const integrator::ZhaiExplicit& integ) {
    const auto& x = integ.x();
    const auto& v = integ.v();
    const auto& a = integ.a();
    values = {integ.time(), x[0], a[0], x[1], a[1], model.contact_load(integ.time(), x, v),
              irr.z(speed * integ.time())};
    p_max = std::max(p_max, values[5]);
    p_min = std::min(p_min, values[5]);
  }

  const vehicle::QuarterCar& model;
  const excitation::HarmonicIrregularity& irr;
  double speed;
  std::array<double, 7> values{};
  double p_max = -std::numeric_limits<double>::infinity(), p_min = -p_max;
};

// Steps 1 … steps, each row to the recorder and the full-rate metrics; stops after the step at
// which a signal arrives or at probe_steps (a cost probe). Returns the steps done.
long step_and_record(const vehicle::QuarterCar& model, long steps, long probe_steps,
                     integrator::ZhaiExplicit& integ, QuarterCarRow& row,
                     system::ChannelRecorder& rec, FullRateMetrics& full_rate, Progress& progress) {
  for (long n = 1; n <= steps; ++n) {
    integ.step(model);
    row.fill(integ);
    rec.push(row.values.data());
    full_rate.observe(n, row.values.data());
    if (progress.stop_requested(n) || n == probe_steps)  // SIGINT/SIGTERM: keep the rows
      return n;
  }
  return steps;
}

void add_quarter_car_metrics(const QuarterCarSetup& s, const QuarterCarRow& row, RunOutput& out) {
  // Steady-state harmonic amplitudes at the excitation frequency ω = 2π·v/L.
  const auto& tt = out.series["t"].values;
  std::size_t first = 0;
  while (first < tt.size() && tt[first] < s.steady_from) ++first;
  const double omega = s.irr.wavenumber() * s.speed;
  const double w = (s.params.sprung_mass + s.params.unsprung_mass) * s.params.gravity;
  add_metric(out.metrics, "excitation.frequency", "Hz", omega / (2.0 * M_PI));
  add_metric(out.metrics, "body.z.amplitude", "m",
             harmonic_amplitude(tt, out.series["body.z"].values, first, omega));
  add_metric(out.metrics, "wheel.z.amplitude", "m",
             harmonic_amplitude(tt, out.series["wheel.z"].values, first, omega));
  add_metric(out.metrics, "contact.P.amplitude", "N",
             harmonic_amplitude(tt, out.series["contact.P"].values, first, omega));
  add_metric(out.metrics, "contact.P.static", "N", w);
  add_metric(out.metrics, "contact.P.max", "N", row.p_max);
  add_metric(out.metrics, "contact.P.min", "N", row.p_min);
}

}  // namespace

void validate_quarter_car_case(const LoadedCase& c) { (void)read_setup(c); }

RunOutput run_quarter_car_case(const LoadedCase& c, const RunOptions& opt) {
  const auto t_setup = std::chrono::steady_clock::now();
  const QuarterCarSetup s = read_setup(c);
  const double dt = s.dt;
  const vehicle::QuarterCar model(s.params, s.irr, s.speed);
  const long every = std::max(1L, std::lround(1.0 / (s.rate * dt)));
  const long steps = std::lround(s.duration / dt);

  system::ChannelRecorder rec(every);
  add_quarter_car_channels(rec);
  integrator::ZhaiExplicit integ(2, dt);
  integ.initialize(model, 0.0, Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2));
  QuarterCarRow row(model, s.irr, s.speed);
  FullRateMetrics full_rate(c.tree, rec.table());
  row.fill(integ);
  rec.start(row.values.data(), steps);
  full_rate.observe(0, row.values.data());
  Progress progress(c.id.c_str(), steps, s.speed * dt);
  const auto t_loop = std::chrono::steady_clock::now();
  const long done = step_and_record(model, steps, opt.probe_steps, integ, row, rec, full_rate,
                                    progress);
  const auto t_end = std::chrono::steady_clock::now();
  progress.finish();

  RunOutput out;
  out.info.decimation = rec.describe(dt);
  out.info.setup_s = std::chrono::duration<double>(t_loop - t_setup).count();
  out.info.loop_s = std::chrono::duration<double>(t_end - t_loop).count();
  out.info.dofs = 2;
  out.series = std::move(rec.table());
  out.full_rate_safety = full_rate.safety_maxima();
  out.info.dt = dt;
  out.info.steps = done;
  out.info.planned_steps = steps;
  out.info.simulated_s = integ.time();
  progress.throw_if_stopped(out);  // before the steady-state metrics of a finished run
  if (opt.probe_steps > 0) return out;  // a cost probe: no metrics of an incomplete run
  add_quarter_car_metrics(s, row, out);
  return out;
}

}  // namespace ttdyn::harness
