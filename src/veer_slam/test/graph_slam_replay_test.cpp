// SLAM with loop closure on the shipped Intel log: loop closure takes the trajectory error of
// local SLAM into submaps down under the bound; bad records are reported with their line
// and skipped or used as the replay can. Skips when ../shared/data is absent.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "veer_slam/slam_replay.hpp"

namespace veer::slam {
namespace {

namespace fs = std::filesystem;

fs::path intel() { return fs::path(VEER_SHARED_DATA_DIR) / "carmen" / "intel-corrected.log.gz"; }

TEST(GraphSlamReplay, IntelLoopClosureBringsAteUnderTheBound) {
  if (!fs::exists(intel())) GTEST_SKIP() << intel() << " is absent (../shared/data not here)";
  const auto log = veer::localization::read_carmen_log(intel().string());
  GraphSlam slam(GraphSlamConfig{});
  const SlamReplayResult r = replay_graph_slam(log, slam);
  EXPECT_EQ(r.scans, 910u);
  EXPECT_EQ(r.skipped, 0u);
  EXPECT_GT(r.matched, 900u);
  EXPECT_GT(r.loop_closures, 200u);
  EXPECT_LT(r.error.ate_rmse_m, 0.075);
  RecordProperty("ate_rmse_m", std::to_string(r.error.ate_rmse_m));

  // The same local SLAM without closures drifts: the graph is what brings the error down.
  GraphSlamConfig open;
  open.global.loop_closure = false;
  GraphSlam local_only(open);
  const SlamReplayResult o = replay_graph_slam(log, local_only);
  EXPECT_EQ(o.loop_closures, 0u);
  EXPECT_GT(o.error.ate_rmse_m, 3.0 * r.error.ate_rmse_m);
}

TEST(GraphSlamReplay, BadRecordsAreNamedAndSkippedOrUsed) {
  if (!fs::exists(intel())) GTEST_SKIP() << intel() << " is absent (../shared/data not here)";
  auto log = veer::localization::read_carmen_log(intel().string());
  log.scans.resize(60);
  log.scans[10].ranges.resize(90);                              // another beam count
  log.scans[20].ranges[3] = std::numeric_limits<float>::quiet_NaN();
  log.scans[20].ranges[4] = -1.0f;                              // NaN and a negative range
  for (std::size_t i = 30; i < log.scans.size(); ++i) log.scans[i].timestamp += 1000.0;  // a gap
  std::vector<std::pair<std::size_t, std::string>> warnings;
  SlamReplayOptions o;
  o.on_warning = [&](std::size_t line, const std::string& w) { warnings.emplace_back(line, w); };
  GraphSlam slam(GraphSlamConfig{});
  const SlamReplayResult r = replay_graph_slam(log, slam, o);
  EXPECT_EQ(r.scans, 59u);
  EXPECT_EQ(r.skipped, 1u);
  auto said = [&](std::size_t scan, const std::string& what) {
    for (const auto& [line, w] : warnings) {
      if (line == log.scans[scan].line && w.find(what) != std::string::npos) return true;
    }
    return false;
  };
  EXPECT_TRUE(said(10, "90 beams, the first scan 180: record skipped"));
  EXPECT_TRUE(said(20, "2 NaN, infinite or negative ranges"));
  EXPECT_TRUE(said(30, "time steps from"));
  EXPECT_EQ(r.warnings, warnings.size());
  // The rest of the log is used as usual.
  EXPECT_LT(r.error.ate_rmse_m, 0.2);
}

TEST(GraphSlamReplay, AnEmptyLogIsAnError) {
  veer::localization::CarmenLog empty;
  GraphSlam slam(GraphSlamConfig{});
  EXPECT_THROW(replay_graph_slam(empty, slam), std::invalid_argument);
}

}  // namespace
}  // namespace veer::slam
