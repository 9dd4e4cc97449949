// DDS Security the ROS 2 way: rcl's lookup, rmw_fastrtps's properties, SROS2's permissions.
#include "veer_runtime/security.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <filesystem>
#include <fstream>
#include <map>

#include "veer_runtime/context.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/testing.hpp"

namespace veer::security {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "veer-security-test-XXXXXX").string();
    path = ::mkdtemp(tmpl.data());
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

void touch(const fs::path& p) { std::ofstream(p) << "x"; }

std::map<std::string, std::string> as_map(const ParticipantSecurity& s) {
  return {s.properties.begin(), s.properties.end()};
}

TEST(Security, DisabledUnlessExactlyTrue) {
  ::setenv("ROS_SECURITY_ENABLE", "1", 1);
  ::setenv("ROS_SECURITY_STRATEGY", "enforce", 1);
  auto o = SecurityOptions::from_environment();
  EXPECT_FALSE(o.enabled);                          // rcl: strcmp(..., "true")
  EXPECT_EQ(o.strategy, Strategy::Permissive);      // rcl: strcmp(..., "Enforce")
  ::setenv("ROS_SECURITY_ENABLE", "true", 1);
  ::setenv("ROS_SECURITY_STRATEGY", "Enforce", 1);
  o = SecurityOptions::from_environment();
  EXPECT_TRUE(o.enabled);
  EXPECT_EQ(o.strategy, Strategy::Enforce);
  ::unsetenv("ROS_SECURITY_ENABLE");
  ::unsetenv("ROS_SECURITY_STRATEGY");
  const auto r = resolve("/", SecurityOptions{});
  EXPECT_FALSE(r.secured);
  EXPECT_TRUE(r.warning.empty());
}

TEST(Security, EnclaveDirectoryAsRcl) {
  EXPECT_EQ(enclave_directory("/ks", "/"), "/ks/enclaves");
  EXPECT_EQ(enclave_directory("/ks", "/veer/talker"), "/ks/enclaves/veer/talker");
  EXPECT_TRUE(is_valid_enclave_name("/"));
  EXPECT_TRUE(is_valid_enclave_name("/veer/talker_1"));
  for (const char* bad : {"", "veer", "/veer/", "//veer", "/veer/1talker", "/ve-er", "/a b"}) {
    EXPECT_FALSE(is_valid_enclave_name(bad)) << bad;
  }
}

TEST(Security, EnforceNamesWhatIsMissingPermissiveWarns) {
  TempDir tmp;
  SecurityOptions o;
  o.enabled = true;
  o.strategy = Strategy::Enforce;
  o.keystore = tmp.path.string();
  // No enclave directory.
  try {
    resolve("/veer/a", o);
    FAIL() << "no throw";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find((tmp.path / "enclaves/veer/a").string()),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("Enforce"), std::string::npos);
  }
  // An incomplete one: every missing file is named, the present ones are not.
  const fs::path dir = tmp.path / "enclaves" / "veer" / "a";
  fs::create_directories(dir);
  for (const auto& f : required_enclave_files()) {
    if (f != "key.pem" && f != "permissions.p7s") touch(dir / f);
  }
  try {
    resolve("/veer/a", o);
    FAIL() << "no throw";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find((dir / "key.pem").string()), std::string::npos) << m;
    EXPECT_NE(m.find((dir / "permissions.p7s").string()), std::string::npos) << m;
    EXPECT_EQ(m.find("cert.pem,"), std::string::npos) << m;
  }
  o.strategy = Strategy::Permissive;
  const auto p = resolve("/veer/a", o);
  EXPECT_FALSE(p.secured);
  EXPECT_TRUE(p.properties.empty());
  EXPECT_NE(p.warning.find("WITHOUT security"), std::string::npos) << p.warning;
  o.keystore.clear();
  o.strategy = Strategy::Enforce;
  EXPECT_THROW(resolve("/", o), Error);
}

TEST(Security, PropertiesAsRmwFastrtps) {
  TempDir tmp;
  const fs::path dir = tmp.path / "enclaves" / "veer" / "b";
  fs::create_directories(dir);
  for (const auto& f : required_enclave_files()) touch(dir / f);
  SecurityOptions o;
  o.enabled = true;
  o.strategy = Strategy::Enforce;
  o.keystore = tmp.path.string();
  o.enclave_override = "/veer/b";
  const auto r = resolve("/", o);  // the override wins over the process's enclave
  ASSERT_TRUE(r.secured);
  EXPECT_EQ(r.enclave, "/veer/b");
  const auto m = as_map(r);
  EXPECT_EQ(m.size(), 9u);
  EXPECT_EQ(m.at("dds.sec.auth.plugin"), "builtin.PKI-DH");
  EXPECT_EQ(m.at("dds.sec.crypto.plugin"), "builtin.AES-GCM-GMAC");
  EXPECT_EQ(m.at("dds.sec.access.plugin"), "builtin.Access-Permissions");
  const std::string uri = "file://" + dir.string() + "/";
  EXPECT_EQ(m.at("dds.sec.auth.builtin.PKI-DH.identity_ca"), uri + "identity_ca.cert.pem");
  EXPECT_EQ(m.at("dds.sec.auth.builtin.PKI-DH.identity_certificate"), uri + "cert.pem");
  EXPECT_EQ(m.at("dds.sec.auth.builtin.PKI-DH.private_key"), uri + "key.pem");
  EXPECT_EQ(m.at("dds.sec.access.builtin.Access-Permissions.permissions_ca"),
            uri + "permissions_ca.cert.pem");
  EXPECT_EQ(m.at("dds.sec.access.builtin.Access-Permissions.governance"),
            uri + "governance.p7s");
  EXPECT_EQ(m.at("dds.sec.access.builtin.Access-Permissions.permissions"),
            uri + "permissions.p7s");
  touch(dir / "crl.pem");
  EXPECT_EQ(as_map(resolve("/", o)).at("dds.sec.auth.builtin.PKI-DH.identity_crl"),
            uri + "crl.pem");
}

TEST(Security, PermissionsFromPolicyAsSros2) {
  const std::string policy = R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- a comment -->
<policy version="0.2.0">
  <enclaves>
    <enclave path="/other"><profiles/></enclave>
    <enclave path="/veer/nav">
      <profiles>
        <profile ns="/robot1" node="nav">
          <topics publish="ALLOW"><topic>cmd_vel</topic><topic>/tf</topic></topics>
          <topics subscribe="ALLOW"><topic>~/status</topic></topics>
          <topics publish="DENY"><topic>/secret</topic></topics>
          <services reply="ALLOW"><service>~/get_parameters</service></services>
          <services request="ALLOW"><service>/map_server/load_map</service></services>
          <actions call="ALLOW"><action>navigate</action></actions>
        </profile>
      </profiles>
    </enclave>
  </enclaves>
</policy>
)";
  const std::string x = permissions_xml(policy, "/veer/nav", 42, "2026-01-01T00:00:00",
                                        "2036-01-01T00:00:00");
  auto has = [&](const std::string& s) { return x.find(s) != std::string::npos; };
  EXPECT_TRUE(has("<grant name=\"/veer/nav\">"));
  EXPECT_TRUE(has("<subject_name>CN=/veer/nav</subject_name>"));
  EXPECT_TRUE(has("<not_before>2026-01-01T00:00:00</not_before>"));
  EXPECT_TRUE(has("<id>42</id>"));
  EXPECT_TRUE(has("<topic>rt/robot1/cmd_vel</topic>"));
  EXPECT_TRUE(has("<topic>rt/tf</topic>"));
  EXPECT_TRUE(has("<topic>rt/robot1/nav/status</topic>"));
  EXPECT_TRUE(has("<topic>rr/robot1/nav/get_parametersReply</topic>"));
  EXPECT_TRUE(has("<topic>rq/robot1/nav/get_parametersRequest</topic>"));
  EXPECT_TRUE(has("<topic>rq/map_server/load_mapRequest</topic>"));
  EXPECT_TRUE(has("<topic>rr/map_server/load_mapReply</topic>"));
  EXPECT_TRUE(has("<topic>rq/robot1/navigate/_action/send_goalRequest</topic>"));
  EXPECT_TRUE(has("<topic>rt/robot1/navigate/_action/feedback</topic>"));
  EXPECT_TRUE(has("<topic>ros_discovery_info</topic>"));
  EXPECT_TRUE(has("<default>DENY</default>"));
  // The deny rule comes first (rules are evaluated in order) and holds /secret.
  const auto deny = x.find("<deny_rule>");
  const auto allow = x.find("<allow_rule>");
  ASSERT_NE(deny, std::string::npos);
  ASSERT_NE(allow, std::string::npos);
  EXPECT_LT(deny, allow);
  EXPECT_LT(x.find("rt/secret"), allow);
  // /cmd_vel at the root is not granted (only /robot1/cmd_vel).
  EXPECT_FALSE(has("<topic>rt/cmd_vel</topic>"));

  EXPECT_THROW(permissions_xml(policy, "/veer/none", 0, "a", "b"), Error);
  EXPECT_THROW(permissions_xml("<policy><enclaves>", "/veer/nav", 0, "a", "b"), Error);
  EXPECT_THROW(permissions_xml("<policy><enclaves><enclave path=\"/a\"><profiles><profile>"
                               "<topics publish=\"MAYBE\"><topic>x</topic></topics>"
                               "</profile></profiles></enclave></enclaves></policy>",
                               "/a", 0, "a", "b"),
               Error);
  // The wildcard default of create-enclave.
  const std::string d = permissions_xml(default_policy_xml("/e"), "/e", 0, "a", "b");
  EXPECT_NE(d.find("<topic>rt/*</topic>"), std::string::npos);
  EXPECT_NE(d.find("<topic>rq/*Request</topic>"), std::string::npos);
  EXPECT_NE(d.find("<topic>rr/*Reply</topic>"), std::string::npos);
}

std::string user_data_of(const Context& c) {
  const auto v = c.participant()->get_qos().user_data().data_vec();
  return std::string(v.begin(), v.end());
}

// A real keystore (made with the openssl command) accepted by Fast DDS's security plugins; the
// participant names its enclave in USER_DATA.
TEST(Security, SecuredContextNamesItsEnclave) {
  testing::DomainLease lease;
  TempDir tmp;
  const std::string ks = (tmp.path / "ks").string();
  create_keystore(ks, lease.id());
  create_enclave(ks, "/veer/gtest", lease.id());
  ::setenv("ROS_SECURITY_ENABLE", "true", 1);
  ::setenv("ROS_SECURITY_STRATEGY", "Enforce", 1);
  ::setenv("ROS_SECURITY_KEYSTORE", ks.c_str(), 1);
  ::setenv("ROS_SECURITY_ENCLAVE_OVERRIDE", "/veer/gtest", 1);
  {
    auto ctx = Context::create();
    ASSERT_TRUE(ctx->dds_enabled());
    EXPECT_EQ(user_data_of(*ctx), std::string("enclave=/veer/gtest;") + '\0');
    EXPECT_EQ(ctx->participant()->get_qos().name().to_string(), "/veer/gtest");
    bool has_auth = false;
    for (const auto& p : ctx->participant()->get_qos().properties().properties()) {
      if (p.name() == "dds.sec.auth.plugin" && p.value() == "builtin.PKI-DH") has_auth = true;
    }
    EXPECT_TRUE(has_auth);
  }
  // Permissions signed by a CA the enclave does not trust: Fast DDS refuses the participant.
  const std::string other = (tmp.path / "other").string();
  create_keystore(other, lease.id());
  fs::copy_file(fs::path(other) / "enclaves" / "governance.p7s",
                fs::path(ks) / "enclaves" / "governance.p7s",
                fs::copy_options::overwrite_existing);
  EXPECT_THROW(Context::create(), Error);
  ::unsetenv("ROS_SECURITY_ENABLE");
  ::unsetenv("ROS_SECURITY_STRATEGY");
  ::unsetenv("ROS_SECURITY_KEYSTORE");
  ::unsetenv("ROS_SECURITY_ENCLAVE_OVERRIDE");
  // Unsecured: rcl's default enclave.
  auto plain = Context::create();
  EXPECT_EQ(user_data_of(*plain), std::string("enclave=/;") + '\0');
}

}  // namespace
}  // namespace veer::security
