// Lookup and content of the type registry, and the generated traits.
#include "veer_interfaces/type_registry.hpp"

#include <gtest/gtest.h>

#include <string>
#include <type_traits>

#include "geometry_msgs/msg/quaternion.hpp"
#include "geometry_msgs/msg/twist.hpp"
#include "rcl_interfaces/srv/get_parameters.hpp"
#include "visualization_msgs/msg/marker.hpp"

namespace {

using veer::introspection::ContainerKind;
using veer::introspection::FieldKind;
using veer::introspection::find_type;

TEST(TypeRegistry, FindsTypesByEveryName) {
  const auto* twist = find_type("geometry_msgs/msg/Twist");
  ASSERT_NE(twist, nullptr);
  EXPECT_EQ(find_type("geometry_msgs/Twist"), twist);
  EXPECT_EQ(find_type("geometry_msgs::msg::dds_::Twist_"), twist);
  EXPECT_EQ(twist->dds_name, "geometry_msgs::msg::dds_::Twist_");
  EXPECT_EQ(find_type("geometry_msgs/msg/Twis"), nullptr);
  EXPECT_EQ(find_type(""), nullptr);
  const auto* request = find_type("rcl_interfaces/srv/GetParameters_Request");
  ASSERT_NE(request, nullptr);
  EXPECT_EQ(request->dds_name, "rcl_interfaces::srv::dds_::GetParameters_Request_");
}

TEST(TypeRegistry, ListsEveryTypeSorted) {
  const auto& types = veer::introspection::all_types();
  // 62 messages, the request and response of 14 services, and the eight types of each of 8
  // actions (goal, result, feedback, the send_goal and get_result requests and responses, the
  // feedback message).
  EXPECT_EQ(types.size(), 62u + 2u * 14u + 8u * 8u);
  for (size_t i = 1; i < types.size(); ++i) {
    EXPECT_LT(types[i - 1]->ros_name, types[i]->ros_name);
  }
}

TEST(TypeRegistry, FieldsAreInWireOrderWithTheirContainers) {
  const auto* odometry = find_type("nav_msgs/msg/Odometry");
  ASSERT_NE(odometry, nullptr);
  ASSERT_EQ(odometry->fields.size(), 4u);
  EXPECT_EQ(odometry->fields[0].name, "header");
  EXPECT_EQ(odometry->fields[0].kind, FieldKind::Nested);
  EXPECT_EQ(odometry->fields[0].nested_type, "std_msgs/msg/Header");
  EXPECT_EQ(odometry->fields[1].kind, FieldKind::String);
  const auto* covariance = find_type("geometry_msgs/msg/PoseWithCovariance");
  EXPECT_EQ(covariance->fields[1].container, ContainerKind::Array);
  EXPECT_EQ(covariance->fields[1].capacity, 36u);
  const auto* info = find_type("rmw_dds_common/msg/NodeEntitiesInfo");
  EXPECT_EQ(info->fields[0].string_capacity, 256u);
  EXPECT_EQ(info->fields[2].container, ContainerKind::UnboundedSequence);
  const auto* gid = find_type("rmw_dds_common/msg/Gid");
  EXPECT_EQ(gid->fields[0].kind, FieldKind::Uint8);  // .msg char is uint8 in IDL.
  const auto* descriptor = find_type("rcl_interfaces/msg/ParameterDescriptor");
  EXPECT_EQ(descriptor->fields[6].container, ContainerKind::BoundedSequence);
  EXPECT_EQ(descriptor->fields[6].capacity, 1u);
}

TEST(TypeRegistry, DefaultsAndConstants) {
  const auto* quaternion = find_type("geometry_msgs/msg/Quaternion");
  EXPECT_EQ(quaternion->fields[3].default_value, "1.0");
  EXPECT_EQ(quaternion->fields[0].default_value, "0.0");
  EXPECT_EQ(find_type("rcl_interfaces/msg/ParameterDescriptor")->fields[4].default_value, "false");
  EXPECT_EQ(find_type("geometry_msgs/msg/Point")->fields[0].default_value, "");

  const auto* marker = find_type("visualization_msgs/msg/Marker");
  ASSERT_EQ(marker->constants.size(), 17u);
  EXPECT_EQ(marker->constants[12].name, "ARROW_STRIP");
  EXPECT_EQ(marker->constants[12].value, "12");
  EXPECT_EQ(marker->constants[12].kind, FieldKind::Int32);
  const auto* log = find_type("rcl_interfaces/msg/Log");
  EXPECT_EQ(log->constants[0].name, "DEBUG");
  EXPECT_EQ(log->constants[0].kind, FieldKind::Octet);  // .msg byte is octet.
  const auto* status = find_type("veer_msgs/msg/NavigationStatus");
  ASSERT_NE(status, nullptr);
  EXPECT_EQ(status->constants.size(), 8u);
  EXPECT_EQ(status->constants[6].name, "STOPPED");
  EXPECT_EQ(status->constants[6].value, "6");
  EXPECT_EQ(status->constants[7].name, "REJECTED");
  EXPECT_EQ(status->constants[7].value, "7");
}

TEST(TypeRegistry, EmptyMessageKeepsItsDummyMember) {
  const auto* empty = find_type("std_msgs/msg/Empty");
  ASSERT_NE(empty, nullptr);
  EXPECT_TRUE(veer::introspection::is_empty_message(*empty));
  EXPECT_FALSE(veer::introspection::is_empty_message(*find_type("std_msgs/msg/String")));
}

TEST(MessageTraits, DescribeTheGeneratedTypes) {
  using Traits = veer::MessageTraits<geometry_msgs::msg::Twist>;
  static_assert(std::is_same_v<Traits::PubSubType, geometry_msgs::msg::TwistPubSubType>);
  EXPECT_STREQ(Traits::ros_name, "geometry_msgs/msg/Twist");
  EXPECT_STREQ(Traits::dds_name, "geometry_msgs::msg::dds_::Twist_");
  static_assert(veer::is_message_v<geometry_msgs::msg::Twist>);
  static_assert(!veer::is_message_v<int>);
  static_assert(!veer::is_message_v<rcl_interfaces::srv::GetParameters>);
  Traits::PubSubType type;
  EXPECT_STREQ(type.getName(), Traits::dds_name);
  EXPECT_DOUBLE_EQ(geometry_msgs::msg::Quaternion().w(), 1.0);
  EXPECT_EQ(visualization_msgs::msg::Marker_Constants::ARROW_STRIP, 12);
}

TEST(ServiceTraits, DescribeTheGeneratedServices) {
  using Service = rcl_interfaces::srv::GetParameters;
  using Traits = veer::ServiceTraits<Service>;
  static_assert(std::is_same_v<Service::Request, rcl_interfaces::srv::GetParameters_Request>);
  static_assert(std::is_same_v<Traits::Response, rcl_interfaces::srv::GetParameters_Response>);
  static_assert(veer::is_service_v<Service>);
  static_assert(veer::is_message_v<Service::Request>);
  EXPECT_STREQ(Traits::ros_name, "rcl_interfaces/srv/GetParameters");
  EXPECT_STREQ(veer::MessageTraits<Service::Response>::dds_name,
               "rcl_interfaces::srv::dds_::GetParameters_Response_");
}

}  // namespace
