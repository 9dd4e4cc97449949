// veer_localization_replay LOG --map MAP.yaml [--out DIR]: AMCL over a CARMEN log in lockstep
// on a given map; writes DIR/trajectory.csv, DIR/map.pgm + map.yaml, DIR/map.png and
// DIR/error.json. The filter starts at the log's first reference pose (as an initial pose
// would be given), or spread over the map with --global.
#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "veer_localization/amcl.hpp"
#include "veer_localization/carmen_log.hpp"
#include "veer_localization/map_io.hpp"
#include "veer_localization/replay_output.hpp"

namespace loc = veer::localization;

int main(int argc, char** argv) {
  CLI::App app{"AMCL over a CARMEN log (plain or gzip) on a map_server map, scan by scan."};
  std::string log_path, map_path, out_dir = "localization_replay";
  bool stop_on_error = false, global = false, quiet = false;
  std::size_t max_scans = 0;
  loc::AmclConfig c;
  app.add_option("LOG", log_path, "CARMEN log (.log or .log.gz)")->required();
  app.add_option("--map", map_path, "map_server YAML of the map to localize in")->required();
  app.add_option("--out", out_dir, "Output folder (created)");
  app.add_flag("--stop-on-error", stop_on_error, "Stop at the first line that does not parse");
  app.add_flag("--global", global, "Start with global localization instead of the first pose");
  app.add_option("--max-scans", max_scans, "Use only the first N scans (0: all)");
  app.add_option("--min-particles", c.min_particles, "KLD lower bound");
  app.add_option("--max-particles", c.max_particles, "KLD upper bound");
  app.add_option("--update-min-d", c.update_min_d, "Update travel (m)");
  app.add_option("--update-min-a", c.update_min_a, "Update turn (rad)");
  app.add_option("--sigma-hit", c.sigma_hit, "Laser model std deviation (m)");
  double alpha = -1.0;
  app.add_option("--alpha", alpha, "alpha1..alpha4 at once (default 0.2 each)");
  app.add_option("--seed", c.seed, "Random seed");
  app.add_option("--recovery-alpha-slow", c.recovery_alpha_slow, "Augmented MCL slow rate");
  app.add_option("--recovery-alpha-fast", c.recovery_alpha_fast, "Augmented MCL fast rate");
  app.add_option("--max-beams", c.max_beams, "Beams used a scan");
  double max_range = 30.0;
  app.add_option("--max-range", max_range, "Beams at or past this range are ignored (m)");
  app.add_flag("--quiet", quiet, "No per-line warnings");
  CLI11_PARSE(app, argc, argv);
  if (alpha >= 0.0) c.noise = {alpha, alpha, alpha, alpha};
  try {
    loc::CarmenOptions co;
    co.stop_on_error = stop_on_error;
    const loc::CarmenLog log = loc::read_carmen_log(log_path, co);
    for (const auto& i : log.issues) {
      if (!quiet) std::cerr << log_path << ":" << i.line << ": " << i.message << "\n";
    }
    const loc::OccupancyMap map = loc::load_map(map_path);
    const std::size_t n = max_scans > 0 ? std::min(max_scans, log.scans.size()) : log.scans.size();
    if (n < 2) throw std::runtime_error(log_path + ": fewer than 2 scans");
    if (!log.scans.front().has_odometry) {
      throw std::runtime_error(log_path + ": no odometry in the log; AMCL needs it");
    }
    loc::Amcl amcl(c, map);
    if (global) {
      amcl.global_localization();
    } else {
      amcl.initialize(log.scans.front().reference,
                      Eigen::Vector3d(0.1 * 0.1, 0.1 * 0.1, 0.05 * 0.05).asDiagonal());
    }
    std::vector<loc::Pose2D> estimate, reference, odometry;
    std::vector<double> stamps;
    std::size_t warnings = 0, updates = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto& s = log.scans[i];
      loc::RangeScan scan;
      scan.ranges = s.ranges;
      scan.angle_min = -M_PI / 2;
      scan.angle_increment = M_PI / static_cast<double>(s.ranges.size() - 1);
      scan.range_min = 0.0;
      // Beams at or past this are "no return" (the logs' SICK reads 81.8 or 50 m then).
      scan.range_max = max_range;
      const loc::AmclStep step = amcl.update(s.odometry, scan);
      if (!step.warning.empty()) {
        ++warnings;
        if (!quiet) std::cerr << log_path << ":" << s.line << ": " << step.warning << "\n";
      }
      if (step.updated) ++updates;
      estimate.push_back(amcl.map_from_odom() * s.odometry);
      reference.push_back(s.reference);
      odometry.push_back(s.odometry);
      stamps.push_back(s.timestamp);
    }
    const loc::TrajectoryError err = loc::trajectory_error(estimate, reference);
    std::filesystem::create_directories(out_dir);
    const std::string dir = out_dir + "/";
    loc::write_trajectory_csv(dir + "trajectory.csv", stamps, estimate, reference, odometry);
    loc::save_map(map, dir + "map");
    loc::write_png(loc::render_map(map, estimate, reference), dir + "map.png");
    // The map is in the reference frame already: the unaligned error is the honest one.
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      sum += std::pow(estimate[i].x - reference[i].x, 2) + std::pow(estimate[i].y - reference[i].y, 2);
    }
    nlohmann::json extra;
    extra["log"] = std::filesystem::path(log_path).filename().string();
    extra["map"] = map_path;
    extra["unaligned_rmse_m"] = std::sqrt(sum / static_cast<double>(n));
    extra["filter_updates"] = updates;
    extra["warnings"] = warnings;
    extra["parse_issues"] = log.issues.size();
    extra["global_start"] = global;
    loc::write_error_json(dir + "error.json", err, n, extra);
    std::cout << "scans " << n << ", filter updates " << updates << ", ATE RMSE " << err.ate_rmse_m
              << " m (unaligned " << extra["unaligned_rmse_m"].get<double>() << " m), RPE "
              << err.rpe_trans_m << " m / " << err.rpe_rot_rad << " rad; wrote " << out_dir << "\n";
  } catch (const std::exception& e) {
    std::cerr << "veer_localization_replay: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
