// veer_slam_replay LOG [--out DIR]: SLAM with loop closure (GraphSlam) over a CARMEN log in
// lockstep, the optimiser run synchronously; writes DIR/trajectory.csv, DIR/map.pgm +
// map.yaml, DIR/map.png and DIR/error.json (errors, counts, CPU time, real-time factor,
// peak RSS).
#include <sys/resource.h>
#include <zlib.h>

#include <CLI/CLI.hpp>
#include <ctime>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "veer_localization/map_io.hpp"
#include "veer_localization/replay_output.hpp"
#include "veer_slam/relation_error.hpp"
#include "veer_slam/slam_replay.hpp"

namespace loc = veer::localization;

namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

// For a gzip file: an empty string, or why the stream does not end as a gzip stream must (a
// truncated or corrupt file: the reader stops at the cut without saying so).
std::string gzip_problem(const std::string& path) {
  std::ifstream probe(path, std::ios::binary);
  unsigned char magic[2] = {0, 0};
  probe.read(reinterpret_cast<char*>(magic), 2);
  if (magic[0] != 0x1f || magic[1] != 0x8b) return "";
  gzFile f = gzopen(path.c_str(), "rb");
  if (f == nullptr) return "cannot open";
  char buf[1 << 16];
  while (gzread(f, buf, sizeof buf) > 0) {
  }
  int err = Z_OK;
  const char* msg = gzerror(f, &err);
  std::string out;
  if (err == Z_BUF_ERROR) {
    out = "the gzip stream is truncated";
  } else if (err != Z_OK && err != Z_STREAM_END) {
    out = std::string("the gzip stream is corrupt (") + (msg != nullptr ? msg : "?") + ")";
  }
  gzclose(f);
  return out;
}

// The time the log took to record: the sum of its forward steps no longer than `max_gap`
// (a clock that jumps is not recording time).
double recorded_seconds(const std::vector<double>& stamps, double max_gap) {
  double total = 0.0;
  for (std::size_t i = 1; i < stamps.size(); ++i) {
    const double dt = stamps[i] - stamps[i - 1];
    if (dt > 0.0 && dt <= max_gap) total += dt;
  }
  return total;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"SLAM with loop closure over a CARMEN log (plain or gzip), scan by scan."};
  std::string log_path, out_dir = "slam_replay";
  bool stop_on_error = false, no_odometry = false, quiet = false, no_loop_closure = false;
  std::size_t max_scans = 0;
  veer::slam::GraphSlamConfig c;
  std::string loss = veer::slam::to_string(c.global.graph.loop_closure_loss);
  veer::slam::SlamReplayOptions ro;
  app.add_option("LOG", log_path, "CARMEN log (.log or .log.gz)")->required();
  app.add_option("--out", out_dir, "Output folder (created)");
  app.add_flag("--stop-on-error", stop_on_error, "Stop at the first line that does not parse");
  app.add_flag("--no-odometry", no_odometry, "Ignore odometry (scan matching alone)");
  app.add_flag("--no-loop-closure", no_loop_closure, "Local SLAM into submaps, no closure search");
  app.add_option("--max-scans", max_scans, "Use only N scans (0: all)");
  std::size_t first_scan = 0;
  app.add_option("--first-scan", first_scan, "Start at this scan of the log (0: the first)");
  app.add_option("--resolution", c.local.submap.resolution, "Finest map cell (m)");
  app.add_option("--levels", c.local.submap.levels, "Map levels");
  app.add_option("--submap-size", c.local.submap.size, "Edge of an active submap (m)");
  app.add_option("--scans-per-submap", c.local.scans_per_submap, "Scans before the next submap starts");
  app.add_option("--insert-distance", c.local.insert_distance, "Insertion travel (m)");
  app.add_option("--insert-angle", c.local.insert_angle, "Insertion turn (rad)");
  app.add_option("--max-range", c.local.laser_max_range, "Longest beam used (m)");
  app.add_option("--min-score", c.global.min_score, "Loop-closure score threshold");
  app.add_option("--blur", c.global.blur_sigma, "Blur of the closure search's grid (m)");
  app.add_option("--max-search-distance", c.global.max_search_distance, "Closure search only near a submap's box (m)");
  app.add_option("--loss", loss, "Loop-closure loss: none, huber, cauchy, huber_cauchy");
  app.add_option("--loss-scale", c.global.graph.loop_closure_loss_scale, "Loop-closure loss scale");
  app.add_option("--optimize-every", c.global.optimize_every_n_nodes, "Solve every N nodes");
  app.add_option("--search-every", c.global.search_every_n_nodes, "Search every N-th node for closures");
  app.add_option("--loop-translation-weight", c.global.loop_translation_weight, "1/sigma of closures (1/m)");
  app.add_option("--loop-rotation-weight", c.global.loop_rotation_weight, "1/sigma of closures (1/rad)");
  app.add_option("--intra-translation-weight", c.global.intra_translation_weight, "1/sigma of node-in-submap constraints (1/m)");
  app.add_option("--intra-rotation-weight", c.global.intra_rotation_weight, "1/sigma of node-in-submap constraints (1/rad)");
  app.add_option("--odometry-translation-weight", c.global.odometry_translation_weight, "1/sigma of consecutive nodes (1/m)");
  app.add_option("--odometry-rotation-weight", c.global.odometry_rotation_weight, "1/sigma of consecutive nodes (1/rad)");
  app.add_option("--outlier-translation", c.global.outlier_translation, "A closure this far off after a solve is dropped (m)");
  app.add_option("--outlier-rotation", c.global.outlier_rotation, "... or turned this much (rad)");
  app.add_option("--submap-gap", c.global.submap_gap, "Closures skip this many submaps before a node's own");
  app.add_option("--iterations", c.local.iterations_per_level, "Gauss-Newton steps a level");
  app.add_option("--prior-translation-weight", c.local.odometry_translation_weight, "Pull of the odometry guess in matching (1/m)");
  app.add_option("--prior-rotation-weight", c.local.odometry_rotation_weight, "Pull of the odometry heading in matching (1/rad)");
  app.add_option("--window-linear-max", c.global.window_linear_max, "Largest closure search half-window (m)");
  app.add_option("--window-angular-max", c.global.window_angular_max, "Largest closure search half-window (rad)");
  app.add_option("--angular-step-range", c.global.angular_step_range, "Range (m) a heading step moves by a cell");
  bool no_pack = false;
  app.add_flag("--no-pack-submaps", no_pack, "Keep finished submaps at five bytes a cell (float log-odds, known flag)");
  app.add_option("--max-cached-matchers", c.global.max_cached_matchers, "Submaps whose search grids are kept");
  app.add_option("--max-cached-matcher-mb", c.global.max_cached_matcher_mb, "... while they take at most this (MiB; 0: no such bound)");
  app.add_option("--max-time-gap", ro.max_time_gap, "Report a step in time longer than this (s)");
  bool reference_poses = false;
  app.add_flag("--reference-poses", reference_poses,
               "Map with the log's corrected poses, no matching: a check of the log and of the "
               "scan conventions, not SLAM (one grid, no submaps)");
  std::string save_graph, relations_path;
  app.add_option("--relations", relations_path,
                 "Relations file of the SLAM benchmark (t1 t2 x y z roll pitch yaw) for the "
                 "relation metric; without it the relations are consecutive scans' corrected poses");
  app.add_option("--save-graph", save_graph, "Also write the pose graph to this file");
  std::string load_graph;
  app.add_option("--load-graph", load_graph,
                 "Resume mapping on this pose graph (--save-graph's file, in the log's frame): its "
                 "submaps and nodes frozen, new nodes closing loops against them");
  app.add_flag("--quiet", quiet, "No per-line warnings");
  CLI11_PARSE(app, argc, argv);
  try {
    c.global.graph.loop_closure_loss = veer::slam::parse_robust_loss(loss);
    c.global.loop_closure = !no_loop_closure;
    c.local.submap.pack_finished = !no_pack;
    if (const std::string bad = c.validate(); !bad.empty()) throw std::invalid_argument(bad);
    loc::CarmenOptions co;
    co.stop_on_error = stop_on_error;
    const loc::CarmenLog log = loc::read_carmen_log(log_path, co);
    for (const auto& i : log.issues) {
      if (!quiet) std::cerr << log_path << ":" << i.line << ": " << i.message << "\n";
    }
    if (const std::string bad = gzip_problem(log_path); !bad.empty()) {
      std::cerr << log_path << ": " << bad << " after line " << (log.scans.empty() ? 0 : log.scans.back().line)
                << " (the last FLASER read): the replay uses what was read\n";
    }
    if (log.scans.empty()) throw std::invalid_argument(log_path + ": no FLASER scans in the log");
    if (log.flaser_odometry_is_reference) {
      std::cerr << log_path << ": the FLASER odom fields equal the corrected poses; odometry is "
                << "taken from the ODOM records instead\n";
    }
    const std::unique_ptr<veer::slam::GraphSlam> slam_ptr =
        load_graph.empty()
            ? std::make_unique<veer::slam::GraphSlam>(c)
            : std::make_unique<veer::slam::GraphSlam>(c, veer::slam::GlobalSlam::load(load_graph, c.global));
    veer::slam::GraphSlam& slam = *slam_ptr;
    const std::size_t loaded_nodes = slam.global().graph().frozen_nodes();
    const std::size_t loaded_submaps = slam.global().graph().frozen_submaps();
    ro.use_odometry = !no_odometry;
    ro.max_scans = max_scans;
    ro.first_scan = first_scan;
    ro.on_warning = [&](std::size_t line, const std::string& w) {
      if (!quiet) std::cerr << log_path << ":" << line << ": " << w << "\n";
    };
    if (reference_poses) {
      veer::slam::HectorSlamConfig hc;
      hc.resolution = c.local.submap.resolution;
      hc.laser_min_range = c.local.laser_min_range;
      hc.laser_max_range = c.local.laser_max_range;
      hc.map_size = 2.0 * c.local.submap.size;
      veer::slam::HectorSlam mapper(hc);
      ro.reference_poses = true;
      const auto r = veer::slam::replay_slam(log, mapper, ro);
      std::filesystem::create_directories(out_dir);
      const std::string dir = out_dir + "/";
      loc::write_trajectory_csv(dir + "trajectory.csv", r.timestamps, r.estimate, r.reference, r.odometry);
      const loc::OccupancyMap map = mapper.occupancy_map();
      loc::save_map(map, dir + "map");
      loc::write_png(loc::render_map(map, r.estimate, r.reference), dir + "map.png");
      nlohmann::json extra;
      extra["log"] = std::filesystem::path(log_path).filename().string();
      extra["reference_poses"] = true;
      loc::write_error_json(dir + "error.json", r.error, r.scans, extra);
      std::cout << "scans " << r.scans << " mapped at the corrected poses; wrote " << out_dir << "\n";
      return 0;
    }
    const double cpu0 = cpu_seconds();
    const auto r = veer::slam::replay_graph_slam(log, slam, ro);
    const double cpu = cpu_seconds() - cpu0;
    const double slam_rss_mb = peak_rss_mb();  // before the map and its picture are made
    const double recorded = recorded_seconds(r.timestamps, ro.max_time_gap);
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
    const auto& st = slam.global().stats();
    std::size_t unmatched = 0;
    const std::vector<veer::slam::Relation> relations =
        relations_path.empty() ? veer::slam::relations_from_reference(r.reference)
                               : veer::slam::read_relations(relations_path, r.timestamps, 1e-3, &unmatched);
    const veer::slam::RelationError re = veer::slam::relation_error(r.estimate, relations);
    if (unmatched > 0) {
      std::cerr << relations_path << ": " << unmatched << " relations match no scan's timestamp: not used\n";
    }
    nlohmann::json extra;
    extra["relations"] = {{"source", relations_path.empty() ? "consecutive scans' corrected poses" : relations_path},
                          {"count", re.relations},
                          {"unmatched", unmatched},
                          {"translation_mean_m", re.translation_mean_m},
                          {"translation_std_m", re.translation_std_m},
                          {"rotation_mean_rad", re.rotation_mean_rad},
                          {"rotation_std_rad", re.rotation_std_rad}};
    extra["log"] = std::filesystem::path(log_path).filename().string();
    extra["first_scan"] = first_scan;
    if (!load_graph.empty()) {
      extra["loaded_graph"] = {{"file", load_graph},
                               {"nodes", loaded_nodes},
                               {"submaps", loaded_submaps},
                               {"closures_to_loaded_submaps", slam.global().graph().loop_closures_to_frozen()}};
    }
    extra["unaligned_rmse_m"] = loc::unaligned_rmse(r.estimate, r.reference);
    extra["matched"] = r.matched;
    extra["nodes"] = r.nodes;
    extra["submaps"] = r.submaps;
    extra["loop_closures"] = r.loop_closures;
    extra["closure_searches"] = st.searches;
    extra["closure_evaluations"] = st.evaluations;
    extra["optimizations"] = r.optimizations;
    extra["closure_outliers"] = st.outliers;
    extra["warnings"] = r.warnings;
    extra["skipped_records"] = r.skipped;
    extra["parse_issues"] = log.issues.size();
    extra["odometry"] = !no_odometry;
    extra["cpu_seconds"] = cpu;
    extra["search_seconds"] = st.search_seconds;
    extra["optimize_seconds"] = st.optimize_seconds;
    extra["recorded_seconds"] = recorded;
    extra["real_time_factor"] = recorded > 0.0 && cpu > 0.0 ? nlohmann::json(recorded / cpu) : nlohmann::json();
    extra["scans_per_second"] = static_cast<double>(r.scans) / std::max(cpu, 1e-9);
    const veer::slam::GlobalSlamMemory mem = slam.global().memory();
    constexpr double kMiB = 1024.0 * 1024.0;
    extra["memory_mb"] = {{"finished_submaps", static_cast<double>(mem.finished_submaps) / kMiB},
                          {"search_grids", static_cast<double>(mem.matchers) / kMiB},
                          {"search_grids_peak", static_cast<double>(st.peak_matcher_bytes) / kMiB},
                          {"search_grids_cached", mem.cached_matchers},
                          {"search_grid_builds", st.matcher_builds},
                          {"node_points", static_cast<double>(mem.node_points) / kMiB}};
    extra["peak_rss_mb"] = peak_rss_mb();
    extra["peak_rss_mb_slam"] = slam_rss_mb;
    loc::write_error_json(dir + "error.json", r.error, r.scans, extra);
    if (!save_graph.empty()) slam.global().save(save_graph);
    std::cout << "scans " << r.scans << " (skipped " << r.skipped << "), nodes " << r.nodes
              << ", submaps " << r.submaps << ", loop closures " << r.loop_closures << "/"
              << st.searches << " (outliers " << st.outliers << ", " << st.evaluations << " candidate scores), ATE RMSE " << r.error.ate_rmse_m << " m (max "
              << r.error.ate_max_m << "), RPE " << r.error.rpe_trans_m << " m / "
              << r.error.rpe_rot_rad << " rad, relations (" << re.relations << ") "
              << re.translation_mean_m << " +- " << re.translation_std_m << " m, "
              << re.rotation_mean_rad << " +- " << re.rotation_std_rad << " rad; CPU " << cpu << " s (search " << st.search_seconds
              << ", optimise " << st.optimize_seconds << "), "
              << static_cast<double>(r.scans) / std::max(cpu, 1e-9) << " scans/s, real-time factor ";
    if (recorded > 0.0 && cpu > 0.0) {
      std::cout << recorded / cpu;
    } else {
      std::cout << "n/a (the timestamps give no recording time)";
    }
    std::cout << ", peak RSS " << slam_rss_mb << " MB in SLAM, " << peak_rss_mb() << " MB with the map written; wrote " << out_dir << "\n";
  } catch (const std::exception& e) {
    std::cerr << "veer_slam_replay: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
