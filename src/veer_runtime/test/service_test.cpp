// Services in the rmw_fastrtps form and the ROS 2 parameter services of a node.
#include <gtest/gtest.h>

#include <rcl_interfaces/srv/describe_parameters.hpp>
#include <rcl_interfaces/srv/get_parameters.hpp>
#include <rcl_interfaces/srv/list_parameters.hpp>
#include <rcl_interfaces/srv/set_parameters.hpp>
#include <thread>

#include "veer_runtime/node.hpp"
#include "veer_runtime/parameter_service.hpp"
#include "veer_runtime/testing.hpp"

namespace veer {
namespace {

namespace srv = rcl_interfaces::srv;

}  // namespace

TEST(Service, RequestAndReplyAcrossParticipants) {
  testing::DomainLease domain;
  auto server_ctx = Context::create();
  auto client_ctx = Context::create();
  Node server(server_ctx, testing::node_options("server", false)),
      client_node(client_ctx, testing::node_options("client", false));
  auto service = server.create_service<srv::GetParameterTypes>(
      "types", [](const srv::GetParameterTypes_Request& req, srv::GetParameterTypes_Response& r) {
        for (std::size_t i = 0; i < req.names().size(); ++i) r.types().push_back(uint8_t(i + 1));
      });
  testing::Spinner spin(*server_ctx);
  auto client = client_node.create_client<srv::GetParameterTypes>("/types");
  ASSERT_TRUE(client->wait_for_service(std::chrono::seconds(20)));
  for (int round = 0; round < 3; ++round) {
    srv::GetParameterTypes_Request req;
    req.names({"a", "b", "c"});
    const auto resp = client->call(req, std::chrono::seconds(20));
    ASSERT_EQ(resp.types().size(), 3u);
    EXPECT_EQ(resp.types()[2], 3);
  }
}

TEST(Service, MissingServerTimesOutWithItsName) {
  testing::DomainLease domain;
  auto ctx = Context::create();
  Node n(ctx, testing::node_options("n", false));
  auto client = n.create_client<srv::GetParameterTypes>("/nobody");
  try {
    client->call(srv::GetParameterTypes_Request(), std::chrono::milliseconds(200));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nobody"), std::string::npos);
  }
}

TEST(ParameterService, ListGetSetDescribeAsRos2Param) {
  testing::DomainLease domain;
  auto node_ctx = Context::create();
  auto cli_ctx = Context::create();
  Node node(node_ctx, testing::node_options("talker", true));
  node.parameters().declare<double>("rate_hz", 10.0, "rate", FloatingPointRange{0.1, 100.0});
  node.parameters().declare<std::string>("message", "hello", "text");
  testing::Spinner spin(*node_ctx);
  Node cli(cli_ctx, testing::node_options("cli", false));

  auto list = cli.create_client<srv::ListParameters>("/talker/list_parameters");
  ASSERT_TRUE(list->wait_for_service(std::chrono::seconds(20)));
  auto names = list->call(srv::ListParameters_Request(), std::chrono::seconds(20)).result().names();
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"message", "rate_hz", "use_sim_time"}));

  auto set = cli.create_client<srv::SetParameters>("/talker/set_parameters");
  ASSERT_TRUE(set->wait_for_service(std::chrono::seconds(20)));
  srv::SetParameters_Request sreq;
  rcl_interfaces::msg::Parameter p;
  p.name("rate_hz");
  p.value(to_msg(ParameterValue(20.0)));
  sreq.parameters().push_back(p);
  auto sresp = set->call(sreq, std::chrono::seconds(20));
  ASSERT_EQ(sresp.results().size(), 1u);
  EXPECT_TRUE(sresp.results()[0].successful()) << sresp.results()[0].reason();

  // Out of range: refused with the reason, value unchanged.
  sreq.parameters()[0].value(to_msg(ParameterValue(1000.0)));
  sresp = set->call(sreq, std::chrono::seconds(20));
  EXPECT_FALSE(sresp.results()[0].successful());
  EXPECT_FALSE(sresp.results()[0].reason().empty());

  auto get = cli.create_client<srv::GetParameters>("/talker/get_parameters");
  ASSERT_TRUE(get->wait_for_service(std::chrono::seconds(20)));
  srv::GetParameters_Request greq;
  greq.names({"rate_hz", "nonexistent"});
  const auto gresp = get->call(greq, std::chrono::seconds(20));
  ASSERT_EQ(gresp.values().size(), 2u);
  EXPECT_DOUBLE_EQ(from_msg(gresp.values()[0]).as_double(), 20.0);
  EXPECT_EQ(gresp.values()[1].type(), 0);

  auto describe = cli.create_client<srv::DescribeParameters>("/talker/describe_parameters");
  ASSERT_TRUE(describe->wait_for_service(std::chrono::seconds(20)));
  srv::DescribeParameters_Request dreq;
  dreq.names({"rate_hz"});
  const auto dresp = describe->call(dreq, std::chrono::seconds(20));
  ASSERT_EQ(dresp.descriptors().size(), 1u);
  EXPECT_EQ(dresp.descriptors()[0].type(), 3);
  ASSERT_EQ(dresp.descriptors()[0].floating_point_range().size(), 1u);
  EXPECT_DOUBLE_EQ(dresp.descriptors()[0].floating_point_range()[0].to_value(), 100.0);
}

}  // namespace veer
