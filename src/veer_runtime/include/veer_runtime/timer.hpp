// A periodic timer on a clock; its callback runs on the executor.
#pragma once

#include <functional>
#include <memory>
#include <mutex>

#include "veer_runtime/clock.hpp"

namespace veer {

class Timer {
 public:
  Timer(Clock clock, Duration period, std::function<void()> callback);
  Timer(const Timer&) = delete;
  Timer& operator=(const Timer&) = delete;

  Duration period() const { return period_; }
  const Clock& clock() const { return clock_; }
  /// Stops the timer; it never fires again until reset().
  void cancel();
  bool is_canceled() const;
  /// Restarts the period from now.
  void reset();

  /// The executor's part: true if due at the clock's now (and re-arms it).
  bool take_if_due();
  void fire() { callback_(); }
  /// Nanoseconds of the timer's clock until due (negative when overdue).
  int64_t ns_until_due() const;

 private:
  Clock clock_;
  Duration period_;
  std::function<void()> callback_;
  mutable std::mutex mutex_;
  Time next_due_;
  bool canceled_{false};
};

}  // namespace veer
