// The ride quantities of the sensitivity study (tools/harness/study/ride_sensitivity.hpp) on
// synthetic floor accelerations with known closed-form answers.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "model/metrics/sperling.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/study/ride_sensitivity.hpp"

namespace ride_quantities_test {
using namespace ttdyn;
using harness::study::ride_quantities;

constexpr double kRate = 200.0;  // Hz
constexpr double kDuration = 21.5;  // s: from 1.5 s on, 20 s = five 4 s segments and four 5 s windows

// Adds a channel with a(t) = Σ amplitude·sin(2π f t).
void add(system::ChannelTable& t, const std::string& name,
         std::initializer_list<std::pair<double, double>> tones) {
  system::Channel c;
  c.name = name;
  c.unit = "m/s2";
  for (const double time : t.channels.front().values) {
    double a = 0.0;
    for (const auto& [amplitude, f] : tones) a += amplitude * std::sin(2.0 * std::numbers::pi * f * time);
    c.values.push_back(a);
  }
  t.channels.push_back(c);
}

system::ChannelTable series() {
  system::ChannelTable t;
  system::Channel time;
  time.name = "t";
  time.unit = "s";
  for (int i = 0; i < static_cast<int>(kDuration * kRate); ++i) time.values.push_back(i / kRate);
  t.channels.push_back(time);
  return t;
}

// Band power of a tone on a Welch line (4 s segments: 0.25 Hz lines) is its mean square a²/2 —
// Parseval, since a periodic Hann window spreads it over the line and its two neighbours only, all
// inside 0.5–4 Hz; a 10 Hz tone's three lines lie outside. The mean over the two floor points.
TEST(RideQuantities, BandPowerIsTheMeanSquareOfTheTonesInsideTheBand) {
  auto t = series();
  add(t, "car2.body.floor1.ay", {{0.10, 2.0}, {0.50, 10.0}});
  add(t, "car2.body.floor2.ay", {{0.20, 1.0}});
  add(t, "car2.body.floor1.az", {{0.05, 3.0}});
  add(t, "car2.body.floor2.az", {{0.05, 3.0}, {0.30, 0.25}});  // 0.25 Hz: its lines at 0–0.5 Hz
  const auto q = ride_quantities(t);
  ASSERT_EQ(q.size(), 1u);
  EXPECT_EQ(q[0].car, 2);
  EXPECT_NEAR(q[0].lateral_band_power, 0.5 * (0.10 * 0.10 / 2 + 0.20 * 0.20 / 2), 1e-9);
  // The 0.25 Hz tone's upper neighbour line, 0.5 Hz, is inside the band: the periodic Hann window
  // gives a tone on line k0 2/3 of its power there and 1/6 on each of k0 ± 1, so 1/6 is counted.
  const double tone_3hz = 0.05 * 0.05 / 2;
  const double tone_025hz_in_band = (1.0 / 6.0) * 0.30 * 0.30 / 2;  // its line at 0.5 Hz
  EXPECT_NEAR(q[0].vertical_band_power, 0.5 * (tone_3hz + tone_3hz + tone_025hz_in_band), 1e-9);
}

// Sperling: the larger of the two floor points, each as the metrics library gives it.
TEST(RideQuantities, SperlingIsTheLargerOfTheTwoFloorPoints) {
  auto t = series();
  add(t, "car1.body.floor1.ay", {{0.3, 2.0}});
  add(t, "car1.body.floor2.ay", {{0.6, 2.0}});
  add(t, "car1.body.floor1.az", {{0.4, 5.0}});
  add(t, "car1.body.floor2.az", {{0.2, 5.0}});
  const auto q = ride_quantities(t);
  ASSERT_EQ(q.size(), 1u);
  const auto from = static_cast<std::ptrdiff_t>(1.5 * kRate);
  auto w = [&](const char* name, metrics::RideDirection d) {
    const auto& v = t[name].values;
    return metrics::sperling_index({v.begin() + from, v.end()}, 1.0 / kRate, d).W_max;
  };
  EXPECT_DOUBLE_EQ(q[0].lateral_sperling, w("car1.body.floor2.ay", metrics::RideDirection::lateral));
  EXPECT_DOUBLE_EQ(q[0].vertical_sperling, w("car1.body.floor1.az", metrics::RideDirection::vertical));
  // W grows as a^0.3 (W ∝ (a³/f·F(f))^0.1): twice the amplitude, 2^0.3 the index.
  EXPECT_NEAR(q[0].lateral_sperling / w("car1.body.floor1.ay", metrics::RideDirection::lateral),
              std::pow(2.0, 0.3), 1e-9);
}

TEST(RideQuantities, MissingChannelsOrAShortRecordAreRefused) {
  auto t = series();
  add(t, "car1.body.floor1.ay", {{0.1, 2.0}});
  EXPECT_THROW(ride_quantities(t), harness::InputError);  // floor2 and az missing
  add(t, "car1.body.floor2.ay", {{0.1, 2.0}});
  add(t, "car1.body.floor1.az", {{0.1, 2.0}});
  add(t, "car1.body.floor2.az", {{0.1, 2.0}});
  harness::study::RideOptions late;
  late.from_s = 19.0;  // 2.5 s left: less than a 4 s segment
  EXPECT_THROW(ride_quantities(t, late), harness::InputError);
}

}  // namespace ride_quantities_test
