#include "veer_runtime/names.hpp"

#include <cctype>

#include "veer_runtime/error.hpp"

namespace veer::names {
namespace {

bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

void fail(const std::string& what, const std::string& name, const std::string& reason) {
  throw Error("invalid " + what + " '" + name + "': " + reason);
}

}  // namespace

void validate_topic_name(const std::string& name, const std::string& what) {
  if (name.empty()) fail(what, name, "must not be empty");
  if (name.size() > 255) fail(what, name, "longer than 255 characters");
  if (name.back() == '/' && name != "/") fail(what, name, "must not end with '/'");
  if (name == "/") fail(what, name, "must not be only '/'");
  if (name.find("//") != std::string::npos) fail(what, name, "must not contain '//'");
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (c == '~') {
      if (i != 0) fail(what, name, "'~' is allowed only at the start");
      if (name.size() > 1 && name[1] != '/') fail(what, name, "'~' must be followed by '/'");
      continue;
    }
    if (c == '/') continue;
    if (!is_name_char(c)) {
      fail(what, name,
           std::string("contains '") + c + "'; allowed are letters, digits, '_' and '/'");
    }
  }
  // No token may start with a digit.
  std::size_t start = 0;
  while (start < name.size()) {
    std::size_t end = name.find('/', start);
    if (end == std::string::npos) end = name.size();
    if (end > start && std::isdigit(static_cast<unsigned char>(name[start]))) {
      fail(what, name, "a token must not start with a digit");
    }
    start = end + 1;
  }
}

void validate_node_name(const std::string& name) {
  if (name.empty()) fail("node name", name, "must not be empty");
  if (std::isdigit(static_cast<unsigned char>(name[0]))) {
    fail("node name", name, "must not start with a digit");
  }
  for (char c : name) {
    if (!is_name_char(c)) fail("node name", name, "allowed are letters, digits and '_'");
  }
}

std::string normalize_namespace(const std::string& ns) {
  std::string out = ns;
  if (out.empty() || out[0] != '/') out = "/" + out;
  while (out.size() > 1 && out.back() == '/') out.pop_back();
  return out;
}

void validate_namespace(const std::string& ns) {
  const std::string n = normalize_namespace(ns);
  if (n == "/") return;
  validate_topic_name(n, "namespace");
}

std::string node_fqn(const std::string& ns, const std::string& name) {
  const std::string n = normalize_namespace(ns);
  return n == "/" ? "/" + name : n + "/" + name;
}

std::string expand(const std::string& name, const std::string& node_name, const std::string& ns) {
  validate_topic_name(name);
  const std::string n = normalize_namespace(ns);
  std::string out;
  if (name[0] == '/') {
    out = name;
  } else if (name[0] == '~') {
    out = node_fqn(n, node_name) + name.substr(1);
  } else {
    out = (n == "/" ? "" : n) + "/" + name;
  }
  validate_topic_name(out);
  return out;
}

Remap parse_remap(const std::string& rule) {
  const auto pos = rule.find(":=");
  if (pos == std::string::npos || pos == 0 || pos + 2 >= rule.size()) {
    throw Error("invalid remapping '" + rule + "': expected FROM:=TO");
  }
  Remap r{rule.substr(0, pos), rule.substr(pos + 2)};
  validate_topic_name(r.from, "remapping source");
  validate_topic_name(r.to, "remapping target");
  return r;
}

std::string remap(const std::string& fqn, const std::vector<Remap>& rules,
                  const std::string& node_name, const std::string& ns) {
  for (const auto& r : rules) {
    if (expand(r.from, node_name, ns) == fqn) return expand(r.to, node_name, ns);
  }
  return fqn;
}

std::string dds_to_topic(const std::string& dds_name) {
  if (dds_name.size() > 3 && dds_name.compare(0, 3, "rt/") == 0) return dds_name.substr(2);
  return "";
}

std::string dds_to_service(const std::string& dds_name) {
  auto strip = [&](const char* prefix, const char* suffix) -> std::string {
    const std::string p(prefix), s(suffix);
    if (dds_name.size() > p.size() + s.size() && dds_name.compare(0, p.size(), p) == 0 &&
        dds_name.compare(dds_name.size() - s.size(), s.size(), s) == 0) {
      return dds_name.substr(p.size() - 1, dds_name.size() - p.size() - s.size() + 1);
    }
    return "";
  };
  std::string s = strip("rq/", "Request");
  if (s.empty()) s = strip("rr/", "Reply");
  return s;
}

std::string dds_to_ros_type(const std::string& dds_type) {
  const std::string marker = "::dds_::";
  const auto pos = dds_type.find(marker);
  if (pos == std::string::npos || dds_type.empty() || dds_type.back() != '_') return dds_type;
  std::string ns = dds_type.substr(0, pos);
  std::string out;
  for (std::size_t i = 0; i < ns.size(); ++i) {
    if (ns.compare(i, 2, "::") == 0) {
      out += '/';
      ++i;
    } else {
      out += ns[i];
    }
  }
  return out + "/" +
         dds_type.substr(pos + marker.size(), dds_type.size() - pos - marker.size() - 1);
}

std::string ros_to_dds_type(const std::string& ros_type) {
  const auto last = ros_type.rfind('/');
  if (last == std::string::npos) return ros_type;
  std::string ns = ros_type.substr(0, last);
  std::string out;
  for (char c : ns) {
    if (c == '/')
      out += "::";
    else
      out += c;
  }
  return out + "::dds_::" + ros_type.substr(last + 1) + "_";
}

bool is_hidden(const std::string& fqn) {
  std::size_t start = 0;
  while (start < fqn.size()) {
    if (fqn[start] == '_') return true;
    const auto next = fqn.find('/', start);
    if (next == std::string::npos) break;
    start = next + 1;
  }
  return false;
}

}  // namespace veer::names
