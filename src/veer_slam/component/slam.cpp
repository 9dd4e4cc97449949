// veer_slam::Slam: SLAM with loop closure as a component. The scan callback runs local SLAM
// (Hector-style matching into submaps, odometry from tf as the initial guess when
// use_odometry) and hands each new node and finished submap to global SLAM (loop-closure
// search, pose-graph optimisation with Ceres) in a thread of its own through a queue, so
// that the callback never waits for the optimiser; the optimiser's result arrives as new
// submap poses and a new map -> local correction. The map (the union of the submaps at their
// optimised poses) is published at map_publish_period; map -> odom on tf after every scan.
//
// Topics:
//   subscribes scan (sensor_msgs/LaserScan, sensor data), tf (odom -> base_link,
//              base_link -> the scan's frame)
//   publishes  map (nav_msgs/OccupancyGrid, reliable, transient local, depth 1),
//              tf (map -> odom)
// Parameters: declared in the constructor, one line each.
#include <cmath>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <nav_msgs/msg/occupancy_grid.hpp>
#include <optional>
#include <sensor_msgs/msg/laser_scan.hpp>
#include <thread>

#include "veer_localization/ros_conversions.hpp"
#include "veer_runtime/component.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/tf.hpp"
#include "veer_slam/global_slam.hpp"
#include "veer_slam/local_slam.hpp"

namespace veer_slam {

using veer::FloatingPointRange;
using veer::IntegerRange;
namespace conv = veer::localization::ros;
using veer::localization::Pose2D;

class Slam : public veer::Component {
 public:
  explicit Slam(const veer::ComponentOptions& options) : veer::Component(options) {
    auto& p = node().parameters();
    veer::slam::LocalSlamConfig& c = local_config_;
    veer::slam::GlobalSlamConfig& g = global_config_;
    c.submap.resolution = p.declare<double>("resolution", 0.05, "Finest map cell (m).", FloatingPointRange{0.005, 1.0});
    c.submap.levels = static_cast<int>(p.declare<int64_t>("map_levels", 4, "Map levels, each twice as coarse.", IntegerRange{1, 8}));
    c.submap.size = p.declare<double>("map_size", 80.0, "Edge of an active submap's square grid (m).", FloatingPointRange{1.0, 1000.0});
    c.scans_per_submap = static_cast<int>(p.declare<int64_t>("scans_per_submap", 20, "Inserted scans before the next submap starts (a submap takes twice as many).", IntegerRange{1, 100000}));
    c.laser_min_range = p.declare<double>("laser_min_range", 0.1, "Shorter beams ignored (m).", FloatingPointRange{0.0, 100.0});
    c.laser_max_range = p.declare<double>("laser_max_range", 30.0, "Longer beams ignored (m).", FloatingPointRange{0.01, 1000.0});
    c.min_valid_beams = static_cast<int>(p.declare<int64_t>("min_valid_beams", 30, "A scan with fewer usable beams is not used.", IntegerRange{3, 100000}));
    c.insert_distance = p.declare<double>("map_update_distance_thresh", 0.25, "A scan is inserted after this travel (m).", FloatingPointRange{0.0, 100.0});
    c.insert_angle = p.declare<double>("map_update_angle_thresh", 0.25, "... or this turn (rad).", FloatingPointRange{0.0, 6.3});
    c.iterations_per_level = static_cast<int>(p.declare<int64_t>("iterations_per_level", 30, "Gauss-Newton steps a level at most.", IntegerRange{1, 1000}));
    c.odometry_translation_weight = p.declare<double>("odometry_translation_weight", 1.0, "Pull of the odometry guess in matching (1/m).", FloatingPointRange{0.0, 1000.0});
    c.odometry_rotation_weight = p.declare<double>("odometry_rotation_weight", 0.2, "Pull of the odometry heading in matching (1/rad).", FloatingPointRange{0.0, 1000.0});
    c.max_correction_m = p.declare<double>("max_correction", 0.6, "A match further from the odometry guess is rejected (m).", FloatingPointRange{0.0, 100.0});
    c.max_correction_rad = p.declare<double>("max_correction_angle", 0.6, "... or turned more (rad).", FloatingPointRange{0.0, 6.3});
    c.max_odom_step_m = p.declare<double>("max_odom_step", 2.0, "An odometry step between scans past this is a jump (m).", FloatingPointRange{0.0, 1000.0});
    c.max_odom_step_rad = p.declare<double>("max_odom_step_angle", 1.5, "... or turning past this (rad).", FloatingPointRange{0.0, 6.3});
    g.loop_closure = p.declare<bool>("loop_closure", true, "Search nodes against finished submaps for loop closures.");
    g.min_score = p.declare<double>("loop_closure_min_score", g.min_score, "A closure needs this mean occupancy probability of its end points.", FloatingPointRange{0.01, 1.0});
    g.optimize_every_n_nodes = static_cast<int>(p.declare<int64_t>("optimize_every_n_nodes", g.optimize_every_n_nodes, "Solve the pose graph after this many new nodes.", IntegerRange{1, 100000}));
    g.search_every_n_nodes = static_cast<int>(p.declare<int64_t>("loop_closure_every_n_nodes", g.search_every_n_nodes, "Only every n-th node is searched for closures.", IntegerRange{1, 100000}));
    g.window_linear_max = p.declare<double>("loop_closure_window", g.window_linear_max, "Largest half-window of the closure search (m).", FloatingPointRange{0.0, 100.0});
    g.window_angular_max = p.declare<double>("loop_closure_window_angle", g.window_angular_max, "... and of its heading (rad).", FloatingPointRange{0.0, 3.2});
    const std::string loss = p.declare<std::string>("loop_closure_loss", veer::slam::to_string(g.graph.loop_closure_loss), "Robust loss on closures: none, huber, cauchy, huber_cauchy.");
    use_odometry_ = p.declare<bool>("use_odometry", true, "Odometry from tf as the matcher's initial guess.");
    map_frame_ = p.declare<std::string>("map_frame", "map", "The map frame.");
    odom_frame_ = p.declare<std::string>("odom_frame", "odom", "The odometry frame.");
    base_frame_ = p.declare<std::string>("base_frame", "base_link", "The robot's frame.");
    map_margin_ = p.declare<double>("map_publish_margin", 0.25, "Unknown margin round the known cells in the published map (m): wider lets a goal beyond what was seen lie on the map.", FloatingPointRange{0.0, 1000.0});
    const double period = p.declare<double>("map_publish_period", 2.0, "Map publishing period (s).", FloatingPointRange{0.01, 3600.0});
    tolerance_ = veer::Duration::from_seconds(p.declare<double>("transform_tolerance", 0.1, "Future-dating of map -> odom (s).", FloatingPointRange{0.0, 10.0}));
    const bool set_initial = p.declare<bool>("set_initial_pose", false, "Put the robot at initial_pose.* in the map at the first scan (else the map starts where odometry is).");
    const double ix = p.declare<double>("initial_pose.x", 0.0, "The robot's x in the map at the first scan (m).", FloatingPointRange{-1e6, 1e6});
    const double iy = p.declare<double>("initial_pose.y", 0.0, "... its y (m).", FloatingPointRange{-1e6, 1e6});
    const double iyaw = p.declare<double>("initial_pose.yaw", 0.0, "... its heading (rad).", FloatingPointRange{-10.0, 10.0});
    if (set_initial) initial_pose_ = Pose2D{ix, iy, iyaw};
    const std::string load_graph = p.declare<std::string>("load_graph", "", "A pose graph file (veer slam replay --save-graph) to resume mapping on: its submaps frozen, new scans closing loops against them; the map frame is the graph's (set initial_pose.* to where the robot is in it).");
    try {
      g.graph.loop_closure_loss = veer::slam::parse_robust_loss(loss);
    } catch (const std::invalid_argument& e) {
      throw veer::ConfigError(node().fqn() + ": loop_closure_loss: " + e.what());
    }
    std::string bad = c.validate();
    if (bad.empty()) bad = g.validate();
    if (!bad.empty()) throw veer::ConfigError(node().fqn() + ": " + bad);
    local_ = std::make_unique<veer::slam::LocalSlam>(local_config_);
    if (load_graph.empty()) {
      global_ = std::make_unique<veer::slam::GlobalSlam>(global_config_);
    } else {
      try {
        global_ = veer::slam::GlobalSlam::load(load_graph, global_config_);
      } catch (const std::runtime_error& e) {
        throw veer::ConfigError(node().fqn() + ": load_graph: " + e.what());
      }
      global_->resume(Pose2D{});
      local_->set_next_submap_id(static_cast<int>(global_->num_submaps()));
      for (const auto& [submap, pose] : global_->submaps()) {
        submaps_.push_back(submap);
        submap_poses_.push_back(pose);
      }
      map_dirty_ = true;
      VEER_INFO(node().logger(), "resuming on " + load_graph + ": " + std::to_string(global_->num_submaps()) +
                                     " submaps, " + std::to_string(global_->num_nodes()) + " nodes");
    }

    auto& n = node();
    listener_ = std::make_unique<veer::TransformListener>(n, tf_);
    broadcaster_ = std::make_unique<veer::TransformBroadcaster>(n);
    map_pub_ = n.create_publisher<nav_msgs::msg::OccupancyGrid>("map", veer::qos::map());
    scan_sub_ = n.create_subscription<sensor_msgs::msg::LaserScan>(
        "scan", veer::qos::sensor_data(),
        [this](const sensor_msgs::msg::LaserScan& m) { on_scan(m); });
    map_timer_ = n.create_timer(veer::Duration::from_seconds(period), [this] { publish_map(); });
    worker_ = std::thread([this] { run_global_slam(); });
  }

  ~Slam() override {
    {
      std::lock_guard<std::mutex> lock(queue_mutex_);
      stop_ = true;
    }
    queue_cv_.notify_all();
    if (worker_.joinable()) worker_.join();
  }

 private:
  // Work for global SLAM, in the order local SLAM produced it.
  struct Job {
    std::shared_ptr<const veer::slam::Submap> new_submap;
    bool has_node{false};
    Pose2D local_pose;
    std::vector<Eigen::Vector2d> points;
    std::vector<int> submaps;
    int finished_submap{-1};
  };

  void on_scan(const sensor_msgs::msg::LaserScan& m) {
    const veer::Time stamp = conv::stamp_of(m);
    Pose2D base_from_laser, odom_from_base;
    try {
      base_from_laser = conv::pose_of(tf_.lookup(base_frame_, m.header().frame_id(), stamp).transform);
      odom_from_base = conv::pose_of(tf_.lookup(odom_frame_, base_frame_, stamp).transform);
    } catch (const veer::TransformError& e) {
      return warn(std::string("scan not used, no transform: ") + e.what());
    }
    if (!started_) {
      // The map frame starts where odometry is (map -> odom is identity until matching moves
      // it), or with set_initial_pose where the robot is said to be (a known start).
      local_->set_initial_pose(initial_pose_ ? *initial_pose_ * base_from_laser
                                             : odom_from_base * base_from_laser);
      started_ = true;
    }
    veer::slam::LaserScan2D scan;
    scan.ranges = m.ranges();
    scan.angle_min = m.angle_min();
    scan.angle_increment = m.angle_increment();
    scan.range_min = m.range_min();
    scan.range_max = m.range_max();
    std::optional<Pose2D> odom;
    if (use_odometry_) odom = odom_from_base * base_from_laser;
    veer::slam::LocalStep step = local_->process(scan, odom);
    if (!step.warning.empty()) warn(step.warning);
    if (step.new_submap) submaps_.push_back(step.new_submap);
    if (step.new_submap || step.inserted || step.finished_submap) {
      Job job;
      job.new_submap = step.new_submap;
      job.has_node = step.inserted;
      job.local_pose = step.pose;
      job.points = std::move(step.points);
      job.submaps = step.submaps;
      job.finished_submap = step.finished_submap ? step.finished_submap->id() : -1;
      {
        std::lock_guard<std::mutex> lock(queue_mutex_);
        queue_.push_back(std::move(job));
      }
      queue_cv_.notify_one();
      map_dirty_ = true;
    }
    Pose2D map_from_local;
    {
      std::lock_guard<std::mutex> lock(result_mutex_);
      map_from_local = map_from_local_;
    }
    const Pose2D map_from_base = map_from_local * step.pose * base_from_laser.inverse();
    map_from_odom_ = map_from_base * odom_from_base.inverse();
    broadcaster_->send(conv::to_transform(map_frame_, odom_frame_, map_from_odom_, stamp + tolerance_));
  }

  // The global SLAM thread: takes jobs until stopped; after each batch it shares the
  // optimised submap poses and the map -> local correction.
  void run_global_slam() {
    while (true) {
      std::deque<Job> jobs;
      {
        std::unique_lock<std::mutex> lock(queue_mutex_);
        queue_cv_.wait(lock, [this] { return stop_ || !queue_.empty(); });
        if (stop_) return;
        jobs.swap(queue_);
      }
      for (Job& job : jobs) {
        if (job.new_submap) global_->add_submap(job.new_submap);
        if (job.has_node) global_->add_node(job.local_pose, std::move(job.points), job.submaps);
        if (job.finished_submap >= 0) global_->finish_submap(job.finished_submap);
      }
      const std::size_t optimizations = global_->stats().optimizations;
      std::lock_guard<std::mutex> lock(result_mutex_);
      map_from_local_ = global_->global_from_local();
      submap_poses_ = global_->submap_poses();
      if (optimizations != last_optimizations_) optimized_ = true;
      last_optimizations_ = optimizations;
    }
  }

  void publish_map() {
    std::vector<std::pair<std::shared_ptr<const veer::slam::Submap>, Pose2D>> placed;
    {
      std::lock_guard<std::mutex> lock(result_mutex_);
      if (!map_dirty_ && !optimized_) return;
      optimized_ = false;
      for (std::size_t i = 0; i < submaps_.size(); ++i) {
        // A submap the optimiser has not seen yet sits where local SLAM put it.
        placed.emplace_back(submaps_[i], i < submap_poses_.size() ? submap_poses_[i] : map_from_local_ * submaps_[i]->local_pose());
      }
    }
    map_dirty_ = false;
    const int margin = static_cast<int>(std::lround(map_margin_ / local_config_.submap.resolution));
    map_pub_->publish(conv::to_grid_msg(veer::slam::assemble_map(placed, local_config_.submap.resolution, margin), node().now(), map_frame_));
  }

  // At most one warning a second, on the steady clock.
  void warn(const std::string& what) {
    const veer::Time now = veer::Clock::steady_now();
    if (last_warn_ && (now - *last_warn_).seconds() < 1.0) return;
    last_warn_ = now;
    VEER_WARN(node().logger(), what);
  }

  veer::slam::LocalSlamConfig local_config_;
  veer::slam::GlobalSlamConfig global_config_;
  std::unique_ptr<veer::slam::LocalSlam> local_;       // the callback's
  std::unique_ptr<veer::slam::GlobalSlam> global_;     // the worker's
  std::vector<std::shared_ptr<const veer::slam::Submap>> submaps_;  // every submap, by id
  bool use_odometry_{true}, started_{false}, map_dirty_{false};
  std::string map_frame_, odom_frame_, base_frame_;
  veer::Duration tolerance_{};
  Pose2D map_from_odom_{};
  std::optional<Pose2D> initial_pose_;
  double map_margin_{0.25};
  std::optional<veer::Time> last_warn_;

  std::mutex queue_mutex_;
  std::condition_variable queue_cv_;
  std::deque<Job> queue_;
  bool stop_{false};
  std::mutex result_mutex_;        // guards the four below
  Pose2D map_from_local_{};
  std::vector<Pose2D> submap_poses_;
  bool optimized_{false};
  std::size_t last_optimizations_{0};

  veer::TransformBuffer tf_;
  std::unique_ptr<veer::TransformListener> listener_;
  std::unique_ptr<veer::TransformBroadcaster> broadcaster_;
  std::shared_ptr<veer::Publisher<nav_msgs::msg::OccupancyGrid>> map_pub_;
  std::shared_ptr<veer::Subscription<sensor_msgs::msg::LaserScan>> scan_sub_;
  std::shared_ptr<veer::Timer> map_timer_;
  std::thread worker_;  // last: started when everything it uses exists
};

}  // namespace veer_slam

VEER_REGISTER_COMPONENT(veer_slam::Slam)
