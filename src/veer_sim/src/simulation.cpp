#include "veer_sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace veer::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

void require(bool ok, const char* field, const std::string& reason) {
  if (!ok) throw std::invalid_argument(std::string("SimulationConfig.") + field + ": " + reason);
}

double wrap_angle(double a) { return std::remainder(a, 2.0 * kPi); }

// Two independent streams from one seed: the laser's and the odometry's.
std::mt19937_64 stream(uint64_t seed, uint64_t which) {
  std::seed_seq seq{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32),
                    static_cast<uint32_t>(which)};
  return std::mt19937_64(seq);
}

// Names a static shape of the world: obstacles come first in file order, then the walls.
std::string describe_static(const World& world, int index) {
  std::ostringstream out;
  if (index < static_cast<int>(world.obstacles.size())) {
    out << "obstacle " << index;
    if (world.obstacles[index].line > 0) out << " (line " << world.obstacles[index].line << ")";
  } else {
    static const char* kWalls[] = {"bottom", "top", "left", "right"};
    const int w = index - static_cast<int>(world.obstacles.size());
    out << "the " << (w >= 0 && w < 4 ? kWalls[w] : "outer") << " wall";
  }
  return out.str();
}

}  // namespace

const char* to_string(Outcome outcome) {
  switch (outcome) {
    case Outcome::Running: return "running";
    case Outcome::Succeeded: return "succeeded";
    case Outcome::Collided: return "collided";
    case Outcome::TimedOut: return "timed_out";
    case Outcome::Aborted: return "aborted";
  }
  return "unknown";
}

std::optional<double> barn_score(const World& world, Outcome outcome, double time_s) {
  if (!world.reference_path_length) return std::nullopt;
  if (outcome != Outcome::Succeeded) return 0.0;
  // 2.0 m/s is the BARN robot's top speed.
  const double ot = *world.reference_path_length / 2.0;
  return ot / std::clamp(time_s, 2.0 * ot, 8.0 * ot);
}

void SimulationConfig::validate() const {
  robot.validate();
  laser.validate();
  require(std::isfinite(physics_rate_hz) && physics_rate_hz > 0.0 && physics_rate_hz <= 10000.0,
          "physics_rate_hz", "must lie in (0, 10000]");
  require(std::isfinite(odometry_rate_hz) && odometry_rate_hz > 0.0, "odometry.rate_hz",
          "must be positive");
  require(odometry_rate_hz <= physics_rate_hz, "odometry.rate_hz",
          "must not exceed physics_rate_hz");
  require(laser.rate_hz <= physics_rate_hz, "laser.rate_hz", "must not exceed physics_rate_hz");
  require(odometry.v_stddev_per_mps >= 0.0 && odometry.w_stddev_per_radps >= 0.0,
          "odometry", "noise must not be negative");
  require(odometry.slip_fraction >= 0.0 && odometry.slip_fraction < 1.0, "odometry.slip",
          "must lie in [0, 1)");
  require(index_cell_size > 0.0, "index_cell_size", "must be positive");
}

Simulation::Simulation(World world, SimulationConfig config)
    : world_(std::move(world)),
      config_((config.validate(), std::move(config))),
      index_(world_, config_.index_cell_size),
      robot_(config_.robot, world_.start),
      odometry_(config_.odometry),
      laser_(config_.laser),
      laser_rng_(stream(config_.seed, 1)),
      odometry_rng_(stream(config_.seed, 2)) {
  step_ns_ = static_cast<int64_t>(std::llround(1e9 / config_.physics_rate_hz));
  deadline_s_ = world_.time_limit_s;
  index_.set_moving(world_, 0.0);
  clearance_ = index_.clearance(robot_.footprint());
  min_clearance_ = clearance_;
  check_outcome();
}

bool Simulation::set_command(double v, double w) {
  if (finished() && (!going_on_ || outcome_ == Outcome::Collided)) return false;
  return robot_.set_command(v, w, time());
}

bool Simulation::due(int64_t& next_ns, int64_t& count, double rate_hz) {
  if (t_ns_ < next_ns) return false;
  // The k-th item falls at round(k / rate) seconds, so that periods do not drift.
  while (next_ns <= t_ns_) {
    ++count;
    next_ns = static_cast<int64_t>(std::llround(static_cast<double>(count) * 1e9 / rate_hz));
  }
  return true;
}

StepEvents Simulation::poll_due() {
  StepEvents e;
  e.odometry = due(next_odom_ns_, odom_count_, config_.odometry_rate_hz);
  e.scan = due(next_scan_ns_, scan_count_, config_.laser.rate_hz);
  return e;
}

StepEvents Simulation::step() {
  if (finished()) return {};
  advance();
  refresh();
  return poll_due();
}

void Simulation::advance() {
  if (finished()) return;
  const double t0 = time();
  const double dt = static_cast<double>(step_ns_) * 1e-9;
  const Pose2D before = robot_.pose();
  robot_.step(dt, t0);
  odometry_.update(robot_.v(), robot_.w(), dt, odometry_rng_);
  ++steps_;
  t_ns_ = steps_ * step_ns_;
  run_ns_ += step_ns_;
  path_length_ += std::hypot(robot_.pose().x - before.x, robot_.pose().y - before.y);
  abs_v_integral_ += std::abs(robot_.v()) * dt;
  max_speed_ = std::max(max_speed_, std::abs(robot_.v()));
}

StepEvents Simulation::go_on(int64_t t_ns) {
  if (!finished()) return {};
  going_on_ = true;
  const double dt = static_cast<double>(step_ns_) * 1e-9;
  while (steps_ < t_ns / step_ns_) {
    if (outcome_ == Outcome::Collided) {
      robot_.reset(robot_.pose(), 0.0, 0.0, time());
      odometry_.update(0.0, 0.0, 0.0, odometry_rng_);  // at rest, nothing integrated, no draw
    } else {
      robot_.step(dt, time());
      odometry_.update(robot_.v(), robot_.w(), dt, odometry_rng_);
    }
    ++steps_;
    t_ns_ = steps_ * step_ns_;
  }
  place_moving_shapes();
  return poll_due();
}

void Simulation::place_moving_shapes() {
  index_.set_moving(world_, time());
  if (!others_.empty()) {
    std::vector<Shape> moving = index_.moving_shapes();
    moving.insert(moving.end(), others_.begin(), others_.end());
    index_.set_moving_shapes(std::move(moving));
  }
}

void Simulation::refresh() {
  if (finished()) return;
  place_moving_shapes();
  clearance_ = index_.clearance(robot_.footprint());
  min_clearance_ = std::min(min_clearance_, clearance_);
  check_outcome();
}

void Simulation::set_other_robots(std::vector<Polygon> footprints, std::vector<std::string> names) {
  if (names.size() != footprints.size()) {
    throw std::invalid_argument("set_other_robots: " + std::to_string(footprints.size()) +
                                " footprints but " + std::to_string(names.size()) + " names");
  }
  others_ = std::move(footprints);
  other_names_ = std::move(names);
  refresh();
}

bool Simulation::set_goal(const Goal& goal, double time_limit_s, std::string* why) {
  auto refuse = [why](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  if (outcome_ == Outcome::Collided) return refuse("the robot collided: " + outcome_reason_);
  if (!std::isfinite(goal.x) || !std::isfinite(goal.y) || !(goal.xy_tolerance > 0.0)) {
    return refuse("the goal is not finite or its tolerance not positive");
  }
  if (!std::isfinite(time_limit_s) || time_limit_s <= 0.0) {
    return refuse("the time limit must be positive");
  }
  world_.goal = goal;
  deadline_s_ = time() + time_limit_s;
  outcome_ = Outcome::Running;
  outcome_reason_.clear();
  ++goals_set_;
  check_outcome();
  if (why) why->clear();
  return true;
}

Scan Simulation::scan() { return laser_.scan(index_, robot_.pose(), laser_rng_); }

double Simulation::distance_to_goal() const {
  return std::hypot(robot_.pose().x - world_.goal.x, robot_.pose().y - world_.goal.y);
}

std::string Simulation::describe_contact(const ObstacleIndex::Contact& c) const {
  if (!c.moving) return describe_static(world_, c.index);
  const int dynamic = static_cast<int>(world_.dynamic_obstacles.size());
  if (c.index >= dynamic && c.index - dynamic < static_cast<int>(other_names_.size())) {
    return "robot " + other_names_[c.index - dynamic];
  }
  return "moving obstacle " + std::to_string(c.index);
}

void Simulation::check_outcome() {
  if (finished()) return;
  if (const auto c = index_.contact(robot_.footprint())) {
    ++collisions_;
    collision_contact_ = *c;
    std::ostringstream why;
    why << "the footprint touched " << describe_contact(*c)
        << " at (" << robot_.pose().x << ", " << robot_.pose().y << ")";
    finish(Outcome::Collided, why.str());
    return;
  }
  const Goal& g = world_.goal;
  bool at_goal = distance_to_goal() <= g.xy_tolerance;
  if (at_goal && g.yaw && g.yaw_tolerance) {
    at_goal = std::abs(wrap_angle(robot_.pose().yaw - *g.yaw)) <= *g.yaw_tolerance;
  }
  if (at_goal) {
    finish(Outcome::Succeeded, "the robot reached the goal");
    return;
  }
  if (time() >= deadline_s_) {
    std::ostringstream why;
    why << "the time limit of " << world_.time_limit_s << " s passed "
        << distance_to_goal() << " m from the goal";
    finish(Outcome::TimedOut, why.str());
  }
}

bool Simulation::teleport(const Pose2D& pose, std::string* why) {
  auto refuse = [why](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  std::ostringstream where;
  where << "(" << pose.x << ", " << pose.y << ", yaw " << pose.yaw << ")";
  if (finished()) return refuse("the run is over (" + std::string(to_string(outcome_)) + ")");
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.yaw)) {
    return refuse("the pose " + where.str() + " is not finite");
  }
  if (world_.bounds) {
    const Bounds& b = *world_.bounds;
    if (pose.x < b.xmin || pose.x > b.xmax || pose.y < b.ymin || pose.y > b.ymax) {
      std::ostringstream out;
      out << where.str() << " is outside the world [" << b.xmin << ", " << b.xmax << "] x ["
          << b.ymin << ", " << b.ymax << "]";
      return refuse(out.str());
    }
  }
  const Pose2D target{pose.x, pose.y, wrap_angle(pose.yaw)};
  if (const auto c = index_.contact(config_.robot.footprint_at(target))) {
    return refuse("the footprint at " + where.str() + " would touch " + describe_contact(*c));
  }
  // Set down at rest; the command in force stays (the controller's next one replaces it).
  const double cmd_v = robot_.command_v(), cmd_w = robot_.command_w();
  const double cmd_t = robot_.last_command_time();
  robot_.reset(target, 0.0, 0.0, cmd_t);
  robot_.set_command(cmd_v, cmd_w, cmd_t);
  ++teleports_;
  last_teleport_t_ = time();
  clearance_ = index_.clearance(robot_.footprint());
  min_clearance_ = std::min(min_clearance_, clearance_);
  check_outcome();
  if (why) why->clear();
  return true;
}

bool Simulation::recover(const Pose2D& pose, std::string* why) {
  if (outcome_ != Outcome::Collided) {
    if (why) *why = "the robot has not collided (" + std::string(to_string(outcome_)) + ")";
    return false;
  }
  outcome_ = Outcome::Running;
  if (!teleport(pose, why)) {
    outcome_ = Outcome::Collided;
    return false;
  }
  return true;
}

void Simulation::abort(const std::string& reason) {
  if (finished()) return;
  finish(Outcome::Aborted, reason.empty() ? "the navigation stack gave up" : reason);
}

void Simulation::finish(Outcome outcome, const std::string& reason) {
  outcome_ = outcome;
  outcome_reason_ = reason;
  outcome_time_ = time();
}

}  // namespace veer::sim
