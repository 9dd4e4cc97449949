// The Foxglove protocol layer of veer_bridge: BridgeCore with its parser (parse_client_text,
// parse_client_binary) and the parameters' JSON (from_parameter_json), driven by a sequence of
// client frames from two clients against two channels. The input is records separated by a
// line "%%"; a record starting with 'T' is a text frame of client 1, 'B' a binary frame of
// client 1, 't' and 'b' the same for client 2; the rest of the record is the frame. Every bad
// frame must be answered with a status (never an exception out of the core).
#include <string>
#include <string_view>

#include "fuzz_common.hpp"
#include "veer_bridge/bridge_core.hpp"
#include "veer_bridge/parameter_json.hpp"

namespace {

using veer_bridge::ClientId;

struct NullTransport : veer_bridge::Transport {
  void send_text(ClientId, const std::string&) override {}
  bool send_binary(ClientId, const uint8_t*, std::size_t) override { return true; }
};

// Checks what the bridge's component checks; refuses one topic as the component refuses
// unknown types.
struct CheckingBackend : veer_bridge::Backend {
  void start_channel(const veer_bridge::Channel&) override {}
  void stop_channel(uint32_t) override {}
  void client_advertise(ClientId, const veer_bridge::ClientChannel& c) override {
    if (c.encoding != "cdr") throw veer_bridge::ProtocolError("encoding");
  }
  void client_unadvertise(ClientId, uint32_t) override {}
  void client_publish(ClientId, uint32_t, const uint8_t*, std::size_t) override {}
  void get_parameters(ClientId, const veer_bridge::GetParametersRequest& r) override {
    for (const auto& n : r.names) {
      try {
        (void)veer_bridge::split_parameter_name(n);
      } catch (const veer_bridge::ProtocolError&) {
      }
    }
  }
  void set_parameters(ClientId, const veer_bridge::SetParametersRequest& r) override {
    for (const auto& p : r.parameters) {
      (void)veer_bridge::split_parameter_name(p.name);
      (void)veer_bridge::from_parameter_json(p);
    }
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  NullTransport transport;
  CheckingBackend backend;
  veer_bridge::CoreOptions options;
  options.max_message_size = 1 << 16;
  veer_bridge::BridgeCore core(transport, backend, options);
  veer_bridge::Channel scan{0, "/scan", "cdr", "sensor_msgs/msg/LaserScan", "", "ros2msg"};
  const uint32_t scan_id = core.add_channel(scan);
  core.on_open(1);
  core.on_open(2);
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::string_view separator = "\n%%\n";
  std::size_t start = 0;
  int record = 0;
  while (start <= input.size()) {
    const std::size_t end = std::min(input.find(separator, start), input.size());
    const std::string_view r = input.substr(start, end - start);
    if (!r.empty()) {
      const std::string_view frame = r.substr(1);
      const ClientId client = (r[0] == 't' || r[0] == 'b') ? 2 : 1;
      if (r[0] == 'T' || r[0] == 't') {
        core.on_text(client, frame);
      } else if (r[0] == 'B' || r[0] == 'b') {
        core.on_binary(client, reinterpret_cast<const uint8_t*>(frame.data()), frame.size());
      }
    }
    // Channels come and go between frames, and messages arrive.
    if (++record == 3) core.remove_channel(scan_id);
    const uint8_t cdr[] = {0, 1, 0, 0, 1, 2, 3, 4};
    core.publish(scan_id, 1, cdr, sizeof cdr);
    if (end == input.size()) break;
    start = end + separator.size();
  }
  core.on_close(1);
  core.on_close(2);
  return 0;
}
