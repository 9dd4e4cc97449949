#include "veer_bridge/bridge_core.hpp"

#include <chrono>
#include <cstring>
#include <random>
#include <sstream>

namespace veer_bridge {

namespace {

std::string make_session_id() {
  std::random_device rd;
  std::ostringstream s;
  s << std::hex << std::chrono::system_clock::now().time_since_epoch().count() << "-" << rd();
  return s.str();
}

}  // namespace

BridgeCore::BridgeCore(Transport& transport, Backend& backend, CoreOptions options)
    : transport_(transport),
      backend_(backend),
      options_(std::move(options)),
      session_id_(make_session_id()) {}

void BridgeCore::on_open(ClientId client) {
  std::lock_guard<std::mutex> lock(mutex_);
  clients_[client] = {};
  transport_.send_text(client, server_info_json(options_.name, options_.capabilities,
                                                options_.supported_encodings, session_id_));
  std::vector<Channel> list;
  for (const auto& [id, state] : channels_) list.push_back(state.channel);
  if (!list.empty()) transport_.send_text(client, advertise_json(list));
}

void BridgeCore::on_close(ClientId client) {
  std::vector<uint32_t> unused_channels;
  std::set<uint32_t> advertised;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = clients_.find(client);
    if (it == clients_.end()) return;
    std::vector<uint32_t> subscriptions;
    for (const auto& [sub, channel] : it->second.channel_of_subscription)
      subscriptions.push_back(sub);
    for (uint32_t sub : subscriptions) {
      const uint32_t channel = it->second.channel_of_subscription[sub];
      if (drop_subscription_locked(client, it->second, sub)) unused_channels.push_back(channel);
    }
    advertised = it->second.advertised;
    clients_.erase(it);
  }
  for (uint32_t channel : unused_channels) backend_.stop_channel(channel);
  for (uint32_t channel : advertised) backend_.client_unadvertise(client, channel);
}

void BridgeCore::on_text(ClientId client, std::string_view text) {
  if (text.size() > options_.max_message_size) {
    send_status(client, StatusLevel::Error,
                "text message of " + std::to_string(text.size()) + " bytes is over the limit of " +
                    std::to_string(options_.max_message_size) + " bytes");
    return;
  }
  try {
    const ClientTextMessage message = parse_client_text(text);
    std::visit([&](const auto& request) { handle(client, request); }, message);
  } catch (const ProtocolError& e) {
    send_status(client, StatusLevel::Error, e.what());
  }
}

void BridgeCore::on_binary(ClientId client, const uint8_t* data, std::size_t size) {
  if (size > options_.max_message_size) {
    send_status(client, StatusLevel::Error,
                "binary message of " + std::to_string(size) + " bytes is over the limit of " +
                    std::to_string(options_.max_message_size) + " bytes");
    return;
  }
  try {
    const ClientMessageData m = parse_client_binary(data, size);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto it = clients_.find(client);
      if (it == clients_.end()) return;
      if (it->second.advertised.count(m.channel_id) == 0) {
        throw ProtocolError("message data on client channel " + std::to_string(m.channel_id) +
                            ", which this client has not advertised");
      }
    }
    backend_.client_publish(client, m.channel_id, m.data, m.size);
  } catch (const ProtocolError& e) {
    send_status(client, StatusLevel::Error, e.what());
  }
}

void BridgeCore::handle(ClientId client, const SubscribeRequest& r) {
  std::vector<Channel> to_start;
  std::vector<std::string> errors;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto cit = clients_.find(client);
    if (cit == clients_.end()) return;
    ClientState& state = cit->second;
    for (const auto& s : r.subscriptions) {
      auto ch = channels_.find(s.channel_id);
      if (ch == channels_.end()) {
        errors.push_back("subscribe: unknown channel id " + std::to_string(s.channel_id));
        continue;
      }
      if (state.channel_of_subscription.count(s.id) != 0) {
        errors.push_back("subscribe: subscription id " + std::to_string(s.id) +
                         " is already in use");
        continue;
      }
      if (state.subscription_of_channel.count(s.channel_id) != 0) {
        errors.push_back("subscribe: already subscribed to channel " +
                         std::to_string(s.channel_id) + " (" + ch->second.channel.topic + ")");
        continue;
      }
      state.channel_of_subscription[s.id] = s.channel_id;
      state.subscription_of_channel[s.channel_id] = s.id;
      ch->second.subscribers[client] = s.id;
      if (ch->second.subscribers.size() == 1) to_start.push_back(ch->second.channel);
    }
  }
  for (const auto& channel : to_start) {
    try {
      backend_.start_channel(channel);
    } catch (const ProtocolError& e) {
      errors.push_back(std::string("subscribe: ") + e.what());
    }
  }
  for (const auto& e : errors) send_status(client, StatusLevel::Error, e);
}

bool BridgeCore::drop_subscription_locked(ClientId client, ClientState& state,
                                          uint32_t subscription_id) {
  auto it = state.channel_of_subscription.find(subscription_id);
  if (it == state.channel_of_subscription.end()) return false;
  const uint32_t channel_id = it->second;
  state.channel_of_subscription.erase(it);
  state.subscription_of_channel.erase(channel_id);
  auto ch = channels_.find(channel_id);
  if (ch == channels_.end()) return false;
  ch->second.subscribers.erase(client);
  return ch->second.subscribers.empty();
}

void BridgeCore::handle(ClientId client, const UnsubscribeRequest& r) {
  std::vector<uint32_t> to_stop;
  std::vector<std::string> errors;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto cit = clients_.find(client);
    if (cit == clients_.end()) return;
    for (uint32_t id : r.subscription_ids) {
      auto sub = cit->second.channel_of_subscription.find(id);
      if (sub == cit->second.channel_of_subscription.end()) {
        errors.push_back("unsubscribe: unknown subscription id " + std::to_string(id));
        continue;
      }
      const uint32_t channel = sub->second;
      if (drop_subscription_locked(client, cit->second, id)) to_stop.push_back(channel);
    }
  }
  for (uint32_t channel : to_stop) backend_.stop_channel(channel);
  for (const auto& e : errors) send_status(client, StatusLevel::Error, e);
}

void BridgeCore::handle(ClientId client, const AdvertiseRequest& r) {
  for (const auto& channel : r.channels) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto cit = clients_.find(client);
      if (cit == clients_.end()) return;
      if (cit->second.advertised.count(channel.id) != 0) {
        transport_.send_text(client,
                             status_json(StatusLevel::Error, "advertise: client channel id " +
                                                                 std::to_string(channel.id) +
                                                                 " is already advertised"));
        continue;
      }
    }
    try {
      backend_.client_advertise(client, channel);
    } catch (const ProtocolError& e) {
      send_status(client, StatusLevel::Error,
                  "advertise: channel " + std::to_string(channel.id) + " (" + channel.topic +
                      "): " + e.what());
      continue;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    auto cit = clients_.find(client);
    if (cit != clients_.end()) cit->second.advertised.insert(channel.id);
  }
}

void BridgeCore::handle(ClientId client, const UnadvertiseRequest& r) {
  std::vector<uint32_t> removed;
  std::vector<std::string> errors;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto cit = clients_.find(client);
    if (cit == clients_.end()) return;
    for (uint32_t id : r.channel_ids) {
      if (cit->second.advertised.erase(id) == 0) {
        errors.push_back("unadvertise: unknown client channel id " + std::to_string(id));
      } else {
        removed.push_back(id);
      }
    }
  }
  for (uint32_t id : removed) backend_.client_unadvertise(client, id);
  for (const auto& e : errors) send_status(client, StatusLevel::Error, e);
}

void BridgeCore::handle(ClientId client, const GetParametersRequest& r) {
  backend_.get_parameters(client, r);
}

void BridgeCore::handle(ClientId client, const SetParametersRequest& r) {
  backend_.set_parameters(client, r);
}

uint32_t BridgeCore::add_channel(Channel channel) {
  std::lock_guard<std::mutex> lock(mutex_);
  channel.id = next_channel_id_++;
  const std::string message = advertise_json({channel});
  channels_[channel.id] = ChannelState{channel, {}};
  for (const auto& [client, state] : clients_) transport_.send_text(client, message);
  return channel.id;
}

void BridgeCore::remove_channel(uint32_t channel_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto ch = channels_.find(channel_id);
  if (ch == channels_.end()) return;
  for (const auto& [client, sub] : ch->second.subscribers) {
    auto cit = clients_.find(client);
    if (cit == clients_.end()) continue;
    cit->second.channel_of_subscription.erase(sub);
    cit->second.subscription_of_channel.erase(channel_id);
  }
  channels_.erase(ch);
  const std::string message = unadvertise_json({channel_id});
  for (const auto& [client, state] : clients_) transport_.send_text(client, message);
}

std::vector<Channel> BridgeCore::channels() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<Channel> out;
  for (const auto& [id, state] : channels_) out.push_back(state.channel);
  return out;
}

void BridgeCore::publish(uint32_t channel_id, uint64_t receive_time_ns, const uint8_t* data,
                         std::size_t size) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto ch = channels_.find(channel_id);
  if (ch == channels_.end() || ch->second.subscribers.empty()) return;
  frame_.resize(kMessageDataHeaderSize + size);
  if (size > 0) std::memcpy(frame_.data() + kMessageDataHeaderSize, data, size);
  for (const auto& [client, subscription] : ch->second.subscribers) {
    write_message_data_header(frame_.data(), subscription, receive_time_ns);
    if (!transport_.send_binary(client, frame_.data(), frame_.size())) ++dropped_frames_;
  }
}

void BridgeCore::broadcast_time(uint64_t time_ns) {
  const auto frame = time_frame(time_ns);
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [client, state] : clients_)
    transport_.send_binary(client, frame.data(), frame.size());
}

void BridgeCore::send_text(ClientId client, const std::string& text) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (clients_.count(client) != 0) transport_.send_text(client, text);
}

void BridgeCore::send_status(ClientId client, StatusLevel level, const std::string& message) {
  send_text(client, status_json(level, message));
}

std::size_t BridgeCore::client_count() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return clients_.size();
}

std::size_t BridgeCore::subscriber_count(uint32_t channel_id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto ch = channels_.find(channel_id);
  return ch == channels_.end() ? 0 : ch->second.subscribers.size();
}

uint64_t BridgeCore::dropped_frames() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_frames_;
}

}  // namespace veer_bridge
