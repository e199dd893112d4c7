#pragma once
// Shared set-ups for the contact tests: the Manchester benchmark mounting of docs/model.md §7.1.
#include <string>

#include "model/contact/contact_geometry.hpp"
#include "tools/harness/profiles/profile_reader.hpp"

namespace ttdyn::contact::fixtures {

inline std::string profile_path(const std::string& file) {
  return std::string(TTDYN_SOURCE_DIR) + "/reference/data/profiles/" + file;
}

inline const Profile& s1002() {
  static const Profile p = harness::load_profile(profile_path("MBench_S1002_v3.prw"));
  return p;
}
inline const Profile& uic60() {
  static const Profile p = harness::load_profile(profile_path("MBench_UIC60_v3.prr"));
  return p;
}

// Benchmark set-up: gauge 1435 mm at 14 mm, flange backs 1360 mm apart, r0 = 460 mm, rail already
// canted.
inline Mounting benchmark_mounting() {
  Mounting m;
  m.flange_back_distance = 1.360;
  m.flange_back_position = -0.070;
  m.nominal_radius = 0.460;
  m.gauge = 1.435;
  m.gauge_height = 0.014;
  m.rail_inclination = 0.0;
  return m;
}

struct BenchmarkPair {
  WheelRailGeometry left{s1002(), uic60(), benchmark_mounting(), Side::left};
  WheelRailGeometry right{s1002(), uic60(), benchmark_mounting(), Side::right};
};

}  // namespace ttdyn::contact::fixtures
