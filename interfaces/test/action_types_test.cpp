// The action, lifecycle and goal-status types against ROS 2 Jazzy: their RIHS01 hashes
// (the type_hashes of the .json files rosidl_generator_type_description installs with Jazzy's
// nav2_msgs, action_msgs, unique_identifier_msgs, lifecycle_msgs and std_srvs, in
// ../shared/tools/ros2-jazzy) and the DDS names rmw_fastrtps gives them.
#include <gtest/gtest.h>

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "action_msgs/msg/goal_status_array.hpp"
#include "nav2_msgs/action/navigate_to_pose.hpp"
#include "veer_interfaces/type_registry.hpp"

namespace {

using veer::introspection::find_type;

const std::vector<std::pair<std::string, std::string>>& jazzy_hashes() {
  static const std::vector<std::pair<std::string, std::string>> table = {
      {"nav2_msgs/action/NavigateToPose_Goal",
       "RIHS01_22a9dffbd6733011220460bd52edbc7843c8fc86282d40bc7ad3ca176a9dec10"},
      {"nav2_msgs/action/NavigateToPose_Result",
       "RIHS01_ddbff7fc6d1e51d774d5defdb8398a57cb23fa8709355002d676408bb4860b85"},
      {"nav2_msgs/action/NavigateToPose_Feedback",
       "RIHS01_9ebc544c7d41bd8c6060b191bf9f5e4ddca6c2f61ee9e04fcb62ed5d67218a33"},
      {"nav2_msgs/action/NavigateToPose_SendGoal_Request",
       "RIHS01_e9381f2acfe9fa8c4838a277d0cde28a93c483564827b9f13496b9c2092e4f09"},
      {"nav2_msgs/action/NavigateToPose_SendGoal_Response",
       "RIHS01_99f97fcbb07daf024df4b8c3f02f19ce7fa3183fcedfb76b8772a61a371a55fa"},
      {"nav2_msgs/action/NavigateToPose_GetResult_Request",
       "RIHS01_106d3457cf0db4c4a8d3373bab3ff6aa8ba8ad99ae6392ce9784830a7d04ac93"},
      {"nav2_msgs/action/NavigateToPose_GetResult_Response",
       "RIHS01_c59f178c377de5318919c00bdbf7884cb3b185acfdffceba6c9f161e0aa3cc81"},
      {"nav2_msgs/action/NavigateToPose_FeedbackMessage",
       "RIHS01_9d1f6fa2eb975ce733b419ac2e97b134d8ff92b6478b6559feed9a50bdfd82b3"},
      {"nav2_msgs/action/FollowWaypoints_SendGoal_Request",
       "RIHS01_9fa0988dacd6ca16e16c3d6f854a19aa413ba354d9ff55f8d93395ab2f525c23"},
      {"nav2_msgs/action/FollowWaypoints_FeedbackMessage",
       "RIHS01_467071c0ede294cafe6be7251e6e85716a6e19b8ed46db18952ac0c05597abcf"},
      {"nav2_msgs/action/FollowWaypoints_GetResult_Response",
       "RIHS01_7ab1988a42cff9cf0effe22d523680ba5c9053d6c52bfeafd06df5ddd3e68604"},
      {"nav2_msgs/action/ComputePathToPose_SendGoal_Request",
       "RIHS01_7febfe253154b28fa86ff7badebe59ddfb79829c86485903efd19884a73e178e"},
      {"nav2_msgs/action/ComputePathToPose_GetResult_Response",
       "RIHS01_f278e880ee5e06bc9498152d76991cc90096b0265f1b1e1234baf23f395ce1d5"},
      {"action_msgs/msg/GoalStatusArray",
       "RIHS01_6c1684b00f177d37438febe6e709fc4e2b0d4248dca4854946f9ed8b30cda83e"},
      {"action_msgs/srv/CancelGoal_Request",
       "RIHS01_3d3c84653c1f96918086887e1dcb236faec88b81a5b14fd4cf4840065bcdf8af"},
      {"action_msgs/srv/CancelGoal_Response",
       "RIHS01_35e682cf3f510e83c70a82a4aac888496dedee56773bf9d8e5e0aa81f9e1c960"},
      {"unique_identifier_msgs/msg/UUID",
       "RIHS01_1b8e8aca958cbea28fe6ef60bf6c19b683c97a9ef60bb34752067d0f2f7ab437"},
      {"lifecycle_msgs/msg/TransitionEvent",
       "RIHS01_d5f8873a2f0146498f812d7885c7327ce27e463d36811d8792f35ee38c0d6c38"},
      {"lifecycle_msgs/srv/ChangeState_Request",
       "RIHS01_d74c6f524e14cade7b67e7297190360ed749264af300524fc1456f27cc2a553a"},
      {"lifecycle_msgs/srv/ChangeState_Response",
       "RIHS01_e1ddfed0271fefe63767aa71561926e4d9eac0f1ddf9e71a8873eb46b36deac2"},
      {"lifecycle_msgs/srv/GetState_Request",
       "RIHS01_77a9c844e7975f15bc2221e8bbebafc4d118afb78c7f7071eef91f83f940f2f6"},
      {"lifecycle_msgs/srv/GetState_Response",
       "RIHS01_fe249babab472e42cb5653b5d6a6b0c42a003b0fdfb84851aea3fde08760b4f5"},
      {"nav2_msgs/srv/ManageLifecycleNodes_Request",
       "RIHS01_927841759575a5565b3d879a58fd035a5a69e9fdf3365c02b33cc9ad03a7a227"},
      {"nav2_msgs/srv/ManageLifecycleNodes_Response",
       "RIHS01_3ab0ddcbe7307ad89c089d1a8749030929efc63c22ec506faf11440ec2f5c159"},
      {"std_srvs/srv/Trigger_Request",
       "RIHS01_d010825374ce8918e72bfd826c82603e60f45419e932ea976f807b74a863a199"},
      {"std_srvs/srv/Trigger_Response",
       "RIHS01_2d946c21e2fc3f1e9ca6986a8191d85fcc70097a8bb7771a053564bc47009cdf"},
  };
  return table;
}

TEST(ActionTypes, HashesAreJazzys) {
  for (const auto& [name, hash] : jazzy_hashes()) {
    const auto* type = find_type(name);
    ASSERT_NE(type, nullptr) << name;
    EXPECT_EQ(type->type_hash, hash) << name;
  }
}

TEST(ActionTypes, TagTypesAndDdsNames) {
  using A = nav2_msgs::action::NavigateToPose;
  static_assert(veer::is_action_v<A>);
  static_assert(veer::is_service_v<A::SendGoalService>);
  static_assert(std::is_same_v<A::SendGoalService::Request,
                               nav2_msgs::action::NavigateToPose_SendGoal_Request>);
  EXPECT_STREQ(veer::ActionTraits<A>::ros_name, "nav2_msgs/action/NavigateToPose");
  EXPECT_STREQ(veer::MessageTraits<A::SendGoalService::Request>::dds_name,
               "nav2_msgs::action::dds_::NavigateToPose_SendGoal_Request_");
  EXPECT_STREQ(veer::MessageTraits<A::FeedbackMessage>::dds_name,
               "nav2_msgs::action::dds_::NavigateToPose_FeedbackMessage_");
  EXPECT_STREQ(veer::MessageTraits<A::GetResultService::Response>::type_hash,
               "RIHS01_c59f178c377de5318919c00bdbf7884cb3b185acfdffceba6c9f161e0aa3cc81");
  EXPECT_STREQ(veer::MessageTraits<action_msgs::msg::GoalStatusArray>::dds_name,
               "action_msgs::msg::dds_::GoalStatusArray_");
}

}  // namespace
