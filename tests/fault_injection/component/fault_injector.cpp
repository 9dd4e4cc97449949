// veer_fault_injection::FaultInjector: sits between a sensor's producer and its consumers
// (by remapping) and, on a schedule given by parameters, drops or corrupts what it relays: a
// laser that goes silent or returns only +inf or NaN, odometry that stops or freezes, tf that
// goes stale. Outside a fault every message is forwarded unchanged (the same object, in
// process). It runs in any container, in lockstep under `veer scenario run` as under
// `veer launch` against a real robot.
//
// Topics (relative, so they follow the namespace and remappings), for each stream in `relay`:
//   scan: subscribes scan_in, publishes scan (sensor_msgs/LaserScan, sensor data QoS)
//   odom: subscribes odom_in, publishes odom (nav_msgs/Odometry, default QoS)
//   tf:   subscribes tf_in,   publishes /tf  (tf2_msgs/TFMessage, tf QoS)
// The producer's output is remapped onto the input (the simulator: scan:=scan_in,
// odom:=odom_in, /tf:=/tf_in), or the injector's input onto the producer's topic and the
// consumers onto its output.
//
// Parameters (declared in the constructor):
//   relay              streams to relay: scan, odom, tf
//   faults.topic       the faulted stream of each fault (parallel lists, entry i = fault i)
//   faults.mode        drop | all_inf | all_nan (scan only) | freeze | stale_stamp | throw
//   faults.start_s     when it begins
//   faults.duration_s  how long it lasts
//   absolute_times     start_s on the node's clock (sim time: since the simulation started)
//                      rather than since the injector's first relayed message
//   tf_child_frames    tf faults touch only transforms to these child frames (empty: all)
// Each fault is logged when it begins and when it ends, with the count of messages it touched.
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <nav_msgs/msg/odometry.hpp>
#include <sensor_msgs/msg/laser_scan.hpp>
#include <tf2_msgs/msg/tf_message.hpp>

#include "veer_fault_injection/fault_schedule.hpp"
#include "veer_runtime/component.hpp"
#include "veer_runtime/error.hpp"

namespace veer_fault_injection {

namespace F = veer::fault;

namespace {

template <class Header>
void copy_stamp(Header& to, const Header& from) {
  to.stamp().sec(from.stamp().sec());
  to.stamp().nanosec(from.stamp().nanosec());
}

}  // namespace

class FaultInjector : public veer::Component {
 public:
  explicit FaultInjector(const veer::ComponentOptions& options) : veer::Component(options) {
    auto& p = node().parameters();
    const auto relayed_names = p.declare<std::vector<std::string>>(
        "relay", {"scan", "odom", "tf"}, "Streams to relay: scan, odom, tf.");
    const auto topics = p.declare<std::vector<std::string>>(
        "faults.topic", {}, "The faulted stream of each fault: scan, odom or tf.");
    const auto modes = p.declare<std::vector<std::string>>(
        "faults.mode", {}, "What each fault does: drop, all_inf, all_nan, freeze, stale_stamp, throw.");
    const auto starts = p.declare<std::vector<double>>("faults.start_s", {},
                                                       "When each fault begins (s).");
    const auto durations = p.declare<std::vector<double>>("faults.duration_s", {},
                                                          "How long each fault lasts (s).");
    absolute_ = p.declare<bool>(
        "absolute_times", false,
        "faults.start_s on the node's clock (sim time: since the start) rather than since the "
        "first relayed message.");
    const auto frames = p.declare<std::vector<std::string>>(
        "tf_child_frames", {}, "tf faults touch only transforms to these child frames (empty: all).");
    tf_frames_.insert(frames.begin(), frames.end());

    std::vector<F::Stream> relayed;
    try {
      for (const auto& s : relayed_names) {
        const F::Stream stream = F::parse_stream(s);
        for (const auto r : relayed) {
          if (r == stream) throw std::invalid_argument("'" + s + "' is listed twice");
        }
        relayed.push_back(stream);
      }
      if (relayed.empty()) throw std::invalid_argument("nothing to relay");
    } catch (const std::invalid_argument& e) {
      throw veer::ConfigError(node().fqn() + ": relay: " + e.what());
    }
    try {
      schedule_ = F::FaultSchedule::from_lists(topics, modes, starts, durations, relayed);
    } catch (const std::invalid_argument& e) {
      throw veer::ConfigError(node().fqn() + ": " + e.what());
    }
    fault_state_.resize(schedule_.faults().size());

    for (const auto stream : relayed) {
      switch (stream) {
        case F::Stream::kScan:
          open(stream, scan_, "scan", veer::qos::sensor_data());
          break;
        case F::Stream::kOdom:
          open(stream, odom_, "odom", veer::qos::default_profile());
          break;
        case F::Stream::kTf:
          open(stream, tf_, "/tf", veer::qos::tf());
          break;
      }
    }
    for (const auto& f : schedule_.faults()) {
      VEER_INFO(node().logger(), "scheduled: " << f.describe()
                                          << (absolute_ ? " (on the clock)" : " (after the first message)"));
    }
  }

 private:
  template <class T>
  struct Relay {
    std::shared_ptr<veer::Publisher<T>> pub;
    std::shared_ptr<veer::Subscription<T>> sub;
    std::shared_ptr<const T> last;  // the last message forwarded outside a fault
  };

  struct FaultState {
    bool begun{false}, ended{false};
    uint64_t touched{0};
  };

  // Relays `stream` from <stream>_in to `output`.
  template <class T>
  void open(F::Stream stream, Relay<T>& r, const std::string& output, const veer::QoS& qos) {
    r.pub = node().create_publisher<T>(output, qos);
    r.sub = node().create_subscription<T>(
        std::string(F::to_string(stream)) + "_in", qos,
        [this, stream, &r](const std::shared_ptr<const T>& m) { forward(stream, r, m); });
  }

  // The schedule's time of a message arriving now.
  double schedule_time() {
    const veer::Time now = node().now();
    if (absolute_) return now.seconds();
    if (!origin_ && !now.is_zero()) origin_ = now;  // a sim clock reads zero before /clock
    return origin_ ? (now - *origin_).seconds() : 0.0;
  }

  // Logs the end of `stream`'s fault that was running, and the beginning of `index`.
  void transition(F::Stream stream, std::optional<std::size_t> index, double t) {
    for (std::size_t i = 0; i < fault_state_.size(); ++i) {
      const F::Fault& f = schedule_.faults()[i];
      FaultState& s = fault_state_[i];
      if (f.stream != stream || !s.begun || s.ended || index == i) continue;
      s.ended = true;
      VEER_INFO(node().logger(), "fault " << i << " ended at " << t << " s (" << f.describe()
                                          << "): " << s.touched << " messages touched");
    }
    if (index && !fault_state_[*index].begun) {
      fault_state_[*index].begun = true;
      VEER_WARN(node().logger(), "fault " << *index << " began at " << t << " s ("
                                          << schedule_.faults()[*index].describe() << ")");
    }
  }

  template <class T>
  void forward(F::Stream stream, Relay<T>& r, const std::shared_ptr<const T>& m) {
    const double t = schedule_time();
    const auto index = schedule_.active(stream, t);
    transition(stream, index, t);
    if (!index) {
      if constexpr (std::is_same_v<T, tf2_msgs::msg::TFMessage>) remember_tf(*m);
      r.last = m;
      r.pub->publish(m);
      return;
    }
    const F::Mode mode = schedule_.faults()[*index].mode;
    ++fault_state_[*index].touched;
    if (mode == F::Mode::kThrow) {
      // The runtime reports it (node, callback, this text) and, with VEER_ON_EXCEPTION=exit,
      // ends the process: a component's bug, made to order.
      throw std::runtime_error("fault " + std::to_string(*index) + " injected (" +
                               schedule_.faults()[*index].describe() + ")");
    }
    std::optional<T> out;
    if constexpr (std::is_same_v<T, tf2_msgs::msg::TFMessage>) {
      out = fault_tf(*m, mode);
    } else {
      out = fault_message(*m, r.last, mode);
    }
    if (out) r.pub->publish(*out);
  }

  // A LaserScan or Odometry under a fault; nullopt when nothing goes out.
  template <class T>
  static std::optional<T> fault_message(const T& m, const std::shared_ptr<const T>& last, F::Mode mode) {
    switch (mode) {
      case F::Mode::kDrop:
      case F::Mode::kThrow:  // thrown before
        return std::nullopt;
      case F::Mode::kFreeze:
        if (!last) return std::nullopt;
        return *last;
      case F::Mode::kStaleStamp: {
        if (!last) return std::nullopt;
        T out = m;
        copy_stamp(out.header(), last->header());
        return out;
      }
      case F::Mode::kAllInf:
      case F::Mode::kAllNan:
        if constexpr (std::is_same_v<T, sensor_msgs::msg::LaserScan>) {
          T out = m;
          const float v = mode == F::Mode::kAllInf ? std::numeric_limits<float>::infinity()
                                                   : std::numeric_limits<float>::quiet_NaN();
          for (float& r : out.ranges()) r = v;
          return out;
        }
        return std::nullopt;  // rejected for other streams by the schedule
    }
    return std::nullopt;
  }

  bool tf_affected(const std::string& child) const {
    return tf_frames_.empty() || tf_frames_.count(child) > 0;
  }

  void remember_tf(const tf2_msgs::msg::TFMessage& m) {
    for (const auto& t : m.transforms()) {
      if (tf_affected(t.child_frame_id())) last_tf_[t.child_frame_id()] = t;
    }
  }

  // A TFMessage under a fault: the transforms to other child frames pass; the faulted ones
  // are dropped, replaced by their last value before the fault (freeze) or keep that value's
  // stamp (stale_stamp). Nullopt when no transform is left.
  std::optional<tf2_msgs::msg::TFMessage> fault_tf(const tf2_msgs::msg::TFMessage& m, F::Mode mode) const {
    tf2_msgs::msg::TFMessage out;
    for (const auto& t : m.transforms()) {
      if (!tf_affected(t.child_frame_id())) {
        out.transforms().push_back(t);
        continue;
      }
      const auto last = last_tf_.find(t.child_frame_id());
      if (mode == F::Mode::kDrop || mode == F::Mode::kThrow || last == last_tf_.end()) continue;
      if (mode == F::Mode::kFreeze) {
        out.transforms().push_back(last->second);
      } else {
        out.transforms().push_back(t);
        copy_stamp(out.transforms().back().header(), last->second.header());
      }
    }
    if (out.transforms().empty()) return std::nullopt;
    return out;
  }

  F::FaultSchedule schedule_;
  std::vector<FaultState> fault_state_;
  bool absolute_{false};
  std::optional<veer::Time> origin_;
  std::set<std::string> tf_frames_;
  std::map<std::string, geometry_msgs::msg::TransformStamped> last_tf_;
  Relay<sensor_msgs::msg::LaserScan> scan_;
  Relay<nav_msgs::msg::Odometry> odom_;
  Relay<tf2_msgs::msg::TFMessage> tf_;
};

}  // namespace veer_fault_injection

VEER_REGISTER_COMPONENT(veer_fault_injection::FaultInjector)
