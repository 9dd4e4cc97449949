// The Foxglove WebSocket protocol v1 (subprotocol "foxglove.websocket.v1"): the messages a
// client sends, parsed with every check the bridge makes, and the messages the server sends.
// Pure functions: no sockets, no DDS. The spec is docs/spec.md of foxglove/ws-protocol.
#pragma once

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace veer_bridge {

inline constexpr char kSubprotocol[] = "foxglove.websocket.v1";

// Thrown for a client message the bridge rejects; the text names the problem and is sent back
// to the client in a status message of level error.
class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class StatusLevel : int { Info = 0, Warning = 1, Error = 2 };

// A channel the server advertises: one (topic, type) of the DDS graph.
struct Channel {
  uint32_t id{0};
  std::string topic;
  std::string encoding;         // "cdr"
  std::string schema_name;      // "sensor_msgs/msg/LaserScan"
  std::string schema;           // the ros2msg text
  std::string schema_encoding;  // "ros2msg"
};

// A channel a client advertises for clientPublish.
struct ClientChannel {
  uint32_t id{0};
  std::string topic;
  std::string encoding;
  std::string schema_name;
  std::optional<std::string> schema;
  std::optional<std::string> schema_encoding;
};

struct Subscription {
  uint32_t id{0};
  uint32_t channel_id{0};
};

// One parameter as the protocol carries it; `value` is a JSON number, boolean, string or array
// (a byte array is a base64 string with type "byte_array").
struct ParameterJson {
  std::string name;
  nlohmann::json value;
  std::optional<std::string> type;
};

struct SubscribeRequest {
  std::vector<Subscription> subscriptions;
};
struct UnsubscribeRequest {
  std::vector<uint32_t> subscription_ids;
};
struct AdvertiseRequest {
  std::vector<ClientChannel> channels;
};
struct UnadvertiseRequest {
  std::vector<uint32_t> channel_ids;
};
struct GetParametersRequest {
  std::vector<std::string> names;
  std::optional<std::string> id;
};
struct SetParametersRequest {
  std::vector<ParameterJson> parameters;
  std::optional<std::string> id;
};

using ClientTextMessage =
    std::variant<SubscribeRequest, UnsubscribeRequest, AdvertiseRequest, UnadvertiseRequest,
                 GetParametersRequest, SetParametersRequest>;

// Binary opcodes.
enum class ServerBinaryOp : uint8_t { MessageData = 1, Time = 2, ServiceCallResponse = 3 };
enum class ClientBinaryOp : uint8_t { MessageData = 1, ServiceCallRequest = 2 };

// A client's message on one of its advertised channels (points into the frame it came in).
struct ClientMessageData {
  uint32_t channel_id{0};
  const uint8_t* data{nullptr};
  std::size_t size{0};
};

// Parses one text frame. Malformed JSON, a missing or mistyped field, an id out of range of
// uint32 and an unknown op throw ProtocolError naming it ("subscribe: subscriptions[1].channelId
// is missing").
ClientTextMessage parse_client_text(std::string_view text);

// Parses one binary frame. An empty frame, an unknown opcode and a frame shorter than its
// header throw ProtocolError naming the opcode and the lengths. A service call request throws
// ProtocolError too (the bridge does not offer services).
ClientMessageData parse_client_binary(const uint8_t* data, std::size_t size);

// The server's messages.
std::string server_info_json(const std::string& name, const std::vector<std::string>& capabilities,
                             const std::vector<std::string>& supported_encodings,
                             const std::string& session_id);
std::string status_json(StatusLevel level, const std::string& message);
std::string advertise_json(const std::vector<Channel>& channels);
std::string unadvertise_json(const std::vector<uint32_t>& channel_ids);
std::string parameter_values_json(const std::vector<ParameterJson>& parameters,
                                  const std::optional<std::string>& id);

// The header of a message-data frame: opcode 1, the subscription id and the receive time
// (ns), little-endian; the payload follows it.
inline constexpr std::size_t kMessageDataHeaderSize = 1 + 4 + 8;
void write_message_data_header(uint8_t* out, uint32_t subscription_id, uint64_t receive_time_ns);
// A time frame: opcode 2 and the time (ns).
std::vector<uint8_t> time_frame(uint64_t time_ns);

}  // namespace veer_bridge
