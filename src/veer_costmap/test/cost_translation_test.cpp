// Costs to OccupancyGrid values, as Nav2 scales them.
#include "veer_costmap/cost_translation.hpp"

#include <gtest/gtest.h>

namespace veer::costmap {
namespace {

TEST(CostTranslation, ScalesAsNav2) {
  EXPECT_EQ(to_occupancy_value(0), 0);
  EXPECT_EQ(to_occupancy_value(1), 1);
  EXPECT_EQ(to_occupancy_value(128), 1 + 97 * 127 / 251);  // 50
  EXPECT_EQ(to_occupancy_value(128), 50);
  EXPECT_EQ(to_occupancy_value(252), 98);
  EXPECT_EQ(to_occupancy_value(253), 99);
  EXPECT_EQ(to_occupancy_value(254), 100);
  EXPECT_EQ(to_occupancy_value(255), -1);
  for (int c = 1; c < 252; ++c) {
    ASSERT_LE(to_occupancy_value(c), to_occupancy_value(c + 1)) << c;
    ASSERT_GE(to_occupancy_value(c), 1);
    ASSERT_LE(to_occupancy_value(c), 98);
  }
  const uint8_t costs[] = {0, 254, 255, 253};
  std::vector<int8_t> out;
  to_occupancy_values(costs, 4, out);
  EXPECT_EQ(out, (std::vector<int8_t>{0, 100, -1, 99}));
}

}  // namespace
}  // namespace veer::costmap
