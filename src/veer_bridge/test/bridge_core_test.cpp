// BridgeCore against a recording transport and backend: channels advertised to every client,
// subscriptions started and stopped once, message data framed per subscriber, and every bad
// client input answered with a status error while the other client keeps being served.
#include "veer_bridge/bridge_core.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <vector>

namespace veer_bridge {
namespace {

using nlohmann::json;

struct RecordingTransport : Transport {
  std::map<ClientId, std::vector<json>> texts;
  std::map<ClientId, std::vector<std::vector<uint8_t>>> binaries;
  void send_text(ClientId client, const std::string& text) override {
    texts[client].push_back(json::parse(text));
  }
  bool send_binary(ClientId client, const uint8_t* data, std::size_t size) override {
    binaries[client].emplace_back(data, data + size);
    return true;
  }
  std::vector<std::string> errors(ClientId client) const {
    std::vector<std::string> out;
    auto it = texts.find(client);
    if (it == texts.end()) return out;
    for (const auto& m : it->second) {
      if (m["op"] == "status" && m["level"] == 2) out.push_back(m["message"]);
    }
    return out;
  }
};

struct RecordingBackend : Backend {
  std::vector<uint32_t> started, stopped, unadvertised;
  std::vector<ClientChannel> advertised;
  std::vector<std::vector<uint8_t>> published;
  bool refuse_advertise{false};
  void start_channel(const Channel& c) override { started.push_back(c.id); }
  void stop_channel(uint32_t id) override { stopped.push_back(id); }
  void client_advertise(ClientId, const ClientChannel& c) override {
    if (refuse_advertise) throw ProtocolError("unknown message type '" + c.schema_name + "'");
    advertised.push_back(c);
  }
  void client_unadvertise(ClientId, uint32_t id) override { unadvertised.push_back(id); }
  void client_publish(ClientId, uint32_t, const uint8_t* data, std::size_t size) override {
    published.emplace_back(data, data + size);
  }
  void get_parameters(ClientId, const GetParametersRequest&) override {}
  void set_parameters(ClientId, const SetParametersRequest&) override {}
};

Channel scan_channel() {
  Channel c;
  c.topic = "/scan";
  c.encoding = "cdr";
  c.schema_name = "sensor_msgs/msg/LaserScan";
  c.schema = "float32 angle_min";
  c.schema_encoding = "ros2msg";
  return c;
}

struct CoreTest : ::testing::Test {
  RecordingTransport transport;
  RecordingBackend backend;
  CoreOptions options = [] {
    CoreOptions o;
    o.max_message_size = 1000;
    return o;
  }();
  BridgeCore core{transport, backend, options};
};

TEST_F(CoreTest, NewClientGetsServerInfoThenTheChannels) {
  const uint32_t id = core.add_channel(scan_channel());
  core.on_open(1);
  ASSERT_EQ(transport.texts[1].size(), 2u);
  EXPECT_EQ(transport.texts[1][0]["op"], "serverInfo");
  EXPECT_EQ(transport.texts[1][1]["op"], "advertise");
  EXPECT_EQ(transport.texts[1][1]["channels"][0]["id"], id);
  EXPECT_EQ(transport.texts[1][1]["channels"][0]["schemaName"], "sensor_msgs/msg/LaserScan");
}

TEST_F(CoreTest, ChannelsComeAndGoForConnectedClients) {
  core.on_open(1);
  const uint32_t id = core.add_channel(scan_channel());
  EXPECT_EQ(transport.texts[1].back()["op"], "advertise");
  core.remove_channel(id);
  EXPECT_EQ(transport.texts[1].back(), json({{"op", "unadvertise"}, {"channelIds", {id}}}));
  EXPECT_TRUE(core.channels().empty());
}

TEST_F(CoreTest, MessageDataGoesToEachSubscriberWithItsSubscriptionId) {
  const uint32_t id = core.add_channel(scan_channel());
  core.on_open(1);
  core.on_open(2);
  core.on_text(1, R"({"op":"subscribe","subscriptions":[{"id":10,"channelId":)" +
                      std::to_string(id) + "}]}");
  core.on_text(2, R"({"op":"subscribe","subscriptions":[{"id":20,"channelId":)" +
                      std::to_string(id) + "}]}");
  EXPECT_EQ(backend.started, std::vector<uint32_t>{id});  // started once
  const uint8_t cdr[] = {0, 1, 0, 0, 42};
  core.publish(id, 0x1122334455667788ull, cdr, sizeof cdr);
  ASSERT_EQ(transport.binaries[1].size(), 1u);
  ASSERT_EQ(transport.binaries[2].size(), 1u);
  const auto& f = transport.binaries[2][0];
  ASSERT_EQ(f.size(), kMessageDataHeaderSize + sizeof cdr);
  EXPECT_EQ(f[0], 1);
  uint32_t sub = 0;
  std::memcpy(&sub, f.data() + 1, 4);
  EXPECT_EQ(sub, 20u);
  uint64_t t = 0;
  std::memcpy(&t, f.data() + 5, 8);
  EXPECT_EQ(t, 0x1122334455667788ull);
  EXPECT_EQ(f.back(), 42);
  core.on_text(1, R"({"op":"unsubscribe","subscriptionIds":[10]})");
  EXPECT_TRUE(backend.stopped.empty());  // client 2 still subscribed
  core.on_close(2);
  EXPECT_EQ(backend.stopped, std::vector<uint32_t>{id});
  EXPECT_TRUE(transport.errors(1).empty());
}

TEST_F(CoreTest, BadInputGetsAnErrorAndTheOtherClientIsStillServed) {
  const uint32_t id = core.add_channel(scan_channel());
  core.on_open(1);
  core.on_open(2);
  core.on_text(
      2, R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":)" + std::to_string(id) + "}]}");
  core.on_text(1, "{not json");
  core.on_text(1, R"({"op":"explode"})");
  core.on_text(1, R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":999}]})");
  core.on_text(1, R"({"op":"unsubscribe","subscriptionIds":[77]})");
  const uint8_t short_frame[] = {1, 2};
  core.on_binary(1, short_frame, sizeof short_frame);
  const uint8_t unadvertised[] = {1, 5, 0, 0, 0, 9};
  core.on_binary(1, unadvertised, sizeof unadvertised);
  core.on_text(1, std::string(2000, ' '));
  const std::vector<uint8_t> big(2000, 1);
  core.on_binary(1, big.data(), big.size());
  core.on_text(1, R"({"op":"unadvertise","channelIds":[3]})");
  const auto errors = transport.errors(1);
  ASSERT_EQ(errors.size(), 9u);
  EXPECT_NE(errors[0].find("malformed JSON"), std::string::npos) << errors[0];
  EXPECT_EQ(errors[1], "unknown op 'explode'");
  EXPECT_EQ(errors[2], "subscribe: unknown channel id 999");
  EXPECT_EQ(errors[3], "unsubscribe: unknown subscription id 77");
  EXPECT_NE(errors[4].find("2 bytes"), std::string::npos) << errors[4];
  EXPECT_NE(errors[5].find("client channel 5"), std::string::npos) << errors[5];
  EXPECT_NE(errors[6].find("over the limit of 1000 bytes"), std::string::npos) << errors[6];
  EXPECT_NE(errors[7].find("over the limit of 1000 bytes"), std::string::npos) << errors[7];
  EXPECT_EQ(errors[8], "unadvertise: unknown client channel id 3");
  EXPECT_TRUE(backend.published.empty());
  const uint8_t cdr[] = {0, 1, 0, 0};
  core.publish(id, 1, cdr, sizeof cdr);
  EXPECT_EQ(transport.binaries[2].size(), 1u);
  EXPECT_TRUE(transport.errors(2).empty());
}

TEST_F(CoreTest, ClientPublishReachesTheBackendOnAnAdvertisedChannel) {
  core.on_open(1);
  core.on_text(1, R"({"op":"advertise","channels":[{"id":4,"topic":"/goal_pose",)"
                  R"("encoding":"cdr","schemaName":"geometry_msgs/msg/PoseStamped"}]})");
  ASSERT_EQ(backend.advertised.size(), 1u);
  const uint8_t frame[] = {1, 4, 0, 0, 0, 0, 1, 0, 0, 7};
  core.on_binary(1, frame, sizeof frame);
  ASSERT_EQ(backend.published.size(), 1u);
  EXPECT_EQ(backend.published[0], (std::vector<uint8_t>{0, 1, 0, 0, 7}));
  core.on_text(1, R"({"op":"advertise","channels":[{"id":4,"topic":"/goal_pose",)"
                  R"("encoding":"cdr","schemaName":"geometry_msgs/msg/PoseStamped"}]})");
  EXPECT_EQ(transport.errors(1).size(), 1u);  // the id is taken
  core.on_close(1);
  EXPECT_EQ(backend.unadvertised, std::vector<uint32_t>{4});
}

TEST_F(CoreTest, AnAdvertiseTheBackendRefusesIsAnError) {
  backend.refuse_advertise = true;
  core.on_open(1);
  core.on_text(1, R"({"op":"advertise","channels":[{"id":4,"topic":"/x",)"
                  R"("encoding":"cdr","schemaName":"no_pkg/msg/Nothing"}]})");
  ASSERT_EQ(transport.errors(1).size(), 1u);
  EXPECT_NE(transport.errors(1)[0].find("no_pkg/msg/Nothing"), std::string::npos);
  const uint8_t frame[] = {1, 4, 0, 0, 0, 0};
  core.on_binary(1, frame, sizeof frame);
  EXPECT_EQ(transport.errors(1).size(), 2u);
  EXPECT_TRUE(backend.published.empty());
}

}  // namespace
}  // namespace veer_bridge
