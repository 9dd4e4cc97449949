// The generated table behind the type registry (type_registry_data.cpp).
#pragma once

#include <vector>

#include "veer_interfaces/type_registry.hpp"

namespace veer::introspection::detail {

// Every type description, sorted by ROS name; built once on first use.
const std::vector<TypeDescription>& registry_table();

}  // namespace veer::introspection::detail
