#include "veer_bridge/protocol.hpp"

#include <cstring>
#include <limits>

namespace veer_bridge {

using nlohmann::json;

namespace {

// `where` is the path of `object` ("subscribe: subscriptions[1]"), or "op:" for the message.
std::string path_of(const std::string& where, const char* name) {
  return where.back() == ':' ? where + " " + name : where + "." + name;
}

const json& field(const json& object, const std::string& where, const char* name) {
  auto it = object.find(name);
  if (it == object.end()) throw ProtocolError(path_of(where, name) + " is missing");
  return *it;
}

uint32_t as_id(const json& value, const std::string& where) {
  if (!value.is_number_integer()) throw ProtocolError(where + " must be an integer");
  if (value.is_number_unsigned()) {
    const auto v = value.get<uint64_t>();
    if (v > std::numeric_limits<uint32_t>::max()) {
      throw ProtocolError(where + " is out of range (0 to 4294967295)");
    }
    return static_cast<uint32_t>(v);
  }
  const auto v = value.get<int64_t>();
  if (v < 0 || v > static_cast<int64_t>(std::numeric_limits<uint32_t>::max())) {
    throw ProtocolError(where + " is out of range (0 to 4294967295)");
  }
  return static_cast<uint32_t>(v);
}

std::string as_string(const json& value, const std::string& where) {
  if (!value.is_string()) throw ProtocolError(where + " must be a string");
  return value.get<std::string>();
}

const json& as_array(const json& value, const std::string& where) {
  if (!value.is_array()) throw ProtocolError(where + " must be an array");
  return value;
}

std::optional<std::string> optional_string(const json& object, const std::string& where,
                                           const char* name) {
  auto it = object.find(name);
  if (it == object.end() || it->is_null()) return std::nullopt;
  return as_string(*it, path_of(where, name));
}

std::string item(const std::string& where, std::size_t i) {
  return where + "[" + std::to_string(i) + "]";
}

std::vector<uint32_t> id_list(const json& message, const std::string& op, const char* name) {
  const std::string where = op + ": " + name;
  const json& ids = as_array(field(message, op + ":", name), where);
  std::vector<uint32_t> out;
  out.reserve(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) out.push_back(as_id(ids[i], item(where, i)));
  return out;
}

SubscribeRequest parse_subscribe(const json& m) {
  const json& subs = as_array(field(m, "subscribe:", "subscriptions"), "subscribe: subscriptions");
  SubscribeRequest r;
  for (std::size_t i = 0; i < subs.size(); ++i) {
    const std::string where = item("subscribe: subscriptions", i);
    if (!subs[i].is_object()) throw ProtocolError(where + " must be an object");
    r.subscriptions.push_back({as_id(field(subs[i], where, "id"), where + ".id"),
                               as_id(field(subs[i], where, "channelId"), where + ".channelId")});
  }
  return r;
}

AdvertiseRequest parse_advertise(const json& m) {
  const json& channels = as_array(field(m, "advertise:", "channels"), "advertise: channels");
  AdvertiseRequest r;
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const std::string where = item("advertise: channels", i);
    const json& c = channels[i];
    if (!c.is_object()) throw ProtocolError(where + " must be an object");
    ClientChannel ch;
    ch.id = as_id(field(c, where, "id"), where + ".id");
    ch.topic = as_string(field(c, where, "topic"), where + ".topic");
    ch.encoding = as_string(field(c, where, "encoding"), where + ".encoding");
    ch.schema_name = as_string(field(c, where, "schemaName"), where + ".schemaName");
    ch.schema = optional_string(c, where, "schema");
    ch.schema_encoding = optional_string(c, where, "schemaEncoding");
    r.channels.push_back(std::move(ch));
  }
  return r;
}

GetParametersRequest parse_get_parameters(const json& m) {
  const std::string where = "getParameters: parameterNames";
  const json& names = as_array(field(m, "getParameters:", "parameterNames"), where);
  GetParametersRequest r;
  for (std::size_t i = 0; i < names.size(); ++i)
    r.names.push_back(as_string(names[i], item(where, i)));
  r.id = optional_string(m, "getParameters:", "id");
  return r;
}

SetParametersRequest parse_set_parameters(const json& m) {
  const std::string where = "setParameters: parameters";
  const json& params = as_array(field(m, "setParameters:", "parameters"), where);
  SetParametersRequest r;
  for (std::size_t i = 0; i < params.size(); ++i) {
    const std::string at = item(where, i);
    if (!params[i].is_object()) throw ProtocolError(at + " must be an object");
    ParameterJson p;
    p.name = as_string(field(params[i], at, "name"), at + ".name");
    auto value = params[i].find("value");
    p.value = value == params[i].end() ? json() : *value;
    p.type = optional_string(params[i], at, "type");
    r.parameters.push_back(std::move(p));
  }
  r.id = optional_string(m, "setParameters:", "id");
  return r;
}

uint32_t read_u32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 |
         static_cast<uint32_t>(p[2]) << 16 | static_cast<uint32_t>(p[3]) << 24;
}

void write_u32(uint8_t* out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out[i] = static_cast<uint8_t>(v >> (8 * i));
}

void write_u64(uint8_t* out, uint64_t v) {
  for (int i = 0; i < 8; ++i) out[i] = static_cast<uint8_t>(v >> (8 * i));
}

}  // namespace

ClientTextMessage parse_client_text(std::string_view text) {
  json m;
  try {
    m = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    throw ProtocolError(std::string("malformed JSON: ") + e.what());
  }
  if (!m.is_object()) throw ProtocolError("a text message must be a JSON object with an \"op\"");
  auto op_it = m.find("op");
  if (op_it == m.end()) throw ProtocolError("the message has no \"op\" field");
  if (!op_it->is_string()) throw ProtocolError("\"op\" must be a string");
  const std::string op = op_it->get<std::string>();
  if (op == "subscribe") return parse_subscribe(m);
  if (op == "unsubscribe") return UnsubscribeRequest{id_list(m, op, "subscriptionIds")};
  if (op == "advertise") return parse_advertise(m);
  if (op == "unadvertise") return UnadvertiseRequest{id_list(m, op, "channelIds")};
  if (op == "getParameters") return parse_get_parameters(m);
  if (op == "setParameters") return parse_set_parameters(m);
  throw ProtocolError("unknown op '" + op + "'");
}

ClientMessageData parse_client_binary(const uint8_t* data, std::size_t size) {
  if (size == 0) throw ProtocolError("empty binary message");
  const uint8_t op = data[0];
  if (op == static_cast<uint8_t>(ClientBinaryOp::MessageData)) {
    if (size < 5) {
      throw ProtocolError("binary message data (opcode 1) is " + std::to_string(size) +
                          " bytes; it needs at least 5 (opcode and channel id)");
    }
    return {read_u32(data + 1), data + 5, size - 5};
  }
  if (op == static_cast<uint8_t>(ClientBinaryOp::ServiceCallRequest)) {
    throw ProtocolError("service call request (opcode 2): this server offers no services");
  }
  throw ProtocolError("unknown binary opcode " + std::to_string(op));
}

std::string server_info_json(const std::string& name, const std::vector<std::string>& capabilities,
                             const std::vector<std::string>& supported_encodings,
                             const std::string& session_id) {
  return json{{"op", "serverInfo"},           {"name", name},
              {"capabilities", capabilities}, {"supportedEncodings", supported_encodings},
              {"metadata", json::object()},   {"sessionId", session_id}}
      .dump();
}

std::string status_json(StatusLevel level, const std::string& message) {
  return json{{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}}.dump(
      -1, ' ', false, json::error_handler_t::replace);
}

std::string advertise_json(const std::vector<Channel>& channels) {
  json list = json::array();
  for (const auto& c : channels) {
    list.push_back({{"id", c.id},
                    {"topic", c.topic},
                    {"encoding", c.encoding},
                    {"schemaName", c.schema_name},
                    {"schema", c.schema},
                    {"schemaEncoding", c.schema_encoding}});
  }
  return json{{"op", "advertise"}, {"channels", list}}.dump(-1, ' ', false,
                                                            json::error_handler_t::replace);
}

std::string unadvertise_json(const std::vector<uint32_t>& channel_ids) {
  return json{{"op", "unadvertise"}, {"channelIds", channel_ids}}.dump();
}

std::string parameter_values_json(const std::vector<ParameterJson>& parameters,
                                  const std::optional<std::string>& id) {
  json list = json::array();
  for (const auto& p : parameters) {
    json entry{{"name", p.name}, {"value", p.value}};
    if (p.type) entry["type"] = *p.type;
    list.push_back(std::move(entry));
  }
  json m{{"op", "parameterValues"}, {"parameters", list}};
  if (id) m["id"] = *id;
  return m.dump(-1, ' ', false, json::error_handler_t::replace);
}

void write_message_data_header(uint8_t* out, uint32_t subscription_id, uint64_t receive_time_ns) {
  out[0] = static_cast<uint8_t>(ServerBinaryOp::MessageData);
  write_u32(out + 1, subscription_id);
  write_u64(out + 5, receive_time_ns);
}

std::vector<uint8_t> time_frame(uint64_t time_ns) {
  std::vector<uint8_t> out(9);
  out[0] = static_cast<uint8_t>(ServerBinaryOp::Time);
  write_u64(out.data() + 1, time_ns);
  return out;
}

}  // namespace veer_bridge
