// The per-step evaluation allocates nothing (house rule: nothing allocates inside a time loop).
// This test file replaces the global operator new of the unit_contact executable with a counting
// one; the count is only read around the calls under test.
#include <vector>
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "model/contact/rigid_wheelset.hpp"
#include "model/contact/wheel_rail_pair.hpp"
#include "suites/unit/contact/contact_fixtures.hpp"

#include "suites/support/counting_allocator.hpp"

namespace {
using namespace ttdyn::contact;

void evaluate_without_allocation(const ContactMaterial& material) {
  const WheelRailPair pair(fixtures::s1002(), fixtures::uic60(), fixtures::benchmark_mounting(),
                           Side::right, material);
  WheelOnRailKinematics k;
  k.speed = 80.0;
  k.rolling_speed = 80.0 / 0.46;
  k.wheelset.pose.z = 0.25e-3;
  WheelRailContactResult r;
  const long before = ttdyn::test::allocation_count();
  for (int i = 0; i < 50; ++i) {
    k.wheelset.pose.y = -8e-3 + 16e-3 * i / 49.0;  // tread and flange contacts, and separations
    k.wheelset.pose.yaw = 1e-3 * (i % 3 - 1);
    pair.evaluate(k, r);
  }
  EXPECT_EQ(ttdyn::test::allocation_count() - before, 0);
}

TEST(NoAllocation, WheelRailPairEvaluate) { evaluate_without_allocation(ContactMaterial{}); }

TEST(NoAllocation, WheelRailPairEvaluateKikPiotrowski) {
  ContactMaterial m;
  m.normal_model = NormalModel::kik_piotrowski;
  evaluate_without_allocation(m);
}

}  // namespace

// The allocation checks above are only meaningful if the counting operator new is the one linked.
TEST(CountingAllocator, CountsAHeapAllocationInThisProgram) {
  const long before = ttdyn::test::allocation_count();
  auto* p = new std::vector<double>(16);
  EXPECT_GE(ttdyn::test::allocation_count() - before, 1);
  delete p;
}
