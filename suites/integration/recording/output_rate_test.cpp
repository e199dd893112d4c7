// The case's derived quantities do not depend on the output rate (docs/model.md §17). V1v-quick
// (the wheelsets cross a 20 m / 10 mm dip at 300 km/h) is run with its series recorded at 1 kHz
// and at 10 kHz. With point sampling the 30 Hz low-passed wheel-force extremes of the two differed
// by up to 2.2 % (P) and 5.9 % (Q): sleeper passing (139 Hz) and its harmonics folded into the
// filters' band, and the peaks fell between the rows. Through the anti-aliasing filter, with the
// peaks taken between the rows and the unfiltered maxima from every solver step, they agree to
// 0.1 %, the figure the paper-cases issue set (a tenth of the smallest effect a claim judges).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "model/metrics/sperling.hpp"
#include "model/metrics/wheel_rail_safety.hpp"
#include "tools/harness/case/case_file.hpp"
#include "tools/harness/report/v1_track_comparison.hpp"
#include "tools/harness/run/run_case.hpp"
#include "suites/support/rel_near.hpp"

namespace output_rate_test {

using namespace ttdyn;
using harness::Override;

constexpr double kAgreement = 1e-3;  // relative: the issue's 0.1 %

harness::RunOutput run_at(double rate_hz) {
  const auto c = harness::load_case(std::string(TTDYN_SOURCE_DIR) + "/suites/cases/V1v-quick.toml",
                                    {{Override::Kind::set, "output.rate_hz", std::to_string(rate_hz)}});
  return harness::run_case(c);
}

double metric(const harness::RunOutput& r, const std::string& name) {
  return r.metrics[name].values.at(0);
}

// One test for the three checks: CTest runs each TEST in its own process, and the two runs are
// what costs (≈ 30 s).
struct Runs {
  const harness::RunOutput* slow_;
  const harness::RunOutput* fast_;
  void wheel_force_extremes() const;
  void safety_maxima() const;
  void floor_sperling() const;
};

TEST(OutputRate, DerivedQuantitiesAgreeAt1And10kHz) {
  const harness::RunOutput slow = run_at(1000.0), fast = run_at(10000.0);
  const Runs r{&slow, &fast};
  {
    SCOPED_TRACE("30 Hz low-passed wheel-force extremes");
    r.wheel_force_extremes();
  }
  {
    SCOPED_TRACE("Q/P and dP/P maxima");
    r.safety_maxima();
  }
  {
    SCOPED_TRACE("floor Sperling indices");
    r.floor_sperling();
  }
}

void Runs::wheel_force_extremes() const {
  for (const char* force : {"P", "Q"})
    for (int ws = 1; ws <= 4; ++ws)
      for (const char* side : {"L", "R"}) {
        const std::string ch = "car1.ws" + std::to_string(ws) + "." + side + "." + force;
        const harness::report::PeakQuantity q{ch, {ch}, "N", 30.0};
        const double a = harness::report::peak_magnitude(slow_->series, q);
        const double b = harness::report::peak_magnitude(fast_->series, q);
        EXPECT_REL_NEAR(a, b, kAgreement) << ch << ": 1 kHz " << a << " N, 10 kHz " << b << " N";
      }
}

void Runs::safety_maxima() const {
  const double qp_slow = metric(*slow_, "car1.Q_over_P_max");
  const double qp_fast = metric(*fast_, "car1.Q_over_P_max");
  EXPECT_REL_NEAR(qp_slow, qp_fast, kAgreement) << "1 kHz " << qp_slow << ", 10 kHz " << qp_fast;
  // The dip is under both rails: ΔP/P̄ stays ≈ 0 and is compared with 0.1 % of its 0.8 limit.
  const double dp_slow = metric(*slow_, "car1.dP_over_P_max");
  const double dp_fast = metric(*fast_, "car1.dP_over_P_max");
  EXPECT_NEAR(dp_slow, dp_fast, kAgreement * 0.8) << "1 kHz " << dp_slow << ", 10 kHz " << dp_fast;
  // From every solver step whatever the output rate: the same numbers.
  for (const char* m : {"car1.dP_over_P_max_unfiltered", "car1.Q_over_P_max_unfiltered"})
    EXPECT_EQ(metric(*slow_, m), metric(*fast_, m)) << m;
  // And not the rows' maximum: an unfiltered peak falls between the 1 kHz rows.
  const auto& t = slow_->series.channels.at(0).values;
  std::vector<metrics::WheelsetForceHistory> ws(4);
  for (int k = 0; k < 4; ++k) {
    const std::string p = "car1.ws" + std::to_string(k + 1) + ".";
    ws[k].left = {slow_->series[p + "L.Q"].values, slow_->series[p + "L.P"].values};
    ws[k].right = {slow_->series[p + "R.Q"].values, slow_->series[p + "R.P"].values};
  }
  metrics::SafetyOptions o;
  o.evaluation_start = 1.0;
  const auto rows = metrics::evaluate_wheel_rail_safety(t, ws, o);
  EXPECT_GE(metric(*slow_, "car1.Q_over_P_max_unfiltered"), rows.unfiltered.q_over_p.value);
  EXPECT_GE(metric(*slow_, "car1.dP_over_P_max_unfiltered"), rows.unfiltered.dp_over_p.value);
}

void Runs::floor_sperling() const {
  // One 1 s window after the run-in (the record is 2.04 s): a check of the recording, not a ride
  // judgement (GB/T 5599 uses 5 s windows).
  for (const char* ch : {"car1.body.floor1.az", "car1.body.floor2.az"}) {
    double w[2];
    int i = 0;
    for (const harness::RunOutput* r : {slow_, fast_}) {
      const auto& t = r->series.channels.at(0).values;
      const std::vector<double> tail = r->series.values_from(ch, 1.0);
      w[i++] = metrics::sperling_index(tail, t[1] - t[0], metrics::RideDirection::vertical,
                                       {1.0, metrics::SperlingMethod::spectral})
                   .W_max;
    }
    EXPECT_REL_NEAR(w[0], w[1], kAgreement) << ch << ": 1 kHz " << w[0] << ", 10 kHz " << w[1];
  }
}

}  // namespace output_rate_test
