#include "veer_planner/planner_config.hpp"

#include <algorithm>
#include <cmath>

namespace veer::planner {

const std::vector<std::string>& planner_names() {
  static const std::vector<std::string> names = {"hybrid",           "astar",    "rrtstar",
                                                 "informed_rrtstar", "prmstar",  "lazyprmstar",
                                                 "bitstar",          "abitstar", "rrtconnect"};
  return names;
}

bool is_known_planner(const std::string& name) {
  const auto& names = planner_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string PlannerConfig::validate() const {
  if (!is_known_planner(planner)) {
    std::string known;
    for (const std::string& n : planner_names()) known += (known.empty() ? "" : ", ") + n;
    return "unknown planner '" + planner + "' (known: " + known + ")";
  }
  if (!(std::isfinite(time_budget_s) && time_budget_s > 0.0)) {
    return "time_budget_s must be a positive number of seconds, got " +
           std::to_string(time_budget_s);
  }
  if (!(std::isfinite(cost_weight) && cost_weight >= 0.0)) {
    return "cost_weight must be finite and not negative, got " + std::to_string(cost_weight);
  }
  if (!(std::isfinite(goal_tolerance_m) && goal_tolerance_m >= 0.0)) {
    return "goal_tolerance_m must be finite and not negative, got " +
           std::to_string(goal_tolerance_m);
  }
  return "";
}

}  // namespace veer::planner
