#include "veer_navigator/nav2_error_codes.hpp"

namespace veer::nav {

namespace {

bool has(const std::string& text, const char* part) { return text.find(part) != std::string::npos; }

}  // namespace

uint16_t goal_error_code(const std::string& why) {
  if (has(why, "is outside the global costmap") || has(why, "not finite")) {
    return nav2_error::kGoalOutsideMap;
  }
  if (has(why, "is in an obstacle") || has(why, "is in unknown space")) {
    return nav2_error::kGoalOccupied;
  }
  if (has(why, "has no transform") || has(why, "not in global_frame")) {
    return nav2_error::kTfError;
  }
  return nav2_error::kPlannerUnknown;
}

uint16_t abort_error_code(const std::string& reason) {
  if (has(reason, "the planner gave up")) return nav2_error::kNoValidPath;
  if (has(reason, "no plan from the planner within")) return nav2_error::kPlannerTimeout;
  if (has(reason, "a sensor fault stopped the controller")) return nav2_error::kNoValidControl;
  if (has(reason, "gave up after")) {
    return has(reason, "no admissible velocity") ? nav2_error::kPatienceExceeded
                                                 : nav2_error::kFailedToMakeProgress;
  }
  return nav2_error::kFollowPathUnknown;
}

}  // namespace veer::nav
