// Footprints: radii of discs and polygons, padding, and the errors of bad polygons.
#include "veer_core/footprint.hpp"
#include "veer_core/footprint_checker.hpp"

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

namespace {

// A 2 m x 2 m map of 0.05 m cells with one lethal cell whose centre is at (1.025, 1.025).
struct OneCell {
  OneCell() : costs(40 * 40, veer::core::kFreeSpace) {
    g.size_x = g.size_y = 40;
    g.resolution = 0.05;
    g.origin = {0.0, 0.0};
    costs[g.index(20, 20)] = veer::core::kLethalObstacle;
  }
  veer::core::CostmapView view() const { return {g, "map", costs.data()}; }
  veer::core::GridGeometry g;
  std::vector<uint8_t> costs;
};

TEST(FootprintClearance, SignedDistanceToTheNearestLethalCell) {
  OneCell m;
  const auto v = m.view();
  const auto disc = veer::core::Footprint::circle(0.2);
  const veer::core::FootprintChecker dc(v, disc);
  EXPECT_NEAR(dc.clearance(0.525, 1.025, 0.0, 1.0), 0.3, 1e-9);
  EXPECT_NEAR(dc.clearance(0.925, 1.025, 0.0, 1.0), -0.1, 1e-9) << "inside: negative";
  EXPECT_DOUBLE_EQ(dc.clearance(0.1, 0.1, 0.0, 0.2), 0.2) << "nothing within the horizon";
  // A 0.6 x 0.2 box: its reach depends on the heading.
  const auto box = veer::core::Footprint::polygon({{0.3, 0.1}, {-0.3, 0.1}, {-0.3, -0.1}, {0.3, -0.1}});
  const veer::core::FootprintChecker bc(v, box);
  EXPECT_NEAR(bc.clearance(0.625, 1.025, 0.0, 1.0), 0.1, 1e-9);   // nose 0.1 m short
  EXPECT_NEAR(bc.clearance(0.625, 1.025, M_PI / 2, 1.0), 0.3, 1e-9);  // turned: its side
  EXPECT_NEAR(bc.clearance(0.825, 1.025, 0.0, 1.0), -0.1, 1e-9);  // 0.1 m deep
  EXPECT_TRUE(bc.clearance(0.825, 1.025, 0.0, 1.0) < bc.clearance(0.725, 1.025, 0.0, 1.0));
}

}  // namespace
