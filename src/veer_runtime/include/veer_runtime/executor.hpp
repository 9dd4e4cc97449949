// A single-threaded executor: every callback of the components it serves runs on the thread
// that spins it, one at a time, so a component's callbacks never run concurrently.
//
// Work arrives as tasks (posted by DDS listener threads, by intra-process publishers and by
// service replies) and as timers. spin_until_idle() runs everything that is ready and stops
// when nothing is: the lockstep scenario runner uses it after each simulation step.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace veer {

class Timer;

class Executor {
 public:
  Executor() = default;
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  /// Queues `task` to run on the executor thread. Safe from any thread.
  void post(std::function<void()> task);

  /// Adds a timer; the executor keeps a weak reference and drops it once destroyed.
  void add_timer(const std::shared_ptr<Timer>& timer);

  /// Runs until shutdown() is called (or the process is interrupted, see install_signal_handlers).
  void spin();
  /// Runs ready work; waits at most `timeout` for some to arrive. Returns true if work ran.
  bool spin_once(std::chrono::nanoseconds timeout);
  /// Runs everything ready now, including work that running it made ready, then returns the
  /// number of callbacks run. Never waits.
  std::size_t spin_until_idle();
  /// Runs until `done()` is true or `timeout` passes; returns done().
  bool spin_until(const std::function<bool()>& done, std::chrono::nanoseconds timeout);

  /// Makes spin() return. Safe from any thread and from a signal handler's helper thread.
  void shutdown();
  bool is_shut_down() const { return shutdown_.load(); }
  /// Clears a previous shutdown so the executor can spin again.
  void reset();
  /// Destroys every queued task without running it. A Container calls it once its components
  /// are gone and before it unloads their libraries: a queued delivery holds a weak_ptr to a
  /// component's subscription, whose control block's code is in the component's library
  /// (std::make_shared in node.hpp). Work queued for other components goes too.
  void discard_tasks();

  /// Wakes a waiting spin (a sim clock calls this when time moves).
  void notify();

  /// True on the thread currently spinning.
  bool on_executor_thread() const;

  /// Installs SIGINT/SIGTERM handlers that shut down every executor (once per process).
  static void install_signal_handlers();
  /// True once SIGINT or SIGTERM arrived.
  static bool interrupted();

 private:
  // Runs ready tasks and due timers once; returns how many callbacks ran.
  std::size_t run_ready();
  // Time until the next system-clock timer is due, or `cap`.
  std::chrono::nanoseconds time_to_next_timer(std::chrono::nanoseconds cap);

  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::function<void()>> tasks_;
  std::vector<std::weak_ptr<Timer>> timers_;
  std::atomic<bool> shutdown_{false};
  std::atomic<bool> notified_{false};
  std::atomic<std::thread::id> spinning_thread_{};
};

}  // namespace veer
