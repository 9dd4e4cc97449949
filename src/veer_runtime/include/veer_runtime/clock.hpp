// Clocks: system time, steady time, and ROS time, which follows /clock (or a lockstep runner)
// when `use_sim_time` is set, as in ROS 2.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "veer_runtime/time.hpp"

namespace veer {

enum class ClockType { System, Steady, Ros };

/// The process-wide source of sim time. Time moves only forward unless reset.
class TimeSource {
 public:
  /// True once sim time is in use in this process (a node set use_sim_time, or a runner).
  bool sim_time_active() const { return active_.load(); }
  void set_active(bool active) { active_.store(active); }
  /// Sim time now; zero until the first /clock message, as ROS 2 reports.
  Time sim_now() const { return Time{sim_ns_.load()}; }
  /// Sets sim time and wakes everything that waits on it.
  void set_sim_time(Time t);
  /// Called after every set_sim_time (executors register to wake their timers).
  void add_listener(std::function<void()> on_change);

 private:
  std::atomic<bool> active_{false};
  std::atomic<int64_t> sim_ns_{0};
  std::mutex mutex_;
  std::vector<std::function<void()>> listeners_;
};

class Clock {
 public:
  Clock(ClockType type, std::shared_ptr<TimeSource> source)
      : type_(type), source_(std::move(source)) {}
  ClockType type() const { return type_; }
  /// ROS time: sim time when active, else system time.
  Time now() const;
  /// True when this clock reads sim time now.
  bool uses_sim_time() const;

  static Time system_now();
  static Time steady_now();

 private:
  ClockType type_;
  std::shared_ptr<TimeSource> source_;
};

}  // namespace veer
