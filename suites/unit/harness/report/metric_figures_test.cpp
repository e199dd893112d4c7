// Figure builders for PSD and metric-vs-speed plots (tools/harness/report/metric_figures.hpp).
#include <gtest/gtest.h>

#include <stdexcept>

#include "tools/harness/report/metric_figures.hpp"

namespace metric_figures_test {

using namespace ttdyn::harness;

TEST(MetricFigures, PsdIsLogLogAndDropsUndrawableLines) {
  ttdyn::metrics::Spectrum s{{0.0, 0.5, 1.0, 1.5, 2.0}, {1.0, 2e-3, 0.0, 4e-3, 5e-3}};
  const auto fig = psd_figure("v2_psd_az", "car-body vertical acceleration", "f [Hz]",
                              "PSD [(m/s2)^2/Hz]", {{"VTM", &s}}, 0.0, 1.8);
  EXPECT_TRUE(fig.logx);
  EXPECT_TRUE(fig.logy);
  ASSERT_EQ(fig.series.size(), 1u);
  // f = 0 (log axis), the zero density at 1 Hz and the line above f_max are left out.
  EXPECT_EQ(fig.series[0].x, (std::vector<double>{0.5, 1.5}));
  EXPECT_EQ(fig.series[0].y, (std::vector<double>{2e-3, 4e-3}));
  EXPECT_THROW(psd_figure("bad name", "", "", "", {{"x", &s}}), std::invalid_argument);
  EXPECT_THROW(psd_figure("ok", "", "", "", {{"x", nullptr}}), std::invalid_argument);
}

TEST(MetricFigures, MetricVsSpeedWithLimitLine) {
  const auto fig = metric_vs_speed_figure(
      "v4_qp", "max derailment coefficient", "Q/P [-]",
      {{"VTM", {200, 300, 400}, {0.2, 0.3, 0.45}}, {"TTM leading", {250, 350}, {0.25, 0.4}}}, 0.8, "limit 0.8");
  EXPECT_FALSE(fig.logx);
  EXPECT_EQ(fig.xlabel, "speed [km/h]");
  ASSERT_EQ(fig.series.size(), 3u);
  EXPECT_EQ(fig.series[0].style, "linespoints");
  EXPECT_EQ(fig.series[2].x, (std::vector<double>{200, 400}));  // spans all speeds
  EXPECT_EQ(fig.series[2].y, (std::vector<double>{0.8, 0.8}));
  EXPECT_THROW(metric_vs_speed_figure("x", "", "", {{"a", {200, 300}, {1.0}}}), std::invalid_argument);
  EXPECT_THROW(metric_vs_speed_figure("x", "", "", {}), std::invalid_argument);
}

}  // namespace metric_figures_test
