// Number formatting and parsing of the codec (an internal header).
#include "scalar_text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using veer::introspection::format_float;
using veer::introspection::parse_float;
using veer::introspection::parse_integer;

TEST(ScalarText, FormatsFloatsLikePythonRepr) {
  EXPECT_EQ(format_float(0.0), "0.0");
  EXPECT_EQ(format_float(1.0), "1.0");
  EXPECT_EQ(format_float(0.1), "0.1");
  EXPECT_EQ(format_float(-2.5), "-2.5");
  EXPECT_EQ(format_float(1e22), "1.0e+22");
  EXPECT_EQ(format_float(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(format_float(123456789012345678.0), "1.2345678901234568e+17");
  EXPECT_EQ(format_float(9999999999999998.0), "9999999999999998.0");
  EXPECT_EQ(format_float(0.00012), "0.00012");
  EXPECT_EQ(format_float(std::numeric_limits<double>::max()), "1.7976931348623157e+308");
  EXPECT_EQ(format_float(std::nan("")), ".nan");
  EXPECT_EQ(format_float(-HUGE_VAL), "-.inf");
  EXPECT_EQ(format_float(static_cast<double>(0.1f)), "0.10000000149011612");
}

TEST(ScalarText, ParsesYamlNumbers) {
  EXPECT_EQ(parse_integer("42")->magnitude, 42u);
  EXPECT_TRUE(parse_integer("-7")->negative);
  EXPECT_EQ(parse_integer("0x1F")->magnitude, 31u);
  EXPECT_EQ(parse_integer("0o17")->magnitude, 15u);
  EXPECT_EQ(parse_integer("1_000")->magnitude, 1000u);
  EXPECT_EQ(parse_integer("18446744073709551615")->magnitude, std::numeric_limits<uint64_t>::max());
  EXPECT_FALSE(parse_integer("18446744073709551616"));
  EXPECT_FALSE(parse_integer("1.0"));
  EXPECT_FALSE(parse_integer("abc"));
  EXPECT_FALSE(parse_integer(""));
  EXPECT_DOUBLE_EQ(*parse_float("1e-3"), 0.001);
  EXPECT_DOUBLE_EQ(*parse_float("7"), 7.0);
  EXPECT_TRUE(std::isnan(*parse_float(".nan")));
  EXPECT_EQ(*parse_float("-.inf"), -HUGE_VAL);
  EXPECT_FALSE(parse_float("abc"));
  EXPECT_FALSE(parse_float("1.0x"));
  EXPECT_FALSE(parse_float(""));
}

}  // namespace
