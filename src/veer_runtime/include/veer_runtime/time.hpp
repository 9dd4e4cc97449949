// Time points and durations in integer nanoseconds, as ROS 2 keeps them.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

namespace veer {

/// A span of time in nanoseconds.
struct Duration {
  int64_t ns{0};

  static constexpr Duration from_seconds(double s) {
    return Duration{static_cast<int64_t>(s * 1e9 + (s >= 0 ? 0.5 : -0.5))};
  }
  static constexpr Duration from_milliseconds(int64_t ms) { return Duration{ms * 1000000}; }
  constexpr double seconds() const { return static_cast<double>(ns) * 1e-9; }

  constexpr Duration operator+(Duration o) const { return Duration{ns + o.ns}; }
  constexpr Duration operator-(Duration o) const { return Duration{ns - o.ns}; }
  constexpr Duration operator-() const { return Duration{-ns}; }
  constexpr Duration operator*(double f) const {
    return Duration{static_cast<int64_t>(static_cast<double>(ns) * f)};
  }
  constexpr bool operator<(Duration o) const { return ns < o.ns; }
  constexpr bool operator<=(Duration o) const { return ns <= o.ns; }
  constexpr bool operator>(Duration o) const { return ns > o.ns; }
  constexpr bool operator>=(Duration o) const { return ns >= o.ns; }
  constexpr bool operator==(Duration o) const { return ns == o.ns; }
  constexpr bool operator!=(Duration o) const { return ns != o.ns; }
};

/// A point in time: nanoseconds since the epoch of its clock (system: Unix epoch; sim: start).
struct Time {
  int64_t ns{0};

  static constexpr Time from_seconds(double s) { return Time{Duration::from_seconds(s).ns}; }
  /// From the two fields of builtin_interfaces/Time.
  static constexpr Time from_msg(int32_t sec, uint32_t nanosec) {
    return Time{static_cast<int64_t>(sec) * 1000000000 + static_cast<int64_t>(nanosec)};
  }
  constexpr double seconds() const { return static_cast<double>(ns) * 1e-9; }
  /// The seconds field of builtin_interfaces/Time (floor division).
  constexpr int32_t sec() const {
    return static_cast<int32_t>(ns >= 0 ? ns / 1000000000 : -((-ns + 999999999) / 1000000000));
  }
  /// The nanosec field of builtin_interfaces/Time, in [0, 1e9).
  constexpr uint32_t nanosec() const {
    return static_cast<uint32_t>(ns - static_cast<int64_t>(sec()) * 1000000000);
  }
  constexpr bool is_zero() const { return ns == 0; }

  constexpr Time operator+(Duration d) const { return Time{ns + d.ns}; }
  constexpr Time operator-(Duration d) const { return Time{ns - d.ns}; }
  constexpr Duration operator-(Time o) const { return Duration{ns - o.ns}; }
  constexpr bool operator<(Time o) const { return ns < o.ns; }
  constexpr bool operator<=(Time o) const { return ns <= o.ns; }
  constexpr bool operator>(Time o) const { return ns > o.ns; }
  constexpr bool operator>=(Time o) const { return ns >= o.ns; }
  constexpr bool operator==(Time o) const { return ns == o.ns; }
  constexpr bool operator!=(Time o) const { return ns != o.ns; }
};

/// Sets a std_msgs/Header (or any type with stamp() and frame_id()) to time `t` in `frame`.
template <class Header>
void set_header(Header& header, Time t, const std::string& frame) {
  header.stamp().sec(t.sec());
  header.stamp().nanosec(t.nanosec());
  header.frame_id(frame);
}

}  // namespace veer
