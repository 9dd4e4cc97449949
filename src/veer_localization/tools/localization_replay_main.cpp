// veer_localization_replay LOG --map MAP.yaml [--out DIR]: AMCL over a CARMEN log in lockstep
// on a given map; writes DIR/trajectory.csv, DIR/fit.csv (the share of fitting beams at each
// update), DIR/map.pgm + map.yaml, DIR/map.png and DIR/error.json. The filter starts at the
// log's first reference pose (as an initial pose would be given), or spread over the map with
// --global.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "veer_localization/amcl_replay.hpp"
#include "veer_localization/map_io.hpp"
#include "veer_localization/replay_output.hpp"

namespace loc = veer::localization;

int main(int argc, char** argv) {
  CLI::App app{"AMCL over a CARMEN log (plain or gzip) on a map_server map, scan by scan."};
  std::string log_path, map_path, out_dir = "localization_replay";
  bool stop_on_error = false, quiet = false;
  loc::AmclReplayOptions ro;
  loc::AmclConfig c;
  double alpha = -1.0;
  app.add_option("LOG", log_path, "CARMEN log (.log or .log.gz)")->required();
  app.add_option("--map", map_path, "map_server YAML of the map to localize in")->required();
  app.add_option("--out", out_dir, "Output folder (created)");
  app.add_flag("--stop-on-error", stop_on_error, "Stop at the first line that does not parse");
  app.add_flag("--global", ro.global, "Start with global localization instead of the first pose");
  app.add_option("--max-scans", ro.max_scans, "Use only the first N scans (0: all)");
  app.add_option("--max-range", ro.max_range, "Beams at or past this range are ignored (m)");
  app.add_option("--min-particles", c.min_particles, "KLD lower bound");
  app.add_option("--max-particles", c.max_particles, "KLD upper bound");
  app.add_option("--update-min-d", c.update_min_d, "Update travel (m)");
  app.add_option("--update-min-a", c.update_min_a, "Update turn (rad)");
  app.add_option("--sigma-hit", c.sigma_hit, "Laser model std deviation (m)");
  app.add_option("--alpha", alpha, "alpha1..alpha4 at once (default 0.2 each)");
  app.add_option("--recovery-alpha-slow", c.recovery_alpha_slow, "Augmented MCL slow rate");
  app.add_option("--recovery-alpha-fast", c.recovery_alpha_fast, "Augmented MCL fast rate");
  app.add_option("--lost-fit", c.lost_fit, "Lost below this share of fitting beams (0: off)");
  app.add_option("--found-fit", c.found_fit, "Lost, found again at this share of fitting beams");
  app.add_option("--lost-jitter-xy", c.lost_jitter_xy, "Jitter while lost (m)");
  app.add_option("--lost-jitter-yaw", c.lost_jitter_yaw, "Jitter while lost (rad)");
  app.add_option("--lost-candidates", c.lost_candidates, "Candidates of a random particle while lost");
  app.add_option("--max-beams", c.max_beams, "Beams used a scan");
  app.add_option("--laser-model", c.laser_model, "likelihood_field or likelihood_field_product");
  app.add_option("--seed", c.seed, "Random seed");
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
    ro.on_warning = [&](std::size_t line, const std::string& w) {
      if (!quiet) std::cerr << log_path << ":" << line << ": " << w << "\n";
    };
    const loc::AmclReplayResult r = loc::replay_amcl(log, map, c, ro);
    std::filesystem::create_directories(out_dir);
    const std::string dir = out_dir + "/";
    loc::write_trajectory_csv(dir + "trajectory.csv", r.timestamps, r.estimate, r.reference,
                              r.odometry);
    {
      std::ofstream fit(dir + "fit.csv");
      fit << "scan,fit\n";
      for (std::size_t i = 0; i < r.fit.size(); ++i) fit << i << "," << r.fit[i] << "\n";
    }
    loc::save_map(map, dir + "map");
    loc::write_png(loc::render_map(map, r.estimate, r.reference), dir + "map.png");
    nlohmann::json extra;
    extra["log"] = std::filesystem::path(log_path).filename().string();
    extra["map"] = map_path;
    extra["unaligned_rmse_m"] = r.unaligned_rmse_m;  // the map is in the log's frame
    extra["filter_updates"] = r.updates;
    extra["warnings"] = r.warnings;
    extra["parse_issues"] = log.issues.size();
    extra["global_start"] = ro.global;
    extra["lost_updates"] = r.lost_updates;
    extra["localized_from_scan"] = r.localized_from_scan;
    extra["localized_rmse_m"] = r.localized_rmse_m;
    extra["lost_fit"] = c.lost_fit;
    extra["max_particles"] = c.max_particles;
    extra["laser_model"] = c.laser_model;
    loc::write_error_json(dir + "error.json", r.error, r.scans, extra);
    std::cout << "scans " << r.scans << ", filter updates " << r.updates << ", ATE RMSE "
              << r.error.ate_rmse_m << " m (unaligned " << r.unaligned_rmse_m << " m), RPE "
              << r.error.rpe_trans_m << " m / " << r.error.rpe_rot_rad << " rad; lost after "
              << r.lost_updates << " updates; within 0.5 m from scan " << r.localized_from_scan
              << " (then " << r.localized_rmse_m << " m RMS); wrote "
              << out_dir << "\n";
  } catch (const std::exception& e) {
    std::cerr << "veer_localization_replay: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
