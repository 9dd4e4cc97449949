#include "veer_planner/movingai.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "veer_core/cost_values.hpp"

namespace veer::planner {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what);
}

bool is_free(char c) { return c == '.' || c == 'G' || c == 'S'; }

}  // namespace

MovingAiMap load_movingai_map(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, "cannot open the map file");
  int height = -1, width = -1;
  std::string word;
  bool have_type = false;
  while (in >> word) {
    if (word == "type") {
      std::string type;
      in >> type;
      have_type = true;
    } else if (word == "height") {
      in >> height;
    } else if (word == "width") {
      in >> width;
    } else if (word == "map") {
      break;
    } else {
      fail(path, "unexpected header word '" + word + "'");
    }
    if (!in) fail(path, "bad header after '" + word + "'");
  }
  if (!have_type || word != "map") fail(path, "the header lacks 'type' or 'map'");
  if (width <= 0 || height <= 0) fail(path, "the header needs a positive width and height");
  MovingAiMap map;
  map.geometry.size_x = width;
  map.geometry.size_y = height;
  map.geometry.resolution = 1.0;
  map.geometry.origin = Eigen::Vector2d::Zero();
  map.costs.assign(map.geometry.cell_count(), veer::core::kLethalObstacle);
  std::string row;
  std::getline(in, row);  // The rest of the "map" line.
  for (int y = 0; y < height; ++y) {
    if (!std::getline(in, row))
      fail(path, "only " + std::to_string(y) + " of " + std::to_string(height) + " map rows");
    if (!row.empty() && row.back() == '\r') row.pop_back();
    if (static_cast<int>(row.size()) != width) {
      fail(path, "map row " + std::to_string(y) + " has " + std::to_string(row.size()) +
                     " characters, not " + std::to_string(width));
    }
    for (int x = 0; x < width; ++x) {
      if (is_free(row[x])) map.costs[map.geometry.index(x, y)] = veer::core::kFreeSpace;
    }
  }
  return map;
}

std::vector<MovingAiQuery> load_movingai_scenario(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, "cannot open the scenario file");
  std::string line;
  if (!std::getline(in, line) || line.rfind("version", 0) != 0) {
    fail(path, "the first line is not 'version ...'");
  }
  std::vector<MovingAiQuery> queries;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::istringstream fields(line);
    MovingAiQuery q;
    std::string map_name;
    int width, height;
    if (!(fields >> q.bucket >> map_name >> width >> height >> q.start_x >> q.start_y >> q.goal_x >>
          q.goal_y >> q.optimal_length)) {
      fail(path, "line " + std::to_string(number) + " does not hold 9 fields");
    }
    queries.push_back(q);
  }
  return queries;
}

}  // namespace veer::planner
