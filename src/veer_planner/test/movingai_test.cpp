// MovingAI maps and scenarios: loading, bad files, and a development map's first queries
// against their optimal octile lengths.
#include "veer_planner/movingai.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>

#include "veer_planner/global_planner.hpp"

namespace veer::planner {
namespace {

#ifndef VEER_SHARED_DATA_DIR
#error "VEER_SHARED_DATA_DIR must be defined by the build (see CMakeLists.txt)"
#endif

const std::string kMovingAi = VEER_SHARED_DATA_DIR "/movingai/";

bool have(const std::string& path) { return std::ifstream(path).good(); }

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(MovingAi, LoadsASmallMap) {
  const std::string path =
      write_temp("veer_planner_small.map", "type octile\nheight 2\nwidth 3\nmap\n.@G\nST.\n");
  const MovingAiMap m = load_movingai_map(path);
  EXPECT_EQ(m.geometry.size_x, 3);
  EXPECT_EQ(m.geometry.size_y, 2);
  EXPECT_DOUBLE_EQ(m.geometry.resolution, 1.0);
  const auto view = m.view();
  EXPECT_EQ(view.cost(0, 0), veer::core::kFreeSpace);
  EXPECT_EQ(view.cost(1, 0), veer::core::kLethalObstacle);
  EXPECT_EQ(view.cost(2, 0), veer::core::kFreeSpace);       // 'G'
  EXPECT_EQ(view.cost(0, 1), veer::core::kFreeSpace);       // 'S'
  EXPECT_EQ(view.cost(1, 1), veer::core::kLethalObstacle);  // 'T'
}

TEST(MovingAi, BadFilesAreReportedWithTheirName) {
  const std::string short_rows =
      write_temp("veer_planner_bad.map", "type octile\nheight 3\nwidth 3\nmap\n...\n..\n");
  try {
    load_movingai_map(short_rows);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("veer_planner_bad.map: map row 1 has 2 characters"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(load_movingai_map(::testing::TempDir() + "no_such.map"), std::runtime_error);
  const std::string bad_scen =
      write_temp("veer_planner_bad.scen", "version 1\n0\tm.map\t3\t3\t0\t0\t1\n");
  EXPECT_THROW(load_movingai_scenario(bad_scen), std::runtime_error);
}

// The first queries of a development map: A* finds exactly the optimal octile length; the
// hybrid planner finds a path no longer than it (an any-angle path may cut corners).
void check_first_queries(const std::string& name, std::size_t count) {
  const std::string map_path = kMovingAi + name, scen_path = kMovingAi + name + ".scen";
  if (!have(map_path) || !have(scen_path)) GTEST_SKIP() << "no MovingAI data at " << map_path;
  const MovingAiMap map = load_movingai_map(map_path);
  const std::vector<MovingAiQuery> queries = load_movingai_scenario(scen_path);
  ASSERT_GE(queries.size(), count);
  const auto view = map.view();
  PlannerConfig grid;
  grid.planner = "astar";
  const GlobalPlanner astar(grid);
  const GlobalPlanner hybrid{PlannerConfig{}};
  for (std::size_t i = 0; i < count; ++i) {
    const MovingAiQuery& q = queries[i];
    SCOPED_TRACE(name + " query " + std::to_string(i));
    const PlanResult a = astar.plan(view, q.start(), q.goal());
    ASSERT_TRUE(a.ok) << a.error;
    EXPECT_NEAR(a.length, q.optimal_length, 1e-4 + 1e-6 * q.optimal_length);
    const PlanResult h = hybrid.plan(view, q.start(), q.goal());
    ASSERT_TRUE(h.ok) << h.error;
    EXPECT_LE(h.length, q.optimal_length + 1e-4);
  }
}

TEST(MovingAi, ArenaFirstQueriesMatchTheirOptimalLengths) { check_first_queries("arena.map", 40); }

TEST(MovingAi, Den312dFirstQueriesMatchTheirOptimalLengths) {
  check_first_queries("den312d.map", 40);
}

}  // namespace
}  // namespace veer::planner
