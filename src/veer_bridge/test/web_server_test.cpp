// The socket side on a real port: the subprotocol is required, frames reach the core and its
// answers reach the client, a frame over the server's limit closes only its own connection,
// and HTTP serves the web root's files and nothing outside it.
#include <gtest/gtest.h>

#ifndef ASIO_STANDALONE
#define ASIO_STANDALONE
#endif
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>
#include <websocketpp/client.hpp>
#include <websocketpp/config/asio_no_tls_client.hpp>

#include "veer_bridge/web_server.hpp"

namespace veer_bridge {
namespace {

using nlohmann::json;
using WsClient = websocketpp::client<websocketpp::config::asio_client>;
namespace fs = std::filesystem;

struct NoBackend : Backend {
  void start_channel(const Channel&) override {}
  void stop_channel(uint32_t) override {}
  void client_advertise(ClientId, const ClientChannel&) override {}
  void client_unadvertise(ClientId, uint32_t) override {}
  void client_publish(ClientId, uint32_t, const uint8_t*, std::size_t) override {}
  void get_parameters(ClientId, const GetParametersRequest&) override {}
  void set_parameters(ClientId, const SetParametersRequest&) override {}
};

// Relays the core's frames to the server created after it.
struct Relay : Transport {
  Transport* target{nullptr};
  void send_text(ClientId c, const std::string& t) override { target->send_text(c, t); }
  bool send_binary(ClientId c, const uint8_t* d, std::size_t n) override {
    return target->send_binary(c, d, n);
  }
};

class TestClient {
 public:
  TestClient(uint16_t port, bool offer_subprotocol = true) {
    client_.clear_access_channels(websocketpp::log::alevel::all);
    client_.clear_error_channels(websocketpp::log::elevel::all);
    client_.init_asio();
    client_.set_open_handler(
        [this](websocketpp::connection_hdl) { set([this] { open_ = true; }); });
    client_.set_fail_handler(
        [this](websocketpp::connection_hdl) { set([this] { failed_ = true; }); });
    client_.set_close_handler(
        [this](websocketpp::connection_hdl) { set([this] { closed_ = true; }); });
    client_.set_message_handler([this](websocketpp::connection_hdl, WsClient::message_ptr m) {
      set([&] {
        if (m->get_opcode() == websocketpp::frame::opcode::text) {
          texts_.push_back(json::parse(m->get_payload()));
        } else {
          binaries_.push_back(m->get_payload());
        }
      });
    });
    websocketpp::lib::error_code ec;
    auto con = client_.get_connection("ws://127.0.0.1:" + std::to_string(port) + "/", ec);
    if (ec) throw std::runtime_error(ec.message());
    if (offer_subprotocol) con->add_subprotocol(kSubprotocol);
    handle_ = con->get_handle();
    client_.connect(con);
    thread_ = std::thread([this] { client_.run(); });
  }
  ~TestClient() {
    client_.stop();
    thread_.join();
  }
  bool wait(const std::function<bool()>& pred) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, std::chrono::seconds(20), pred);
  }
  bool wait_open() {
    return wait([this] { return open_ || failed_; }) && open_;
  }
  bool wait_failed() {
    return wait([this] { return failed_ || open_; }) && failed_;
  }
  bool wait_closed() {
    return wait([this] { return closed_; });
  }
  bool wait_texts(std::size_t n) {
    return wait([&] { return texts_.size() >= n; });
  }
  void send_text(const std::string& text) {
    client_.send(handle_, text, websocketpp::frame::opcode::text);
  }
  void send_binary(const std::string& bytes) {
    client_.send(handle_, bytes, websocketpp::frame::opcode::binary);
  }
  std::vector<json> texts() {
    std::lock_guard<std::mutex> lock(mutex_);
    return texts_;
  }
  // The subprotocol the server chose (its handshake answer).
  std::string subprotocol() {
    return client_.get_con_from_hdl(handle_)->get_response_header("Sec-WebSocket-Protocol");
  }

 private:
  void set(const std::function<void()>& f) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      f();
    }
    cv_.notify_all();
  }
  WsClient client_;
  websocketpp::connection_hdl handle_;
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool open_{false}, failed_{false}, closed_{false};
  std::vector<json> texts_;
  std::vector<std::string> binaries_;
};

std::string http_get(uint16_t port, const std::string& path) {
  asio::io_context io;
  asio::ip::tcp::socket socket(io);
  socket.connect({asio::ip::make_address("127.0.0.1"), port});
  const std::string request =
      "GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n";
  asio::write(socket, asio::buffer(request));
  std::string response;
  asio::error_code ec;
  char buf[4096];
  for (;;) {
    const std::size_t n = socket.read_some(asio::buffer(buf), ec);
    response.append(buf, n);
    if (ec) break;
  }
  return response;
}

struct ServerTest : ::testing::Test {
  ServerTest() {
    root = fs::temp_directory_path() / ("veer_bridge_web_" + std::to_string(::getpid()));
    fs::create_directories(root / "js");
    std::ofstream(root / "index.html") << "<html>veer</html>";
    std::ofstream(root / "js" / "app.js") << "console.log(1);";
    CoreOptions core_options;
    core_options.max_message_size = 1000;
    core = std::make_unique<BridgeCore>(relay, backend, core_options);
    WebServerOptions o;
    o.port = 0;
    o.web_root = root.string();
    o.max_frame_size = 4000;
    WebServerHandlers h;
    h.on_open = [this](ClientId c) { core->on_open(c); };
    h.on_close = [this](ClientId c) { core->on_close(c); };
    h.on_text = [this](ClientId c, const std::string& t) { core->on_text(c, t); };
    h.on_binary = [this](ClientId c, const uint8_t* d, std::size_t n) { core->on_binary(c, d, n); };
    server = std::make_unique<WebServer>(o, h);
    relay.target = server.get();
    server->start();
  }
  ~ServerTest() override {
    server.reset();
    fs::remove_all(root);
  }
  fs::path root;
  NoBackend backend;
  Relay relay;
  std::unique_ptr<BridgeCore> core;
  std::unique_ptr<WebServer> server;
};

TEST_F(ServerTest, AClientWithTheSubprotocolGetsServerInfo) {
  ASSERT_NE(server->port(), 0);
  TestClient client(server->port());
  ASSERT_TRUE(client.wait_open());
  EXPECT_EQ(client.subprotocol(), kSubprotocol);
  ASSERT_TRUE(client.wait_texts(1));
  EXPECT_EQ(client.texts()[0]["op"], "serverInfo");
}

TEST_F(ServerTest, AClientWithoutTheSubprotocolIsRefused) {
  TestClient client(server->port(), false);
  EXPECT_TRUE(client.wait_failed());
}

TEST_F(ServerTest, ErrorsGoToTheirClientAndAnOversizedFrameClosesOnlyItsConnection) {
  TestClient bad(server->port());
  TestClient good(server->port());
  ASSERT_TRUE(bad.wait_open());
  ASSERT_TRUE(good.wait_open());
  bad.send_text("{oops");
  bad.send_binary(std::string("\x01\x02", 2));
  bad.send_text(std::string(2000, ' '));  // over the core's limit: a status
  ASSERT_TRUE(bad.wait_texts(4));
  const auto texts = bad.texts();
  EXPECT_NE(texts[1]["message"].get<std::string>().find("malformed JSON"), std::string::npos);
  EXPECT_EQ(texts[2]["level"], 2);
  EXPECT_NE(texts[3]["message"].get<std::string>().find("over the limit"), std::string::npos);
  bad.send_text(std::string(5000, ' '));  // over the server's frame limit: closed
  EXPECT_TRUE(bad.wait_closed());
  good.send_text(R"({"op":"unsubscribe","subscriptionIds":[1]})");
  ASSERT_TRUE(good.wait_texts(2));
  EXPECT_EQ(good.texts()[1]["message"], "unsubscribe: unknown subscription id 1");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (core->client_count() != 1 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(core->client_count(), 1u);
}

TEST_F(ServerTest, HttpServesTheWebRootOnly) {
  const std::string index = http_get(server->port(), "/");
  EXPECT_NE(index.find("200 OK"), std::string::npos) << index;
  EXPECT_NE(index.find("text/html"), std::string::npos);
  EXPECT_NE(index.find("<html>veer</html>"), std::string::npos);
  const std::string js = http_get(server->port(), "/js/app.js?v=1");
  EXPECT_NE(js.find("text/javascript"), std::string::npos);
  EXPECT_NE(http_get(server->port(), "/missing.html").find("404"), std::string::npos);
  EXPECT_NE(http_get(server->port(), "/../etc/passwd").find("404"), std::string::npos);
  EXPECT_NE(http_get(server->port(), "/js").find("404"), std::string::npos);
}

TEST(StaticFiles, PathsAndTypes) {
  EXPECT_EQ(content_type_of("a/b.js"), "text/javascript; charset=utf-8");
  EXPECT_EQ(content_type_of("x.bin"), "application/octet-stream");
  EXPECT_EQ(resolve_static_path("", "/"), "");
  EXPECT_EQ(resolve_static_path("/tmp", "no-slash"), "");
  EXPECT_EQ(resolve_static_path("/tmp", "/a/../../etc/passwd"), "");
}

TEST(WebServerStart, AnAddressInUseIsNamed) {
  NoBackend backend;
  Relay relay;
  BridgeCore core(relay, backend, CoreOptions{});
  WebServerOptions o;
  o.port = 0;
  WebServer first(o, {});
  o.port = first.port();
  try {
    WebServer second(o, {});
    FAIL() << "second server on port " << o.port;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(o.port)), std::string::npos)
        << e.what();
  }
  o.address = "not-an-address";
  EXPECT_THROW(WebServer(o, {}), std::runtime_error);
}

}  // namespace
}  // namespace veer_bridge
