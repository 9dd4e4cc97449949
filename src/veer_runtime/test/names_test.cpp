#include "veer_runtime/names.hpp"

#include <gtest/gtest.h>

#include "veer_runtime/error.hpp"

namespace veer::names {

TEST(Names, MangleTopicsAndServicesAsRmwFastrtps) {
  EXPECT_EQ(topic_to_dds("/chatter"), "rt/chatter");
  EXPECT_EQ(topic_to_dds("/robot1/cmd_vel"), "rt/robot1/cmd_vel");
  EXPECT_EQ(service_request_to_dds("/add_two_ints"), "rq/add_two_intsRequest");
  EXPECT_EQ(service_reply_to_dds("/add_two_ints"), "rr/add_two_intsReply");
  EXPECT_EQ(dds_to_topic("rt/robot1/cmd_vel"), "/robot1/cmd_vel");
  EXPECT_EQ(dds_to_topic("ros_discovery_info"), "");
  EXPECT_EQ(dds_to_service("rq/talker/get_parametersRequest"), "/talker/get_parameters");
  EXPECT_EQ(dds_to_service("rr/talker/get_parametersReply"), "/talker/get_parameters");
  EXPECT_EQ(dds_to_service("rt/chatter"), "");
}

TEST(Names, MangleTypesAsRmwFastrtps) {
  EXPECT_EQ(ros_to_dds_type("geometry_msgs/msg/Twist"), "geometry_msgs::msg::dds_::Twist_");
  EXPECT_EQ(ros_to_dds_type("rcl_interfaces/srv/GetParameters_Request"),
            "rcl_interfaces::srv::dds_::GetParameters_Request_");
  EXPECT_EQ(dds_to_ros_type("std_msgs::msg::dds_::String_"), "std_msgs/msg/String");
  EXPECT_EQ(dds_to_ros_type("pkg::sub::dir::dds_::T_"), "pkg/sub/dir/T");
  EXPECT_EQ(dds_to_ros_type("NotRos"), "NotRos");
}

TEST(Names, ExpandsRelativePrivateAndAbsoluteNames) {
  EXPECT_EQ(expand("chatter", "talker", "/"), "/chatter");
  EXPECT_EQ(expand("chatter", "talker", "/robot1"), "/robot1/chatter");
  EXPECT_EQ(expand("/abs", "talker", "/robot1"), "/abs");
  EXPECT_EQ(expand("~", "talker", "/robot1"), "/robot1/talker");
  EXPECT_EQ(expand("~/state", "talker", ""), "/talker/state");
  EXPECT_EQ(node_fqn("", "talker"), "/talker");
  EXPECT_EQ(node_fqn("/a/b/", "n"), "/a/b/n");
}

TEST(Names, RemapsAfterExpansion) {
  std::vector<Remap> rules{parse_remap("chatter:=/talk"), parse_remap("/x:=y")};
  EXPECT_EQ(remap("/chatter", rules, "talker", "/"), "/talk");
  EXPECT_EQ(remap("/ns/chatter", rules, "talker", "/ns"), "/talk");
  EXPECT_EQ(remap("/x", rules, "talker", "/ns"), "/ns/y");
  EXPECT_EQ(remap("/other", rules, "talker", "/"), "/other");
}

TEST(Names, RejectsInvalidNamesWithTheReason) {
  for (const char* bad : {"", "a//b", "9lives", "a/9b", "sp ace", "ends/", "a~b", "~x"}) {
    try {
      validate_topic_name(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + bad + "'"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_THROW(validate_node_name("my-node"), Error);
  EXPECT_THROW(validate_node_name("1node"), Error);
  EXPECT_NO_THROW(validate_node_name("node_1"));
  EXPECT_THROW(parse_remap("nothing"), Error);
  EXPECT_THROW(parse_remap(":=x"), Error);
}

TEST(Names, HiddenNamesAsRos2Cli) {
  EXPECT_TRUE(is_hidden("/_private"));
  EXPECT_TRUE(is_hidden("/a/_b/c"));
  EXPECT_FALSE(is_hidden("/a/b_c"));
}

}  // namespace veer::names
