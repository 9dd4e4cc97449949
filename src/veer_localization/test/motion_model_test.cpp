// The odometry motion model: samples centre on the odometry step and their spread follows
// alpha1..alpha4 as the model says.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "veer_localization/motion_model.hpp"

namespace veer::localization {
namespace {

struct Stats {
  double mean_x{0}, mean_y{0}, mean_t{0}, var_trans{0}, var_t{0};
};

Stats sample_stats(const Pose2D& before, const Pose2D& after, const DiffDriveNoise& n, int count) {
  std::mt19937 rng(42);
  std::vector<Pose2D> s;
  for (int i = 0; i < count; ++i) s.push_back(sample_motion({0, 0, 0}, before, after, n, rng));
  Stats st;
  for (const auto& p : s) {
    st.mean_x += p.x / count;
    st.mean_y += p.y / count;
    st.mean_t += p.theta / count;
  }
  for (const auto& p : s) {
    const double tr = std::hypot(p.x, p.y) - std::hypot(st.mean_x, st.mean_y);
    st.var_trans += tr * tr / count;
    st.var_t += (p.theta - st.mean_t) * (p.theta - st.mean_t) / count;
  }
  return st;
}

TEST(MotionModel, DecomposesASteps) {
  const OdometryStep s = decompose({1, 1, 0.5}, {1 + std::cos(0.5), 1 + std::sin(0.5), 0.8});
  EXPECT_NEAR(s.trans, 1.0, 1e-9);
  EXPECT_NEAR(s.rot1, 0.0, 1e-9);
  EXPECT_NEAR(s.rot2, 0.3, 1e-9);
  const OdometryStep turn = decompose({0, 0, 0}, {0.001, 0, 1.0});  // in place
  EXPECT_DOUBLE_EQ(turn.rot1, 0.0);
  EXPECT_NEAR(turn.rot2, 1.0, 1e-9);
}

TEST(MotionModel, NoNoiseIsExact) {
  std::mt19937 rng(1);
  const Pose2D p = sample_motion({2, 3, M_PI / 2}, {0, 0, 0}, {1, 0, 0.2}, DiffDriveNoise{0, 0, 0, 0}, rng);
  EXPECT_NEAR(p.x, 2.0, 1e-9);
  EXPECT_NEAR(p.y, 4.0, 1e-9);
  EXPECT_NEAR(p.theta, M_PI / 2 + 0.2, 1e-9);
}

TEST(MotionModel, StraightStepStatistics) {
  // 1 m straight: translation variance alpha3 * 1, heading variance 2 * alpha2 * 1 (two
  // rotations, each alpha2 * trans^2).
  DiffDriveNoise n{0.0, 0.01, 0.04, 0.0};
  const Stats st = sample_stats({0, 0, 0}, {1, 0, 0}, n, 20000);
  EXPECT_NEAR(st.mean_x, 1.0, 0.01);
  EXPECT_NEAR(st.mean_y, 0.0, 0.01);
  EXPECT_NEAR(st.mean_t, 0.0, 0.005);
  EXPECT_NEAR(st.var_trans, 0.04, 0.004);
  EXPECT_NEAR(st.var_t, 0.02, 0.002);
}

TEST(MotionModel, RotationStatistics) {
  // A turn in place of 1 rad: heading variance alpha1 * 1 (rot2 only), translation variance
  // alpha4 * 1.
  DiffDriveNoise n{0.05, 0.0, 0.0, 0.01};
  const Stats st = sample_stats({0, 0, 0}, {0, 0, 1.0}, n, 20000);
  EXPECT_NEAR(st.mean_t, 1.0, 0.01);
  EXPECT_NEAR(st.var_t, 0.05, 0.005);
  // |trans| of a zero-mean Gaussian of variance 0.01: mean sqrt(2/pi) * 0.1.
  EXPECT_NEAR(std::hypot(st.mean_x, st.mean_y), 0.0, 0.01);
  // Backwards is not a half turn: 1 m back keeps the heading.
  const Stats back = sample_stats({0, 0, 0}, {-1, 0, 0}, DiffDriveNoise{0.2, 0.0, 0.0, 0.0}, 2000);
  EXPECT_NEAR(back.mean_x, -1.0, 0.02);
  EXPECT_LT(back.var_t, 1e-6);
}

}  // namespace
}  // namespace veer::localization
