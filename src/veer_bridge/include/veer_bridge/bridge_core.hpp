// The protocol side of the bridge: which channels exist, which client subscribed to which, and
// what every client message means. It knows neither sockets nor DDS: frames come in through
// on_text/on_binary, go out through a Transport, and everything that touches the robot goes
// through a Backend. Every bad input is answered with a status message of level error naming
// the problem; the client and every other client carry on.
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "veer_bridge/protocol.hpp"

namespace veer_bridge {

using ClientId = uint64_t;

class Transport {
 public:
  virtual ~Transport() = default;
  virtual void send_text(ClientId client, const std::string& text) = 0;
  // False when the frame was dropped (the client is too slow or gone).
  virtual bool send_binary(ClientId client, const uint8_t* data, std::size_t size) = 0;
};

// What the core asks of the robot side. Calls come from the thread that delivers the client's
// frames, never with the core's lock held; a call that fails throws ProtocolError, whose text
// goes back to the client.
class Backend {
 public:
  virtual ~Backend() = default;
  // The first subscription to `channel` was made / the last one went.
  virtual void start_channel(const Channel& channel) = 0;
  virtual void stop_channel(uint32_t channel_id) = 0;
  virtual void client_advertise(ClientId client, const ClientChannel& channel) = 0;
  virtual void client_unadvertise(ClientId client, uint32_t channel_id) = 0;
  virtual void client_publish(ClientId client, uint32_t channel_id, const uint8_t* data,
                              std::size_t size) = 0;
  // Answered later with BridgeCore::send_text(parameter_values_json(...)).
  virtual void get_parameters(ClientId client, const GetParametersRequest& request) = 0;
  virtual void set_parameters(ClientId client, const SetParametersRequest& request) = 0;
};

struct CoreOptions {
  std::string name{"veer_bridge"};
  std::vector<std::string> capabilities{"clientPublish", "parameters"};
  std::vector<std::string> supported_encodings{"cdr"};
  // A client frame longer than this is rejected with a status error.
  std::size_t max_message_size{16u << 20};
};

class BridgeCore {
 public:
  BridgeCore(Transport& transport, Backend& backend, CoreOptions options);
  BridgeCore(const BridgeCore&) = delete;
  BridgeCore& operator=(const BridgeCore&) = delete;

  // A client connected (it gets serverInfo and the current channels) or went.
  void on_open(ClientId client);
  void on_close(ClientId client);
  void on_text(ClientId client, std::string_view text);
  void on_binary(ClientId client, const uint8_t* data, std::size_t size);

  // Adds a channel (its id is assigned here) and advertises it to every client.
  uint32_t add_channel(Channel channel);
  // Unadvertises a channel; its subscriptions end.
  void remove_channel(uint32_t channel_id);
  std::vector<Channel> channels() const;

  // Sends one message that arrived on `channel_id` to every client subscribed to it.
  void publish(uint32_t channel_id, uint64_t receive_time_ns, const uint8_t* data,
               std::size_t size);
  // Sends a time frame to every client.
  void broadcast_time(uint64_t time_ns);
  void send_text(ClientId client, const std::string& text);
  void send_status(ClientId client, StatusLevel level, const std::string& message);

  std::size_t client_count() const;
  std::size_t subscriber_count(uint32_t channel_id) const;
  // Frames dropped because a client could not keep up.
  uint64_t dropped_frames() const;

 private:
  struct ClientState {
    std::map<uint32_t, uint32_t> channel_of_subscription;
    std::map<uint32_t, uint32_t> subscription_of_channel;
    std::set<uint32_t> advertised;
  };
  struct ChannelState {
    Channel channel;
    std::map<ClientId, uint32_t> subscribers;  // client -> its subscription id
  };

  void handle(ClientId client, const SubscribeRequest& r);
  void handle(ClientId client, const UnsubscribeRequest& r);
  void handle(ClientId client, const AdvertiseRequest& r);
  void handle(ClientId client, const UnadvertiseRequest& r);
  void handle(ClientId client, const GetParametersRequest& r);
  void handle(ClientId client, const SetParametersRequest& r);
  // Removes the client's subscription to `channel_id`; true if that left the channel unused.
  bool drop_subscription_locked(ClientId client, ClientState& state, uint32_t subscription_id);

  Transport& transport_;
  Backend& backend_;
  CoreOptions options_;
  std::string session_id_;
  mutable std::mutex mutex_;
  std::map<ClientId, ClientState> clients_;
  std::map<uint32_t, ChannelState> channels_;
  uint32_t next_channel_id_{1};
  uint64_t dropped_frames_{0};
  std::vector<uint8_t> frame_;
};

}  // namespace veer_bridge
