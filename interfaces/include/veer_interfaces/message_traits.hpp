// Compile-time facts about the generated message and service types.
//
// Each generated header <pkg>/<msg|srv>/<snake_name>.hpp specializes these
// templates for its types, e.g. geometry_msgs/msg/twist.hpp gives
//
//   veer::MessageTraits<geometry_msgs::msg::Twist>::PubSubType  // fastddsgen's TwistPubSubType
//   veer::MessageTraits<geometry_msgs::msg::Twist>::ros_name    // "geometry_msgs/msg/Twist"
//   veer::MessageTraits<geometry_msgs::msg::Twist>::dds_name    //
//   "geometry_msgs::msg::dds_::Twist_" veer::MessageTraits<geometry_msgs::msg::Twist>::type_hash //
//   "RIHS01_9c45bf16..."
//
// and a service header such as rcl_interfaces/srv/get_parameters.hpp also
// defines the tag type rcl_interfaces::srv::GetParameters (with Request and
// Response aliases) and veer::ServiceTraits<rcl_interfaces::srv::GetParameters>.
#pragma once

#include <type_traits>

namespace veer {

// Specialized for every message type, and for every service request and
// response type, by the generated headers. The primary template is only
// declared, so using an unknown type fails to compile.
template <class T>
struct MessageTraits;

// Specialized for every service tag type by the generated service headers:
//   using Request = <pkg>::srv::<Name>_Request;
//   using Response = <pkg>::srv::<Name>_Response;
//   static constexpr const char* ros_name = "<pkg>/srv/<Name>";
template <class T>
struct ServiceTraits;

// Specialized for every action tag type by the generated action headers, e.g.
// nav2_msgs/action/navigate_to_pose.hpp, which also defines the tag type
// nav2_msgs::action::NavigateToPose with the aliases Goal, Result, Feedback,
// SendGoalService, GetResultService and FeedbackMessage:
//   static constexpr const char* ros_name = "<pkg>/action/<Name>";
template <class T>
struct ActionTraits;

namespace detail {

template <class T, class = void>
struct has_message_traits : std::false_type {};

template <class T>
struct has_message_traits<T, std::void_t<decltype(MessageTraits<T>::ros_name)>> : std::true_type {};

template <class T, class = void>
struct has_service_traits : std::false_type {};

template <class T>
struct has_service_traits<T, std::void_t<decltype(ServiceTraits<T>::ros_name)>> : std::true_type {};

template <class T, class = void>
struct has_action_traits : std::false_type {};

template <class T>
struct has_action_traits<T, std::void_t<decltype(ActionTraits<T>::ros_name)>> : std::true_type {};

}  // namespace detail

// True when T is a message (or service request or response) type whose
// generated header has been included.
template <class T>
inline constexpr bool is_message_v = detail::has_message_traits<T>::value;

// True when T is a service tag type whose generated header has been included.
template <class T>
inline constexpr bool is_service_v = detail::has_service_traits<T>::value;

// True when T is an action tag type whose generated header has been included.
template <class T>
inline constexpr bool is_action_v = detail::has_action_traits<T>::value;

}  // namespace veer
