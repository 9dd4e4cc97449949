#include "veer_fault_injection/fault_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace veer::fault {
namespace {

struct ModeName {
  Mode mode;
  const char* name;
};
constexpr ModeName kModes[] = {{Mode::kDrop, "drop"},
                               {Mode::kAllInf, "all_inf"},
                               {Mode::kAllNan, "all_nan"},
                               {Mode::kFreeze, "freeze"},
                               {Mode::kStaleStamp, "stale_stamp"},
                               {Mode::kThrow, "throw"}};
struct StreamName {
  Stream stream;
  const char* name;
};
constexpr StreamName kStreams[] = {{Stream::kScan, "scan"}, {Stream::kOdom, "odom"}, {Stream::kTf, "tf"}};

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string entry(const char* list, std::size_t i) {
  return std::string(list) + "[" + std::to_string(i) + "]";
}

}  // namespace

Mode parse_mode(const std::string& text) {
  for (const auto& m : kModes) {
    if (text == m.name) return m.mode;
  }
  throw std::invalid_argument("unknown mode '" + text +
                              "' (expected drop, all_inf, all_nan, freeze, stale_stamp or throw)");
}

const char* to_string(Mode mode) {
  for (const auto& m : kModes) {
    if (m.mode == mode) return m.name;
  }
  return "?";
}

Stream parse_stream(const std::string& text) {
  for (const auto& s : kStreams) {
    if (text == s.name) return s.stream;
  }
  throw std::invalid_argument("unknown stream '" + text + "' (expected scan, odom or tf)");
}

const char* to_string(Stream stream) {
  for (const auto& s : kStreams) {
    if (s.stream == stream) return s.name;
  }
  return "?";
}

std::string Fault::describe() const {
  return std::string(to_string(stream)) + ": " + to_string(mode) + " from " + number(start_s) +
         " s for " + number(duration_s) + " s";
}

FaultSchedule FaultSchedule::from_lists(const std::vector<std::string>& streams,
                                        const std::vector<std::string>& modes,
                                        const std::vector<double>& starts_s,
                                        const std::vector<double>& durations_s,
                                        const std::vector<Stream>& relayed) {
  const std::size_t n = streams.size();
  if (modes.size() != n || starts_s.size() != n || durations_s.size() != n) {
    throw std::invalid_argument(
        "faults.topic, faults.mode, faults.start_s and faults.duration_s must have one entry per "
        "fault; they have " + std::to_string(n) + ", " + std::to_string(modes.size()) + ", " +
        std::to_string(starts_s.size()) + " and " + std::to_string(durations_s.size()));
  }
  FaultSchedule schedule;
  for (std::size_t i = 0; i < n; ++i) {
    Fault f;
    try {
      f.stream = parse_stream(streams[i]);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(entry("faults.topic", i) + ": " + e.what());
    }
    try {
      f.mode = parse_mode(modes[i]);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(entry("faults.mode", i) + ": " + e.what());
    }
    if ((f.mode == Mode::kAllInf || f.mode == Mode::kAllNan) && f.stream != Stream::kScan) {
      throw std::invalid_argument(entry("faults.mode", i) + ": '" + modes[i] +
                                  "' is for the scan only, not for " + streams[i]);
    }
    if (std::find(relayed.begin(), relayed.end(), f.stream) == relayed.end()) {
      throw std::invalid_argument(entry("faults.topic", i) + ": '" + streams[i] +
                                  "' is not relayed (add it to 'relay')");
    }
    f.start_s = starts_s[i];
    f.duration_s = durations_s[i];
    if (!std::isfinite(f.start_s) || f.start_s < 0.0) {
      throw std::invalid_argument(entry("faults.start_s", i) + ": " + number(f.start_s) +
                                  " is not a time >= 0");
    }
    if (!std::isfinite(f.duration_s) || f.duration_s <= 0.0) {
      throw std::invalid_argument(entry("faults.duration_s", i) + ": " + number(f.duration_s) +
                                  " is not a duration > 0");
    }
    for (std::size_t j = 0; j < schedule.faults_.size(); ++j) {
      const Fault& o = schedule.faults_[j];
      if (o.stream == f.stream && f.start_s < o.end_s() && o.start_s < f.end_s()) {
        throw std::invalid_argument("faults " + std::to_string(j) + " and " + std::to_string(i) +
                                    " overlap on " + streams[i] + " (" + o.describe() + "; " +
                                    f.describe() + ")");
      }
    }
    schedule.faults_.push_back(f);
  }
  return schedule;
}

std::optional<std::size_t> FaultSchedule::active(Stream stream, double t_s) const {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const Fault& f = faults_[i];
    if (f.stream == stream && t_s >= f.start_s && t_s < f.end_s()) return i;
  }
  return std::nullopt;
}

}  // namespace veer::fault
