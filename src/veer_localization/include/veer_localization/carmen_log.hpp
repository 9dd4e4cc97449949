// CARMEN laser logs (plain or gzip): FLASER scans with their reference (corrected) poses and
// odometry, and the ODOM stream. Format: ../shared/data/README.md.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "veer_localization/pose2d.hpp"

namespace veer::localization {

/// One FLASER record: `ranges` over [-90, +90] degrees in equal steps.
struct CarmenScan {
  std::vector<float> ranges;
  Pose2D reference;       ///< The log's (corrected) laser pose: the ground truth to compare with.
  Pose2D odometry;        ///< Odometry at the scan, in an odometry frame of its own (see below).
  bool has_odometry{false};
  double timestamp{0.0};
  std::size_t line{0};    ///< 1-based line of the record in the file.
};

/// A line that could not be used, and why.
struct CarmenIssue {
  std::size_t line{0};
  std::string message;
};

struct CarmenLog {
  std::vector<CarmenScan> scans;
  std::vector<CarmenIssue> issues;
  std::size_t odom_records{0};
  std::size_t odom_jumps{0};        ///< ODOM increments rejected as jumps.
  std::size_t anchor_records{0};    ///< ODOM records re-anchored to the corrected pose (skipped).
  /// True when the FLASER odom fields equal its corrected pose in (nearly) every scan, as in
  /// the Radish "corrected" logs: then those fields are not odometry and the ODOM stream is used.
  bool flaser_odometry_is_reference{false};
};

/// A parse error when the caller asked to stop at the first bad line.
class CarmenError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CarmenOptions {
  bool stop_on_error{false};     ///< Throw CarmenError at the first bad line, else skip it.
  double max_odom_jump_m{2.0};   ///< An ODOM-to-ODOM step longer than this is a jump (dropped).
  double max_odom_jump_rad{1.5}; ///< Likewise for the heading change.
};

/// Reads `path` (gzip or plain). Odometry: the scan's odometry is the ODOM stream integrated
/// step by step (each step the motion between consecutive ODOM records). An ODOM record with
/// timestamp 0 right after a FLASER that equals its corrected pose (how the corrected Radish
/// logs re-anchor odometry) is not a motion and is skipped; a step past the jump limits is
/// reported with its line and dropped. Without ODOM records the FLASER odom fields are used.
/// Throws CarmenError when the file cannot be read (always) or a line does not parse (when
/// `options.stop_on_error`).
CarmenLog read_carmen_log(const std::string& path, const CarmenOptions& options = {});

}  // namespace veer::localization
