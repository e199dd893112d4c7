// One wheel's contact evaluation per time step (geometry + Hertz normal + creep + resolution), the
// kernel the coupled system calls 2 × wheelsets × (integrator stages) times per step (docs/model.md §13).
#include <string>

#include <benchmark/benchmark.h>

#include "model/contact/rigid_wheelset.hpp"
#include "model/contact/wheel_rail_pair.hpp"
#include "tools/harness/profiles/profile_reader.hpp"

namespace {
using namespace ttdyn;

struct Setup {
  contact::Profile wheel = harness::load_profile(std::string(TTDYN_SOURCE_DIR) +
                                                 "/reference/data/profiles/MBench_S1002_v3.prw");
  contact::Profile rail = harness::load_profile(std::string(TTDYN_SOURCE_DIR) +
                                                "/reference/data/profiles/MBench_UIC60_v3.prr");
  contact::Mounting mounting = [] {
    contact::Mounting m;
    m.flange_back_distance = 1.353;
    m.nominal_radius = 0.43;
    return m;
  }();
  contact::WheelRailPair left{wheel, rail, mounting, contact::Side::left, {}};
  contact::WheelRailPair right{wheel, rail, mounting, contact::Side::right, {}};
  contact::WheelRailPair right_kik_piotrowski{wheel, rail, mounting, contact::Side::right, [] {
    contact::ContactMaterial m;
    m.normal_model = contact::NormalModel::kik_piotrowski;
    return m;
  }()};
};

void evaluate_wheel(benchmark::State& state, double y, bool kik_piotrowski = false) {
  static const Setup s;
  contact::WheelOnRailKinematics k;
  // Pressed 60 µm below the rigid wheelset's touching height: tens of kN on the tread.
  const contact::RigidWheelset ws(s.left.geometry(), s.right.geometry());
  const auto st = ws.equilibrium(y, 1e-3);
  k.wheelset.pose.y = y;
  k.wheelset.pose.z = st.pose.z + 60e-6;
  k.wheelset.pose.roll = st.pose.roll;
  k.wheelset.pose.yaw = 1e-3;
  k.speed = 97.2;  // 350 km/h
  k.rolling_speed = k.speed / 0.43;
  k.wheelset.rate.y = 0.01;
  contact::WheelRailContactResult r;
  double flip = 1.0;
  for (auto _ : state) {
    (kik_piotrowski ? s.right_kik_piotrowski : s.right).evaluate(k, r);
    benchmark::DoNotOptimize(r.force_on_wheelset);
    // Alternate by 1 nm: no caching, no drift of the pose.
    k.wheelset.pose.y += (flip = -flip) * 1e-9;
  }
  state.counters["N_kN"] = r.normal_force * 1e-3;
}

void BM_WheelContact_Tread(benchmark::State& state) { evaluate_wheel(state, 1.0e-3); }
void BM_WheelContact_Flange(benchmark::State& state) { evaluate_wheel(state, 10.5e-3); }
// Tread and flange root together: two Hertz patches (two minima refined).
void BM_WheelContact_TwoPoint(benchmark::State& state) { evaluate_wheel(state, 8.5e-3); }
// Kik–Piotrowski (docs/model.md §7.2): on the tread, in the conformal root region (two minima, blended)
// and in flange contact.
void BM_WheelContactKikPiotrowski_Tread(benchmark::State& state) { evaluate_wheel(state, 1.0e-3, true); }
void BM_WheelContactKikPiotrowski_Root(benchmark::State& state) { evaluate_wheel(state, 8.5e-3, true); }
void BM_WheelContactKikPiotrowski_Flange(benchmark::State& state) { evaluate_wheel(state, 10.5e-3, true); }
BENCHMARK(BM_WheelContact_Tread)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WheelContact_Flange)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WheelContact_TwoPoint)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WheelContactKikPiotrowski_Tread)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WheelContactKikPiotrowski_Root)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WheelContactKikPiotrowski_Flange)->Unit(benchmark::kMicrosecond);

}  // namespace
