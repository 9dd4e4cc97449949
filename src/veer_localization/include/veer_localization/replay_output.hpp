// What both replay programs write: the trajectory CSV, the map (pgm + yaml and a png with
// the trajectories drawn on it) and error.json.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "veer_localization/occupancy_map.hpp"
#include "veer_localization/trajectory_error.hpp"

namespace veer::localization {

/// An RGB image, row-major from the top row.
struct RgbImage {
  int width{0};
  int height{0};
  std::vector<uint8_t> rgb;  ///< 3 bytes a pixel
};

/// Writes `image` as an 8-bit RGB PNG (zlib deflate); throws std::runtime_error naming `path`.
void write_png(const RgbImage& image, const std::string& path);

/// The map in grey (unknown 205, free 254, occupied 0) with `reference` in blue and
/// `estimate` (mapped into the reference frame by `reference_from_estimate` when it is not in
/// the map frame already) in red, both in the map frame.
RgbImage render_map(const OccupancyMap& map, const std::vector<Pose2D>& estimate,
                    const std::vector<Pose2D>& reference);

/// DIR/trajectory.csv: scan,timestamp,x,y,theta,ref_x,ref_y,ref_theta,odom_x,odom_y,odom_theta.
void write_trajectory_csv(const std::string& path, const std::vector<double>& timestamps,
                          const std::vector<Pose2D>& estimate,
                          const std::vector<Pose2D>& reference,
                          const std::vector<Pose2D>& odometry);

/// DIR/error.json: ate_rmse_m, ate_max_m, rpe_trans_m, rpe_rot_rad, their pair counts, scans,
/// and the keys of `extra` (an object).
void write_error_json(const std::string& path, const TrajectoryError& error, std::size_t scans,
                      const nlohmann::json& extra = nlohmann::json::object());

}  // namespace veer::localization
