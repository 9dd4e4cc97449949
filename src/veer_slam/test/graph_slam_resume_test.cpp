// Resuming on a saved pose graph: a graph saved after one part of a walk (or of a log),
// loaded and resumed on the rest, keeps its submaps and nodes where they were, its submap ids
// continue, new nodes close loops against the loaded submaps (which also correct a start pose
// given wrong), and the map of both sessions agrees with the truth. The Intel case skips when
// ../shared/data is absent.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "test_world.hpp"
#include "veer_slam/slam_replay.hpp"

namespace veer::slam {
namespace {

namespace fs = std::filesystem;

std::string temp_path(const std::string& name) {
  return (fs::temp_directory_path() / ("veer_slam_resume_" + std::to_string(::getpid()) + "_" + name)).string();
}

// Loop closures from a node of the resumed session to a loaded submap.
std::size_t closures_to_loaded(const GlobalSlam& g) { return g.graph().loop_closures_to_frozen(); }

// The room walked for a lap, saved, loaded and resumed on the second lap from a start
// `start_error` off the truth.
struct Resumed {
  std::unique_ptr<GraphSlam> first, second;
};
Resumed resume_room(const Pose2D& start_error) {
  Resumed r;
  r.first = std::make_unique<GraphSlam>(test::small_submap_config());
  test::walk_room(*r.first, 0, 24);
  const std::string path = temp_path("room.vpg");
  r.first->global().save(path);
  r.second = std::make_unique<GraphSlam>(test::small_submap_config(),
                                         GlobalSlam::load(path, r.first->global().config()));
  fs::remove(path);
  test::walk_room(*r.second, 24, 48, start_error);
  return r;
}

TEST(GraphSlamResume, TheSecondLapClosesAgainstTheLoadedGraphAndKeepsItFrozen) {
  const Resumed r = resume_room(Pose2D{});
  const GlobalSlam& a = r.first->global();
  const GlobalSlam& b = r.second->global();
  ASSERT_EQ(b.graph().frozen_nodes(), a.num_nodes());
  ASSERT_EQ(b.graph().frozen_submaps(), a.num_submaps());
  EXPECT_GT(b.num_submaps(), a.num_submaps());
  for (std::size_t i = 0; i < b.num_submaps(); ++i) EXPECT_EQ(b.submaps()[i].first->id(), static_cast<int>(i));
  EXPECT_GT(closures_to_loaded(b), 5u);
  // The loaded poses did not move in the resumed session's solves.
  for (std::size_t i = 0; i < a.num_nodes(); ++i) {
    EXPECT_EQ(b.graph().node_pose(i).x, a.graph().node_pose(i).x);
    EXPECT_EQ(b.graph().node_pose(i).theta, a.graph().node_pose(i).theta);
  }
  for (std::size_t i = 0; i < a.num_submaps(); ++i) EXPECT_EQ(b.graph().submap_pose(i).y, a.graph().submap_pose(i).y);
  // The second lap is where the truth is, in the loaded graph's frame.
  const std::vector<Pose2D> t = r.second->trajectory();
  ASSERT_EQ(t.size(), 24u);
  for (int i = 0; i < 24; ++i) {
    EXPECT_NEAR(t[i].x, test::room_walk(24 + i).x, 0.03) << i;
    EXPECT_NEAR(t[i].y, test::room_walk(24 + i).y, 0.03) << i;
  }
  // Its map is the union of both sessions' submaps: the room's walls, as the whole walk maps them.
  auto whole = std::make_unique<GraphSlam>(test::small_submap_config());
  test::walk_room(*whole, 0, 48);
  const auto m = r.second->occupancy_map(), w = whole->occupancy_map();
  int agree = 0, occupied = 0;
  for (int y = 0; y < m.height; ++y) {
    for (int x = 0; x < m.width; ++x) {
      if (m.data[static_cast<std::size_t>(y) * m.width + x] < 65) continue;
      ++occupied;
      // The same world point in the whole walk's map, within a cell.
      const double wx = m.origin.x + (x + 0.5) * m.resolution, wy = m.origin.y + (y + 0.5) * m.resolution;
      const int cx = static_cast<int>(std::floor((wx - w.origin.x) / w.resolution));
      const int cy = static_cast<int>(std::floor((wy - w.origin.y) / w.resolution));
      bool near = false;
      for (int dy = -1; dy <= 1 && !near; ++dy) {
        for (int dx = -1; dx <= 1 && !near; ++dx) {
          const int u = cx + dx, v = cy + dy;
          near = u >= 0 && v >= 0 && u < w.width && v < w.height && w.data[static_cast<std::size_t>(v) * w.width + u] >= 65;
        }
      }
      agree += near;
    }
  }
  EXPECT_GT(occupied, 300);
  EXPECT_GT(agree, 0.95 * occupied);
}

TEST(GraphSlamResume, ClosuresToTheLoadedGraphCorrectAWrongStart) {
  const Pose2D error{0.15, -0.1, 0.05};
  const Resumed r = resume_room(error);
  EXPECT_GT(closures_to_loaded(r.second->global()), 5u);
  const std::vector<Pose2D> t = r.second->trajectory();
  // Local SLAM alone would carry the start's error through the lap; by its end the
  // closures have taken it out.
  EXPECT_NEAR(t.back().x, test::room_walk(47).x, 0.03);
  EXPECT_NEAR(t.back().y, test::room_walk(47).y, 0.03);
  EXPECT_NEAR(veer::localization::normalize_angle(t.back().theta - test::room_walk(47).theta), 0.0, 0.02);
}

TEST(GraphSlamResume, IntelSecondHalfOnTheFirstHalfsGraph) {
  const fs::path intel = fs::path(VEER_SHARED_DATA_DIR) / "carmen" / "intel-corrected.log.gz";
  if (!fs::exists(intel)) GTEST_SKIP() << intel << " is absent (../shared/data not here)";
  const auto log = veer::localization::read_carmen_log(intel.string());
  const std::size_t half = log.scans.size() / 2;
  SlamReplayOptions o;
  o.max_scans = half;
  GraphSlam first(GraphSlamConfig{});
  const SlamReplayResult a = replay_graph_slam(log, first, o);
  const std::string path = temp_path("intel.vpg");
  first.global().save(path);
  GraphSlam second(GraphSlamConfig{}, GlobalSlam::load(path, GraphSlamConfig{}.global));
  fs::remove(path);
  o.max_scans = 0;
  o.first_scan = half;
  const SlamReplayResult b = replay_graph_slam(log, second, o);
  EXPECT_EQ(a.scans + b.scans, log.scans.size());
  EXPECT_GT(closures_to_loaded(second.global()), 100u);
  // Both halves in the log's frame without alignment, as one run of the whole log is.
  std::vector<Pose2D> estimate = a.estimate, reference = a.reference;
  estimate.insert(estimate.end(), b.estimate.begin(), b.estimate.end());
  reference.insert(reference.end(), b.reference.begin(), b.reference.end());
  const double whole = veer::localization::unaligned_rmse(estimate, reference);
  EXPECT_LT(whole, 0.15);
  EXPECT_LT(b.error.ate_rmse_m, 0.1);
  RecordProperty("unaligned_rmse_m", std::to_string(whole));
}

}  // namespace
}  // namespace veer::slam
