#include "veer_runtime/timer.hpp"

#include "veer_runtime/error.hpp"

namespace veer {

Timer::Timer(Clock clock, Duration period, std::function<void()> callback)
    : clock_(std::move(clock)), period_(period), callback_(std::move(callback)) {
  if (period_.ns <= 0)
    throw Error("timer period must be positive, got " + std::to_string(period_.seconds()) + " s");
  next_due_ = clock_.now() + period_;
}

void Timer::cancel() {
  std::lock_guard<std::mutex> lock(mutex_);
  canceled_ = true;
}

bool Timer::is_canceled() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return canceled_;
}

void Timer::reset() {
  std::lock_guard<std::mutex> lock(mutex_);
  canceled_ = false;
  next_due_ = clock_.now() + period_;
}

bool Timer::take_if_due() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (canceled_) return false;
  const Time now = clock_.now();
  if (now + period_ < next_due_ - period_) {
    // The clock jumped backwards (a sim restart): start the period again.
    next_due_ = now + period_;
    return false;
  }
  if (now < next_due_) return false;
  // Fire once and skip the periods that were missed, as rclcpp does.
  next_due_ = next_due_ + period_;
  if (next_due_ <= now) {
    const int64_t missed = (now.ns - next_due_.ns) / period_.ns + 1;
    next_due_ = next_due_ + Duration{missed * period_.ns};
  }
  return true;
}

int64_t Timer::ns_until_due() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return (next_due_ - clock_.now()).ns;
}

}  // namespace veer
