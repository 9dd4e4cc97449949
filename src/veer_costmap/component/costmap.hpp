// veer_costmap::Costmap: the layered costmap (veer_costmap's LayeredCostmap) as a component,
// global over the map or a rolling window centred on the robot, by parameter.
//
// Topics (each name a parameter; relative names follow the namespace and remappings):
//   subscribes scan_topic     (/scan)      sensor_msgs/LaserScan, sensor data QoS
//              map_topic      (/map)       nav_msgs/OccupancyGrid, reliable transient local depth 1
//              /tf, /tf_static             through a veer::TransformListener
//              ~/clear        std_msgs/Empty: clears the obstacles, as the service below
//                                          does (the navigator's recovery uses it)
//   publishes  costmap_topic  (~/costmap)  nav_msgs/OccupancyGrid, reliable transient local
//                                          depth 1, costs scaled to 0..100 and -1 as Nav2 does
// Services:    ~/clear_entirely_<node name>  nav2_msgs/ClearEntireCostmap: forget every
//                                          obstacle, as Nav2's costmap offers it
// In-process:  veer::costmap::CostmapRegistry under the node's fully qualified name: an
//              immutable snapshot (read-only view) after each update, and the footprint.
//
// Lifecycle: a managed node (veer_runtime/lifecycle.hpp; autostart). Only while active does
// it take scans, update and publish the costmap (the in-process snapshot included, so a
// controller reading it sees it go stale); the map it takes in any state, and activating it
// publishes the costmap at the next publish tick.
//
// Parameters: all declared in declare_parameters() in costmap.cpp, one line each, with ranges,
// from the defaults of veer::costmap::CostmapConfig; read-only (set from files or the command
// line at start). docs/costmap.md has the table. Out-of-range values and
// inconsistent ones (a polygon footprint of fewer than 3 points, max height below min) stop
// the start with veer::ConfigError naming the parameter.
//
// Each scan is placed by tf (laser frame -> global_frame at the scan's stamp, or the newest
// transform when within transform_tolerance). Bad input (a scan whose ranges do not match its
// angles, an unknown frame, a stamp too far from tf, a malformed map) is rejected with a
// warning naming the topic and the reason, at most once per 5 s for each kind, and the
// costmap keeps its last good state.
#pragma once

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <nav2_msgs/srv/clear_entire_costmap.hpp>
#include <nav_msgs/msg/occupancy_grid.hpp>
#include <sensor_msgs/msg/laser_scan.hpp>
#include <std_msgs/msg/empty.hpp>

#include "veer_core/footprint.hpp"
#include "veer_costmap/costmap_config.hpp"
#include "veer_costmap/layered_costmap.hpp"
#include "veer_runtime/component.hpp"
#include "veer_runtime/lifecycle.hpp"
#include "veer_runtime/tf.hpp"

namespace veer_costmap {

class Costmap : public veer::Component {
 public:
  /// Throws veer::ConfigError for bad parameters.
  explicit Costmap(const veer::ComponentOptions& options);
  ~Costmap() override;

 private:
  veer::costmap::CostmapConfig declare_parameters();
  void on_scan(const sensor_msgs::msg::LaserScan& msg);
  void on_map(const nav_msgs::msg::OccupancyGrid& msg);
  void on_update_timer();
  void on_publish_timer();
  void clear_entirely();
  /// The navigator's recovery: clear_entirely but for the last scan's blind zone when
  /// clear_keeps_blind_zone.
  void clear_for_recovery();
  /// global_frame <- `frame` at `stamp` (or the newest within transform_tolerance); nullopt
  /// with the reason in `why` and its kind ("frame" or "stamp") in `kind` when there is none.
  std::optional<veer::StampedTransform> lookup(const std::string& frame, veer::Time stamp,
                                               std::string& why, std::string& kind) const;
  void recentre(veer::Time stamp);
  void apply_update();
  void publish_grid();
  void warn_throttled(const std::string& kind, const std::string& text);

  // Parameters besides those of the costmap's configuration.
  std::string robot_base_frame_;
  std::string scan_topic_;
  std::string map_topic_;
  std::string costmap_topic_;
  double update_hz_{5.0};
  double publish_hz_{2.0};
  double transform_tolerance_s_{0.3};
  bool update_on_scan_{true};
  bool clear_keeps_blind_zone_{true};
  // Where the last scan inserted was taken (the grid's frame) and its range_min.
  struct BlindZone {
    Eigen::Vector2d sensor;
    double range_min;
  };
  std::optional<BlindZone> blind_zone_;
  bool use_tf_sensor_height_{true};
  double sensor_height_{0.0};

  std::unique_ptr<veer::costmap::LayeredCostmap> costmap_;
  std::shared_ptr<const veer::core::Footprint> footprint_;
  veer::TransformBuffer tf_buffer_;
  std::unique_ptr<veer::TransformListener> tf_listener_;
  std::shared_ptr<veer::Subscription<sensor_msgs::msg::LaserScan>> scan_sub_;
  std::shared_ptr<veer::Subscription<nav_msgs::msg::OccupancyGrid>> map_sub_;
  std::shared_ptr<veer::Publisher<nav_msgs::msg::OccupancyGrid>> costmap_pub_;
  std::shared_ptr<veer::Service<nav2_msgs::srv::ClearEntireCostmap>> clear_service_;
  std::shared_ptr<veer::Subscription<std_msgs::msg::Empty>> clear_sub_;
  std::shared_ptr<veer::Timer> update_timer_;
  std::shared_ptr<veer::Timer> publish_timer_;
  std::unique_ptr<veer::Lifecycle> lifecycle_;

  uint64_t published_version_{0};
  bool published_once_{false};
  uint64_t offered_version_{0};
  std::map<std::string, std::chrono::steady_clock::time_point> last_warning_;
};

}  // namespace veer_costmap
