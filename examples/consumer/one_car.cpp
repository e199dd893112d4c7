// One car from C++, against the installed ttdyn package: the case VTM-rigid-tangent-quick, a
// CRH380A-type car on rigid tangent track at 300 km/h over a 20 m vertical sine defect, here made
// 1 mm deep instead of the case's 10 mm (an override, as `ttdyn run --set` gives one).
//
// Prints the static wheel loads, then the left wheel load of the leading wheelset at a few
// instants of the run. Exit 0 when the static wheel loads carry the car's weight and the wheel
// load stays at its static value until the wheel meets the defect; 1 otherwise; 2 when the case
// cannot be read or run.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include "tools/harness/case/case_file.hpp"
#include "tools/harness/run/run_case.hpp"
#include "tools/harness/run/vehicle_case.hpp"

namespace {

// The static solve stops at 1e-9 of the body weights (model/vehicle/static_equilibrium.hpp):
// the wheel loads must carry the weight far better than this.
constexpr double kWeightBalance = 1e-6;
// The defect starts 60 m ahead, the leading wheelset runs 10 m ahead of the car centre: it meets
// the defect after 50 m, at 0.6 s (the case file says so).
constexpr double kDefectReached = 0.6;  // s
// The series is recorded through a centred anti-aliasing filter (docs/model.md §17): a row sees the
// solver steps up to the filter's half-length ahead, 12.5 output periods: 25 ms at this case's 500 Hz.
constexpr double kFilterReach = 0.026;  // s
// Until then the track is smooth and the car starts from its static state: the wheel load moves
// only by the start transient of the creep forces. A broken build, wrong data or a wheel off the
// rail move it by far more.
constexpr double kSmoothTrackLoad = 0.01;

}  // namespace

int main() {
  namespace h = ttdyn::harness;
  try {
    h::use_data_root(TTDYN_DATA_DIR);  // <prefix>/share/ttdyn, from find_package(ttdyn)
    const h::LoadedCase c =
        h::load_case(h::source_dir() + "/suites/cases/VTM-rigid-tangent-quick.toml",
                     {{h::Override::Kind::set, "irregularity.amplitude", "0.001"}});  // m

    std::printf("data: %s\n", h::reference_data_dir().c_str());

    const h::VehicleStaticReport st = h::static_vehicle_case(c);
    std::printf("car weight %.1f N, static wheel loads sum %.1f N\n", st.total_weight,
                st.wheel_load_sum);
    for (int w = 0; w < 4; ++w)
      std::printf("static wheel load ws%d: L %.1f N, R %.1f N\n", w + 1, st.wheel_loads[0][w][0],
                  st.wheel_loads[0][w][1]);
    bool ok = std::abs(st.wheel_load_sum - st.total_weight) <= kWeightBalance * st.total_weight;

    const h::RunOutput run = h::run_case(c);
    const auto& t = run.series["t"].values;
    const auto& p = run.series["car1.ws1.L.P"].values;  // N
    const double p0 = st.wheel_loads[0][0][0];
    double smooth = 0.0, low = p0, high = p0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (t[i] < kDefectReached - kFilterReach) smooth = std::max(smooth, std::abs(p[i] - p0) / p0);
      low = std::min(low, p[i]);
      high = std::max(high, p[i]);
    }
    for (std::size_t i = 0; i < p.size(); i += p.size() / 8)
      std::printf("t = %.3f s: ws1 left wheel load %.1f N\n", t[i], p[i]);
    std::printf("%ld steps; before the defect the wheel load stays within %.3g %% of static; "
                "over it, from %.2f to %.2f x static\n",
                run.info.steps, 100.0 * smooth, low / p0, high / p0);
    ok = ok && run.info.complete && smooth <= kSmoothTrackLoad;
    std::printf("%s\n", ok ? "one_car: ok" : "one_car: FAILED");
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "one_car: %s\n", e.what());
    return 2;
  }
}
