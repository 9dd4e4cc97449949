// Lookup of the generated type descriptions by any of their names.
#include "veer_interfaces/type_registry.hpp"

#include <string>
#include <unordered_map>

#include "type_registry_table.hpp"

namespace veer::introspection {
namespace {

// The index of every type under its three names: "pkg/msg/Name",
// "pkg/Name" and the DDS name.
class TypeIndex {
 public:
  TypeIndex() {
    for (const TypeDescription& type : detail::registry_table()) {
      sorted_.push_back(&type);
      by_name_.emplace(std::string(type.ros_name), &type);
      by_name_.emplace(std::string(type.dds_name), &type);
      by_name_.emplace(short_name(type.ros_name), &type);
    }
  }

  const TypeDescription* find(std::string_view name) const {
    auto found = by_name_.find(std::string(name));
    return found == by_name_.end() ? nullptr : found->second;
  }

  const std::vector<const TypeDescription*>& sorted() const { return sorted_; }

 private:
  // "pkg/msg/Name" without its middle part: "pkg/Name".
  static std::string short_name(std::string_view ros_name) {
    const size_t first = ros_name.find('/');
    const size_t last = ros_name.rfind('/');
    return std::string(ros_name.substr(0, first)) + std::string(ros_name.substr(last));
  }

  std::unordered_map<std::string, const TypeDescription*> by_name_;
  std::vector<const TypeDescription*> sorted_;
};

const TypeIndex& index() {
  static const TypeIndex instance;
  return instance;
}

}  // namespace

const TypeDescription* find_type(std::string_view name) { return index().find(name); }

const std::vector<const TypeDescription*>& all_types() { return index().sorted(); }

bool is_empty_message(const TypeDescription& type) {
  return type.fields.size() == 1 && type.fields.front().name == kEmptyStructureMember;
}

}  // namespace veer::introspection
