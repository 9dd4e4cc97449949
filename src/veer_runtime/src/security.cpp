// DDS Security as ROS 2 does it (SROS2): see veer_runtime/security.hpp and docs/security.md.
#include "veer_runtime/security.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "veer_runtime/error.hpp"

namespace veer::security {

namespace fs = std::filesystem;

namespace {

std::string env_or_empty(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::string(v) : std::string();
}

// ---------------------------------------------------------------- a small XML reader
// Enough for SROS2 policy files: elements, attributes, text, comments, the declaration.

struct XmlNode {
  std::string name;
  std::map<std::string, std::string> attrs;
  std::string text;
  std::vector<XmlNode> children;

  std::string attr(const std::string& key) const {
    auto it = attrs.find(key);
    return it == attrs.end() ? std::string() : it->second;
  }
};

class XmlReader {
 public:
  explicit XmlReader(const std::string& s) : s_(s) {}

  XmlNode parse_document() {
    skip_misc();
    if (!starts("<")) fail("no root element");
    XmlNode root = parse_element();
    skip_misc();
    if (pos_ != s_.size()) fail("content after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    std::size_t line = 1 + std::count(s_.begin(), s_.begin() + std::min(pos_, s_.size()), '\n');
    throw Error("policy XML: " + what + " (line " + std::to_string(line) + ")");
  }
  bool starts(const char* p) const { return s_.compare(pos_, std::strlen(p), p) == 0; }
  void skip_ws() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  void skip_until(const char* end) {
    const auto e = s_.find(end, pos_);
    if (e == std::string::npos) fail(std::string("missing '") + end + "'");
    pos_ = e + std::strlen(end);
  }
  // Whitespace, comments, processing instructions and DOCTYPE.
  void skip_misc() {
    for (;;) {
      skip_ws();
      if (starts("<!--")) {
        skip_until("-->");
      } else if (starts("<?")) {
        skip_until("?>");
      } else if (starts("<!DOCTYPE")) {
        skip_until(">");
      } else {
        return;
      }
    }
  }
  std::string parse_name() {
    const std::size_t b = pos_;
    while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) ||
                                s_[pos_] == '_' || s_[pos_] == ':' || s_[pos_] == '-' ||
                                s_[pos_] == '.')) {
      ++pos_;
    }
    if (b == pos_) fail("expected a name");
    return s_.substr(b, pos_ - b);
  }
  static std::string decode(const std::string& in) {
    std::string out;
    for (std::size_t i = 0; i < in.size(); ++i) {
      if (in[i] != '&') {
        out += in[i];
        continue;
      }
      const auto semi = in.find(';', i);
      const std::string ent = semi == std::string::npos ? "" : in.substr(i + 1, semi - i - 1);
      if (ent == "amp") out += '&';
      else if (ent == "lt") out += '<';
      else if (ent == "gt") out += '>';
      else if (ent == "quot") out += '"';
      else if (ent == "apos") out += '\'';
      else {
        out += '&';
        continue;
      }
      i = semi;
    }
    return out;
  }
  XmlNode parse_element() {
    ++pos_;  // '<'
    XmlNode n;
    n.name = parse_name();
    for (;;) {
      skip_ws();
      if (starts("/>")) {
        pos_ += 2;
        return n;
      }
      if (starts(">")) {
        ++pos_;
        break;
      }
      const std::string key = parse_name();
      skip_ws();
      if (!starts("=")) fail("expected '=' after attribute '" + key + "'");
      ++pos_;
      skip_ws();
      if (pos_ >= s_.size() || (s_[pos_] != '"' && s_[pos_] != '\'')) fail("expected a quote");
      const char q = s_[pos_++];
      const auto e = s_.find(q, pos_);
      if (e == std::string::npos) fail("unterminated attribute value");
      n.attrs[key] = decode(s_.substr(pos_, e - pos_));
      pos_ = e + 1;
    }
    for (;;) {
      if (pos_ >= s_.size()) fail("element <" + n.name + "> is not closed");
      if (starts("<!--")) {
        skip_until("-->");
      } else if (starts("<![CDATA[")) {
        pos_ += 9;
        const auto e = s_.find("]]>", pos_);
        if (e == std::string::npos) fail("unterminated CDATA");
        n.text += s_.substr(pos_, e - pos_);
        pos_ = e + 3;
      } else if (starts("</")) {
        pos_ += 2;
        const std::string close = parse_name();
        if (close != n.name) fail("</" + close + "> closes <" + n.name + ">");
        skip_ws();
        if (!starts(">")) fail("expected '>'");
        ++pos_;
        return n;
      } else if (starts("<")) {
        n.children.push_back(parse_element());
      } else {
        const auto e = s_.find('<', pos_);
        n.text += decode(s_.substr(pos_, e - pos_));
        pos_ = e == std::string::npos ? s_.size() : e;
      }
    }
  }

  const std::string& s_;
  std::size_t pos_{0};
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// ---------------------------------------------------------------- files and openssl

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw Error("cannot read '" + p.string() + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  if (!out) throw Error("cannot write '" + p.string() + "'");
  out << text;
  if (!out.flush()) throw Error("cannot write '" + p.string() + "'");
}

/// Runs `openssl ARGS` (no shell); returns its stdout+stderr; throws with that output on failure.
std::string openssl(const std::vector<std::string>& args) {
  int pipefd[2];
  if (::pipe(pipefd) != 0) throw Error("cannot create a pipe for openssl");
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(pipefd[0]);
    ::close(pipefd[1]);
    throw Error("cannot fork openssl");
  }
  if (pid == 0) {
    ::dup2(pipefd[1], STDOUT_FILENO);
    ::dup2(pipefd[1], STDERR_FILENO);
    ::close(pipefd[0]);
    ::close(pipefd[1]);
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, STDIN_FILENO);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>("openssl"));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execvp("openssl", argv.data());
    const char msg[] = "cannot execute openssl (Debian package 'openssl')\n";
    (void)!::write(STDERR_FILENO, msg, sizeof msg - 1);
    ::_exit(127);
  }
  ::close(pipefd[1]);
  std::string out;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(pipefd[0], buf, sizeof buf);
    if (n > 0) {
      out.append(buf, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  ::close(pipefd[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string cmd = "openssl";
    for (const auto& a : args) cmd += " " + a;
    throw Error("'" + cmd + "' failed:\n" + out);
  }
  return out;
}

std::string random_serial() {
  std::random_device rd;
  std::ostringstream ss;
  ss << "0x" << std::hex << ((rd() & 0x7fffffffu) | 0x10000000u);
  for (int i = 0; i < 3; ++i) {
    ss.width(8);
    ss.fill('0');
    ss << rd();
  }
  return ss.str();
}

/// An OpenSSL config for `req` with the subject CN=`common_name` and the CA / leaf extensions.
fs::path write_req_config(const fs::path& dir, const std::string& common_name) {
  const fs::path p = dir / ".veer_openssl_req.cnf";
  std::string cn;
  for (char c : common_name) {  // the config's own escapes
    if (c == '\\' || c == '"' || c == '$' || c == '#') cn += '\\';
    cn += c;
  }
  write_file(p,
             "[ req ]\n"
             "distinguished_name = dn\n"
             "prompt = no\n"
             "[ dn ]\n"
             "CN = " + cn + "\n"
             "[ v3_ca ]\n"
             "basicConstraints = critical, CA:TRUE, pathlen:1\n"
             "subjectKeyIdentifier = hash\n"
             "authorityKeyIdentifier = keyid:always\n"
             "[ v3_leaf ]\n"
             "basicConstraints = CA:FALSE\n");
  return p;
}

void generate_key(const fs::path& key) {
  openssl({"genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:P-256", "-pkeyopt",
           "ec_param_enc:named_curve", "-out", key.string()});
  fs::permissions(key, fs::perms::owner_read | fs::perms::owner_write);
}

void create_ca(const fs::path& key, const fs::path& cert, const std::string& common_name) {
  generate_key(key);
  const fs::path cnf = write_req_config(key.parent_path(), common_name);
  try {
    openssl({"req", "-new", "-x509", "-config", cnf.string(), "-extensions", "v3_ca", "-key",
             key.string(), "-out", cert.string(), "-days", "3650", "-sha256", "-set_serial",
             random_serial()});
  } catch (...) {
    fs::remove(cnf);
    throw;
  }
  fs::remove(cnf);
}

/// S/MIME, detached, text/plain: what SROS2 writes (PKCS7_DETACHED | PKCS7_TEXT) and what Fast
/// DDS reads (SMIME_read_PKCS7, PKCS7_verify with PKCS7_TEXT).
void smime_sign(const fs::path& ca_cert, const fs::path& ca_key, const fs::path& in,
                const fs::path& out) {
  openssl({"smime", "-sign", "-text", "-md", "sha256", "-in", in.string(), "-out", out.string(),
           "-signer", ca_cert.string(), "-inkey", ca_key.string()});
}

/// "notBefore=Dec 13 15:14:04 2026 GMT" -> "2026-12-13T15:14:04".
std::string x509_date(const std::string& output, const std::string& key) {
  const auto p = output.find(key + "=");
  if (p == std::string::npos) throw Error("no " + key + " in:\n" + output);
  const auto e = output.find('\n', p);
  const std::string v = output.substr(p + key.size() + 1, e - p - key.size() - 1);
  std::tm tm{};
  std::istringstream in(v);
  in >> std::get_time(&tm, "%b %d %H:%M:%S %Y");
  if (in.fail()) throw Error("cannot read the date '" + v + "'");
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

void relative_symlink(const fs::path& target, const fs::path& link) {
  const fs::path rel = fs::relative(fs::absolute(target), fs::absolute(link.parent_path()));
  std::error_code ec;
  if (fs::is_symlink(link, ec) || fs::exists(link, ec)) fs::remove(link);
  fs::create_symlink(rel, link);
}

bool is_valid_keystore(const fs::path& dir) {
  return fs::is_regular_file(dir / "public" / "identity_ca.cert.pem") &&
         fs::is_regular_file(dir / "public" / "permissions_ca.cert.pem") &&
         fs::is_regular_file(dir / "private" / "identity_ca.key.pem") &&
         fs::is_regular_file(dir / "private" / "permissions_ca.key.pem") &&
         fs::is_regular_file(dir / "enclaves" / "governance.p7s");
}

fs::path enclave_path_checked(const std::string& dir, const std::string& enclave) {
  if (!is_valid_keystore(dir)) {
    throw Error("'" + dir + "' is not a keystore (no CAs or governance.p7s): run "
                "'veer security create-keystore " + dir + "' first");
  }
  if (!is_valid_enclave_name(enclave)) {
    throw Error("'" + enclave + "' is not a valid enclave name (a ROS namespace such as "
                "/veer/talker)");
  }
  return enclave_directory(dir, enclave);
}

void sign_permissions(const fs::path& keystore, const fs::path& key_dir) {
  smime_sign(keystore / "public" / "permissions_ca.cert.pem",
             keystore / "private" / "permissions_ca.key.pem", key_dir / "permissions.xml",
             key_dir / "permissions.p7s");
}

void write_permissions(const fs::path& keystore, const fs::path& key_dir,
                       const std::string& policy, const std::string& enclave, int domain_id) {
  const std::string dates = openssl({"x509", "-in", (key_dir / "cert.pem").string(), "-noout",
                                     "-startdate", "-enddate"});
  write_file(key_dir / "permissions.xml",
             permissions_xml(policy, enclave, domain_id, x509_date(dates, "notBefore"),
                             x509_date(dates, "notAfter")));
  sign_permissions(keystore, key_dir);
}

// ---------------------------------------------------------------- policy -> permissions

std::string delimit_namespace(const std::string& ns) {
  if (!ns.empty() && ns.back() == '/') return ns;
  return ns + "/";
}

/// SROS2's name expansion: absolute as is, "~x" private to the profile's node, else relative.
std::string fully_qualified(const std::string& name, const std::string& ns,
                            const std::string& node) {
  if (!name.empty() && name[0] == '/') return name;
  if (!name.empty() && name[0] == '~') return delimit_namespace(ns) + node + name.substr(1);
  return delimit_namespace(ns) + name;
}

struct Rules {
  std::set<std::string> publish, subscribe;
};

void add_action_topics(const std::string& fqn, bool caller, Rules& r) {
  const char* requests[] = {"/_action/cancel_goal", "/_action/get_result", "/_action/send_goal"};
  for (const char* s : requests) {
    (caller ? r.publish : r.subscribe).insert("rq" + fqn + s + "Request");
    (caller ? r.subscribe : r.publish).insert("rr" + fqn + s + "Reply");
  }
  (caller ? r.subscribe : r.publish).insert("rt" + fqn + "/_action/feedback");
  (caller ? r.subscribe : r.publish).insert("rt" + fqn + "/_action/status");
}

void write_rule(std::ostringstream& o, const char* tag, const Rules& r, int domain_id) {
  o << "      <" << tag << ">\n"
    << "        <domains>\n          <id>" << domain_id << "</id>\n        </domains>\n";
  for (int k = 0; k < 2; ++k) {
    const auto& topics = k == 0 ? r.publish : r.subscribe;
    if (topics.empty()) continue;
    const char* kind = k == 0 ? "publish" : "subscribe";
    o << "        <" << kind << ">\n          <topics>\n";
    for (const auto& t : topics) o << "            <topic>" << xml_escape(t) << "</topic>\n";
    o << "          </topics>\n        </" << kind << ">\n";
  }
  o << "      </" << tag << ">\n";
}

}  // namespace

// ---------------------------------------------------------------- environment and lookup

SecurityOptions SecurityOptions::from_environment() {
  SecurityOptions o;
  o.enabled = env_or_empty("ROS_SECURITY_ENABLE") == "true";
  o.strategy = env_or_empty("ROS_SECURITY_STRATEGY") == "Enforce" ? Strategy::Enforce
                                                                   : Strategy::Permissive;
  o.keystore = env_or_empty("ROS_SECURITY_KEYSTORE");
  o.enclave_override = env_or_empty("ROS_SECURITY_ENCLAVE_OVERRIDE");
  return o;
}

const std::vector<std::string>& required_enclave_files() {
  static const std::vector<std::string> files{
      "identity_ca.cert.pem", "cert.pem",       "key.pem",
      "permissions_ca.cert.pem", "governance.p7s", "permissions.p7s"};
  return files;
}

std::string enclave_directory(const std::string& keystore, const std::string& enclave) {
  fs::path p = fs::path(keystore) / "enclaves";
  if (enclave != "/" && !enclave.empty()) p /= enclave.substr(enclave[0] == '/' ? 1 : 0);
  return p.string();
}

bool is_valid_enclave_name(const std::string& enclave) {
  if (enclave == "/") return true;
  if (enclave.empty() || enclave[0] != '/' || enclave.back() == '/') return false;
  std::size_t i = 1;
  while (i <= enclave.size()) {
    const auto e = std::min(enclave.find('/', i), enclave.size());
    if (e == i) return false;  // "//"
    if (std::isdigit(static_cast<unsigned char>(enclave[i]))) return false;
    for (std::size_t k = i; k < e; ++k) {
      const char c = enclave[k];
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
    }
    i = e + 1;
  }
  return true;
}

ParticipantSecurity resolve(const std::string& enclave, const SecurityOptions& options) {
  ParticipantSecurity r;
  r.enclave = options.enclave_override.empty() ? (enclave.empty() ? "/" : enclave)
                                               : options.enclave_override;
  if (!options.enabled) return r;
  const bool enforce = options.strategy == Strategy::Enforce;
  auto refuse = [&](const std::string& why) {
    if (enforce) {
      throw Error("SECURITY ERROR: " + why +
                  ". ROS_SECURITY_STRATEGY=Enforce: refusing to start without security");
    }
    r.warning = "SECURITY WARNING: " + why +
                ". ROS_SECURITY_STRATEGY is Permissive: running WITHOUT security (unauthenticated, "
                "unencrypted)";
    return r;
  };
  if (options.keystore.empty()) {
    return refuse("ROS_SECURITY_ENABLE=true but ROS_SECURITY_KEYSTORE is not set");
  }
  if (!is_valid_enclave_name(r.enclave)) {
    return refuse("the enclave name '" + r.enclave + "' is not valid");
  }
  const fs::path dir = enclave_directory(options.keystore, r.enclave);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    return refuse("directory '" + dir.string() + "' does not exist (no enclave '" + r.enclave +
                  "' in the keystore '" + options.keystore + "')");
  }
  std::vector<std::string> missing;
  for (const auto& f : required_enclave_files()) {
    if (!fs::is_regular_file(dir / f, ec)) missing.push_back((dir / f).string());
  }
  if (!missing.empty()) {
    std::string list;
    for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
    return refuse("the enclave '" + r.enclave + "' is incomplete: missing " + list);
  }
  auto uri = [&](const char* f) { return "file://" + fs::absolute(dir / f).generic_string(); };
  r.secured = true;
  r.properties = {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", uri("identity_ca.cert.pem")},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", uri("cert.pem")},
      {"dds.sec.auth.builtin.PKI-DH.private_key", uri("key.pem")},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", uri("permissions_ca.cert.pem")},
      {"dds.sec.access.builtin.Access-Permissions.governance", uri("governance.p7s")},
      {"dds.sec.access.builtin.Access-Permissions.permissions", uri("permissions.p7s")},
  };
  if (fs::is_regular_file(dir / "crl.pem", ec)) {
    r.properties.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_crl", uri("crl.pem"));
  }
  return r;
}

// ---------------------------------------------------------------- documents

std::string governance_xml(int domain_id) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
       "xsi:noNamespaceSchemaLocation="
       "\"http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd\">\n"
       "  <domain_access_rules>\n"
       "    <domain_rule>\n"
       "      <domains>\n"
       "        <id>" << domain_id << "</id>\n"
       "      </domains>\n"
       "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
       "      <enable_join_access_control>true</enable_join_access_control>\n"
       "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
       "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
       "      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>\n"
       "      <topic_access_rules>\n"
       "        <topic_rule>\n"
       "          <topic_expression>*</topic_expression>\n"
       "          <enable_discovery_protection>true</enable_discovery_protection>\n"
       "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
       "          <enable_read_access_control>true</enable_read_access_control>\n"
       "          <enable_write_access_control>true</enable_write_access_control>\n"
       "          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>\n"
       "          <data_protection_kind>ENCRYPT</data_protection_kind>\n"
       "        </topic_rule>\n"
       "      </topic_access_rules>\n"
       "    </domain_rule>\n"
       "  </domain_access_rules>\n"
       "</dds>\n";
  return o.str();
}

std::string default_policy_xml(const std::string& enclave) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<policy version=\"0.2.0\">\n"
         "  <enclaves>\n"
         "    <enclave path=\"" + xml_escape(enclave) + "\">\n"
         "      <profiles>\n"
         "        <profile ns=\"/\" node=\"\">\n"
         "          <topics publish=\"ALLOW\" subscribe=\"ALLOW\"><topic>*</topic></topics>\n"
         "          <services reply=\"ALLOW\" request=\"ALLOW\"><service>*</service></services>\n"
         "          <actions call=\"ALLOW\" execute=\"ALLOW\"><action>*</action></actions>\n"
         "        </profile>\n"
         "      </profiles>\n"
         "    </enclave>\n"
         "  </enclaves>\n"
         "</policy>\n";
}

std::string permissions_xml(const std::string& policy_xml, const std::string& enclave,
                            int domain_id, const std::string& not_before,
                            const std::string& not_after) {
  const XmlNode root = XmlReader(policy_xml).parse_document();
  if (root.name != "policy") throw Error("policy XML: the root element is not <policy>");
  const XmlNode* found = nullptr;
  std::vector<std::string> seen;
  for (const auto& group : root.children) {
    if (group.name != "enclaves" && group.name != "contexts") continue;  // contexts: SROS2 < 0.2
    for (const auto& e : group.children) {
      if (e.name != "enclave" && e.name != "context") continue;
      seen.push_back(e.attr("path"));
      if (e.attr("path") == enclave) found = &e;
    }
  }
  if (found == nullptr) {
    std::string list;
    for (const auto& s : seen) list += (list.empty() ? "" : ", ") + s;
    throw Error("the policy has no <enclave path=\"" + enclave + "\"> (it has: " +
                (list.empty() ? "none" : list) + ")");
  }
  Rules allow, deny;
  for (const auto& profiles : found->children) {
    if (profiles.name != "profiles") continue;
    for (const auto& profile : profiles.children) {
      if (profile.name != "profile") continue;
      const std::string ns = profile.attrs.count("ns") ? profile.attr("ns") : "/";
      const std::string node = profile.attr("node");
      for (const auto& group : profile.children) {
        std::string item;
        std::vector<std::string> modes;
        if (group.name == "topics") {
          item = "topic", modes = {"publish", "subscribe"};
        } else if (group.name == "services") {
          item = "service", modes = {"request", "reply"};
        } else if (group.name == "actions") {
          item = "action", modes = {"call", "execute"};
        } else {
          throw Error("policy XML: unknown element <" + group.name + "> in a <profile>");
        }
        for (const auto& mode : modes) {
          const std::string q = group.attr(mode);
          if (q.empty()) continue;
          if (q != "ALLOW" && q != "DENY") {
            throw Error("policy XML: " + mode + "=\"" + q + "\" is neither ALLOW nor DENY");
          }
          Rules& r = q == "ALLOW" ? allow : deny;
          for (const auto& c : group.children) {
            if (c.name != item) continue;
            const std::string fqn = fully_qualified(trim(c.text), ns, node);
            if (mode == "publish") r.publish.insert("rt" + fqn);
            if (mode == "subscribe") r.subscribe.insert("rt" + fqn);
            if (mode == "request") {
              r.publish.insert("rq" + fqn + "Request");
              r.subscribe.insert("rr" + fqn + "Reply");
            }
            if (mode == "reply") {
              r.publish.insert("rr" + fqn + "Reply");
              r.subscribe.insert("rq" + fqn + "Request");
            }
            if (mode == "call") add_action_topics(fqn, true, r);
            if (mode == "execute") add_action_topics(fqn, false, r);
          }
        }
      }
    }
  }
  // rmw_fastrtps (like every rmw with a graph topic) needs ros_discovery_info: SROS2 adds it.
  allow.publish.insert("ros_discovery_info");
  allow.subscribe.insert("ros_discovery_info");

  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
       "xsi:noNamespaceSchemaLocation="
       "\"http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd\">\n"
       "  <permissions>\n"
    << "    <grant name=\"" << xml_escape(enclave) << "\">\n"
    << "      <subject_name>CN=" << xml_escape(enclave) << "</subject_name>\n"
    << "      <validity>\n"
    << "        <not_before>" << not_before << "</not_before>\n"
    << "        <not_after>" << not_after << "</not_after>\n"
    << "      </validity>\n";
  if (!deny.publish.empty() || !deny.subscribe.empty()) write_rule(o, "deny_rule", deny, domain_id);
  write_rule(o, "allow_rule", allow, domain_id);
  o << "      <default>DENY</default>\n"
       "    </grant>\n"
       "  </permissions>\n"
       "</dds>\n";
  return o.str();
}

int keystore_domain_id() {
  const std::string v = trim(env_or_empty("ROS_DOMAIN_ID"));
  if (v.empty()) return 0;
  if (v.find_first_not_of("0123456789") != std::string::npos || v.size() > 3 ||
      std::stoi(v) > 232) {
    throw Error("ROS_DOMAIN_ID '" + v + "' is not a domain id in [0, 232]");
  }
  return std::stoi(v);
}

// ---------------------------------------------------------------- keystore

void create_keystore(const std::string& dir, int domain_id) {
  const fs::path root(dir);
  for (const char* sub : {"public", "private", "enclaves"}) fs::create_directories(root / sub);
  fs::permissions(root / "private", fs::perms::owner_all);
  const fs::path id_key = root / "private" / "identity_ca.key.pem";
  const fs::path id_cert = root / "public" / "identity_ca.cert.pem";
  const fs::path perm_key = root / "private" / "permissions_ca.key.pem";
  const fs::path perm_cert = root / "public" / "permissions_ca.cert.pem";
  if (!fs::is_regular_file(id_key) || !fs::is_regular_file(id_cert)) {
    create_ca(id_key, id_cert, "veer identity CA");
  }
  if (!fs::is_regular_file(perm_key) || !fs::is_regular_file(perm_cert)) {
    create_ca(perm_key, perm_cert, "veer permissions CA");
  }
  const fs::path gov = root / "enclaves" / "governance.xml";
  if (!fs::is_regular_file(gov)) write_file(gov, governance_xml(domain_id));
  const fs::path signed_gov = root / "enclaves" / "governance.p7s";
  if (!fs::is_regular_file(signed_gov)) smime_sign(perm_cert, perm_key, gov, signed_gov);
}

void create_enclave(const std::string& dir, const std::string& enclave, int domain_id) {
  const fs::path key_dir = enclave_path_checked(dir, enclave);
  const fs::path root(dir);
  fs::create_directories(key_dir);
  relative_symlink(root / "public" / "identity_ca.cert.pem", key_dir / "identity_ca.cert.pem");
  relative_symlink(root / "public" / "permissions_ca.cert.pem",
                   key_dir / "permissions_ca.cert.pem");
  relative_symlink(root / "enclaves" / "governance.p7s", key_dir / "governance.p7s");
  const fs::path cert = key_dir / "cert.pem";
  const fs::path key = key_dir / "key.pem";
  if (!fs::is_regular_file(cert) || !fs::is_regular_file(key)) {
    generate_key(key);
    const fs::path cnf = write_req_config(key_dir, enclave);
    const fs::path csr = key_dir / ".cert.csr";
    try {
      openssl({"req", "-new", "-config", cnf.string(), "-key", key.string(), "-out",
               csr.string()});
      openssl({"x509", "-req", "-in", csr.string(), "-CA",
               (root / "public" / "identity_ca.cert.pem").string(), "-CAkey",
               (root / "private" / "identity_ca.key.pem").string(), "-set_serial",
               random_serial(), "-days", "3650", "-sha256", "-extfile", cnf.string(),
               "-extensions", "v3_leaf", "-out", cert.string()});
    } catch (...) {
      fs::remove(cnf);
      fs::remove(csr);
      throw;
    }
    fs::remove(cnf);
    fs::remove(csr);
  }
  write_permissions(root, key_dir, default_policy_xml(enclave), enclave, domain_id);
}

void create_permission(const std::string& dir, const std::string& enclave,
                       const std::string& policy_file, int domain_id) {
  const fs::path key_dir = enclave_path_checked(dir, enclave);
  if (!fs::is_regular_file(key_dir / "cert.pem")) {
    throw Error("the enclave '" + enclave + "' has no certificate: run 'veer security "
                "create-enclave " + dir + " " + enclave + "' first");
  }
  write_permissions(dir, key_dir, read_file(policy_file), enclave, domain_id);
}

}  // namespace veer::security
