// veer slam replay | localization replay | map save: the mapping and localization tools.
// The replays are programs of their packages (lib/veer_slam/veer_slam_replay,
// lib/veer_localization/veer_localization_replay), run with the arguments as given; map save
// writes the latest /map in the map_server format (NAME.pgm, NAME.yaml), as map_saver does.
#include <iostream>
#include <optional>

#include <nav_msgs/msg/occupancy_grid.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "veer_localization/map_io.hpp"
#include "veer_localization/ros_conversions.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/executor.hpp"

namespace veer::cli {

namespace {

// A subcommand that hands everything after it to an installed program.
void add_passthrough(CLI::App& parent, const std::string& name, const std::string& help,
                     const std::string& program) {
  auto* sub = parent.add_subcommand(name, help + " (`--help` for its options)");
  sub->allow_extras();
  sub->prefix_command();
  sub->set_help_flag();
  sub->callback([sub, program] { exec_installed(program, sub->remaining()); });
}

struct SaveOptions {
  std::string name;
  std::string topic{"/map"};
  double timeout_s{10.0};
  double occupied{0.65}, free{0.196};
};

int map_save(const SaveOptions& o) {
  if (o.name.empty()) throw Error("NAME must not be empty");
  if (!(o.free < o.occupied)) throw Error("--free-thresh must be below --occupied-thresh");
  auto s = CliSession::create();
  Executor::install_signal_handlers();
  std::optional<nav_msgs::msg::OccupancyGrid> grid;
  auto sub = s.node->create_subscription<nav_msgs::msg::OccupancyGrid>(
      o.topic, qos::map(), [&grid](const nav_msgs::msg::OccupancyGrid& m) { grid = m; });
  s.context->executor().spin_until([&] { return grid.has_value() || Executor::interrupted(); },
                                   std::chrono::milliseconds(static_cast<int64_t>(o.timeout_s * 1000)));
  if (!grid) throw Error("no map on " + o.topic + " within " + std::to_string(o.timeout_s) + " s");
  try {
    veer::localization::save_map(veer::localization::ros::from_grid_msg(*grid), o.name, o.occupied,
                                 o.free);
  } catch (const std::exception& e) {
    throw Error(std::string("cannot save the map: ") + e.what());
  }
  std::cout << "saved " << grid->info().width() << " x " << grid->info().height() << " cells of "
            << grid->info().resolution() << " m to " << o.name << ".pgm and " << o.name << ".yaml"
            << std::endl;
  return 0;
}

}  // namespace

void add_map_commands(CLI::App& root, int& rc) {
  auto* slam = root.add_subcommand("slam", "Mapping (veer_slam).");
  slam->require_subcommand(1);
  add_passthrough(*slam, "replay", "Replay a CARMEN log through SLAM: LOG [--out DIR]",
                  "lib/veer_slam/veer_slam_replay");
  auto* loc = root.add_subcommand("localization", "Localization (veer_localization).");
  loc->require_subcommand(1);
  add_passthrough(*loc, "replay",
                  "Replay a CARMEN log through AMCL on a map: LOG --map MAP.yaml [--out DIR]",
                  "lib/veer_localization/veer_localization_replay");

  auto* map = root.add_subcommand("map", "Maps.");
  map->require_subcommand(1);
  static SaveOptions so;
  auto* save = map->add_subcommand("save", "Write the latest map as NAME.pgm and NAME.yaml (map_server format).");
  save->add_option("name", so.name, "Path and base name of the files.")->required();
  save->add_option("--topic", so.topic, "The map topic.")->capture_default_str();
  save->add_option("--timeout", so.timeout_s, "Wait this long for a map (s).")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 600.0));
  save->add_option("--occupied-thresh", so.occupied, "Occupied at or above this probability.")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  save->add_option("--free-thresh", so.free, "Free at or below this probability.")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  save->callback([&] { rc = map_save(so); });
}

}  // namespace veer::cli
