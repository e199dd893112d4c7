// Replay of recorded wheel poses: the contact's results (N, F_x, F_y, F_z, M_z and the patch count)
// against those an earlier implementation of the same algorithm gave for the same poses, stored in
// suites/unit/contact/data/contact_replay.csv (its header says which commit made it, and how).
// The poses span the operating range: lateral shifts −10.5…+10.5 mm (tread, the conformal root,
// two-point tread + flange, flange), yaw 0 and ±2.5 mrad with the frame's yaw rate of a 7 km curve,
// two depths below the touching height, and a rail that is itself displaced, rolled and moving
// under an irregularity; both sides, two mountings, Hertz and Kik–Piotrowski (docs/model.md §7).
//
// Tolerance: the contact's iterations (trace-line minima to ~1e-11 m, the Hertz ellipse's k to
// ~1e-15) let a faster, equivalent evaluation move the results only at round-off and solver
// tolerance, far below 1e-9 relative. A force near zero (a creep force whose creepage crosses 0)
// has no relative scale of its own: its floor is 1e-9 of the wheel's normal force (the scale every
// contact force is bounded by, μN for the creep forces), and M_z's is that times the nominal
// radius (the lever of the contact forces about the axle centre).
//
// Recording: TTDYN_CONTACT_REPLAY_RECORD=<file> ./unit_contact --gtest_filter='ContactReplay.*'
// writes <file> from the current code instead of comparing (done once, before a change).
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/contact/rigid_wheelset.hpp"
#include "model/contact/wheel_rail_pair.hpp"
#include "suites/unit/contact/contact_fixtures.hpp"

namespace contact_replay_test {
using namespace ttdyn::contact;

constexpr double kReplayRelTol = 1e-9;

// The vehicle's mounting (reference/data/params/contact-s1002-uic60.toml, rail cant in the file)
// and the Manchester benchmark's (contact_fixtures.hpp).
Mounting vehicle_mounting() {
  Mounting m = fixtures::benchmark_mounting();
  m.flange_back_distance = 1.353;
  m.nominal_radius = 0.43;
  return m;
}

struct Pairs {
  Mounting mounting;
  WheelRailGeometry left_geometry{fixtures::s1002(), fixtures::uic60(), mounting, Side::left};
  WheelRailGeometry right_geometry{fixtures::s1002(), fixtures::uic60(), mounting, Side::right};
  // [model][side]: model 0 Hertz, 1 Kik–Piotrowski; side 0 left, 1 right.
  std::array<std::array<WheelRailPair, 2>, 2> pairs;
  explicit Pairs(const Mounting& m)
      : mounting(m),
        pairs{{{WheelRailPair(fixtures::s1002(), fixtures::uic60(), m, Side::left, material(0)),
                WheelRailPair(fixtures::s1002(), fixtures::uic60(), m, Side::right, material(0))},
               {WheelRailPair(fixtures::s1002(), fixtures::uic60(), m, Side::left, material(1)),
                WheelRailPair(fixtures::s1002(), fixtures::uic60(), m, Side::right, material(1))}}} {}
  static ContactMaterial material(int model) {
    ContactMaterial c;
    if (model == 1) c.normal_model = NormalModel::kik_piotrowski;
    return c;
  }
};

const Pairs& pairs(int mounting) {
  static const Pairs vehicle(vehicle_mounting());
  static const Pairs benchmark(fixtures::benchmark_mounting());
  return mounting == 0 ? vehicle : benchmark;
}

// The rail's motion and the irregularity at the wheel (track frame), variant 0: at rest.
void set_rail(int variant, WheelOnRailKinematics& k) {
  if (variant == 0) return;
  k.rail.pose.y = 0.4e-3;
  k.rail.pose.z = 0.3e-3;
  k.rail.pose.roll = 1.5e-3;
  k.rail.rate.y = 0.02;
  k.rail.rate.z = -0.05;
  k.rail.rate.roll = 0.1;
  k.irregularity.pose.y = -0.3e-3;
  k.irregularity.pose.z = 0.5e-3;
  k.irregularity.rate.y = 0.01;
  k.irregularity.rate.z = 0.03;
}

struct Pose {
  int mounting = 0, rail_variant = 0;
  double y = 0, z = 0, roll = 0, yaw = 0;
};

// Everything but the pose follows from the pose: speed 350 km/h, 0.1 % longitudinal slip, the
// wheelset's rates, a 7 km curve's frame yaw rate when yawed.
WheelOnRailKinematics kinematics(const Pose& p) {
  WheelOnRailKinematics k;
  k.wheelset.pose.y = p.y;
  k.wheelset.pose.z = p.z;
  k.wheelset.pose.roll = p.roll;
  k.wheelset.pose.yaw = p.yaw;
  k.wheelset.rate.y = 0.01;
  k.wheelset.rate.z = 0.002;
  k.wheelset.rate.roll = -0.003;
  k.wheelset.rate.yaw = 0.002;
  k.speed = 97.2;
  k.rolling_speed = k.speed / pairs(p.mounting).mounting.nominal_radius * (1.0 - 1e-3);
  if (p.yaw != 0.0) {
    k.frame_yaw_rate = k.speed / 7000.0;
    k.frame_roll_rate = 1e-3;
  }
  set_rail(p.rail_variant, k);
  return k;
}

std::vector<Pose> recorded_poses() {
  std::vector<Pose> out;
  const std::array<double, 13> ys{-10.5e-3, -10e-3, -9e-3, -8.5e-3, -5e-3, -2e-3, 0.0,
                                  2e-3,     5e-3,   8.5e-3, 9e-3,   10e-3, 10.5e-3};
  const std::array<double, 3> yaws{0.0, 2.5e-3, -2.5e-3};
  const std::array<double, 2> depths{20e-6, 100e-6};
  for (int mounting = 0; mounting < 2; ++mounting)
    for (int rail_variant = 0; rail_variant < 2; ++rail_variant) {
      WheelOnRailKinematics k;
      set_rail(rail_variant, k);
      const RailPose rail{k.rail.pose.y + k.irregularity.pose.y,
                          k.rail.pose.z + k.irregularity.pose.z, k.rail.pose.roll};
      const RigidWheelset ws(pairs(mounting).left_geometry, pairs(mounting).right_geometry);
      for (const double y : ys)
        for (const double yaw : yaws) {
          const auto st = ws.equilibrium(y, yaw, rail, rail);
          for (const double depth : depths)
            out.push_back({mounting, rail_variant, y, st.pose.z + depth, st.pose.roll, yaw});
        }
    }
  return out;
}

struct Result {
  double n = 0, fx = 0, fy = 0, fz = 0, mz = 0;
  std::size_t patches = 0;
};

Result evaluate(const Pose& p, int model, int side) {
  WheelRailContactResult r;
  pairs(p.mounting).pairs[model][side].evaluate(kinematics(p), r);
  return {r.normal_force, r.force_on_wheelset[0], r.force_on_wheelset[1], r.force_on_wheelset[2],
          r.moment_on_wheelset[2], r.patch_count};
}

std::string data_path() {
  return std::string(TTDYN_SOURCE_DIR) + "/suites/unit/contact/data/contact_replay.csv";
}

void record(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr) << path;
  std::fprintf(f, "# Contact replay (suites/unit/contact/contact_replay_test.cpp): results of the "
                  "contact for recorded poses.\n"
                  "# Made by TTDYN_CONTACT_REPLAY_RECORD=<this file> unit_contact "
                  "--gtest_filter='ContactReplay.*' (release build).\n");
  if (const char* source = std::getenv("TTDYN_CONTACT_REPLAY_SOURCE"))
    std::fprintf(f, "# Source: %s\n", source);
  std::fprintf(f, "mounting,rail,y,z,roll,yaw,model,side,N,Fx,Fy,Fz,Mz,patches\n");
  for (const Pose& p : recorded_poses())
    for (int model = 0; model < 2; ++model)
      for (int side = 0; side < 2; ++side) {
        const Result r = evaluate(p, model, side);
        std::fprintf(f, "%d,%d,%.17g,%.17g,%.17g,%.17g,%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%zu\n",
                     p.mounting, p.rail_variant, p.y, p.z, p.roll, p.yaw, model, side, r.n, r.fx,
                     r.fy, r.fz, r.mz, r.patches);
      }
  std::fclose(f);
}

struct Row {
  Pose pose;
  int model = 0, side = 0;
  Result expected;
};

std::vector<Row> read_rows() {
  std::ifstream in(data_path());
  std::vector<Row> rows;
  bool header = true;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::istringstream s(line);
    Row r;
    char c = 0;
    s >> r.pose.mounting >> c >> r.pose.rail_variant >> c >> r.pose.y >> c >> r.pose.z >> c >>
        r.pose.roll >> c >> r.pose.yaw >> c >> r.model >> c >> r.side >> c >> r.expected.n >> c >>
        r.expected.fx >> c >> r.expected.fy >> c >> r.expected.fz >> c >> r.expected.mz >> c >>
        r.expected.patches;
    if (!s) ADD_FAILURE() << data_path() << ": cannot read the row '" << line << "'";
    rows.push_back(r);
  }
  return rows;
}

// |actual − expected| / max(|expected|, floor): the error against the tolerance's scale.
double scaled_error(double actual, double expected, double floor) {
  return std::abs(actual - expected) / std::max(std::abs(expected), floor);
}

TEST(ContactReplay, ReproducesTheRecordedForces) {
  if (const char* path = std::getenv("TTDYN_CONTACT_REPLAY_RECORD")) {
    record(path);
    GTEST_SKIP() << "recorded " << path;
  }
  const std::vector<Row> rows = read_rows();
  ASSERT_EQ(rows.size(), 4 * recorded_poses().size()) << data_path();
  std::array<double, 2> worst{};  // per normal model
  std::array<std::string, 2> worst_report;
  std::size_t in_contact = 0, two_patches = 0;
  for (const Row& row : rows) {
    const Result a = evaluate(row.pose, row.model, row.side);
    const Result& e = row.expected;
    EXPECT_EQ(a.patches, e.patches) << "pose y = " << row.pose.y << ", yaw = " << row.pose.yaw
                                    << ", model " << row.model << ", side " << row.side;
    in_contact += e.patches > 0;
    two_patches += e.patches > 1;
    const double force_floor = e.n > 0.0 ? e.n : 1.0;  // [N]; 1 N without contact
    const double r0 = pairs(row.pose.mounting).mounting.nominal_radius;
    const std::array<std::array<double, 3>, 5> checks{{{a.n, e.n, force_floor},
                                                       {a.fx, e.fx, force_floor},
                                                       {a.fy, e.fy, force_floor},
                                                       {a.fz, e.fz, force_floor},
                                                       {a.mz, e.mz, force_floor * r0}}};
    constexpr std::array<const char*, 5> names{"N", "F_x", "F_y", "F_z", "M_z"};
    for (std::size_t i = 0; i < checks.size(); ++i) {
      const double err = scaled_error(checks[i][0], checks[i][1], checks[i][2]);
      if (!(err <= worst[row.model])) {
        worst[row.model] = err;
        std::ostringstream s;
        s.precision(17);
        s << names[i] << " at mounting " << row.pose.mounting << ", rail " << row.pose.rail_variant
          << ", y = " << row.pose.y << ", z = " << row.pose.z << ", roll = " << row.pose.roll
          << ", yaw = " << row.pose.yaw << ", model " << row.model << ", side " << row.side
          << ": now " << checks[i][0] << ", recorded " << checks[i][1];
        worst_report[row.model] = s.str();
      }
    }
  }
  // The poses reach what they are meant to: most wheels in contact, some with two patches.
  EXPECT_GT(in_contact, rows.size() / 2);
  EXPECT_GT(two_patches, 0u);
  constexpr std::array<const char*, 2> models{"Hertz", "Kik–Piotrowski"};
  for (std::size_t m = 0; m < 2; ++m) {
    EXPECT_LE(worst[m], kReplayRelTol) << models[m] << ", worst: " << worst_report[m];
    std::printf("contact replay, %s: worst scaled error %.3g (%s)\n", models[m], worst[m],
                worst_report[m].c_str());
  }
  std::printf("contact replay: %zu evaluations (%zu in contact, %zu with two or more patches)\n",
              rows.size(), in_contact, two_patches);
}

}  // namespace contact_replay_test
