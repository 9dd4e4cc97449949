// The parameter table of docs/costmap.md (under "## Parameters") is the component's declarations: each declared parameter
// has its row (name, type, default, range, description), and the table has no other rows.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "veer_runtime/component.hpp"

namespace veer_costmap {
namespace {

#ifndef VEER_COSTMAP_DOC
#error "VEER_COSTMAP_DOC must be defined by the build (see CMakeLists.txt)"
#endif

std::string range_text(const veer::ParameterDescriptor& d) {
  std::ostringstream s;
  if (d.floating_point_range) {
    s << "[" << d.floating_point_range->from << ", " << d.floating_point_range->to << "]";
  } else if (d.integer_range) {
    s << "[" << d.integer_range->from << ", " << d.integer_range->to << "]";
  }
  return s.str();
}

TEST(ParametersDoc, TheTableMatchesTheDeclarations) {
  if (!std::filesystem::exists(VEER_COSTMAP_DOC)) GTEST_SKIP() << VEER_COSTMAP_DOC << " is absent";
  std::ifstream in(VEER_COSTMAP_DOC);
  std::set<std::string> rows, documented;
  bool in_section = false;  // The rows under "## Parameters".
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0) in_section = line == "## Parameters";
    if (!in_section || line.rfind("| `", 0) != 0) continue;
    rows.insert(line);
    documented.insert(line.substr(3, line.find('`', 3) - 3));
  }
  veer::ContextOptions o;
  o.dds_enabled = false;
  veer::ComponentOptions options;
  options.context = veer::Context::create(o);
  options.node.name = "costmap";
  options.node.parameter_services = false;
  auto component = (*veer::ComponentRegistry::instance().find("veer_costmap::Costmap"))(options);
  veer::Parameters& p = component->node().parameters();
  std::set<std::string> declared;
  for (const std::string& name : p.list().names) {
    if (name == "use_sim_time") continue;
    declared.insert(name);
    const veer::ParameterDescriptor d = p.descriptor(name);
    const std::string row = "| `" + name + "` | " + veer::to_string(d.type) + " | `" +
                            p.get(name).to_yaml_string() + "` | " + range_text(d) + " | " +
                            d.description + " |";
    EXPECT_EQ(rows.count(row), 1u) << "docs/costmap.md needs the row\n" << row;
  }
  for (const std::string& name : documented) {
    EXPECT_EQ(declared.count(name), 1u) << "docs/costmap.md documents '" << name
                                        << "', which the component does not declare";
  }
}

}  // namespace
}  // namespace veer_costmap
