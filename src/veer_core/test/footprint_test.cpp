// Footprints: radii of discs and polygons, padding, and the errors of bad polygons.
#include "veer_core/footprint.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace veer::core {
namespace {

TEST(Footprint, CircleRadiiIncludePadding) {
  const Footprint f = Footprint::circle(0.3, 0.05);
  EXPECT_TRUE(f.is_circle());
  EXPECT_TRUE(f.points().empty());
  EXPECT_DOUBLE_EQ(f.inscribed_radius(), 0.35);
  EXPECT_DOUBLE_EQ(f.circumscribed_radius(), 0.35);
  EXPECT_DOUBLE_EQ(f.padding(), 0.05);
}

TEST(Footprint, RectangleRadii) {
  // 0.6 m long, 0.4 m wide, base_link 0.1 m behind the centre.
  const Footprint f = Footprint::polygon_from_flat({0.4, 0.2, 0.4, -0.2, -0.2, -0.2, -0.2, 0.2});
  EXPECT_FALSE(f.is_circle());
  ASSERT_EQ(f.points().size(), 4u);
  EXPECT_DOUBLE_EQ(f.inscribed_radius(), 0.2);
  EXPECT_DOUBLE_EQ(f.circumscribed_radius(), std::hypot(0.4, 0.2));
}

TEST(Footprint, PaddingMovesPointsAwayFromBothAxes) {
  const Footprint f = Footprint::polygon_from_flat({0.3, 0.2, -0.3, 0.2, -0.3, -0.2, 0.3, -0.2}, 0.1);
  EXPECT_DOUBLE_EQ(f.points()[0].x(), 0.4);
  EXPECT_DOUBLE_EQ(f.points()[0].y(), 0.3);
  EXPECT_DOUBLE_EQ(f.points()[2].x(), -0.4);
  EXPECT_DOUBLE_EQ(f.points()[2].y(), -0.3);
  EXPECT_DOUBLE_EQ(f.inscribed_radius(), 0.3);
  EXPECT_DOUBLE_EQ(f.circumscribed_radius(), 0.5);
}

TEST(Footprint, TriangleInscribedRadiusIsTheNearestEdge) {
  const Footprint f = Footprint::polygon_from_flat({1.0, 0.0, -0.5, 1.0, -0.5, -1.0});
  EXPECT_NEAR(f.inscribed_radius(), 0.5, 1e-12);
  EXPECT_NEAR(f.circumscribed_radius(), std::hypot(0.5, 1.0), 1e-12);
}

std::string error_of(const std::vector<double>& xy, double padding = 0.0) {
  try {
    Footprint::polygon_from_flat(xy, padding);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Footprint, BadPolygonsAreClearErrors) {
  EXPECT_NE(error_of({0.1, 0.1, -0.1, 0.1}).find("at least 3 points, got 2"), std::string::npos);
  EXPECT_NE(error_of({0.1, 0.1, -0.1}).find("pairs"), std::string::npos);
  EXPECT_NE(error_of({1.0, 1.0, 2.0, 1.0, 2.0, 2.0}).find("origin"), std::string::npos);
  EXPECT_NE(error_of({0.1, 0.1, -0.1, 0.1, 0.0, -0.1}, -0.1).find("padding"), std::string::npos);
  EXPECT_NE(error_of({0.1, NAN, -0.1, 0.1, 0.0, -0.1}).find("finite"), std::string::npos);
  EXPECT_THROW(Footprint::circle(-0.1), std::invalid_argument);
}

}  // namespace
}  // namespace veer::core
