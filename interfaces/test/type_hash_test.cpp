// The RIHS01 type hashes against the table of docs/ros2-interop.md, section 4.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "geometry_msgs/msg/twist.hpp"
#include "rmw_dds_common/msg/participant_entities_info.hpp"
#include "std_msgs/msg/string.hpp"
#include "veer_interfaces/type_registry.hpp"

namespace {

using veer::introspection::find_type;

// Every row of the table for a type veer_interfaces builds (JointState is
// in the table but not in this package).
const std::vector<std::pair<std::string, std::string>>& documented_hashes() {
  static const std::vector<std::pair<std::string, std::string>> table = {
      {"std_msgs/msg/String",
       "RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18"},
      {"std_msgs/msg/Header",
       "RIHS01_f49fb3ae2cf070f793645ff749683ac6b06203e41c891e17701b1cb597ce6a01"},
      {"builtin_interfaces/msg/Time",
       "RIHS01_b106235e25a4c5ed35098aa0a61a3ee9c9b18d197f398b0e4206cea9acf9c197"},
      {"builtin_interfaces/msg/Duration",
       "RIHS01_e8d009f659816f758b75334ee1a9ca5b5c0b859843261f14c7f937349599d93b"},
      {"geometry_msgs/msg/Vector3",
       "RIHS01_cc12fe83e4c02719f1ce8070bfd14aecd40f75a96696a67a2a1f37f7dbb0765d"},
      {"geometry_msgs/msg/Twist",
       "RIHS01_9c45bf16fe0983d80e3cfe750d6835843d265a9a6c46bd2e609fcddde6fb8d2a"},
      {"geometry_msgs/msg/TwistStamped",
       "RIHS01_5f0fcd4f81d5d06ad9b4c4c63e3ea51b82d6ae4d0558f1d475229b1121db6f64"},
      {"geometry_msgs/msg/TwistWithCovariance",
       "RIHS01_49f574f033f095d8b6cd1beaca5ca7925e296e84af1716d16c89d38b059c8c18"},
      {"geometry_msgs/msg/Point",
       "RIHS01_6963084842a9b04494d6b2941d11444708d892da2f4b09843b9c43f42a7f6881"},
      {"geometry_msgs/msg/Quaternion",
       "RIHS01_8a765f66778c8ff7c8ab94afcc590a2ed5325a1d9a076ffff38fbce36f458684"},
      {"geometry_msgs/msg/Pose",
       "RIHS01_d501954e9476cea2996984e812054b68026ae0bfae789d9a10b23daf35cc90fa"},
      {"geometry_msgs/msg/PoseStamped",
       "RIHS01_10f3786d7d40fd2b54367835614bff85d4ad3b5dab62bf8bca0cc232d73b4cd8"},
      {"geometry_msgs/msg/PoseWithCovariance",
       "RIHS01_9a7c0fd234b7f45c6098745ecccd773ca1085670e64107135397aee31c02e1bb"},
      {"geometry_msgs/msg/PoseWithCovarianceStamped",
       "RIHS01_26432f9803e43727d3c8f668d1fdb3c630f548af631e2f4e31382371bfea3b6e"},
      {"geometry_msgs/msg/Transform",
       "RIHS01_beb83fbe698636351461f6f35d1abb20010c43d55374d81bd041f1ba2581fddc"},
      {"geometry_msgs/msg/TransformStamped",
       "RIHS01_0a241f87d04668d94099cbb5ba11691d5ad32c2f29682e4eb5653424bd275206"},
      {"nav_msgs/msg/Odometry",
       "RIHS01_3cc97dc7fb7502f8714462c526d369e35b603cfc34d946e3f2eda2766dfec6e0"},
      {"nav_msgs/msg/MapMetaData",
       "RIHS01_2772d4b2000ef2b35dbaeb80fd3946c1369f817fb4f75677d916d27c17d763c8"},
      {"nav_msgs/msg/OccupancyGrid",
       "RIHS01_8d348150c12913a31ee0ec170fbf25089e4745d17035792a1ba94d6f0bc0cfc7"},
      {"nav_msgs/msg/Path",
       "RIHS01_1957a5bb3cee5da65c4e52e52b65a93df227efce4c20f8458b36e73066ca334b"},
      {"sensor_msgs/msg/LaserScan",
       "RIHS01_64c191398013af96509d518dac71d5164f9382553fce5c1f8cca5be7924bd828"},
      {"tf2_msgs/msg/TFMessage",
       "RIHS01_e369d0f05a23ae52508854b66f6aa0437f3449d652e8cbf22d5abe85d020f087"},
      {"visualization_msgs/msg/Marker",
       "RIHS01_45b13ccf791f225962bf74e746f9644518855d783a6f42ba0cc14fde2b4f3ce0"},
      {"rcl_interfaces/msg/Log",
       "RIHS01_e28ce254ca8abc06abf92773b74602cdbf116ed34fbaf294fb9f81da9f318eac"},
      {"rmw_dds_common/msg/ParticipantEntitiesInfo",
       "RIHS01_91a0593bacdcc50ea9bdcf849a938b128412cc1ea821245c663bcd26f83c295e"},
  };
  return table;
}

TEST(TypeHash, MatchesEveryDocumentedHash) {
  for (const auto& [name, hash] : documented_hashes()) {
    const auto* type = find_type(name);
    ASSERT_NE(type, nullptr) << name;
    EXPECT_EQ(type->type_hash, hash) << name;
  }
}

TEST(TypeHash, TraitsCarryTheSameHash) {
  EXPECT_STREQ(veer::MessageTraits<std_msgs::msg::String>::type_hash,
               "RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18");
  EXPECT_STREQ(veer::MessageTraits<geometry_msgs::msg::Twist>::type_hash,
               "RIHS01_9c45bf16fe0983d80e3cfe750d6835843d265a9a6c46bd2e609fcddde6fb8d2a");
  EXPECT_STREQ(veer::MessageTraits<rmw_dds_common::msg::ParticipantEntitiesInfo>::type_hash,
               "RIHS01_91a0593bacdcc50ea9bdcf849a938b128412cc1ea821245c663bcd26f83c295e");
}

TEST(TypeHash, EveryTypeHasAWellFormedHash) {
  for (const auto* type : veer::introspection::all_types()) {
    ASSERT_EQ(type->type_hash.size(), 7u + 64u) << type->ros_name;
    EXPECT_EQ(type->type_hash.substr(0, 7), "RIHS01_") << type->ros_name;
    for (const char c : type->type_hash.substr(7)) {
      EXPECT_TRUE((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f')) << type->ros_name;
    }
  }
}

}  // namespace
