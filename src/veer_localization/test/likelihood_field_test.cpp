// The likelihood field: exact distances to the nearest obstacle, the cap, and the beam model.
#include <gtest/gtest.h>

#include <cmath>

#include "synthetic_world.hpp"
#include "veer_localization/likelihood_field.hpp"

namespace veer::localization {
namespace {

TEST(LikelihoodField, DistancesToTheNearestObstacle) {
  OccupancyMap m;
  m.resolution = 0.1;
  m.width = 50;
  m.height = 40;
  m.data.assign(50 * 40, 0);
  m.data[20 * 50 + 10] = 100;  // one obstacle cell, centre (1.05, 2.05)
  const LikelihoodField f(m, 2.0);
  EXPECT_NEAR(f.distance(1.05, 2.05), 0.0, 1e-6);
  EXPECT_NEAR(f.distance(1.55, 2.05), 0.5, 1e-6);
  EXPECT_NEAR(f.distance(1.35, 2.45), 0.5, 1e-6);  // 3-4-5 diagonal: exact, not chamfer
  EXPECT_NEAR(f.distance(4.5, 3.5), 2.0, 1e-6);    // capped
  EXPECT_NEAR(f.distance(-3.0, 0.0), 2.0, 1e-6);   // outside the map
  // Unknown cells are not obstacles.
  m.data[0] = -1;
  EXPECT_NEAR(LikelihoodField(m, 2.0).distance(0.05, 0.05), std::min(2.0, std::hypot(1.0, 2.0)),
              1e-6);
}

TEST(LikelihoodField, BeamModelValues) {
  const double z_hit = 0.5, z_rand = 0.5, sigma = 0.2, range_max = 10.0;
  EXPECT_NEAR(LikelihoodField::beam_likelihood(0.0, z_hit, z_rand, sigma, range_max), 0.55, 1e-12);
  EXPECT_NEAR(LikelihoodField::beam_likelihood(0.2, z_hit, z_rand, sigma, range_max),
              0.5 * std::exp(-0.5) + 0.05, 1e-12);
  EXPECT_NEAR(LikelihoodField::beam_likelihood(5.0, z_hit, z_rand, sigma, range_max), 0.05, 1e-9);
}

TEST(LikelihoodField, TheTruePoseScoresBest) {
  const OccupancyMap m = test::room_map();
  AmclConfig c;
  Amcl amcl(c, m);
  const Pose2D truth{4.0, 4.5, 0.3};
  const RangeScan s = test::scan_at(m, truth);
  const double at_truth = amcl.measurement_likelihood(truth, s);
  for (const Pose2D off : {Pose2D{4.2, 4.5, 0.3}, Pose2D{4.0, 4.3, 0.3}, Pose2D{4.0, 4.5, 0.4}}) {
    EXPECT_GT(at_truth, amcl.measurement_likelihood(off, s));
  }
  // The upper bound: every one of the beams used on an obstacle.
  EXPECT_LE(at_truth, 1.0 + 60 * std::pow(0.5 + 0.5 / 12.0, 3) + 1e-9);
}

}  // namespace
}  // namespace veer::localization
