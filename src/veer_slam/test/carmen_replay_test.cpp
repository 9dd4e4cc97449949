// SLAM on the shipped Intel log (scans plus odometry): the trajectory error stays under the
// target. Skips when ../shared/data is absent.
#include <gtest/gtest.h>

#include <filesystem>

#include "veer_slam/slam_replay.hpp"

namespace veer::slam {
namespace {

namespace fs = std::filesystem;

TEST(CarmenReplay, IntelAteUnderTarget) {
  const fs::path path = fs::path(VEER_SHARED_DATA_DIR) / "carmen" / "intel-corrected.log.gz";
  if (!fs::exists(path)) GTEST_SKIP() << path << " is absent (../shared/data not here)";
  const auto log = veer::localization::read_carmen_log(path.string());
  HectorSlam slam(HectorSlamConfig{});
  const SlamReplayResult r = replay_slam(log, slam);
  EXPECT_EQ(r.scans, 910u);
  EXPECT_GT(r.matched, 900u);
  EXPECT_LT(r.error.ate_rmse_m, 0.10);
  EXPECT_LT(r.error.rpe_trans_m, 0.08);
  EXPECT_LT(r.error.rpe_rot_rad, 0.02);
  RecordProperty("ate_rmse_m", std::to_string(r.error.ate_rmse_m));
}

TEST(CarmenReplay, OdometryAloneIsFarWorse) {
  // The comparison that shows matching does the work: dead reckoning on the same log.
  const fs::path path = fs::path(VEER_SHARED_DATA_DIR) / "carmen" / "intel-corrected.log.gz";
  if (!fs::exists(path)) GTEST_SKIP() << path << " is absent (../shared/data not here)";
  const auto log = veer::localization::read_carmen_log(path.string());
  std::vector<Pose2D> odom, ref;
  for (const auto& s : log.scans) {
    odom.push_back(s.odometry);
    ref.push_back(s.reference);
  }
  EXPECT_GT(veer::localization::trajectory_error(odom, ref).ate_rmse_m, 1.0);
}

}  // namespace
}  // namespace veer::slam
