#include "veer_runtime/executor.hpp"

#include <gtest/gtest.h>

#include "veer_runtime/timer.hpp"

namespace veer {

TEST(Executor, SpinUntilIdleRunsWorkThatWorkPosts) {
  Executor ex;
  int order = 0, first = -1, second = -1;
  ex.post([&] {
    first = order++;
    ex.post([&] { second = order++; });
  });
  EXPECT_EQ(ex.spin_until_idle(), 2u);
  EXPECT_EQ(first, 0);
  EXPECT_EQ(second, 1);
  EXPECT_EQ(ex.spin_until_idle(), 0u);
}

TEST(Executor, SimTimeTimersFireOnlyWhenTimeMoves) {
  auto source = std::make_shared<TimeSource>();
  source->set_active(true);
  Executor ex;
  int fired = 0;
  auto timer = std::make_shared<Timer>(Clock(ClockType::Ros, source), Duration::from_seconds(0.1),
                                       [&] { ++fired; });
  ex.add_timer(timer);
  ex.spin_until_idle();
  EXPECT_EQ(fired, 0);
  source->set_sim_time(Time::from_seconds(0.1));
  ex.spin_until_idle();
  EXPECT_EQ(fired, 1);
  source->set_sim_time(Time::from_seconds(0.15));
  ex.spin_until_idle();
  EXPECT_EQ(fired, 1);
  // A long jump fires once and skips the missed periods, as rclcpp does.
  source->set_sim_time(Time::from_seconds(1.0));
  ex.spin_until_idle();
  EXPECT_EQ(fired, 2);
  source->set_sim_time(Time::from_seconds(1.1));
  ex.spin_until_idle();
  EXPECT_EQ(fired, 3);
  timer->cancel();
  source->set_sim_time(Time::from_seconds(5.0));
  ex.spin_until_idle();
  EXPECT_EQ(fired, 3);
}

TEST(Executor, DestroyedTimersAreDropped) {
  auto source = std::make_shared<TimeSource>();
  source->set_active(true);
  Executor ex;
  int fired = 0;
  {
    auto timer = std::make_shared<Timer>(Clock(ClockType::Ros, source), Duration::from_seconds(0.1),
                                         [&] { ++fired; });
    ex.add_timer(timer);
  }
  source->set_sim_time(Time::from_seconds(1.0));
  ex.spin_until_idle();
  EXPECT_EQ(fired, 0);
}

TEST(Executor, WallTimerFiresWhileSpinning) {
  Executor ex;
  int fired = 0;
  auto timer = std::make_shared<Timer>(Clock(ClockType::Steady, nullptr),
                                       Duration::from_milliseconds(5), [&] { ++fired; });
  ex.add_timer(timer);
  EXPECT_TRUE(ex.spin_until([&] { return fired >= 3; }, std::chrono::seconds(20)));
}

TEST(Executor, RejectsNonPositivePeriod) {
  EXPECT_THROW(Timer(Clock(ClockType::Steady, nullptr), Duration{0}, [] {}), std::exception);
}

TEST(Time, MessageFieldsRoundTrip) {
  const Time t = Time::from_msg(10, 20);
  EXPECT_EQ(t.sec(), 10);
  EXPECT_EQ(t.nanosec(), 20u);
  const Time n{-1};
  EXPECT_EQ(n.sec(), -1);
  EXPECT_EQ(n.nanosec(), 999999999u);
}

}  // namespace veer
