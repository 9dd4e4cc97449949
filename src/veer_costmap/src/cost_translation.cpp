#include "veer_costmap/cost_translation.hpp"

#include <array>

#include "veer_core/cost_values.hpp"

namespace veer::costmap {
namespace {

std::array<int8_t, 256> make_table() {
  std::array<int8_t, 256> t{};
  t[core::kFreeSpace] = 0;
  for (int i = 1; i < core::kInscribedInflatedObstacle; ++i) {
    t[i] = static_cast<int8_t>(1 + (97 * (i - 1)) / 251);
  }
  t[core::kInscribedInflatedObstacle] = 99;
  t[core::kLethalObstacle] = 100;
  t[core::kNoInformation] = -1;
  return t;
}

const std::array<int8_t, 256>& table() {
  static const std::array<int8_t, 256> t = make_table();
  return t;
}

}  // namespace

int8_t to_occupancy_value(uint8_t cost) { return table()[cost]; }

void to_occupancy_values(const uint8_t* costs, std::size_t count, std::vector<int8_t>& out) {
  const auto& t = table();
  out.resize(count);
  for (std::size_t i = 0; i < count; ++i) out[i] = t[costs[i]];
}

}  // namespace veer::costmap
