#include "veer_navigator/goal_check.hpp"

#include <cmath>
#include <sstream>

#include "veer_core/cost_values.hpp"

namespace veer::nav {

std::string check_goal(const veer::core::CostmapView& view, double x, double y,
                       bool allow_unknown) {
  std::ostringstream where;
  where << "the goal (" << x << ", " << y << ") in '" << view.frame_id() << "'";
  if (!std::isfinite(x) || !std::isfinite(y)) return where.str() + " is not a finite position";
  if (view.empty()) return "the global costmap is empty";
  int mx = 0, my = 0;
  if (!view.world_to_map(x, y, mx, my)) {
    const Eigen::Vector2d lo = view.origin();
    const double w = view.size_x() * view.resolution(), h = view.size_y() * view.resolution();
    std::ostringstream s;
    s << where.str() << " is outside the global costmap, which spans x " << lo.x() << " to "
      << lo.x() + w << " and y " << lo.y() << " to " << lo.y() + h;
    return s.str();
  }
  const uint8_t c = view.cost(mx, my);
  if (c == veer::core::kLethalObstacle) return where.str() + " is in an obstacle";
  if (c == veer::core::kNoInformation && !allow_unknown) return where.str() + " is in unknown space";
  return {};
}

double remaining_length(const std::vector<Eigen::Vector2d>& path, const Eigen::Vector2d& p) {
  if (path.empty()) return 0.0;
  size_t nearest = 0;
  double best = (path[0] - p).squaredNorm();
  for (size_t i = 1; i < path.size(); ++i) {
    const double d = (path[i] - p).squaredNorm();
    if (d < best) {
      best = d;
      nearest = i;
    }
  }
  double length = std::sqrt(best);
  for (size_t i = nearest + 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

}  // namespace veer::nav
