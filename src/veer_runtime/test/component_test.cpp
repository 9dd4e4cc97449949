// Components loaded by name from their shared library, two in one container talking
// intra-process, and strict parameter checking at start.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <std_msgs/msg/string.hpp>

#include "veer_runtime/container.hpp"
#include "veer_runtime/error.hpp"

namespace veer {
namespace {

namespace fs = std::filesystem;

// A prefix with share/veer_components/veer_runtime pointing at the built demo library.
struct FakePrefix {
  FakePrefix() {
    root = fs::temp_directory_path() / ("veer-prefix-" + std::to_string(::getpid()));
    fs::create_directories(root / "share" / "veer_components");
    fs::create_directories(root / "lib");
    const fs::path lib = VEER_DEMO_COMPONENTS_LIB;
    fs::copy_file(lib, root / "lib" / lib.filename(), fs::copy_options::overwrite_existing);
    std::ofstream(root / "share" / "veer_components" / "veer_runtime")
        << "veer_demo::Talker lib/" << lib.filename().string() << "\n"
        << "veer_demo::Listener lib/" << lib.filename().string() << "\n";
  }
  ~FakePrefix() { fs::remove_all(root); }
  fs::path root;
};

ComponentSpec make_spec(const std::string& package, const std::string& plugin,
                        const std::string& name) {
  ComponentSpec s;
  s.package = package;
  s.plugin = plugin;
  s.name = name;
  return s;
}

std::shared_ptr<Context> no_dds() {
  ContextOptions o;
  o.dds_enabled = false;
  return Context::create(o);
}

}  // namespace

TEST(ComponentLoader, FindsClassesThroughTheIndexAndLoadsThem) {
  FakePrefix prefix;
  ComponentLoader loader({prefix.root.string()});
  const auto found = loader.find("veer_runtime", "veer_demo::Talker");
  EXPECT_EQ(fs::path(found.library).parent_path(), prefix.root / "lib");
  ComponentOptions options;
  options.context = no_dds();
  options.node.name = "talker";
  auto talker = loader.create("veer_runtime", "veer_demo::Talker", options);
  ASSERT_NE(talker, nullptr);
  EXPECT_EQ(talker->node().fqn(), "/talker");
  EXPECT_DOUBLE_EQ(talker->node().parameters().get_as<double>("rate_hz"), 10.0);
}

TEST(ComponentLoader, AClassOutlivesTheLoaderThatOpenedItsLibrary) {
  // Two containers of one process (a fleet's stacks): the first loader opens the library,
  // the second finds the class registered; the first going must not unload it.
  FakePrefix prefix;
  ComponentOptions options;
  options.context = no_dds();
  options.node.name = "talker";
  auto first_loader = std::make_unique<ComponentLoader>(std::vector<std::string>{prefix.root.string()});
  auto first = first_loader->create("veer_runtime", "veer_demo::Talker", options);
  ComponentLoader second_loader({prefix.root.string()});
  options.node.name = "talker2";
  auto second = second_loader.create("veer_runtime", "veer_demo::Talker", options);
  first.reset();
  first_loader.reset();
  // Still registered and mapped: a third instance, and the second's destructor, run its code.
  EXPECT_NE(ComponentRegistry::instance().find("veer_demo::Talker"), nullptr);
  options.node.name = "talker3";
  auto third = second_loader.create("veer_runtime", "veer_demo::Talker", options);
  EXPECT_DOUBLE_EQ(third->node().parameters().get_as<double>("rate_hz"), 10.0);
  second.reset();
  third.reset();
}

TEST(ComponentLoader, UnknownPackageClassOrLibraryAreClearErrors) {
  FakePrefix prefix;
  ComponentLoader loader({prefix.root.string()});
  try {
    loader.find("no_such_pkg", "X");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_pkg"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("veer_runtime"), std::string::npos);
  }
  try {
    loader.find("veer_runtime", "veer_demo::Nope");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("veer_demo::Nope"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("veer_demo::Talker"), std::string::npos);
  }
  EXPECT_THROW(loader.load_library((prefix.root / "lib" / "libmissing.so").string()), Error);
  std::ofstream(prefix.root / "lib" / "libbroken.so") << "not an ELF file";
  try {
    loader.load_library((prefix.root / "lib" / "libbroken.so").string());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("libbroken.so"), std::string::npos);
  }
}

TEST(Container, TwoComponentsTalkIntraProcess) {
  FakePrefix prefix;
  auto ctx = no_dds();
  Container container(ctx);
  ComponentSpec talker = make_spec("veer_runtime", "veer_demo::Talker", "talker");
  talker.parameters = parse_command_line_overrides({"rate_hz:=1000.0", "message:=hi"});
  // The container's loader searches the environment; load the library explicitly instead.
  container.loader().load_library(
      (prefix.root / "lib" / fs::path(VEER_DEMO_COMPONENTS_LIB).filename()).string());
  talker.package.clear();
  container.load(talker);
  ComponentSpec listener = make_spec("", "veer_demo::Listener", "listener");
  container.load(listener);
  // A probe subscription in the same process sees the talker's messages.
  std::vector<std::string> heard;
  auto sub = container.components()[1]->node().create_subscription<std_msgs::msg::String>(
      "chatter", qos::default_profile(),
      [&](const std_msgs::msg::String& m) { heard.push_back(m.data()); });
  ctx->executor().spin_until([&] { return heard.size() >= 3; }, std::chrono::seconds(20));
  ASSERT_GE(heard.size(), 3u);
  EXPECT_EQ(heard[0], "hi: 1");
  EXPECT_EQ(heard[2], "hi: 3");
}

// A message for a component that the container's end leaves undelivered: the queued delivery
// holds a weak_ptr to the component's subscription, made in the component's library. It has to
// go before the library does (the context, and its executor, outlive the container).
TEST(Container, WorkLeftQueuedGoesBeforeTheLibraries) {
  FakePrefix prefix;
  auto ctx = no_dds();
  {
    Container container(ctx);
    container.loader().load_library(
        (prefix.root / "lib" / fs::path(VEER_DEMO_COMPONENTS_LIB).filename()).string());
    container.load(make_spec("", "veer_demo::Listener", "listener"));
    NodeOptions options;
    options.name = "sender";
    options.parameter_services = false;
    Node sender(ctx, options);
    auto pub = sender.create_publisher<std_msgs::msg::String>("chatter", qos::default_profile());
    std_msgs::msg::String message;
    message.data("never delivered");
    pub->publish(message);
  }
  // Before Container::~Container discarded it, the delivery was still queued here, and
  // destroying it called into the unloaded library (a SEGV under ASan).
  EXPECT_EQ(ctx->executor().spin_until_idle(), 0u);
  ctx.reset();
}

TEST(Container, UnknownWrongTypedOrOutOfRangeParametersStopTheStart) {
  FakePrefix prefix;
  auto ctx = no_dds();
  Container container(ctx);
  container.loader().load_library(
      (prefix.root / "lib" / fs::path(VEER_DEMO_COMPONENTS_LIB).filename()).string());
  const fs::path file = prefix.root / "bad.yaml";
  std::ofstream(file) << "talker:\n  ros__parameters:\n    rate_hz: 5.0\n    rate_hzz: 3.0\n";
  ComponentSpec spec = make_spec("", "veer_demo::Talker", "talker");
  spec.parameter_files = {file.string()};
  try {
    container.load(spec);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.key(), "rate_hzz");
    EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos);
  }
  std::ofstream(file) << "talker:\n  ros__parameters:\n    rate_hz: fast\n";
  EXPECT_THROW(container.load(spec), ConfigError);
  std::ofstream(file) << "talker:\n  ros__parameters:\n    rate_hz: 5000.0\n";
  EXPECT_THROW(container.load(spec), ConfigError);
  std::ofstream(file) << "/**:\n  ros__parameters:\n    use_sim_time: false\n    speling: 1\n";
  container.load(spec);
  EXPECT_THROW(container.check_wildcard_parameters(), ConfigError);
}

}  // namespace veer
