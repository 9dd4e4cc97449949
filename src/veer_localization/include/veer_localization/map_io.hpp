// Map files in the map_server format (ROS 1 map_server, Nav2 nav2_map_server): NAME.yaml with
// image, resolution, origin, negate, occupied_thresh, free_thresh, mode; NAME.pgm beside it.
#pragma once

#include <stdexcept>
#include <string>

#include "veer_localization/occupancy_map.hpp"

namespace veer::localization {

/// A map file that cannot be read or does not make sense; what() names the file and reason.
class MapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class MapMode { kTrinary, kScale, kRaw };

/// The YAML's fields. `image` is as written (relative to the YAML's folder unless absolute).
struct MapMetadata {
  std::string image;
  double resolution{0.05};
  Pose2D origin{};
  bool negate{false};
  double occupied_thresh{0.65};
  double free_thresh{0.25};
  MapMode mode{MapMode::kTrinary};
};

/// Reads and checks `yaml_path`: resolution and origin are required, the thresholds must
/// satisfy 0 <= free_thresh < occupied_thresh <= 1, the mode must be trinary, scale or raw.
MapMetadata load_map_metadata(const std::string& yaml_path);

/// Loads the map of `yaml_path` as map_server does; throws MapError naming the file and reason
/// (missing image, unreadable or truncated PGM, a PGM that is not what the YAML says).
OccupancyMap load_map(const std::string& yaml_path);

/// Writes `base`.pgm and `base`.yaml (trinary, as map_saver: occupied >= occupied_thresh * 100
/// is black 0, free <= free_thresh * 100 white 254, others grey 205). With the default
/// thresholds (ROS map_saver's 0.65 and 0.196) grey loads back as unknown. The YAML names the
/// image relative to itself. Throws MapError when a file cannot be written or the map is empty.
void save_map(const OccupancyMap& map, const std::string& base, double occupied_thresh = 0.65,
              double free_thresh = 0.196);

/// A greyscale image: `pixels` row-major from the top row.
struct GrayImage {
  int width{0};
  int height{0};
  std::vector<uint8_t> pixels;
};

/// Reads a binary (P5) or plain (P2) PGM of max value <= 255; throws MapError naming `path`.
GrayImage read_pgm(const std::string& path);
void write_pgm(const GrayImage& image, const std::string& path, const std::string& comment = "");

}  // namespace veer::localization
