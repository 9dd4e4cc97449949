// The fault injector's schedule: which stream is faulted, when, for how long and how. Pure
// C++, no DDS: the FaultInjector component reads it from its parameters and asks it, for each
// message, which fault (if any) is active at the message's time.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace veer::fault {

/// What a fault does to the messages of its stream while it lasts.
enum class Mode {
  kDrop,        ///< nothing is forwarded (a silent driver, a cut cable)
  kAllInf,      ///< LaserScan only: every range is +inf (no return anywhere)
  kAllNan,      ///< LaserScan only: every range is NaN (a blind laser)
  kFreeze,      ///< the last message before the fault, again for every new one (a stuck driver)
  kStaleStamp,  ///< the data flows on, its stamp held at the last one before the fault
  kThrow,       ///< the injector's callback throws (a component's bug), nothing goes out
};

/// The streams the injector relays.
enum class Stream { kScan, kOdom, kTf };

/// "drop", "all_inf", "all_nan", "freeze", "stale_stamp", "throw"; throws std::invalid_argument naming
/// the value and the choices.
Mode parse_mode(const std::string& text);
const char* to_string(Mode mode);
/// "scan", "odom", "tf"; throws std::invalid_argument naming the value and the choices.
Stream parse_stream(const std::string& text);
const char* to_string(Stream stream);

struct Fault {
  Stream stream{Stream::kScan};
  Mode mode{Mode::kDrop};
  double start_s{0.0};     ///< on the schedule's clock (see FaultInjector: absolute_times)
  double duration_s{0.0};  ///< > 0
  double end_s() const { return start_s + duration_s; }
  /// "scan: drop from 3 s for 1 s"
  std::string describe() const;
};

class FaultSchedule {
 public:
  FaultSchedule() = default;
  /// Builds the schedule from the parameters' parallel lists (entry i of each list is fault
  /// i). Throws std::invalid_argument naming the list and the entry when the lists differ in
  /// length, a stream or mode is unknown, a mode does not fit its stream (all_inf and all_nan
  /// are for scan only), a time is negative or not finite, a duration is not positive, a
  /// stream is not in `relayed`, or two faults of one stream overlap.
  static FaultSchedule from_lists(const std::vector<std::string>& streams,
                                  const std::vector<std::string>& modes,
                                  const std::vector<double>& starts_s,
                                  const std::vector<double>& durations_s,
                                  const std::vector<Stream>& relayed);

  /// The index of the fault of `stream` active at time `t_s` (start inclusive, end exclusive).
  std::optional<std::size_t> active(Stream stream, double t_s) const;
  const std::vector<Fault>& faults() const { return faults_; }

 private:
  std::vector<Fault> faults_;
};

}  // namespace veer::fault
