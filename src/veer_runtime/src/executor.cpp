#include "veer_runtime/executor.hpp"

#include <algorithm>
#include <csignal>

#include "callback_fault.hpp"
#include "veer_runtime/timer.hpp"

namespace veer {
namespace {

std::atomic<bool> g_interrupted{false};
std::atomic<bool> g_handlers_installed{false};

void on_signal(int) {
  // Only async-signal-safe work here; spinning executors poll the flag and stop.
  g_interrupted.store(true);
}

}  // namespace

void Executor::post(std::function<void()> task) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    tasks_.push_back(std::move(task));
  }
  cv_.notify_all();
}

void Executor::add_timer(const std::shared_ptr<Timer>& timer) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    timers_.push_back(timer);
  }
  cv_.notify_all();
}

void Executor::notify() {
  notified_.store(true);
  cv_.notify_all();
}

bool Executor::on_executor_thread() const {
  return spinning_thread_.load() == std::this_thread::get_id();
}

std::size_t Executor::run_ready() {
  std::size_t ran = 0;
  // Tasks posted before this call; tasks they post run in the next round.
  std::deque<std::function<void()>> batch;
  std::vector<std::shared_ptr<Timer>> timers;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    batch.swap(tasks_);
    timers.reserve(timers_.size());
    for (auto it = timers_.begin(); it != timers_.end();) {
      if (auto t = it->lock()) {
        timers.push_back(std::move(t));
        ++it;
      } else {
        it = timers_.erase(it);
      }
    }
  }
  // Components' callbacks report their faults with the node's name (node.cpp, subscription.cpp,
  // service.cpp); this is the last net, for work posted by anything else: one throwing task
  // never takes the rest of the batch, or the executor, with it.
  for (auto& task : batch) {
    try {
      task();
    } catch (...) {
      detail::report_callback_fault(nullptr, "a task on the executor", std::current_exception());
    }
    ++ran;
  }
  for (auto& t : timers) {
    if (t->take_if_due()) {
      try {
        t->fire();
      } catch (...) {
        detail::report_callback_fault(nullptr, "a timer", std::current_exception());
      }
      ++ran;
    }
  }
  return ran;
}

std::chrono::nanoseconds Executor::time_to_next_timer(std::chrono::nanoseconds cap) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::chrono::nanoseconds best = cap;
  for (const auto& w : timers_) {
    auto t = w.lock();
    if (!t || t->is_canceled() || t->clock().uses_sim_time()) continue;
    best = std::min(best, std::chrono::nanoseconds(std::max<int64_t>(0, t->ns_until_due())));
  }
  return best;
}

bool Executor::spin_once(std::chrono::nanoseconds timeout) {
  spinning_thread_.store(std::this_thread::get_id());
  std::size_t ran = run_ready();
  if (ran == 0 && !shutdown_.load()) {
    const auto wait = time_to_next_timer(timeout);
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, wait, [&] {
      return !tasks_.empty() || shutdown_.load() || notified_.load() || g_interrupted.load();
    });
    notified_.store(false);
    lock.unlock();
    ran = run_ready();
  }
  if (g_interrupted.load()) shutdown();
  return ran > 0;
}

std::size_t Executor::spin_until_idle() {
  spinning_thread_.store(std::this_thread::get_id());
  std::size_t total = 0;
  for (;;) {
    const std::size_t ran = run_ready();
    total += ran;
    if (ran == 0) break;
  }
  return total;
}

void Executor::spin() {
  while (!shutdown_.load() && !g_interrupted.load()) {
    spin_once(std::chrono::milliseconds(100));
  }
}

bool Executor::spin_until(const std::function<bool()>& done, std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (shutdown_.load() || g_interrupted.load()) return done();
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::nanoseconds::zero()) return done();
    spin_once(std::min<std::chrono::nanoseconds>(left, std::chrono::milliseconds(20)));
  }
  return true;
}

void Executor::shutdown() {
  shutdown_.store(true);
  cv_.notify_all();
}

void Executor::reset() { shutdown_.store(false); }

void Executor::discard_tasks() {
  std::deque<std::function<void()>> discarded;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    discarded.swap(tasks_);
  }
  // Destroyed here, outside the lock.
}

void Executor::install_signal_handlers() {
  if (g_handlers_installed.exchange(true)) return;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

bool Executor::interrupted() { return g_interrupted.load(); }

}  // namespace veer
