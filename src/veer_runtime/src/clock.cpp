#include "veer_runtime/clock.hpp"

#include <chrono>

namespace veer {

void TimeSource::set_sim_time(Time t) {
  sim_ns_.store(t.ns);
  std::vector<std::function<void()>> listeners;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    listeners = listeners_;
  }
  for (auto& l : listeners) l();
}

void TimeSource::add_listener(std::function<void()> on_change) {
  std::lock_guard<std::mutex> lock(mutex_);
  listeners_.push_back(std::move(on_change));
}

Time Clock::system_now() {
  return Time{std::chrono::duration_cast<std::chrono::nanoseconds>(
                  std::chrono::system_clock::now().time_since_epoch())
                  .count()};
}

Time Clock::steady_now() {
  return Time{std::chrono::duration_cast<std::chrono::nanoseconds>(
                  std::chrono::steady_clock::now().time_since_epoch())
                  .count()};
}

bool Clock::uses_sim_time() const {
  return type_ == ClockType::Ros && source_ && source_->sim_time_active();
}

Time Clock::now() const {
  switch (type_) {
    case ClockType::Steady:
      return steady_now();
    case ClockType::System:
      return system_now();
    case ClockType::Ros:
      if (uses_sim_time()) return source_->sim_now();
      return system_now();
  }
  return system_now();
}

}  // namespace veer
