// End to end on the Intel log: a map built from the log's scans at its reference poses, then
// AMCL over the first scans of the same log from the first pose. Skips without ../shared/data.
#include <gtest/gtest.h>

#include <filesystem>

#include "veer_localization/amcl_replay.hpp"
#include "veer_slam/slam_replay.hpp"

namespace veer::slam {
namespace {

namespace fs = std::filesystem;
namespace loc = veer::localization;

TEST(AmclOnIntel, ProductModelTracksTheLog) {
  const fs::path path = fs::path(VEER_SHARED_DATA_DIR) / "carmen" / "intel-corrected.log.gz";
  if (!fs::exists(path)) GTEST_SKIP() << path << " is absent (../shared/data not here)";
  const auto log = loc::read_carmen_log(path.string());
  HectorSlam mapper(HectorSlamConfig{});
  SlamReplayOptions so;
  so.reference_poses = true;
  replay_slam(log, mapper, so);
  const loc::OccupancyMap map = mapper.occupancy_map();
  loc::AmclConfig c;
  c.laser_model = "likelihood_field_product";
  loc::AmclReplayOptions ro;
  ro.max_scans = 200;
  const auto r = loc::replay_amcl(log, map, c, ro);
  EXPECT_LT(r.unaligned_rmse_m, 0.15);
  // Nav2's flat sum-of-cubes model loses track on this log (scans ~0.55 m and 0.3 rad apart);
  // nav2_amcl has no lost-robot detection.
  loc::AmclConfig nav2;
  nav2.lost_fit = 0.0;
  const auto flat = loc::replay_amcl(log, map, nav2, ro);
  EXPECT_GT(flat.unaligned_rmse_m, r.unaligned_rmse_m);
}

}  // namespace
}  // namespace veer::slam
