// veer security: make an SROS2 keystore (as `ros2 security` does) with OpenSSL.
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "veer_runtime/security.hpp"

namespace veer::cli {

void add_security_commands(CLI::App& root, int& rc) {
  auto* sec = root.add_subcommand(
      "security",
      "Make an SROS2 keystore (as ros2 security does): CAs, enclaves, signed permissions.\n"
      "Use it with ROS_SECURITY_KEYSTORE, ROS_SECURITY_ENABLE=true, ROS_SECURITY_STRATEGY and\n"
      "ROS_SECURITY_ENCLAVE_OVERRIDE (docs/security.md). The governance and permissions are\n"
      "for the domain ROS_DOMAIN_ID (0 when unset), as SROS2's.");
  sec->require_subcommand(1);

  static std::string dir, enclave, policy;
  auto* ks = sec->add_subcommand(
      "create-keystore", "Create the identity and permissions CAs and the signed governance.");
  ks->add_option("DIR", dir, "Keystore directory (created when missing).")->required();
  ks->callback([&] {
    security::create_keystore(dir, security::keystore_domain_id());
    std::cout << "keystore " << dir << " (identity CA, permissions CA, governance.p7s)\n";
    rc = 0;
  });

  auto* en = sec->add_subcommand(
      "create-enclave", "Create an enclave: key, certificate, wildcard permissions.");
  en->add_option("DIR", dir, "Keystore directory.")->required();
  en->add_option("ENCLAVE", enclave, "Enclave name, e.g. /veer/talker.")->required();
  en->callback([&] {
    security::create_enclave(dir, enclave, security::keystore_domain_id());
    std::cout << "enclave " << enclave << " in "
              << security::enclave_directory(dir, enclave) << "\n";
    rc = 0;
  });

  auto* pe = sec->add_subcommand(
      "create-permission", "Replace an enclave's permissions by those of an SROS2 policy file.");
  pe->add_option("DIR", dir, "Keystore directory.")->required();
  pe->add_option("ENCLAVE", enclave, "Enclave name, e.g. /veer/teleop.")->required();
  pe->add_option("POLICY", policy, "Policy XML (SROS2's policy format).")
      ->required()
      ->check(CLI::ExistingFile);
  pe->callback([&] {
    security::create_permission(dir, enclave, policy, security::keystore_domain_id());
    std::cout << "permissions of " << enclave << " from " << policy << "\n";
    rc = 0;
  });
}

}  // namespace veer::cli
