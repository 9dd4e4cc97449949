// The pose graph file: what is saved loads back the same (poses, constraints, the map); a
// file of another version, a truncated file and a file that is no pose graph are errors that
// name the file and the reason.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "test_world.hpp"
#include "veer_slam/graph_slam.hpp"

namespace veer::slam {
namespace {

namespace fs = std::filesystem;

// SLAM over a walk round the room twice, with small submaps so that some finish and the
// second round closes loops against the first.
std::unique_ptr<GraphSlam> walked_room() {
  auto slam = std::make_unique<GraphSlam>(test::small_submap_config());
  test::walk_room(*slam, 0, 48);
  return slam;
}

std::string temp_path(const std::string& name) {
  return (fs::temp_directory_path() / ("veer_slam_" + std::to_string(::getpid()) + "_" + name)).string();
}

TEST(GlobalSlamFile, SavedGraphLoadsBackTheSame) {
  const auto slam = walked_room();
  const GlobalSlam& g = slam->global();
  ASSERT_GT(g.stats().loop_closures, 0u);
  const std::string path = temp_path("graph.vpg");
  g.save(path);
  const auto loaded = GlobalSlam::load(path, g.config());
  ASSERT_EQ(loaded->num_nodes(), g.num_nodes());
  ASSERT_EQ(loaded->graph().num_submaps(), g.graph().num_submaps());
  ASSERT_EQ(loaded->graph().constraints().size(), g.graph().constraints().size());
  for (std::size_t i = 0; i < g.num_nodes(); ++i) {
    EXPECT_EQ(loaded->graph().node_pose(i).x, g.graph().node_pose(i).x);
    EXPECT_EQ(loaded->graph().node_pose(i).theta, g.graph().node_pose(i).theta);
    EXPECT_EQ(loaded->node_local_pose(i).y, g.node_local_pose(i).y);
  }
  const auto a = assemble_map(g.submaps(), 0.05), b = assemble_map(loaded->submaps(), 0.05);
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.data, b.data);
  for (const auto& [submap, pose] : loaded->submaps()) EXPECT_TRUE(submap->finished());
  fs::remove(path);
}

TEST(GlobalSlamFile, BadFilesAreNamedErrors) {
  const auto slam = walked_room();
  const std::string path = temp_path("bad.vpg");
  auto expect_error = [&](const std::string& what) {
    try {
      GlobalSlam::load(path, slam->global().config());
      ADD_FAILURE() << "no error, expected " << what;
    } catch (const std::runtime_error& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind(path + ": ", 0), 0u) << m;
      EXPECT_NE(m.find(what), std::string::npos) << m;
    }
  };
  slam->global().save(path);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << "veer_pose_graph 2\n" << bytes.substr(bytes.find('\n') + 1);
  }
  expect_error("pose graph version 2, this build reads version 1");
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << bytes.substr(0, bytes.size() / 2);
  }
  expect_error("truncated in");
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << "P5 10 10 255\n";
  }
  expect_error("not a pose graph file");
  fs::remove(path);
  expect_error("cannot open");
}

}  // namespace
}  // namespace veer::slam
