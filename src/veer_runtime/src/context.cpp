#include "veer_runtime/context.hpp"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include <cstdlib>
#include <cstring>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <iostream>

#include "veer_runtime/detail/guid.hpp"
#include "veer_runtime/detail/serialized_type.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/graph.hpp"
#include "veer_runtime/intra_process.hpp"
#include "veer_runtime/rosout.hpp"
#include "veer_runtime/security.hpp"

namespace veer {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

namespace {

std::string env_or_empty(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::string(v) : std::string();
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

}  // namespace

int ContextOptions::parse_domain_id(const std::string& text) {
  const std::string t = trim(text);
  if (t.empty()) return 0;
  for (char c : t) {
    if (c < '0' || c > '9') {
      throw Error("ROS_DOMAIN_ID '" + text + "' is not a non-negative integer");
    }
  }
  if (t.size() > 6 || std::stol(t) > 232) {
    throw Error("ROS_DOMAIN_ID '" + text +
                "' is out of range: DDS ports allow 0 to 232 (ROS recommends 0 to 101)");
  }
  return static_cast<int>(std::stol(t));
}

DiscoveryRange ContextOptions::parse_discovery_range(const std::string& text) {
  const std::string t = trim(text);
  if (t.empty() || t == "SUBNET") return DiscoveryRange::Subnet;
  if (t == "LOCALHOST") return DiscoveryRange::Localhost;
  if (t == "OFF") return DiscoveryRange::Off;
  if (t == "SYSTEM_DEFAULT") return DiscoveryRange::SystemDefault;
  // rcl treats an invalid value as LOCALHOST, with a warning.
  std::cerr << "[WARN] ROS_AUTOMATIC_DISCOVERY_RANGE '" << text
            << "' is not one of OFF, LOCALHOST, SUBNET, SYSTEM_DEFAULT: using LOCALHOST\n";
  return DiscoveryRange::Localhost;
}

ContextOptions ContextOptions::from_environment() {
  ContextOptions o;
  o.domain_id = parse_domain_id(env_or_empty("ROS_DOMAIN_ID"));
  o.discovery_range = parse_discovery_range(env_or_empty("ROS_AUTOMATIC_DISCOVERY_RANGE"));
  const std::string peers = env_or_empty("ROS_STATIC_PEERS");
  std::size_t start = 0;
  while (start <= peers.size() && !peers.empty()) {
    auto end = peers.find(';', start);
    if (end == std::string::npos) end = peers.size();
    const std::string p = trim(peers.substr(start, end - start));
    if (!p.empty()) o.static_peers.push_back(p);
    start = end + 1;
  }
  if (trim(env_or_empty("ROS_LOCALHOST_ONLY")) == "1") {
    std::cerr << "[WARN] ROS_LOCALHOST_ONLY is deprecated: use "
                 "ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST\n";
    o.discovery_range = DiscoveryRange::Localhost;
    o.static_peers.clear();
  }
  o.shared_memory = trim(env_or_empty("VEER_SHARED_MEMORY")) == "1";
  o.profiles_file = env_or_empty("FASTRTPS_DEFAULT_PROFILES_FILE");
  // Veer has no --ros-args --enclave: the enclave is rcl's default "/" unless
  // ROS_SECURITY_ENCLAVE_OVERRIDE names one (docs/security.md).
  const std::string enclave_override = trim(env_or_empty("ROS_SECURITY_ENCLAVE_OVERRIDE"));
  if (!enclave_override.empty()) o.enclave = enclave_override;
  return o;
}

void set_fastdds_intraprocess(bool enabled) {
  eprosima::fastrtps::LibrarySettingsAttributes settings =
      eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings();
  settings.intraprocess_delivery =
      enabled ? eprosima::fastrtps::INTRAPROCESS_FULL : eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(settings);
}

void configure_transports(const ContextOptions& options, dds::DomainParticipantQos& pqos) {
  pqos.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  auto& builtin = pqos.wire_protocol().builtin;
  const bool local_only = options.discovery_range == DiscoveryRange::Localhost ||
                          options.discovery_range == DiscoveryRange::Off;
  if (local_only) {
    udp->interfaceWhiteList.push_back("127.0.0.1");
    builtin.metatrafficMulticastLocatorList.clear();
    Locator_t meta;
    IPLocator::setIPv4(meta, 127, 0, 0, 1);
    builtin.metatrafficUnicastLocatorList.push_back(meta);
    Locator_t user;
    IPLocator::setIPv4(user, 127, 0, 0, 1);
    pqos.wire_protocol().default_unicast_locator_list.push_back(user);
  }
  if (options.discovery_range == DiscoveryRange::Localhost) {
    udp->maxInitialPeersRange = 32;
    Locator_t peer;
    IPLocator::setIPv4(peer, 127, 0, 0, 1);
    builtin.initialPeersList.push_back(peer);
  }
  for (const auto& p : options.static_peers) {
    Locator_t peer;
    if (!IPLocator::setIPv4(peer, p)) {
      throw Error("ROS_STATIC_PEERS entry '" + p + "' is not an IPv4 address");
    }
    udp->maxInitialPeersRange = 32;
    builtin.initialPeersList.push_back(peer);
  }
  pqos.transport().user_transports.push_back(udp);
  if (options.shared_memory) {
    pqos.transport().user_transports.push_back(
        std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
  }
}

std::shared_ptr<Context> Context::create(const ContextOptions& options) {
  std::shared_ptr<Context> ctx(new Context(options));
  if (options.dds_enabled) ctx->create_participant();
  return ctx;
}

Context::Context(const ContextOptions& options)
    : options_(options),
      time_source_(std::make_shared<TimeSource>()),
      intra_(std::make_unique<IntraProcess>()),
      graph_(std::make_unique<Graph>()),
      rosout_(std::make_unique<RosoutWriter>()) {
  time_source_->add_listener([this] { executor_.notify(); });
}

void Context::create_participant() {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  // A user's Fast DDS XML profile (FASTRTPS_DEFAULT_PROFILES_FILE, as rmw_fastrtps honours it):
  // the factory's default participant profile (transports, QoS) comes from it; a file Fast
  // DDS cannot load is an error naming it instead of a line in its log.
  // (Fast DDS 2.9 reads it only in load_profiles(), which create_participant() calls but
  // get_default_participant_qos() does not: without this the profile's transports were lost.)
  const auto ok = eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  if ((factory->load_profiles() != ok && !options_.profiles_file.empty()) ||
      (!options_.profiles_file.empty() && factory->load_XML_profiles_file(options_.profiles_file) != ok)) {
    throw Error("FASTRTPS_DEFAULT_PROFILES_FILE '" + options_.profiles_file +
                "' is not a Fast DDS XML profile file that can be loaded (see Fast DDS's log above)");
  }

  dds::DomainParticipantQos pqos = factory->get_default_participant_qos();
  // DDS Security as rcl + rmw_fastrtps: the keystore's enclave directory gives the PKI-DH,
  // Access-Permissions and AES-GCM-GMAC properties; Enforce without credentials throws.
  const auto security =
      security::resolve(options_.enclave, security::SecurityOptions::from_environment());
  if (!security.warning.empty()) std::cerr << "[WARN] " << security.warning << "\n";
  options_.enclave = security.enclave;
  for (const auto& [name, value] : security.properties) {
    pqos.properties().properties().emplace_back(name, value);
  }
  pqos.name(options_.enclave);
  const std::string enclave = "enclave=" + options_.enclave + ";";
  std::vector<eprosima::fastrtps::rtps::octet> user_data(enclave.begin(), enclave.end());
  user_data.push_back(0);  // rmw writes the trailing NUL
  pqos.user_data().setValue(user_data);

  if (options_.profiles_file.empty()) configure_transports(options_, pqos);

  participant_ = factory->create_participant(options_.domain_id, pqos, graph_->listener(),
                                             dds::StatusMask::none());
  if (participant_ == nullptr) {
    throw Error("cannot create the DDS participant on domain " +
                std::to_string(options_.domain_id) +
                (security.secured
                     ? " with the security enclave '" + options_.enclave +
                           "' (check that its permissions and governance are signed by the "
                           "keystore's permissions CA, valid now and for this domain)"
                     : std::string()) +
                " (see Fast DDS's log above)");
  }
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    throw Error("cannot create the DDS publisher/subscriber");
  }
  graph_->start(*this);
  rosout_->start(*this);
}

Context::~Context() {
  executor_.shutdown();
  rosout_->stop();
  graph_->stop();
  if (participant_ != nullptr) {
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    participant_ = nullptr;
  }
}

dds::Topic* Context::topic(const std::string& dds_topic, const std::string& dds_type,
                           uint32_t max_size_hint) {
  if (participant_ == nullptr) return nullptr;
  std::lock_guard<std::mutex> lock(topics_mutex_);
  auto it = topics_.find(dds_topic);
  if (it != topics_.end()) {
    if (it->second->get_type_name() != dds_type) {
      throw Error("topic '" + dds_topic + "' already has type '" + it->second->get_type_name() +
                  "' in this process, not '" + dds_type + "'");
    }
    return it->second;
  }
  if (registered_types_.count(dds_type) == 0) {
    dds::TypeSupport ts(new detail::SerializedType(dds_type, max_size_hint));
    if (ts.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw Error("cannot register DDS type '" + dds_type + "'");
    }
    registered_types_[dds_type] = max_size_hint;
  }
  dds::Topic* t = participant_->create_topic(dds_topic, dds_type, dds::TOPIC_QOS_DEFAULT);
  if (t == nullptr) throw Error("cannot create DDS topic '" + dds_topic + "'");
  topics_[dds_topic] = t;
  return t;
}

std::vector<uint8_t> Context::participant_gid() const {
  if (participant_ == nullptr) return std::vector<uint8_t>(16, 0);
  const Gid g = detail::to_gid(participant_->guid());
  return std::vector<uint8_t>(g.begin(), g.end());
}

bool Context::is_own_guid(const eprosima::fastrtps::rtps::GUID_t& guid) const {
  return participant_ != nullptr && guid.guidPrefix == participant_->guid().guidPrefix;
}

std::vector<uint8_t> endpoint_user_data(const std::string& type_hash) {
  if (type_hash.empty()) return {};
  const std::string s = "typehash=" + type_hash + ";";
  return std::vector<uint8_t>(s.begin(), s.end());
}

}  // namespace veer
