// The message handlers of one component (chosen at compile time: VEER_FUZZ_COSTMAP,
// VEER_FUZZ_DWA, VEER_FUZZ_AMCL, VEER_FUZZ_NAVIGATOR), loaded from its installed library into
// an in-process container without DDS, on sim time. The input is a sequence of records
//   [topic selector: 1 byte][10 ms steps after it: 1 byte][length: 2 bytes LE][CDR sample]
// each sample is deserialized (fastddsgen type support, as from the wire) as the type of the
// selected input topic; one that does not deserialize is skipped. The component's state lives
// on from input to input, as it would in a running stack. A handler that throws is caught and
// logged by the executor (a callback fault; the process runs on), so the harness aborts when the
// executor's fault count grows: libFuzzer then keeps the input as a crash.
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <geometry_msgs/msg/pose_stamped.hpp>
#include <geometry_msgs/msg/pose_with_covariance_stamped.hpp>
#include <nav_msgs/msg/occupancy_grid.hpp>
#include <nav_msgs/msg/odometry.hpp>
#include <nav_msgs/msg/path.hpp>
#include <sensor_msgs/msg/laser_scan.hpp>
#include <std_msgs/msg/empty.hpp>
#include <tf2_msgs/msg/tf_message.hpp>
#include <veer_msgs/msg/dwa_diagnostics.hpp>
#include <veer_msgs/msg/navigation_status.hpp>
#include <veer_msgs/msg/planner_status.hpp>

#include "callback_fault.hpp"  // veer_runtime/src: the executor's count of callback faults
#include "fuzz_common.hpp"
#include "handler_topics.hpp"
#include "veer_runtime/container.hpp"
#include "veer_runtime/detail/typed.hpp"
#include "veer_runtime/testing.hpp"

namespace {

struct Input {
  std::string topic;
  std::function<bool(const std::vector<uint8_t>&)> publish;
};

template <class T>
Input make_input(veer::Node& node, const std::string& topic, const veer::QoS& qos) {
  auto pub = node.create_publisher<T>(topic, qos);
  return {topic, [pub](const std::vector<uint8_t>& bytes) {
            T msg;
            if (!veer::detail::deserialize(bytes, msg)) return false;
            pub->publish(msg);
            return true;
          }};
}

struct Rig {
  Rig() {
    veer::ContextOptions o;
    o.dds_enabled = false;
    context = veer::Context::create(o);
    context->time_source()->set_active(true);
    context->time_source()->set_sim_time(veer::Time::from_seconds(1.0));
    container = std::make_unique<veer::Container>(context);
    for (const auto& c : veer_fuzz::handler_components()) {
      veer::ComponentSpec spec;
#if defined(VEER_FUZZ_COMPONENTS_COMPILED_IN)
      // Compiled into this fuzzer (instrumented): no package, so that the container creates
      // the registered class and opens no installed library that would register it again.
      spec.package = "";
#else
      spec.package = c.package;
#endif
      spec.plugin = c.plugin;
      spec.name = c.name;
      std::vector<std::string> args{"use_sim_time:=true"};
      args.insert(args.end(), c.parameters.begin(), c.parameters.end());
      spec.parameters = veer::parse_command_line_overrides(args);
      container->load(spec);
    }
    node = std::make_unique<veer::Node>(context, veer::testing::node_options("fuzz_probe"));
    namespace q = veer::qos;
    for (const auto& t : veer_fuzz::handler_topics()) {
      const std::string& ty = t.type;
      if (ty == "sensor_msgs/msg/LaserScan") inputs.push_back(make_input<sensor_msgs::msg::LaserScan>(*node, t.topic, q::default_profile()));
      else if (ty == "nav_msgs/msg/OccupancyGrid") inputs.push_back(make_input<nav_msgs::msg::OccupancyGrid>(*node, t.topic, q::map()));
      else if (ty == "nav_msgs/msg/Odometry") inputs.push_back(make_input<nav_msgs::msg::Odometry>(*node, t.topic, q::default_profile()));
      else if (ty == "nav_msgs/msg/Path") inputs.push_back(make_input<nav_msgs::msg::Path>(*node, t.topic, q::default_profile()));
      else if (ty == "geometry_msgs/msg/PoseStamped") inputs.push_back(make_input<geometry_msgs::msg::PoseStamped>(*node, t.topic, q::default_profile()));
      else if (ty == "geometry_msgs/msg/PoseWithCovarianceStamped") inputs.push_back(make_input<geometry_msgs::msg::PoseWithCovarianceStamped>(*node, t.topic, q::default_profile()));
      else if (ty == "std_msgs/msg/Empty") inputs.push_back(make_input<std_msgs::msg::Empty>(*node, t.topic, q::default_profile()));
      else if (ty == "tf2_msgs/msg/TFMessage") inputs.push_back(make_input<tf2_msgs::msg::TFMessage>(*node, t.topic, t.topic == "/tf_static" ? q::tf_static() : q::tf()));
      else if (ty == "veer_msgs/msg/NavigationStatus") inputs.push_back(make_input<veer_msgs::msg::NavigationStatus>(*node, t.topic, q::default_profile()));
      else if (ty == "veer_msgs/msg/PlannerStatus") inputs.push_back(make_input<veer_msgs::msg::PlannerStatus>(*node, t.topic, q::default_profile()));
      else if (ty == "veer_msgs/msg/DwaDiagnostics") inputs.push_back(make_input<veer_msgs::msg::DwaDiagnostics>(*node, t.topic, q::default_profile()));
      else std::abort();  // a topic type this harness does not know
    }
    context->executor().spin_until_idle();
  }

  void step(int steps) {
    for (int i = 0; i < steps; ++i) {
      context->time_source()->set_sim_time(context->time_source()->sim_now() +
                                           veer::Duration::from_seconds(0.01));
      context->executor().spin_until_idle();
    }
  }

  std::shared_ptr<veer::Context> context;
  std::unique_ptr<veer::Container> container;
  std::unique_ptr<veer::Node> node;
  std::vector<Input> inputs;
};

Rig& rig() {
  static Rig* r = new Rig();  // never destroyed: libFuzzer exits without running destructors
  return *r;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Rig& r = rig();
  const unsigned long faults = veer::detail::callback_fault_count();
  size_t at = 0;
  while (size - at >= 4) {
    const size_t which = data[at] % r.inputs.size();
    const int steps = data[at + 1] % 32;
    size_t len = data[at + 2] | (static_cast<size_t>(data[at + 3]) << 8);
    at += 4;
    if (len > size - at) len = size - at;
    const std::vector<uint8_t> bytes(data + at, data + at + len);
    at += len;
    r.inputs[which].publish(bytes);
    r.context->executor().spin_until_idle();
    r.step(steps);
  }
  if (veer::detail::callback_fault_count() != faults) {
    std::fprintf(stderr, "fuzz: a message handler threw (the callback fault logged above)\n");
    std::abort();
  }
  return 0;
}
