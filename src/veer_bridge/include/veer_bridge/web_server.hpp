// The bridge's socket side: one port that speaks WebSocket (subprotocol foxglove.websocket.v1)
// and plain HTTP (static files from one folder), over websocketpp with standalone asio, on a
// thread of its own. It implements Transport for BridgeCore and hands it every frame.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "veer_bridge/bridge_core.hpp"

namespace veer_bridge {

struct WebServerOptions {
  // The address to bind; 127.0.0.1 keeps the bridge to this machine.
  std::string address{"127.0.0.1"};
  // 0 picks a free port (port() tells which).
  uint16_t port{8765};
  // Static files served over HTTP ("/" is index.html); empty serves none (404).
  std::string web_root;
  // A frame longer than this closes its connection (websocketpp's limit). BridgeCore rejects
  // shorter frames over its own max_message_size with a status, so this is set above that.
  std::size_t max_frame_size{64u << 20};
  // A client with more than this many bytes waiting to be sent gets no new message data
  // frames until it catches up (they are dropped and counted).
  std::size_t send_buffer_limit{8u << 20};
};

// Callbacks into the protocol layer, called on the server's thread.
struct WebServerHandlers {
  std::function<void(ClientId)> on_open;
  std::function<void(ClientId)> on_close;
  std::function<void(ClientId, const std::string&)> on_text;
  std::function<void(ClientId, const uint8_t*, std::size_t)> on_binary;
};

class WebServer : public Transport {
 public:
  // Binds and listens; throws std::runtime_error naming the address and port when it cannot.
  // Connections are served once start() has been called.
  WebServer(WebServerOptions options, WebServerHandlers handlers);
  // Closes every connection and joins the thread.
  ~WebServer() override;
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  void start();
  uint16_t port() const;
  void send_text(ClientId client, const std::string& text) override;
  bool send_binary(ClientId client, const uint8_t* data, std::size_t size) override;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// The Content-Type of a served file by its extension.
std::string content_type_of(const std::string& path);

// The file under `root` that an HTTP request for `resource` ("/", "/app.js?x=1") names, or ""
// when it names none ("..", a folder, a missing file).
std::string resolve_static_path(const std::string& root, const std::string& resource);

}  // namespace veer_bridge
