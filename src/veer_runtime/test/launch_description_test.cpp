// Tests of launch files: actions, substitutions, includes, parameters, and every error.
#include "veer_runtime/launch_description.hpp"

#include <gtest/gtest.h>

#include <map>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <functional>

namespace veer {
namespace {

namespace fs = std::filesystem;

const std::string kLaunch = std::string(VEER_TEST_DATA_DIR) + "/launch/";

std::string canonical(const std::string& path) { return fs::weakly_canonical(path).string(); }

// Runs 'action' and checks that it throws a ConfigError with this file, line, key and text.
void expect_config_error(const std::function<void()>& action, const std::string& file, int line,
                         const std::string& key, const std::string& text) {
  try {
    action();
    ADD_FAILURE() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), file) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

void expect_load_error(const std::string& name, int line, const std::string& key,
                       const std::string& text,
                       const std::map<std::string, std::string>& args = {}) {
  SCOPED_TRACE(name);
  expect_config_error([&] { load_launch_file(kLaunch + name, args); }, kLaunch + name, line, key,
                      text);
}

class DemoLaunchTest : public ::testing::Test {
 protected:
  LaunchDescription demo_ = load_launch_file(kLaunch + "demo.launch.yaml", {});
};

TEST_F(DemoLaunchTest, ArgumentsOfTheTopFile) {
  EXPECT_EQ(demo_.file, kLaunch + "demo.launch.yaml");
  ASSERT_EQ(demo_.arguments.size(), 2u);
  EXPECT_EQ(demo_.arguments[0].name, "rate");
  EXPECT_EQ(demo_.arguments[0].default_value, std::optional<std::string>("10.0"));
  EXPECT_EQ(demo_.arguments[0].description, "talker rate in Hz");
  EXPECT_EQ(demo_.arguments[1].default_value,
            std::optional<std::string>("$(env VEER_TEST_UNSET_VARIABLE bot)"));
}

TEST_F(DemoLaunchTest, ProcessesInOrder) {
  ASSERT_EQ(demo_.processes.size(), 4u);
  EXPECT_EQ(demo_.processes[0].kind, ProcessKind::Container);
  EXPECT_EQ(demo_.processes[1].kind, ProcessKind::Node);
  EXPECT_EQ(demo_.processes[2].kind, ProcessKind::Executable);
  EXPECT_EQ(demo_.processes[3].kind, ProcessKind::Node);
  EXPECT_EQ(demo_.processes[3].name, "sim");
  EXPECT_EQ(demo_.processes[3].file, canonical(kLaunch + "other.launch.yaml"));
}

TEST_F(DemoLaunchTest, ContainerAndItsComponent) {
  const ProcessDescription& container = demo_.processes[0];
  EXPECT_EQ(container.name, "demo_container");
  EXPECT_EQ(container.ns, "/");
  EXPECT_EQ(container.package, "veer_runtime");
  EXPECT_EQ(container.command, "component_container");
  EXPECT_EQ(container.line, 7);
  ASSERT_EQ(container.components.size(), 1u);
  const ComponentDescription& talker = container.components[0];
  EXPECT_EQ(talker.package, "veer_runtime");
  EXPECT_EQ(talker.plugin, "veer_demo::Talker");
  EXPECT_EQ(talker.name, "talker");
  EXPECT_EQ(talker.ns, "/");
  EXPECT_EQ(talker.line, 13);
  EXPECT_EQ(
      talker.parameter_files,
      std::vector<std::string>{canonical(std::string(VEER_TEST_DATA_DIR) + "/params/demo.yaml")});
  ASSERT_EQ(talker.parameters.size(), 3u);
  EXPECT_EQ(talker.parameters[0].name, "rate_hz");
  EXPECT_EQ(talker.parameters[0].value, ParameterValue(10.0));
  EXPECT_EQ(talker.parameters[1].value, ParameterValue("5"));
  EXPECT_EQ(talker.parameters[2].value, ParameterValue(std::vector<double>{1.0, 10.0}));
  EXPECT_EQ(talker.parameter_lines, (std::vector<int>{19, 21, 23}));
  ASSERT_EQ(talker.remaps.size(), 1u);
  EXPECT_EQ(talker.remaps[0].from, "/chatter");
  EXPECT_EQ(talker.remaps[0].to, "/talk");
}

TEST_F(DemoLaunchTest, NodeInItsOwnProcess) {
  const ProcessDescription& listener = demo_.processes[1];
  EXPECT_EQ(listener.name, "listener");
  EXPECT_EQ(listener.ns, "/robots/bot");
  ASSERT_EQ(listener.components.size(), 1u);
  EXPECT_EQ(listener.components[0].plugin, "veer_demo::Listener");
  EXPECT_EQ(listener.components[0].parameters[0].value, ParameterValue("/talk"));
  EXPECT_EQ(node_fqn(listener.components[0].ns, listener.components[0].name),
            "/robots/bot/listener");
  EXPECT_EQ(listener.env.at("VEER_LOG"), "debug");
  EXPECT_EQ(listener.env.at("ROS_DOMAIN_ID"), "7");
}

TEST_F(DemoLaunchTest, Executable) {
  const ProcessDescription& greeter = demo_.processes[2];
  EXPECT_EQ(greeter.name, "greeter");
  EXPECT_EQ(greeter.command, "echo");
  EXPECT_EQ(greeter.args, (std::vector<std::string>{"hello world", "bot", "-n"}));
  EXPECT_TRUE(greeter.components.empty());
}

TEST_F(DemoLaunchTest, IncludesGetTheirArgumentsAndKeepTheirEnvironment) {
  const ProcessDescription& sim = demo_.processes[3];
  EXPECT_EQ(sim.components[0].parameters[0].value, ParameterValue(5));
  EXPECT_EQ(sim.env.at("INNER"), "1");
  EXPECT_EQ(sim.env.at("ROS_DOMAIN_ID"), "7");
  EXPECT_EQ(demo_.env, (std::map<std::string, std::string>{{"ROS_DOMAIN_ID", "7"}}));
}

TEST_F(DemoLaunchTest, ParameterOverridesOfAComponent) {
  const ComponentDescription& talker = demo_.processes[0].components[0];
  const ParameterOverrides overrides = parameter_overrides_for(talker);
  EXPECT_EQ(overrides.at("rate_hz").value, ParameterValue(10.0));  // Inline beats the file.
  EXPECT_EQ(overrides.at("rate_hz").file, kLaunch + "demo.launch.yaml");
  EXPECT_EQ(overrides.at("rate_hz").line, 19);
  EXPECT_FALSE(overrides.at("rate_hz").from_wildcard);
  EXPECT_EQ(overrides.at("topic").value, ParameterValue("chatter"));  // From the file.
  EXPECT_TRUE(overrides.at("use_sim_time").from_wildcard);
}

TEST(LaunchDescriptionTest, CommandLineArgumentsWin) {
  const LaunchDescription launch = load_launch_file(
      kLaunch + "demo.launch.yaml", parse_launch_arguments({"rate:=2.5", "robot:=r2"}));
  EXPECT_EQ(launch.processes[0].components[0].parameters[0].value, ParameterValue(2.5));
  EXPECT_EQ(launch.processes[1].ns, "/robots/r2");
}

TEST(LaunchDescriptionTest, EnvironmentSubstitution) {
  ::setenv("VEER_TEST_ROBOT_NAME", "envbot", 1);
  const LaunchDescription launch =
      load_launch_file(kLaunch + "demo.launch.yaml", {{"robot", "$(env VEER_TEST_ROBOT_NAME)"}});
  // Command-line values are taken as they are, never substituted.
  EXPECT_EQ(launch.processes[1].ns, "/robots/$(env VEER_TEST_ROBOT_NAME)");
  ::unsetenv("VEER_TEST_ROBOT_NAME");
}

TEST(LaunchDescriptionTest, FindPackageShare) {
  const auto share = [](const std::string& package) {
    return package == "veer_sim" ? std::string("/opt/veer/share/veer_sim") : std::string();
  };
  const LaunchDescription launch = load_launch_file(kLaunch + "packages.launch.yaml", {}, share);
  EXPECT_EQ(launch.processes[0].components[0].parameters[0].value,
            ParameterValue("/opt/veer/share/veer_sim/worlds/case1.yaml"));
  expect_config_error(
      [&] {
        load_launch_file(kLaunch + "packages.launch.yaml", {},
                         [](const std::string&) { return std::string(); });
      },
      kLaunch + "packages.launch.yaml", 8, "world", "package 'veer_sim' not found");
  expect_load_error("packages.launch.yaml", 8, "world", "no package index given");
}

TEST(LaunchDescriptionTest, ParseLaunchArguments) {
  EXPECT_EQ(parse_launch_arguments({"a:=1", "b:=x:=y", "a:=2", "c:="}),
            (std::map<std::string, std::string>{{"a", "2"}, {"b", "x:=y"}, {"c", ""}}));
  expect_config_error([] { parse_launch_arguments({"rate=2"}); }, "<command line>", 0, "rate=2",
                      "NAME:=VALUE");
}

TEST(LaunchDescriptionTest, NodeFqn) {
  EXPECT_EQ(node_fqn("/", "talker"), "/talker");
  EXPECT_EQ(node_fqn("", "talker"), "/talker");
  EXPECT_EQ(node_fqn("/a/b", "talker"), "/a/b/talker");
}

// Every shipped launch file loads with its defaults, and every parameter file it names parses.
TEST(ShippedLaunchFilesTest, AllLoad) {
  const fs::path root = fs::path(VEER_TEST_DATA_DIR) / ".." / ".." / ".." / "..";
  const fs::path scripts = root / "launch-scripts";
  if (!fs::is_directory(scripts)) GTEST_SKIP() << "no " << scripts << " in this tree";
  int loaded = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(scripts)) {
    const std::string path = entry.path().string();
    if (path.size() < 12 || path.compare(path.size() - 12, 12, ".launch.yaml") != 0) continue;
    SCOPED_TRACE(path);
    // Arguments without a default (a scenario stack's `world`) get a stand-in value.
    std::map<std::string, std::string> args;
    for (const YAML::Node& action : YAML::LoadFile(path)["launch"]) {
      const YAML::Node arg = action["arg"];
      if (arg && !arg["default"]) args[arg["name"].as<std::string>()] = "stand-in";
    }
    const LaunchDescription launch = load_launch_file(path, args, [&](const std::string& package) {
      const fs::path share = root / "src" / package;
      return fs::is_directory(share) ? share.string() : std::string();
    });
    for (const ProcessDescription& process : launch.processes) {
      for (const ComponentDescription& component : process.components) {
        EXPECT_NO_THROW(parameter_overrides_for(component)) << component.name;
      }
    }
    ++loaded;
  }
  EXPECT_GT(loaded, 0);
}

TEST(ShippedParameterFilesTest, AllParse) {
  const fs::path params = fs::path(VEER_TEST_DATA_DIR) / ".." / ".." / ".." / ".." / "params";
  if (!fs::is_directory(params)) GTEST_SKIP() << "no " << params << " in this tree";
  for (const fs::directory_entry& entry : fs::directory_iterator(params)) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(ParameterFile::load(entry.path().string())) << entry.path();
  }
}

TEST(LaunchDescriptionErrorTest, MissingFile) {
  expect_load_error("absent.launch.yaml", 0, "", "cannot open: No such file or directory");
}

TEST(LaunchDescriptionErrorTest, MalformedYaml) {
  expect_load_error("bad_syntax.launch.yaml", 3, "", "end of map flow not found");
}

TEST(LaunchDescriptionErrorTest, NoLaunchList) {
  expect_load_error("bad_no_launch.launch.yaml", 1, "launch",
                    "a launch file needs a top-level 'launch' list of actions");
  expect_load_error("bad_launch_not_list.launch.yaml", 2, "launch",
                    "'launch' must be a list of actions");
  expect_load_error("bad_action_shape.launch.yaml", 2, "", "each launch action is a map");
}

TEST(LaunchDescriptionErrorTest, UnknownActionAndKey) {
  expect_load_error("bad_unknown_action.launch.yaml", 3, "group",
                    "unknown action (known: arg, let, set_env, node, node_container, executable, "
                    "include)");
  expect_load_error("bad_unknown_key.launch.yaml", 6, "output",
                    "unknown key in 'node' (allowed: env, name, namespace, param, pkg, plugin, "
                    "remap)");
}

TEST(LaunchDescriptionErrorTest, MissingRequiredKey) {
  expect_load_error("bad_missing_plugin.launch.yaml", 7, "plugin",
                    "'composable_node' needs 'plugin'");
}

TEST(LaunchDescriptionErrorTest, EmptyRequiredKey) {
  expect_load_error("bad_empty_name.launch.yaml", 3, "name", "'name' must not be empty");
}

TEST(LaunchDescriptionErrorTest, ArgumentWithoutValue) {
  expect_load_error("bad_arg_without_value.launch.yaml", 3, "world",
                    "launch argument 'world' has no value: pass world:=...");
  EXPECT_NO_THROW(load_launch_file(kLaunch + "bad_arg_without_value.launch.yaml",
                                   {{"world", "/worlds/a.yaml"}}));
}

TEST(LaunchDescriptionErrorTest, UndeclaredArgument) {
  expect_config_error(
      [] {
        load_launch_file(kLaunch + "demo.launch.yaml", {{"speed", "1"}});
      },
      "<command line>", 0, "speed",
      "launch argument 'speed' is not declared by " + kLaunch +
          "demo.launch.yaml (declared: rate, robot)");
  expect_load_error("bad_include_undeclared_arg.launch.yaml", 2, "speed",
                    "launch argument 'speed' is not declared by ");
}

TEST(LaunchDescriptionErrorTest, BadSubstitutions) {
  expect_load_error("bad_unknown_substitution.launch.yaml", 2, "value",
                    "unknown substitution '$(eval)' (known: var, env, dirname, find-pkg-share)");
  expect_load_error("bad_unterminated.launch.yaml", 3, "value",
                    "unterminated '$(' in '$(var rate'");
  expect_load_error("bad_unset_variable.launch.yaml", 2, "value",
                    "launch argument or variable 'rate' is not set here");
}

TEST(LaunchDescriptionErrorTest, IncludeLoop) {
  const std::string a = canonical(kLaunch + "bad_loop_a.launch.yaml");
  const std::string b = canonical(kLaunch + "bad_loop_b.launch.yaml");
  expect_config_error([] { load_launch_file(kLaunch + "bad_loop_a.launch.yaml", {}); }, b, 2,
                      "file", "include loop: " + a + " -> " + b + " -> " + a);
}

TEST(LaunchDescriptionErrorTest, MissingParameterFileOrInclude) {
  expect_load_error("bad_missing_param_file.launch.yaml", 7, "from",
                    "parameter file '" + canonical(kLaunch) + "/absent.yaml' does not exist");
  expect_load_error("bad_missing_include.launch.yaml", 2, "file",
                    "absent.launch.yaml': No such file or directory");
}

TEST(LaunchDescriptionErrorTest, BadInlineParameterValue) {
  expect_load_error("bad_param_value.launch.yaml", 8, "points",
                    "a map inside a sequence is not a parameter value");
}

}  // namespace
}  // namespace veer
