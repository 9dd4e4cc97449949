// veer_localization::MapServer: loads a map_server map (YAML + PGM) and publishes it, latched.
//
// Topics:
//   publishes  map (nav_msgs/OccupancyGrid, reliable, transient local, depth 1)
// Parameters: declared in the constructor, one line each. A missing or bad map file stops
// the component at start with a message naming the file and the reason.
// Lifecycle: a managed node (veer_runtime/lifecycle.hpp; autostart); it publishes the map it
// loaded at start when activated.
#include <nav_msgs/msg/occupancy_grid.hpp>

#include "veer_localization/map_io.hpp"
#include "veer_localization/ros_conversions.hpp"
#include "veer_runtime/component.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/lifecycle.hpp"

namespace veer_localization {

class MapServer : public veer::Component {
 public:
  explicit MapServer(const veer::ComponentOptions& options) : veer::Component(options) {
    auto& p = node().parameters();
    const std::string yaml = p.declare<std::string>(
        "yaml_filename", "", "The map's YAML file (map_server format); required.");
    const std::string topic = p.declare<std::string>("topic_name", "map", "Topic of the map.");
    frame_id_ = p.declare<std::string>("frame_id", "map", "Frame of the published map.");
    if (yaml.empty()) {
      throw veer::ConfigError("", 0, "yaml_filename", node().fqn() + ": no map file given");
    }
    try {
      map_ = veer::localization::load_map(yaml);
    } catch (const veer::localization::MapError& e) {
      throw veer::ConfigError("", 0, "yaml_filename", node().fqn() + ": " + e.what());
    }
    pub_ = node().create_publisher<nav_msgs::msg::OccupancyGrid>(topic, veer::qos::map());
    VEER_INFO(node().logger(), "map " << yaml << ": " << map_.width << " x " << map_.height
                                      << " at " << map_.resolution << " m");
    veer::LifecycleCallbacks callbacks;
    callbacks.on_activate = [this] {
      pub_->publish(veer::localization::ros::to_grid_msg(map_, node().now(), frame_id_));
      return veer::CallbackReturn::Success;
    };
    lifecycle_ = std::make_unique<veer::Lifecycle>(node(), callbacks);
    lifecycle_->start_if_autostart();
  }

 private:
  veer::localization::OccupancyMap map_;
  std::string frame_id_;
  std::shared_ptr<veer::Publisher<nav_msgs::msg::OccupancyGrid>> pub_;
  std::unique_ptr<veer::Lifecycle> lifecycle_;
};

}  // namespace veer_localization

VEER_REGISTER_COMPONENT(veer_localization::MapServer)
