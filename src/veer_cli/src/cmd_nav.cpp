// veer nav goto X Y [YAW] | cancel | status: talk to a running navigator
// (veer_navigator::Navigator) as RViz and Nav2's tools would: a goal on /goal_pose, a cancel
// on /navigation/cancel, and its progress read from /navigation/status.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <thread>

#include <geometry_msgs/msg/pose_stamped.hpp>
#include <std_msgs/msg/empty.hpp>
#include <veer_msgs/msg/navigation_status.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/executor.hpp"

namespace veer::cli {

namespace {

namespace C = veer_msgs::msg::NavigationStatus_Constants;
using Status = veer_msgs::msg::NavigationStatus;

const char* state_name(uint8_t s) {
  static const char* const kNames[] = {"idle",      "planning", "controlling", "recovering",
                                       "succeeded", "aborted",  "stopped",     "rejected"};
  return s < 8 ? kNames[s] : "unknown";
}

std::string describe(const Status& s) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(2) << state_name(s.state());
  if (!s.reason().empty()) o << ": " << s.reason();
  if (s.state() == C::CONTROLLING) o << " (" << s.distance_remaining() << " m to go)";
  return o.str();
}

// Waits up to `seconds` for a subscriber to match `pub`; throws naming the topic otherwise.
template <class P>
void wait_for_subscriber(P& pub, const std::string& topic, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(static_cast<int64_t>(seconds * 1000));
  while (pub.subscription_count() == 0 && std::chrono::steady_clock::now() < deadline &&
         !Executor::interrupted()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (pub.subscription_count() == 0) {
    throw Error("nothing subscribes to " + topic + " (is a navigator running, in this ROS_DOMAIN_ID?)");
  }
}

struct GotoOptions {
  double x{0.0}, y{0.0};
  std::optional<double> yaw;
  std::string frame{"map"};
  bool no_wait{false};
  double timeout_s{0.0};
  double discovery_s{5.0};
};

int nav_goto(const GotoOptions& o) {
  if (!std::isfinite(o.x) || !std::isfinite(o.y)) throw Error("X and Y must be finite numbers");
  if (o.yaw && !std::isfinite(*o.yaw)) throw Error("YAW must be a finite number (radians)");
  if (o.frame.empty()) throw Error("--frame must not be empty");
  auto s = CliSession::create();
  Executor::install_signal_handlers();
  std::optional<Status> result;
  bool ours = false, sent = false;
  uint8_t last_state = 255;
  std::string last_reason;
  auto sub = s.node->create_subscription<Status>(
      "/navigation/status", qos::default_profile(), [&](const Status& m) {
        if (result) return;
        const bool same_frame = o.frame == m.header().frame_id();
        const auto& g = m.goal().pose().position();
        const bool matches = !same_frame || (std::abs(g.x() - o.x) < 1e-6 && std::abs(g.y() - o.y) < 1e-6);
        if (!ours) {
          // In the goal's own frame any status about its position answers it; otherwise the
          // first PLANNING or REJECTED after it.
          const bool answer =
              same_frame ? matches : m.state() == C::PLANNING || m.state() == C::REJECTED;
          if (!answer || !sent) return;
          ours = true;
        } else if (m.state() == C::REJECTED && !matches) {
          return;  // someone else's refused goal
        }
        if (m.state() != last_state || m.reason() != last_reason) {
          std::cout << describe(m) << std::endl;
          last_state = m.state();
          last_reason = m.reason();
        }
        if (m.state() == C::SUCCEEDED || m.state() == C::ABORTED || m.state() == C::STOPPED ||
            m.state() == C::REJECTED) {
          result = m;
        }
      });
  auto pub = s.node->create_publisher<geometry_msgs::msg::PoseStamped>("/goal_pose",
                                                                       qos::default_profile());
  wait_for_subscriber(*pub, "/goal_pose", o.discovery_s);
  // The status must reach us from the first message on.
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(static_cast<int64_t>(o.discovery_s * 1000));
  while (sub->publisher_count() == 0 && std::chrono::steady_clock::now() < deadline &&
         !Executor::interrupted()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (sub->publisher_count() == 0) {
    throw Error("nothing publishes /navigation/status (is a navigator running?)");
  }
  geometry_msgs::msg::PoseStamped goal;
  goal.header().frame_id(o.frame);
  const Time now = s.node->now();
  goal.header().stamp().sec(now.sec());
  goal.header().stamp().nanosec(now.nanosec());
  goal.pose().position().x(o.x);
  goal.pose().position().y(o.y);
  if (o.yaw) {  // without a yaw the quaternion stays all zeros: any heading
    goal.pose().orientation().z(std::sin(0.5 * *o.yaw));
    goal.pose().orientation().w(std::cos(0.5 * *o.yaw));
  }
  sent = true;
  pub->publish(goal);
  pub->wait_for_acknowledgments(std::chrono::seconds(2));
  std::cout << "goal sent: (" << o.x << ", " << o.y << ")" << (o.yaw ? " yaw " + std::to_string(*o.yaw) : "")
            << " in '" << o.frame << "'" << std::endl;
  if (o.no_wait) return 0;
  const auto limit = o.timeout_s > 0 ? std::chrono::milliseconds(static_cast<int64_t>(o.timeout_s * 1000))
                                     : std::chrono::hours(24 * 365);
  s.context->executor().spin_until([&] { return result.has_value() || Executor::interrupted(); }, limit);
  if (!result) {
    if (Executor::interrupted()) return 130;
    throw Error(std::string("no outcome within ") + std::to_string(o.timeout_s) + " s" +
                (ours ? "" : " (the navigator never answered the goal)"));
  }
  return result->state() == C::SUCCEEDED ? 0 : 3;
}

int nav_cancel(double discovery_s) {
  auto s = CliSession::create();
  auto pub = s.node->create_publisher<std_msgs::msg::Empty>("/navigation/cancel", qos::default_profile());
  wait_for_subscriber(*pub, "/navigation/cancel", discovery_s);
  pub->publish(std_msgs::msg::Empty{});
  pub->wait_for_acknowledgments(std::chrono::seconds(2));
  std::cout << "cancel sent" << std::endl;
  return 0;
}

int nav_status(double timeout_s) {
  auto s = CliSession::create();
  Executor::install_signal_handlers();
  std::optional<Status> got;
  auto sub = s.node->create_subscription<Status>("/navigation/status", qos::default_profile(),
                                                 [&](const Status& m) { got = m; });
  s.context->executor().spin_until([&] { return got.has_value() || Executor::interrupted(); },
                                   std::chrono::milliseconds(static_cast<int64_t>(timeout_s * 1000)));
  if (!got) {
    throw Error("no status on /navigation/status within " + std::to_string(timeout_s) +
                " s (the navigator publishes while a goal is active)");
  }
  const auto& g = got->goal().pose().position();
  std::cout << "state: " << state_name(got->state()) << "\nreason: " << got->reason()
            << "\ngoal: [" << g.x() << ", " << g.y() << "] in '" << got->goal().header().frame_id()
            << "'\ndistance_remaining: " << got->distance_remaining()
            << "\ntime_elapsed: " << got->time_elapsed() << "\nrecoveries: " << got->recoveries()
            << std::endl;
  return 0;
}

}  // namespace

void add_nav_commands(CLI::App& root, int& rc) {
  auto* nav = root.add_subcommand("nav", "Send goals to a running navigator and follow them.");
  nav->require_subcommand(1);

  static GotoOptions go;
  static std::vector<double> pose;
  auto* g = nav->add_subcommand(
      "goto", "Send a goal on /goal_pose and follow /navigation/status until it ends "
              "(exit 0 succeeded, 3 aborted, stopped or rejected).");
  g->add_option("pose", pose, "X Y [YAW]: metres, metres, radians (no YAW: any heading).")
      ->required()
      ->expected(2, 3);
  g->add_option("--frame", go.frame, "Frame of the goal.")->capture_default_str();
  g->add_flag("--no-wait", go.no_wait, "Send the goal and return.");
  g->add_option("--timeout", go.timeout_s, "Give up waiting after this many seconds (0: never).")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e7));
  g->add_option("--discovery-timeout", go.discovery_s, "Wait this long for the navigator.")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 600.0));
  g->callback([&] {
    go.x = pose[0];
    go.y = pose[1];
    if (pose.size() == 3) go.yaw = pose[2];
    rc = nav_goto(go);
  });

  static double cancel_discovery = 5.0;
  auto* c = nav->add_subcommand("cancel", "Stop the navigator's current goal.");
  c->add_option("--discovery-timeout", cancel_discovery, "Wait this long for the navigator.")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 600.0));
  c->callback([&] { rc = nav_cancel(cancel_discovery); });

  static double status_timeout = 5.0;
  auto* st = nav->add_subcommand("status", "Print the navigator's next status.");
  st->add_option("--timeout", status_timeout, "Wait this long for one.")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 600.0));
  st->callback([&] { rc = nav_status(status_timeout); });
}

}  // namespace veer::cli
