#include "veer_planner/path_check.hpp"

#include <cmath>
#include <cstdio>

#include "veer_core/cost_values.hpp"

namespace veer::planner {
namespace {

std::string describe(std::size_t i, const Pose2D& p) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), "pose %zu (%.2f, %.2f)", i, p.x, p.y);
  return buf;
}

}  // namespace

std::string pose_problem(const Pose2D& pose, const CostmapSpace& space) {
  if (space.pose_valid(pose)) return "";
  const veer::core::CostmapView& view = space.view();
  int mx, my;
  if (!view.world_to_map(pose.x, pose.y, mx, my)) return "is off the costmap";
  const uint8_t c = view.cost(mx, my);
  if (c == veer::core::kLethalObstacle) return "is in a lethal cell";
  if (c == veer::core::kNoInformation) return "is in an unknown cell (allow_unknown is false)";
  return "is in collision (the footprint overlaps an obstacle)";
}

std::optional<std::size_t> first_blocked_pose(const std::vector<Pose2D>& path,
                                              const CostmapSpace& space, std::size_t from_index,
                                              double lookahead_m) {
  if (from_index >= path.size()) return std::nullopt;
  if (!(lookahead_m > 0.0)) lookahead_m = 0.0;
  if (!space.pose_valid(path[from_index])) return from_index;
  double travelled = 0.0;
  for (std::size_t i = from_index + 1; i < path.size(); ++i) {
    if (travelled > lookahead_m) break;
    if (!space.pose_valid(path[i]) || !space.motion_valid(path[i - 1], path[i])) return i;
    travelled += std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
  }
  return std::nullopt;
}

bool path_blocked(const std::vector<Pose2D>& path, const veer::core::CostmapView& costmap,
                  const veer::core::Footprint& footprint, std::size_t from_index,
                  double lookahead_m, bool allow_unknown) {
  if (from_index >= path.size()) return false;
  if (costmap.empty()) return true;
  const CostmapSpace space(costmap, footprint, /*cost_weight=*/0.0, allow_unknown);
  return first_blocked_pose(path, space, from_index, lookahead_m).has_value();
}

std::string check_path(const std::vector<Pose2D>& path, const CostmapSpace& space,
                       double max_spacing) {
  if (path.empty()) return "the path is empty";
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Pose2D& p = path[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw)) {
      return "pose " + std::to_string(i) + " is not finite";
    }
    if (!space.pose_valid(p)) return describe(i, p) + " " + pose_problem(p, space);
    if (i == 0) continue;
    const double step = std::hypot(p.x - path[i - 1].x, p.y - path[i - 1].y);
    if (step > max_spacing * (1.0 + 1e-9)) {
      return describe(i, p) + " is " + std::to_string(step) + " m from the pose before";
    }
    if (!space.motion_valid(path[i - 1], Pose2D{p.x, p.y, path[i - 1].yaw})) {
      return "the motion to " + describe(i, p) + " crosses a blocked cell";
    }
    if (!space.turn_valid({p.x, p.y}, path[i - 1].yaw, p.yaw)) {
      return "the turn on the spot at " + describe(i, p) + " collides";
    }
  }
  return "";
}

}  // namespace veer::planner
