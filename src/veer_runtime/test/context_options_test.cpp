#include <gtest/gtest.h>

#include <cstdlib>

#include "veer_runtime/context.hpp"
#include "veer_runtime/error.hpp"

namespace veer {

TEST(ContextOptions, DomainIdFromEnvironment) {
  EXPECT_EQ(ContextOptions::parse_domain_id(""), 0);
  EXPECT_EQ(ContextOptions::parse_domain_id("42"), 42);
  EXPECT_EQ(ContextOptions::parse_domain_id(" 7 "), 7);
  EXPECT_EQ(ContextOptions::parse_domain_id("232"), 232);
  for (const char* bad : {"233", "1000", "-1", "abc", "1.5", "99999999999"}) {
    try {
      ContextOptions::parse_domain_id(bad);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("ROS_DOMAIN_ID"), std::string::npos);
    }
  }
}

TEST(ContextOptions, DiscoveryRangeAsRcl) {
  EXPECT_EQ(ContextOptions::parse_discovery_range(""), DiscoveryRange::Subnet);
  EXPECT_EQ(ContextOptions::parse_discovery_range("SUBNET"), DiscoveryRange::Subnet);
  EXPECT_EQ(ContextOptions::parse_discovery_range("LOCALHOST"), DiscoveryRange::Localhost);
  EXPECT_EQ(ContextOptions::parse_discovery_range("OFF"), DiscoveryRange::Off);
  EXPECT_EQ(ContextOptions::parse_discovery_range("SYSTEM_DEFAULT"), DiscoveryRange::SystemDefault);
  // rcl: an invalid value means LOCALHOST.
  EXPECT_EQ(ContextOptions::parse_discovery_range("bogus"), DiscoveryRange::Localhost);
}

TEST(ContextOptions, LocalhostOnlyAndStaticPeers) {
  ::setenv("ROS_STATIC_PEERS", "192.168.0.1; 10.0.0.2;", 1);
  ::setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "SUBNET", 1);
  ::unsetenv("ROS_LOCALHOST_ONLY");
  auto o = ContextOptions::from_environment();
  ASSERT_EQ(o.static_peers.size(), 2u);
  EXPECT_EQ(o.static_peers[1], "10.0.0.2");
  ::setenv("ROS_LOCALHOST_ONLY", "1", 1);
  o = ContextOptions::from_environment();
  EXPECT_EQ(o.discovery_range, DiscoveryRange::Localhost);
  EXPECT_TRUE(o.static_peers.empty());
  ::unsetenv("ROS_LOCALHOST_ONLY");
  ::unsetenv("ROS_STATIC_PEERS");
  ::setenv("ROS_DOMAIN_ID", "500", 1);
  EXPECT_THROW(ContextOptions::from_environment(), Error);
  ::unsetenv("ROS_DOMAIN_ID");
}

}  // namespace veer
