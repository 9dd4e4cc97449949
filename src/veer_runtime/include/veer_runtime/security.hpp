// DDS Security the way ROS 2 (SROS2) does it: the environment variables rcl reads, the keystore
// layout of `ros2 security`, the Fast DDS participant properties rmw_fastrtps sets, and the
// making of a keystore (CAs, enclaves, signed governance and permissions) with OpenSSL.
// See docs/security.md.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace veer::security {

enum class Strategy { Permissive, Enforce };

/// What rcl reads: ROS_SECURITY_ENABLE ("true" exactly enables), ROS_SECURITY_STRATEGY
/// ("Enforce" exactly enforces, anything else is Permissive), ROS_SECURITY_KEYSTORE,
/// ROS_SECURITY_ENCLAVE_OVERRIDE.
struct SecurityOptions {
  bool enabled{false};
  Strategy strategy{Strategy::Permissive};
  std::string keystore;
  std::string enclave_override;
  static SecurityOptions from_environment();
};

/// The six files rmw_dds_common looks for in an enclave directory, in its order of the names
/// used in messages (the optional crl.pem is not listed).
const std::vector<std::string>& required_enclave_files();

/// rcl's exact-match lookup: KEYSTORE/enclaves for "/", KEYSTORE/enclaves/a/b for "/a/b".
std::string enclave_directory(const std::string& keystore, const std::string& enclave);

/// A valid enclave name is a ROS namespace: "/" or "/a/b" with [A-Za-z0-9_] tokens not
/// starting with a digit.
bool is_valid_enclave_name(const std::string& enclave);

/// The outcome of resolving security for a participant of `enclave`.
struct ParticipantSecurity {
  /// True when the properties below are to be set on the participant.
  bool secured{false};
  /// The enclave whose credentials are used (the override when set): what USER_DATA names.
  std::string enclave{"/"};
  /// Fast DDS PropertyPolicy entries, as rmw_fastrtps sets them (file:// URIs).
  std::vector<std::pair<std::string, std::string>> properties;
  /// A warning to print (Permissive fallback to an unsecured participant), empty otherwise.
  std::string warning;
};

/// Resolves the keystore as rcl + rmw_fastrtps do. Throws veer::Error with a message naming the
/// missing directory or file when Enforce cannot be honoured; in Permissive mode the same
/// condition gives an unsecured result with `warning` set.
ParticipantSecurity resolve(const std::string& enclave, const SecurityOptions& options);

// ---- making a keystore (the `openssl` command) ----

/// The governance document SROS2 writes for `domain_id`: no unauthenticated participants,
/// join access control, everything (discovery, liveliness, RTPS, data, metadata) ENCRYPT.
std::string governance_xml(int domain_id);

/// The permissions document of `enclave` from a policy (SROS2's policy.xml format, subset in
/// docs/security.md). Throws veer::Error when the policy is malformed or has no such enclave.
/// Dates are "YYYY-MM-DDThh:mm:ss" (UTC).
std::string permissions_xml(const std::string& policy_xml, const std::string& enclave,
                            int domain_id, const std::string& not_before,
                            const std::string& not_after);

/// The wildcard policy `ros2 security create_enclave` uses for a new enclave.
std::string default_policy_xml(const std::string& enclave);

/// ROS_DOMAIN_ID as SROS2 reads it for the governance and permissions ("0" when unset).
int keystore_domain_id();

/// `veer security create-keystore DIR`: identity and permissions CAs (self-signed, P-256),
/// enclaves/governance.xml signed to enclaves/governance.p7s. Keeps existing CAs.
void create_keystore(const std::string& dir, int domain_id);
/// `veer security create-enclave DIR /veer/NAME`: key, certificate (CN=enclave) from the
/// identity CA, the CA certificates and the governance linked in, wildcard permissions.
void create_enclave(const std::string& dir, const std::string& enclave, int domain_id);
/// `veer security create-permission DIR /veer/NAME POLICY.xml`: the enclave's permissions
/// from a policy, signed by the permissions CA.
void create_permission(const std::string& dir, const std::string& enclave,
                       const std::string& policy_file, int domain_id);

}  // namespace veer::security
