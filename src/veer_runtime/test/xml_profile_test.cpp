// FASTRTPS_DEFAULT_PROFILES_FILE: a user's Fast DDS XML profile decides the transports (here:
// UDPv4 only, shared memory off, as a user on a host with another Fast DDS would write it),
// and a file that does not load is an error naming it.
#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "veer_runtime/context.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/testing.hpp"

namespace veer {
namespace {

namespace dds = eprosima::fastdds::dds;

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

class XmlProfile : public ::testing::Test {
 protected:
  // The profile becomes the factory's default for the whole process: put it back.
  void TearDown() override {
    dds::DomainParticipantFactory::get_instance()->set_default_participant_qos(
        dds::PARTICIPANT_QOS_DEFAULT);
  }
};

// The factory reads the environment's file once, when it is made: a fresh process (a
// "threadsafe" death test re-runs this binary) with the variable set from the start.
int run_with_profile(const std::string& path) {
  ::setenv("FASTRTPS_DEFAULT_PROFILES_FILE", path.c_str(), 1);
  testing::DomainLease lease;
  const auto ctx = Context::create(ContextOptions::from_environment());
  const auto& transport = ctx->participant()->get_qos().transport();
  if (transport.use_builtin_transports) return 2;  // builtin shared memory still there
  if (transport.user_transports.size() != 1) return 3;
  const auto udp = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(
      transport.user_transports[0]);
  if (udp == nullptr) return 4;
  if (udp->maxMessageSize != 32000u) return 5;  // the profile's own value, not Veer's
  return 0;
}

TEST_F(XmlProfile, ItsTransportsAreTheOnesUsed) {
  const std::string xml = R"(<?xml version="1.0" encoding="UTF-8" ?>
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>udp_only</transport_id>
      <type>UDPv4</type>
      <maxMessageSize>32000</maxMessageSize>
    </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="no_shared_memory" is_default_profile="true">
    <rtps>
      <userTransports><transport_id>udp_only</transport_id></userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>
</profiles>
)";
  const std::string path = write_file("veer_udp_only_profile.xml", xml);
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(std::exit(run_with_profile(path)), ::testing::ExitedWithCode(0), "");
}

TEST_F(XmlProfile, AFileThatDoesNotLoadIsNamed) {
  testing::DomainLease lease;
  ContextOptions o = ContextOptions::from_environment();
  o.profiles_file = write_file("veer_broken_profile.xml", "<profiles><participant");
  try {
    Context::create(o);
    FAIL() << "created a participant";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("FASTRTPS_DEFAULT_PROFILES_FILE"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("veer_broken_profile.xml"), std::string::npos);
  }
  o.profiles_file = ::testing::TempDir() + "no_such_profile.xml";
  EXPECT_THROW(Context::create(o), Error);
}

}  // namespace
}  // namespace veer
