// The protocol layer alone: every client message parsed, every malformed one rejected with a
// message naming the problem, and the server's messages in the spec's form.
#include "veer_bridge/protocol.hpp"

#include <gtest/gtest.h>

namespace veer_bridge {
namespace {

using nlohmann::json;

std::string error_of(const std::string& text) {
  try {
    parse_client_text(text);
  } catch (const ProtocolError& e) {
    return e.what();
  }
  return "";
}

TEST(Protocol, ParsesSubscribe) {
  const auto m = parse_client_text(
      R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":3},{"id":1,"channelId":5}]})");
  const auto& s = std::get<SubscribeRequest>(m);
  ASSERT_EQ(s.subscriptions.size(), 2u);
  EXPECT_EQ(s.subscriptions[1].id, 1u);
  EXPECT_EQ(s.subscriptions[1].channel_id, 5u);
}

TEST(Protocol, ParsesTheOtherOps) {
  EXPECT_EQ(std::get<UnsubscribeRequest>(
                parse_client_text(R"({"op":"unsubscribe","subscriptionIds":[4,2]})"))
                .subscription_ids,
            (std::vector<uint32_t>{4, 2}));
  const auto a = std::get<AdvertiseRequest>(parse_client_text(
      R"({"op":"advertise","channels":[{"id":7,"topic":"/goal_pose","encoding":"cdr",)"
      R"("schemaName":"geometry_msgs/msg/PoseStamped"}]})"));
  ASSERT_EQ(a.channels.size(), 1u);
  EXPECT_EQ(a.channels[0].topic, "/goal_pose");
  EXPECT_FALSE(a.channels[0].schema.has_value());
  EXPECT_EQ(
      std::get<UnadvertiseRequest>(parse_client_text(R"({"op":"unadvertise","channelIds":[7]})"))
          .channel_ids,
      (std::vector<uint32_t>{7}));
  const auto g = std::get<GetParametersRequest>(parse_client_text(
      R"({"op":"getParameters","parameterNames":["/dwa_controller.alpha"],"id":"r1"})"));
  EXPECT_EQ(g.names, (std::vector<std::string>{"/dwa_controller.alpha"}));
  EXPECT_EQ(g.id.value_or(""), "r1");
  const auto s = std::get<SetParametersRequest>(parse_client_text(
      R"({"op":"setParameters","parameters":[{"name":"/n.a","value":3,"type":"float64"}]})"));
  ASSERT_EQ(s.parameters.size(), 1u);
  EXPECT_EQ(s.parameters[0].value, json(3));
  EXPECT_EQ(s.parameters[0].type.value_or(""), "float64");
  EXPECT_FALSE(s.id.has_value());
}

TEST(Protocol, RejectsMalformedMessagesNamingTheProblem) {
  EXPECT_NE(error_of("{\"op\": ").find("malformed JSON"), std::string::npos);
  EXPECT_NE(error_of("[1,2]").find("JSON object"), std::string::npos);
  EXPECT_NE(error_of("{}").find("\"op\""), std::string::npos);
  EXPECT_NE(error_of(R"({"op":5})").find("\"op\" must be a string"), std::string::npos);
  EXPECT_EQ(error_of(R"({"op":"fly"})"), "unknown op 'fly'");
  EXPECT_EQ(error_of(R"({"op":"subscribe"})"), "subscribe: subscriptions is missing");
  EXPECT_EQ(error_of(R"({"op":"subscribe","subscriptions":{}})"),
            "subscribe: subscriptions must be an array");
  EXPECT_EQ(error_of(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":2},{"id":2}]})"),
            "subscribe: subscriptions[1].channelId is missing");
  EXPECT_EQ(error_of(R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":2}]})"),
            "subscribe: subscriptions[0].id is out of range (0 to 4294967295)");
  EXPECT_EQ(error_of(R"({"op":"subscribe","subscriptions":[{"id":4294967296,"channelId":2}]})"),
            "subscribe: subscriptions[0].id is out of range (0 to 4294967295)");
  EXPECT_EQ(error_of(R"({"op":"unsubscribe","subscriptionIds":["a"]})"),
            "unsubscribe: subscriptionIds[0] must be an integer");
  EXPECT_EQ(error_of(R"({"op":"advertise","channels":[{"id":1,"topic":3}]})"),
            "advertise: channels[0].topic must be a string");
  EXPECT_EQ(error_of(R"({"op":"getParameters","parameterNames":[1]})"),
            "getParameters: parameterNames[0] must be a string");
}

TEST(Protocol, ParsesClientMessageData) {
  const uint8_t frame[] = {1, 7, 0, 0, 0, 0xaa, 0xbb};
  const auto m = parse_client_binary(frame, sizeof frame);
  EXPECT_EQ(m.channel_id, 7u);
  ASSERT_EQ(m.size, 2u);
  EXPECT_EQ(m.data[0], 0xaa);
}

TEST(Protocol, RejectsBinaryFramesOfTheWrongLengthOrOpcode) {
  const uint8_t short_frame[] = {1, 7, 0};
  EXPECT_THROW(parse_client_binary(short_frame, sizeof short_frame), ProtocolError);
  try {
    parse_client_binary(short_frame, sizeof short_frame);
  } catch (const ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find("3 bytes"), std::string::npos) << e.what();
  }
  const uint8_t unknown[] = {9, 0, 0, 0, 0};
  EXPECT_THROW(parse_client_binary(unknown, sizeof unknown), ProtocolError);
  EXPECT_THROW(parse_client_binary(unknown, 0), ProtocolError);
}

TEST(Protocol, WritesServerMessagesAsTheSpecShowsThem) {
  const json info = json::parse(server_info_json("veer", {"clientPublish"}, {"cdr"}, "s1"));
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_EQ(info["capabilities"], json({"clientPublish"}));
  EXPECT_EQ(info["supportedEncodings"], json({"cdr"}));
  EXPECT_EQ(info["sessionId"], "s1");
  const json status = json::parse(status_json(StatusLevel::Error, "bad"));
  EXPECT_EQ(status, json({{"op", "status"}, {"level", 2}, {"message", "bad"}}));
  Channel c{3, "/scan", "cdr", "sensor_msgs/msg/LaserScan", "text", "ros2msg"};
  const json adv = json::parse(advertise_json({c}));
  EXPECT_EQ(adv["channels"][0]["id"], 3);
  EXPECT_EQ(adv["channels"][0]["schemaEncoding"], "ros2msg");
  EXPECT_EQ(json::parse(unadvertise_json({3}))["channelIds"], json({3}));
  const json values = json::parse(parameter_values_json({{"/n.a", 1.5, "float64"}}, "r"));
  EXPECT_EQ(values["parameters"][0]["value"], 1.5);
  EXPECT_EQ(values["id"], "r");
}

TEST(Protocol, FramesAreLittleEndian) {
  uint8_t header[kMessageDataHeaderSize];
  write_message_data_header(header, 0x01020304u, 0x0102030405060708ull);
  EXPECT_EQ(header[0], 1);
  EXPECT_EQ(header[1], 4);
  EXPECT_EQ(header[4], 1);
  EXPECT_EQ(header[5], 8);
  EXPECT_EQ(header[12], 1);
  const auto t = time_frame(5);
  ASSERT_EQ(t.size(), 9u);
  EXPECT_EQ(t[0], 2);
  EXPECT_EQ(t[1], 5);
}

}  // namespace
}  // namespace veer_bridge
