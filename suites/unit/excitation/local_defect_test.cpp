// Local defects (docs/model.md §8): shape, exact derivative vs finite differences, the slope jump of the
// single-period sine at its ends, zero outside, both rails, direction.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "model/excitation/local_defect.hpp"

namespace ex = ttdyn::excitation;

namespace {
ex::LocalDefectParameters v1(ex::DefectShape shape, ex::DefectDirection dir = ex::DefectDirection::vertical) {
  ex::LocalDefectParameters p;  // the paper's V1 defect: 20 m, 10 mm, starting at 100 m
  p.shape = shape;
  p.direction = dir;
  p.wavelength = 20.0;
  p.amplitude = 0.010;
  p.start = 100.0;
  return p;
}
}  // namespace

TEST(LocalDefect, SineShapeAndSupport) {
  const ex::LocalDefect d(v1(ex::DefectShape::sine));
  // Quarter points of one period: +A (a dip, z down) at L/4, −A at 3L/4; the double roundings of
  // sin(π/2) are exact to 1 ulp.
  EXPECT_NEAR(d.z(105.0), 0.010, 1e-17);
  EXPECT_NEAR(d.z(115.0), -0.010, 1e-17);
  EXPECT_NEAR(d.z(100.0), 0.0, 1e-18);
  EXPECT_NEAR(d.z(120.0), 0.0, 1e-17);  // sin(2π) in double ≈ −2.4e-16·A
  EXPECT_EQ(d.z(99.999), 0.0);
  EXPECT_EQ(d.z(120.001), 0.0);
  EXPECT_EQ(d.dz_ds(99.999), 0.0);
  EXPECT_EQ(d.dz_ds(120.001), 0.0);
}

TEST(LocalDefect, ExactDerivativeMatchesCentralDifference) {
  for (auto shape : {ex::DefectShape::sine, ex::DefectShape::versine}) {
    const ex::LocalDefect d(v1(shape));
    const double h = 1e-4;  // m; truncation h²·A·k³/6 ≈ 5e-13, rounding 1e-16·A/h = 1e-14
    for (double s = 100.01; s < 119.99; s += 0.37) {
      const double fd = (d.z(s + h) - d.z(s - h)) / (2 * h);
      EXPECT_NEAR(d.dz_ds(s), fd, 1e-11) << "s = " << s;
    }
  }
}

TEST(LocalDefect, SineHasTheSlopeJumpOfDesign8AtBothEnds) {
  const ex::LocalDefect d(v1(ex::DefectShape::sine));
  const double jump = 2.0 * M_PI * 0.010 / 20.0;  // 2πA/L = 3.14 mrad (docs/model.md §8)
  EXPECT_NEAR(jump, 3.1416e-3, 1e-7);
  EXPECT_NEAR(d.dz_ds(100.0) - d.dz_ds(100.0 - 1e-9), jump, 1e-12);  // entry: 0 → +2πA/L
  EXPECT_NEAR(d.dz_ds(120.0) - d.dz_ds(120.0 + 1e-9), jump, 1e-12);  // exit: +2πA/L → 0
  // At 300 km/h that is the vertical velocity step of docs/model.md §8: 0.26 m/s.
  EXPECT_NEAR(jump * 300.0 / 3.6, 0.26, 0.005);
}

TEST(LocalDefect, VersineIsSmoothAtTheEnds) {
  const ex::LocalDefect d(v1(ex::DefectShape::versine));
  EXPECT_NEAR(d.z(110.0), 0.010, 1e-17);  // deepest point A at mid-length
  EXPECT_NEAR(d.z(100.0), 0.0, 1e-18);
  EXPECT_NEAR(d.dz_ds(100.0), 0.0, 1e-18);
  EXPECT_NEAR(d.dz_ds(120.0), 0.0, 1e-17);
  EXPECT_GE(d.z(107.3), 0.0);  // a dip everywhere for A > 0
}

TEST(LocalDefect, DirectionAndBothRails) {
  const ex::LocalDefect vert(v1(ex::DefectShape::sine));
  const ex::LocalDefect lat(v1(ex::DefectShape::sine, ex::DefectDirection::lateral));
  const auto w = vert.at(103.0), l = lat.at(103.0);
  EXPECT_GT(w.left.vertical, 0.0);
  EXPECT_EQ(w.left.vertical, w.right.vertical);
  EXPECT_EQ(w.left.d_vertical_ds, w.right.d_vertical_ds);
  EXPECT_EQ(w.left.lateral, 0.0);
  EXPECT_EQ(w.right.d_lateral_ds, 0.0);
  EXPECT_EQ(l.left.vertical, 0.0);
  EXPECT_EQ(l.left.lateral, w.left.vertical);  // same shape, moved to the lateral direction
  EXPECT_EQ(l.right.lateral, w.left.vertical);
  EXPECT_EQ(l.right.d_lateral_ds, w.left.d_vertical_ds);
  EXPECT_EQ(vert.rail_at(ex::Rail::right, 103.0).vertical, w.right.vertical);
}

TEST(LocalDefect, RefusesBadParametersNamingTheField) {
  auto p = v1(ex::DefectShape::sine);
  p.wavelength = 0.0;
  try {
    ex::LocalDefect d(p);
    FAIL() << "accepted wavelength 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("irregularity.wavelength"), std::string::npos);
  }
  p = v1(ex::DefectShape::sine);
  p.amplitude = NAN;
  EXPECT_THROW(ex::LocalDefect{p}, std::invalid_argument);
}
