#include "veer_bridge/web_server.hpp"

#ifndef ASIO_STANDALONE
#define ASIO_STANDALONE
#endif
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

namespace veer_bridge {

namespace fs = std::filesystem;
using Server = websocketpp::server<websocketpp::config::asio>;
using Handle = websocketpp::connection_hdl;

std::string content_type_of(const std::string& path) {
  static const std::map<std::string, std::string> kTypes{{".html", "text/html; charset=utf-8"},
                                                         {".js", "text/javascript; charset=utf-8"},
                                                         {".css", "text/css; charset=utf-8"},
                                                         {".json", "application/json"},
                                                         {".png", "image/png"},
                                                         {".svg", "image/svg+xml"},
                                                         {".map", "application/json"},
                                                         {".ico", "image/x-icon"},
                                                         {".txt", "text/plain; charset=utf-8"}};
  const auto it = kTypes.find(fs::path(path).extension().string());
  return it == kTypes.end() ? "application/octet-stream" : it->second;
}

std::string resolve_static_path(const std::string& root, const std::string& resource) {
  if (root.empty() || resource.empty() || resource[0] != '/') return "";
  std::string path = resource.substr(0, resource.find_first_of("?#"));
  if (path.find("..") != std::string::npos || path.find('\\') != std::string::npos ||
      path.find('\0') != std::string::npos) {
    return "";
  }
  if (path.back() == '/') path += "index.html";
  const fs::path file = fs::path(root) / path.substr(1);
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return "";
  return file.string();
}

class WebServer::Impl {
 public:
  Impl(WebServerOptions options, WebServerHandlers handlers)
      : options_(std::move(options)), handlers_(std::move(handlers)) {
    server_.clear_access_channels(websocketpp::log::alevel::all);
    server_.clear_error_channels(websocketpp::log::elevel::all);
    server_.init_asio();
    server_.set_reuse_addr(true);
    server_.set_max_message_size(options_.max_frame_size);
    server_.set_close_handshake_timeout(500);
    server_.set_validate_handler([this](Handle h) { return validate(h); });
    server_.set_open_handler([this](Handle h) { opened(h); });
    server_.set_close_handler([this](Handle h) { closed(h); });
    server_.set_fail_handler([](Handle) {});
    server_.set_message_handler([this](Handle h, Server::message_ptr m) { message(h, m); });
    server_.set_http_handler([this](Handle h) { http(h); });
    websocketpp::lib::error_code ec;
    asio::ip::address address = asio::ip::make_address(options_.address, ec);
    if (ec) {
      throw std::runtime_error("address '" + options_.address +
                               "' is not an IP address: " + ec.message());
    }
    server_.listen(asio::ip::tcp::endpoint(address, options_.port), ec);
    if (ec) {
      throw std::runtime_error("cannot listen on " + options_.address + ":" +
                               std::to_string(options_.port) + ": " + ec.message());
    }
    server_.start_accept(ec);
    if (ec) throw std::runtime_error("cannot accept connections: " + ec.message());
    const auto endpoint = server_.get_local_endpoint(ec);
    port_ = ec ? options_.port : endpoint.port();
  }

  void start() {
    if (!thread_.joinable()) thread_ = std::thread([this] { server_.run(); });
  }

  ~Impl() {
    asio::post(server_.get_io_service(), [this] {
      websocketpp::lib::error_code ec;
      server_.stop_listening(ec);
      std::map<ClientId, Handle> open;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        open = handles_;
      }
      for (auto& [id, handle] : open) {
        server_.close(handle, websocketpp::close::status::going_away, "server stopping", ec);
      }
    });
    {
      std::unique_lock<std::mutex> lock(mutex_);
      closed_cv_.wait_for(lock, std::chrono::milliseconds(500),
                          [this] { return handles_.empty(); });
    }
    server_.stop();
    if (thread_.joinable()) thread_.join();
  }

  uint16_t port() const { return port_; }

  void send_text(ClientId client, const std::string& text) {
    websocketpp::lib::error_code ec;
    Handle h = handle_of(client);
    if (h.expired()) return;
    server_.send(h, text, websocketpp::frame::opcode::text, ec);
  }

  bool send_binary(ClientId client, const uint8_t* data, std::size_t size) {
    Handle h = handle_of(client);
    if (h.expired()) return false;
    websocketpp::lib::error_code ec;
    auto con = server_.get_con_from_hdl(h, ec);
    if (ec || !con) return false;
    if (con->get_buffered_amount() > options_.send_buffer_limit) return false;
    ec = con->send(data, size, websocketpp::frame::opcode::binary);
    return !ec;
  }

 private:
  Handle handle_of(ClientId client) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = handles_.find(client);
    return it == handles_.end() ? Handle() : it->second;
  }

  bool validate(Handle h) {
    auto con = server_.get_con_from_hdl(h);
    const auto& offered = con->get_requested_subprotocols();
    if (std::find(offered.begin(), offered.end(), kSubprotocol) == offered.end()) {
      con->set_status(websocketpp::http::status_code::bad_request);
      con->set_body(std::string("this server speaks the WebSocket subprotocol ") + kSubprotocol +
                    " only\n");
      return false;
    }
    con->select_subprotocol(kSubprotocol);
    return true;
  }

  void opened(Handle h) {
    ClientId id = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      id = next_id_++;
      handles_[id] = h;
      ids_[h] = id;
    }
    if (handlers_.on_open) handlers_.on_open(id);
  }

  void closed(Handle h) {
    ClientId id = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto it = ids_.find(h);
      if (it == ids_.end()) return;
      id = it->second;
      ids_.erase(it);
      handles_.erase(id);
    }
    closed_cv_.notify_all();
    if (handlers_.on_close) handlers_.on_close(id);
  }

  void message(Handle h, const Server::message_ptr& m) {
    ClientId id = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto it = ids_.find(h);
      if (it == ids_.end()) return;
      id = it->second;
    }
    const std::string& payload = m->get_payload();
    if (m->get_opcode() == websocketpp::frame::opcode::text) {
      if (handlers_.on_text) handlers_.on_text(id, payload);
    } else if (handlers_.on_binary) {
      handlers_.on_binary(id, reinterpret_cast<const uint8_t*>(payload.data()), payload.size());
    }
  }

  void http(Handle h) {
    auto con = server_.get_con_from_hdl(h);
    const std::string file = resolve_static_path(options_.web_root, con->get_resource());
    if (file.empty()) {
      con->set_status(websocketpp::http::status_code::not_found);
      con->append_header("Content-Type", "text/plain; charset=utf-8");
      con->set_body("not found: " + con->get_resource() + "\n");
      return;
    }
    std::ifstream in(file, std::ios::binary);
    std::ostringstream body;
    body << in.rdbuf();
    con->set_status(websocketpp::http::status_code::ok);
    con->append_header("Content-Type", content_type_of(file));
    con->append_header("Cache-Control", "no-cache");
    con->set_body(body.str());
  }

  WebServerOptions options_;
  WebServerHandlers handlers_;
  Server server_;
  uint16_t port_{0};
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable closed_cv_;
  ClientId next_id_{1};
  std::map<ClientId, Handle> handles_;
  std::map<Handle, ClientId, std::owner_less<Handle>> ids_;
};

WebServer::WebServer(WebServerOptions options, WebServerHandlers handlers)
    : impl_(std::make_unique<Impl>(std::move(options), std::move(handlers))) {}

WebServer::~WebServer() = default;

void WebServer::start() { impl_->start(); }

uint16_t WebServer::port() const { return impl_->port(); }

void WebServer::send_text(ClientId client, const std::string& text) {
  impl_->send_text(client, text);
}

bool WebServer::send_binary(ClientId client, const uint8_t* data, std::size_t size) {
  return impl_->send_binary(client, data, size);
}

}  // namespace veer_bridge
