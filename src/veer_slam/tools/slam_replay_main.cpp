// veer_slam_replay LOG [--out DIR]: Hector-style SLAM over a CARMEN log in lockstep; writes
// DIR/trajectory.csv, DIR/map.pgm + map.yaml, DIR/map.png and DIR/error.json.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "veer_localization/map_io.hpp"
#include "veer_localization/replay_output.hpp"
#include "veer_slam/slam_replay.hpp"

namespace loc = veer::localization;

int main(int argc, char** argv) {
  CLI::App app{"Hector-style SLAM over a CARMEN log (plain or gzip), scan by scan."};
  std::string log_path, out_dir = "slam_replay";
  bool stop_on_error = false, no_odometry = false, quiet = false;
  std::size_t max_scans = 0;
  veer::slam::HectorSlamConfig c;
  app.add_option("LOG", log_path, "CARMEN log (.log or .log.gz)")->required();
  app.add_option("--out", out_dir, "Output folder (created)");
  app.add_flag("--stop-on-error", stop_on_error, "Stop at the first line that does not parse");
  app.add_flag("--no-odometry", no_odometry, "Ignore odometry (scan matching alone)");
  app.add_option("--max-scans", max_scans, "Use only the first N scans (0: all)");
  app.add_option("--resolution", c.resolution, "Finest map cell (m)");
  app.add_option("--levels", c.levels, "Map levels");
  app.add_option("--map-size", c.map_size, "Map edge (m)");
  app.add_option("--map-update-distance", c.map_update_distance, "Map update travel (m)");
  app.add_option("--map-update-angle", c.map_update_angle, "Map update turn (rad)");
  app.add_option("--odometry-translation-weight", c.odometry_translation_weight,
                 "Pull of the odometry guess in matching (1/m)");
  app.add_option("--odometry-rotation-weight", c.odometry_rotation_weight,
                 "Pull of the odometry heading in matching (1/rad)");
  app.add_option("--occupied-log-odds", c.update.occupied_log_odds, "Hit update");
  app.add_option("--free-log-odds", c.update.free_log_odds, "Miss update");
  app.add_option("--iterations", c.iterations_per_level, "Gauss-Newton steps a level");
  app.add_option("--max-range", c.laser_max_range, "Longest beam used (m)");
  app.add_option("--min-valid-beams", c.min_valid_beams, "Fewer usable beams: scan not used");
  bool reference_poses = false;
  app.add_flag("--reference-poses", reference_poses,
               "Map with the log's corrected poses, no matching (a check, not SLAM)");
  app.add_flag("--quiet", quiet, "No per-line warnings");
  CLI11_PARSE(app, argc, argv);
  try {
    loc::CarmenOptions co;
    co.stop_on_error = stop_on_error;
    const loc::CarmenLog log = loc::read_carmen_log(log_path, co);
    for (const auto& i : log.issues) {
      if (!quiet) std::cerr << log_path << ":" << i.line << ": " << i.message << "\n";
    }
    if (log.flaser_odometry_is_reference) {
      std::cerr << log_path << ": the FLASER odom fields equal the corrected poses; odometry is "
                << "taken from the ODOM records instead\n";
    }
    veer::slam::HectorSlam slam(c);
    veer::slam::SlamReplayOptions ro;
    ro.use_odometry = !no_odometry;
    ro.max_scans = max_scans;
    ro.reference_poses = reference_poses;
    ro.on_warning = [&](std::size_t line, const std::string& w) {
      if (!quiet) std::cerr << log_path << ":" << line << ": " << w << "\n";
    };
    const auto r = veer::slam::replay_slam(log, slam, ro);
    std::filesystem::create_directories(out_dir);
    const std::string dir = out_dir + "/";
    loc::write_trajectory_csv(dir + "trajectory.csv", r.timestamps, r.estimate, r.reference,
                              r.odometry);
    const loc::OccupancyMap map = slam.occupancy_map();
    loc::save_map(map, dir + "map");
    // The reference drawn in the SLAM map frame: the inverse of the alignment.
    const loc::Pose2D estimate_from_reference = r.error.reference_from_estimate.inverse();
    std::vector<loc::Pose2D> reference_in_map;
    for (const auto& p : r.reference) reference_in_map.push_back(estimate_from_reference * p);
    loc::write_png(loc::render_map(map, r.estimate, reference_in_map), dir + "map.png");
    nlohmann::json extra;
    extra["log"] = std::filesystem::path(log_path).filename().string();
    extra["matched"] = r.matched;
    extra["map_updates"] = r.map_updates;
    extra["warnings"] = r.warnings;
    extra["parse_issues"] = log.issues.size();
    extra["odometry"] = !no_odometry;
    extra["reference_poses"] = reference_poses;
    extra["resolution"] = c.resolution;
    extra["levels"] = c.levels;
    loc::write_error_json(dir + "error.json", r.error, r.scans, extra);
    std::cout << "scans " << r.scans << ", matched " << r.matched << ", ATE RMSE "
              << r.error.ate_rmse_m << " m (max " << r.error.ate_max_m << "), RPE "
              << r.error.rpe_trans_m << " m / " << r.error.rpe_rot_rad << " rad; wrote "
              << out_dir << "\n";
  } catch (const std::exception& e) {
    std::cerr << "veer_slam_replay: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
