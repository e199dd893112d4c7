#include "tools/harness/study/ride_sensitivity.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <limits>
#include <mutex>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "model/metrics/spectrum.hpp"
#include "model/metrics/sperling.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/io/atomic_file.hpp"
#include "tools/harness/report/figure.hpp"
#include "tools/harness/run/run_case.hpp"
#include "tools/harness/run/run_output.hpp"

namespace ttdyn::harness::study {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The samples of `values` from time from_s on (t uniform: the recorder's fixed rate).
std::vector<double> tail(const std::vector<double>& t, const std::vector<double>& values, double from_s) {
  const auto first = std::lower_bound(t.begin(), t.end(), from_s - 1e-9) - t.begin();
  return {values.begin() + first, values.end()};
}

// The cars N whose four floor channels car<N>.body.floor{1,2}.{ay,az} are in the series, ascending.
std::vector<int> cars_with_floor_channels(const system::ChannelTable& series) {
  const std::string head = "car", tail_name = ".body.floor1.ay";
  std::vector<int> cars;
  for (const auto& ch : series.channels) {
    const std::string& n = ch.name;
    if (n.size() <= head.size() + tail_name.size() || n.rfind(head, 0) != 0 ||
        n.compare(n.size() - tail_name.size(), tail_name.size(), tail_name) != 0)
      continue;
    const std::string digits = n.substr(head.size(), n.size() - head.size() - tail_name.size());
    if (digits.empty() ||
        !std::all_of(digits.begin(), digits.end(), [](char d) { return d >= '0' && d <= '9'; }))
      continue;
    const std::string body = head + digits + ".body.floor";
    if (series.has(body + "2.ay") && series.has(body + "1.az") && series.has(body + "2.az"))
      cars.push_back(std::stoi(digits));
  }
  std::sort(cars.begin(), cars.end());
  return cars;
}

std::string override_text(const Override& o) {
  return o.key + (o.kind == Override::Kind::set ? "=" : "*") + o.value;
}

std::string factor_text(double f) { return fmt::format("{:g}", f); }

}  // namespace

std::vector<RideQuantities> ride_quantities(const system::ChannelTable& series,
                                            const RideOptions& o) {
  if (series.channels.empty() || series.rows() < 2) throw InputError("ride quantities: empty series");
  const auto& t = series.channels.front().values;
  const double dt = t[1] - t[0];
  const std::size_t segment = static_cast<std::size_t>(std::lround(o.segment_s / dt));
  const std::size_t window = static_cast<std::size_t>(std::lround(o.sperling_window_s / dt));
  std::vector<RideQuantities> out;
  for (const int car : cars_with_floor_channels(series)) {
    const std::string body = fmt::format("car{}.body.floor", car);
    RideQuantities q;
    q.car = car;
    for (const char* axis : {"ay", "az"}) {
      double power = 0.0, sperling = 0.0;
      for (const char* end : {"1", "2"}) {
        const auto a = tail(t, series[body + end + "." + axis].values, o.from_s);
        if (a.size() < segment || a.size() < window)
          throw InputError(fmt::format(
              "ride quantities: {}{}.{}: {} samples after {} s, fewer than a {} s segment or a {} s "
              "Sperling window; run longer (run.distance) or evaluate from earlier",
              body, end, axis, a.size(), o.from_s, o.segment_s, o.sperling_window_s));
        metrics::WelchParameters wp;
        wp.segment_samples = segment;
        power += 0.5 * metrics::band_power(metrics::welch_psd(a, dt, wp), o.band_lo_hz, o.band_hi_hz);
        metrics::SperlingOptions so;
        so.window_s = o.sperling_window_s;
        const auto dir = axis[1] == 'y' ? metrics::RideDirection::lateral : metrics::RideDirection::vertical;
        sperling = std::max(sperling, metrics::sperling_index(a, dt, dir, so).W_max);
      }
      (axis[1] == 'y' ? q.lateral_band_power : q.vertical_band_power) = power;
      (axis[1] == 'y' ? q.lateral_sperling : q.vertical_sperling) = sperling;
    }
    out.push_back(q);
  }
  if (out.empty())
    throw InputError("ride quantities: the series holds no car<N>.body.floor{1,2}.{ay,az} channels "
                     "(add \"car*.body.floor*.ay\" and \"…az\" to output.channels)");
  return out;
}

SensitivityStudy run_sensitivity(const SensitivityOptions& o) {
  SensitivityStudy study;
  study.ride = o.ride;
  for (const auto& ov : o.overrides) study.overrides.push_back(override_text(ov));
  for (const double f : o.factors)
    if (!(f > 0.0 && std::isfinite(f)))
      throw InputError(fmt::format("--factors: {} is not a positive finite factor", f));

  // The runs: their overrides, all checked (load + validate) before the first starts.
  struct Job {
    SensitivityRun run;
    std::vector<Override> overrides;
  };
  std::vector<Job> jobs;
  jobs.push_back({{"baseline", "", 1.0, {}, ""}, o.overrides});
  if (o.with_vtm) {
    auto ov = o.overrides;
    ov.push_back({Override::Kind::set, "formation.cars", "1"});
    jobs.push_back({{"VTM", "", 1.0, {}, ""}, ov});
  }
  for (const auto& p : o.parameters)
    for (const double f : o.factors) {
      auto ov = o.overrides;
      ov.push_back({Override::Kind::scale, p.key, factor_text(f)});
      for (const auto& k : p.also) ov.push_back({Override::Kind::scale, k, factor_text(f)});
      jobs.push_back({{p.key + " ×" + factor_text(f), p.key, f, {}, ""}, ov});
    }
  for (const auto& j : jobs) {
    const LoadedCase c = load_case(o.case_spec, j.overrides);
    validate_case(c);
    if (study.case_id.empty()) study.case_id = c.id;
  }
  study.revision = git_revision();

  std::atomic<std::size_t> next{0};
  std::mutex report;
  auto worker = [&] {
    for (std::size_t i = next++; i < jobs.size(); i = next++) {
      Job& j = jobs[i];
      try {
        j.run.cars = ride_quantities(run_case(load_case(o.case_spec, j.overrides)).series, o.ride);
      } catch (const RunAwayError& e) {
        j.run.refused = e.what();
      } catch (const InputError& e) {
        j.run.refused = e.what();
      }
      if (o.progress != nullptr) {
        const std::lock_guard<std::mutex> lock(report);
        *o.progress << fmt::format("sensitivity: {} {}\n", j.run.label,
                                   j.run.refused.empty() ? "done" : "did not complete: " + j.run.refused);
        o.progress->flush();
      }
    }
  };
  const int n = std::clamp(o.jobs, 1, static_cast<int>(jobs.size()));
  std::vector<std::thread> pool;
  for (int k = 1; k < n; ++k) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  for (auto& j : jobs) study.runs.push_back(std::move(j.run));
  return study;
}

namespace {

// The baseline's quantities of `car`, or nullptr.
const RideQuantities* baseline_of(const SensitivityStudy& s, int car) {
  for (const auto& q : s.runs.front().cars)
    if (q.car == car) return &q;
  return nullptr;
}

double ratio(double v, double b) { return b > 0.0 ? v / b : kNaN; }

const RideQuantities* car_of(const SensitivityRun& r, int car) {
  for (const auto& q : r.cars)
    if (q.car == car) return &q;
  return nullptr;
}

std::string sensitivity_csv(const SensitivityStudy& s) {
  std::ostringstream csv;
  csv << "# ride sensitivity of " << s.case_id << " at revision " << s.revision << "; overrides:";
  for (const auto& ov : s.overrides) csv << ' ' << ov;
  csv << fmt::format("\n# band power: Welch (Hann, {} s segments, 50 % overlap) summed over {}–{} Hz, "
                     "mean of floor1 and floor2; Sperling: GB 5599 spectral, {} s windows, max of "
                     "both; from t = {} s, of the recorded series\n",
                     s.ride.segment_s, s.ride.band_lo_hz, s.ride.band_hi_hz, s.ride.sperling_window_s,
                     s.ride.from_s);
  csv << "run,key,factor,car,lateral_band_power[(m/s2)^2],vertical_band_power[(m/s2)^2],"
         "lateral_sperling[-],vertical_sperling[-],lateral_band_power_ratio[-],"
         "vertical_band_power_ratio[-],refused\n";
  for (const auto& r : s.runs) {
    if (!r.refused.empty()) {
      std::string why = r.refused;
      std::replace(why.begin(), why.end(), ',', ';');
      std::replace(why.begin(), why.end(), '\n', ' ');
      csv << fmt::format("\"{}\",{},{:g},,,,,,,,{}\n", r.label, r.key, r.factor, why);
      continue;
    }
    for (const auto& q : r.cars) {
      const RideQuantities* b = baseline_of(s, q.car);
      csv << fmt::format("\"{}\",{},{:g},{},{:.6e},{:.6e},{:.4f},{:.4f},{:.4f},{:.4f},\n", r.label,
                         r.key, r.factor, q.car, q.lateral_band_power, q.vertical_band_power,
                         q.lateral_sperling, q.vertical_sperling,
                         b ? ratio(q.lateral_band_power, b->lateral_band_power) : kNaN,
                         b ? ratio(q.vertical_band_power, b->vertical_band_power) : kNaN);
    }
  }
  return csv.str();
}

// Lateral band power (with the ratio to the baseline) and Sperling of the baseline's cars.
std::string sensitivity_markdown(const SensitivityStudy& s) {
  std::ostringstream md;
  md << "| run |";
  for (const auto& q : s.runs.front().cars)
    md << fmt::format(" car {} P_lat(0.5–4 Hz) [(m/s²)²] | W_lat |", q.car);
  md << "\n|---|";
  for (std::size_t i = 0; i < s.runs.front().cars.size(); ++i) md << "---|---|";
  md << "\n";
  for (const auto& r : s.runs) {
    md << "| " << r.label << " |";
    for (const auto& b : s.runs.front().cars) {
      const RideQuantities* q = car_of(r, b.car);
      if (q == nullptr) {
        md << (r.refused.empty() ? " – | – |" : " did not complete | – |");
        continue;
      }
      md << fmt::format(" {:.2e} (×{:.2f}) | {:.2f} |", q->lateral_band_power,
                        ratio(q->lateral_band_power, b.lateral_band_power), q->lateral_sperling);
    }
    md << "\n";
  }
  return md.str();
}

// Per car, the lateral band power of each run relative to the baseline (run index on x).
Figure sensitivity_figure(const SensitivityStudy& s) {
  Figure fig;
  fig.name = "ride_sensitivity_lateral";
  fig.title = "Lateral floor acceleration band power 0.5-4 Hz relative to the baseline, " + s.case_id;
  fig.xlabel = "run (see the table: 0 = baseline)";
  fig.ylabel = "P_lat / P_lat(baseline)";
  fig.logy = true;
  for (const auto& b : s.runs.front().cars) {
    FigureSeries fs;
    fs.title = fmt::format("car {}", b.car);
    fs.style = "linespoints";
    for (std::size_t i = 0; i < s.runs.size(); ++i)
      if (const RideQuantities* q = car_of(s.runs[i], b.car)) {
        fs.x.push_back(static_cast<double>(i));
        fs.y.push_back(ratio(q->lateral_band_power, b.lateral_band_power));
      }
    fig.series.push_back(fs);
  }
  return fig;
}

}  // namespace

void write_sensitivity(const SensitivityStudy& s, const std::string& dir) {
  if (s.runs.empty() || s.runs.front().cars.empty())
    throw InputError("sensitivity: the baseline run gave no ride quantities");
  std::filesystem::create_directories(dir);
  write_file_atomically(dir + "/ride_sensitivity.csv", sensitivity_csv(s));
  write_file_atomically(dir + "/ride_sensitivity.md", sensitivity_markdown(s));
  write_figure(sensitivity_figure(s), dir);
}

}  // namespace ttdyn::harness::study
