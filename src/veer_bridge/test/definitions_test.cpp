// The ros2msg schemas: a type's .msg text, then each type it uses once, after a line of 80 '='
// and "MSG: pkg/Name", as foxglove_bridge sends them.
#include "veer_bridge/definitions.hpp"

#include <gtest/gtest.h>

namespace veer_bridge {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(Definitions, HoldEveryInterfaceFileSorted) {
  const auto& all = interface_definitions();
  ASSERT_FALSE(all.empty());
  for (std::size_t i = 1; i < all.size(); ++i) EXPECT_LT(all[i - 1].name, all[i].name);
  ASSERT_NE(find_definition("sensor_msgs/msg/LaserScan"), nullptr);
  EXPECT_NE(find_definition("sensor_msgs/msg/LaserScan")->find("float32[] ranges"),
            std::string::npos);
  EXPECT_NE(find_definition("rcl_interfaces/srv/GetParameters"), nullptr);
  EXPECT_EQ(find_definition("no_pkg/msg/Nothing"), nullptr);
}

TEST(Definitions, SchemaHasTheTypeThenEachDependencyOnce) {
  const std::string schema = ros2msg_schema("nav_msgs/msg/Odometry");
  const std::string delimiter = std::string(80, '=') + "\nMSG: ";
  EXPECT_EQ(schema.rfind(*find_definition("nav_msgs/msg/Odometry"), 0), 0u);
  EXPECT_EQ(count(schema, delimiter + "std_msgs/Header\n"), 1u);
  EXPECT_EQ(count(schema, delimiter + "builtin_interfaces/Time\n"), 1u);
  EXPECT_EQ(count(schema, delimiter + "geometry_msgs/PoseWithCovariance\n"), 1u);
  // Vector3 is used by Twist (linear, angular) and must still appear once.
  EXPECT_EQ(count(schema, delimiter + "geometry_msgs/Vector3\n"), 1u);
  EXPECT_EQ(count(schema, delimiter + "geometry_msgs/Point\n"), 1u);
}

TEST(Definitions, ATypeWithoutDependenciesIsItsTextAlone) {
  EXPECT_EQ(ros2msg_schema("std_msgs/msg/String"), *find_definition("std_msgs/msg/String"));
}

TEST(Definitions, UnknownTypesAreNamed) {
  try {
    ros2msg_schema("no_pkg/msg/Nothing");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no_pkg/msg/Nothing"), std::string::npos);
  }
}

}  // namespace
}  // namespace veer_bridge
