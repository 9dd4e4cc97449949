#include "ompl_planning.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>

#include "veer_planner/path_smoothing.hpp"

namespace veer::planner::detail {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

Eigen::Vector2d to_point(const ob::State* s) {
  const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  return {v[0], v[1]};
}

void set_point(ob::State* s, const Eigen::Vector2d& p) {
  double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  v[0] = p.x();
  v[1] = p.y();
}

/// A state is valid when its point is CostmapSpace::point_valid.
class CostmapValidityChecker : public ob::StateValidityChecker {
 public:
  CostmapValidityChecker(const ob::SpaceInformationPtr& si, const CostmapSpace& space)
      : ob::StateValidityChecker(si), space_(space) {}
  bool isValid(const ob::State* state) const override {
    return space_.point_valid(to_point(state));
  }

 private:
  const CostmapSpace& space_;
};

/// A motion is valid when CostmapSpace::motion_valid says so: exact over the cells, not
/// sampled at a resolution.
class CostmapMotionValidator : public ob::MotionValidator {
 public:
  CostmapMotionValidator(ob::SpaceInformation* si, const CostmapSpace& space)
      : ob::MotionValidator(si), space_(space) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = space_.motion_valid(to_point(s1), to_point(s2));
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    const Eigen::Vector2d a = to_point(s1), b = to_point(s2);
    if (space_.motion_valid(a, b)) {
      ++valid_;
      return true;
    }
    ++invalid_;
    // The last valid point, searched at half-cell steps.
    const double len = (b - a).norm();
    const int steps = std::max(1, static_cast<int>(std::ceil(len / (0.5 * space_.resolution()))));
    double last_t = 0.0;
    for (int k = 1; k < steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      if (!space_.motion_valid(a, a + (b - a) * t)) break;
      last_t = t;
    }
    last_valid.second = last_t;
    if (last_valid.first != nullptr) set_point(last_valid.first, a + (b - a) * last_t);
    return false;
  }

 private:
  const CostmapSpace& space_;
};

/// Path length plus integrated costmap cost: CostmapSpace::motion_cost. Derived from the path
/// length objective because its heuristics (straight-line distance) and its informed sampler
/// stay admissible: a motion never costs less than its length.
class CostmapObjective : public ob::PathLengthOptimizationObjective {
 public:
  CostmapObjective(const ob::SpaceInformationPtr& si, const CostmapSpace& space)
      : ob::PathLengthOptimizationObjective(si), space_(space) {
    description_ = "path length plus integrated costmap cost";
  }
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override {
    return ob::Cost(space_.motion_cost(to_point(s1), to_point(s2)));
  }

 private:
  const CostmapSpace& space_;
};

using PlannerAllocator = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;

const std::map<std::string, PlannerAllocator>& allocators() {
  static const std::map<std::string, PlannerAllocator> table = {
      {"rrtstar", [](const auto& si) { return std::make_shared<og::RRTstar>(si); }},
      {"informed_rrtstar",
       [](const auto& si) { return std::make_shared<og::InformedRRTstar>(si); }},
      {"prmstar", [](const auto& si) { return std::make_shared<og::PRMstar>(si); }},
      {"lazyprmstar", [](const auto& si) { return std::make_shared<og::LazyPRMstar>(si); }},
      {"bitstar", [](const auto& si) { return std::make_shared<og::BITstar>(si, "kBITstar"); }},
      {"abitstar", [](const auto& si) { return std::make_shared<og::ABITstar>(si, "kABITstar"); }},
      {"rrtconnect", [](const auto& si) { return std::make_shared<og::RRTConnect>(si); }},
  };
  return table;
}

/// The plane of the costmap as an OMPL problem setting.
struct OmplSetting {
  ob::SpaceInformationPtr si;
  ob::OptimizationObjectivePtr objective;
};

OmplSetting make_setting(const CostmapSpace& space) {
  const veer::core::CostmapView& view = space.view();
  auto plane = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, view.origin().x());
  bounds.setLow(1, view.origin().y());
  bounds.setHigh(0, view.origin().x() + view.geometry().size_x_metres());
  bounds.setHigh(1, view.origin().y() + view.geometry().size_y_metres());
  plane->setBounds(bounds);
  OmplSetting setting;
  setting.si = std::make_shared<ob::SpaceInformation>(plane);
  setting.si->setStateValidityChecker(std::make_shared<CostmapValidityChecker>(setting.si, space));
  setting.si->setMotionValidator(std::make_shared<CostmapMotionValidator>(setting.si.get(), space));
  setting.si->setup();
  if (space.has_soft_costs()) {
    setting.objective = std::make_shared<CostmapObjective>(setting.si, space);
  } else {
    setting.objective = std::make_shared<ob::PathLengthOptimizationObjective>(setting.si);
  }
  return setting;
}

ob::PlannerTerminationCondition until(Clock::time_point deadline) {
  return ob::PlannerTerminationCondition([deadline] { return Clock::now() > deadline; });
}

std::vector<Eigen::Vector2d> points_of(const og::PathGeometric& path) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(path.getStateCount());
  for (std::size_t i = 0; i < path.getStateCount(); ++i)
    points.push_back(to_point(path.getState(i)));
  return points;
}

og::PathGeometric path_of(const ob::SpaceInformationPtr& si,
                          const std::vector<Eigen::Vector2d>& points) {
  og::PathGeometric path(si);
  ob::State* s = si->allocState();
  for (const Eigen::Vector2d& p : points) {
    set_point(s, p);
    path.append(s);
  }
  si->freeState(s);
  return path;
}

}  // namespace

bool is_ompl_planner(const std::string& name) { return allocators().count(name) > 0; }

OmplOutcome plan_with_ompl(const std::string& name, const CostmapSpace& space,
                           const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                           Clock::time_point deadline) {
  OmplOutcome outcome;
  const auto it = allocators().find(name);
  if (it == allocators().end()) return outcome;
  OmplSetting setting = make_setting(space);
  auto problem = std::make_shared<ob::ProblemDefinition>(setting.si);
  ob::ScopedState<> from(setting.si->getStateSpace()), to(setting.si->getStateSpace());
  set_point(from.get(), start);
  set_point(to.get(), goal);
  problem->setStartAndGoalStates(from, to);
  problem->setOptimizationObjective(setting.objective);
  ob::PlannerPtr planner = it->second(setting.si);
  // OMPL 1.5's LazyPRM (and LazyPRMstar) frees the states of its roadmap in clear() only, not in
  // its destructor (ompl/ompl#833): each plan's roadmap leaked. Every planner is cleared before
  // it goes (the solution path holds copies of its states).
  struct ClearAtExit {
    ob::Planner& planner;
    ~ClearAtExit() { planner.clear(); }
  } clear_at_exit{*planner};
  planner->setProblemDefinition(problem);
  planner->setup();
  const ob::PlannerStatus status = planner->solve(until(deadline));
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !problem->hasExactSolution()) {
    return outcome;
  }
  const auto* path = problem->getSolutionPath()->as<og::PathGeometric>();
  outcome.points = points_of(*path);
  outcome.solved = outcome.points.size() >= 2;
  return outcome;
}

std::vector<Eigen::Vector2d> simplify_with_ompl(const std::vector<Eigen::Vector2d>& points,
                                                const CostmapSpace& space,
                                                Clock::time_point deadline) {
  if (points.size() <= 2) return points;
  OmplSetting setting = make_setting(space);
  og::PathSimplifier simplifier(setting.si, ob::GoalPtr(), setting.objective);
  std::vector<Eigen::Vector2d> best = points;
  double best_cost = polyline_cost(best, space);
  // Vertex reduction compares lengths only: keep its result when the cost did not rise.
  og::PathGeometric path = path_of(setting.si, best);
  simplifier.reduceVertices(path);
  std::vector<Eigen::Vector2d> reduced = points_of(path);
  const double reduced_cost = polyline_cost(reduced, space);
  // OMPL checks motions only; a polygon's turns on the spot are checked here.
  if (reduced_cost <= best_cost && (!space.heading_matters() || polyline_valid(reduced, space))) {
    best = std::move(reduced);
    best_cost = reduced_cost;
  }
  if (Clock::now() > deadline || best.size() <= 2) return best;
  og::PathGeometric shortcut = path_of(setting.si, best);
  simplifier.shortcutPath(shortcut);
  std::vector<Eigen::Vector2d> shortened = points_of(shortcut);
  if (polyline_cost(shortened, space) <= best_cost &&
      (!space.heading_matters() || polyline_valid(shortened, space))) {
    best = std::move(shortened);
  }
  return best;
}

}  // namespace veer::planner::detail
