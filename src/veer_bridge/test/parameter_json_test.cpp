// Parameters between the protocol's JSON and ParameterValue, and the "/node.param" names.
#include "veer_bridge/parameter_json.hpp"

#include <gtest/gtest.h>

namespace veer_bridge {
namespace {

using nlohmann::json;
using veer::ParameterType;
using veer::ParameterValue;

ParameterValue value_of(const json& v, std::optional<std::string> type = std::nullopt) {
  return from_parameter_json(ParameterJson{"/n.p", v, type});
}

TEST(ParameterJson, SplitsNodeAndParameter) {
  EXPECT_EQ(split_parameter_name("/dwa_controller.alpha"),
            std::make_pair(std::string("/dwa_controller"), std::string("alpha")));
  EXPECT_EQ(split_parameter_name("/ns/n.a.b"),
            std::make_pair(std::string("/ns/n"), std::string("a.b")));
  EXPECT_THROW(split_parameter_name("alpha"), ProtocolError);
  EXPECT_THROW(split_parameter_name("/node"), ProtocolError);
  EXPECT_THROW(split_parameter_name("/node."), ProtocolError);
  EXPECT_THROW(split_parameter_name("/.a"), ProtocolError);
}

TEST(ParameterJson, ValuesTakeTheirTypeFromTheJson) {
  EXPECT_EQ(value_of(true), ParameterValue(true));
  EXPECT_EQ(value_of(3), ParameterValue(int64_t{3}));
  EXPECT_EQ(value_of(3, "float64"), ParameterValue(3.0));
  EXPECT_EQ(value_of(0.5), ParameterValue(0.5));
  EXPECT_EQ(value_of("map"), ParameterValue(std::string("map")));
  EXPECT_EQ(value_of(json::array({1, 2})), ParameterValue(std::vector<int64_t>{1, 2}));
  EXPECT_EQ(value_of(json::array({1, 2.5})), ParameterValue(std::vector<double>{1, 2.5}));
  EXPECT_EQ(value_of(json::array({1, 2}), "float64_array"),
            ParameterValue(std::vector<double>{1, 2}));
  EXPECT_EQ(value_of(json::array({"a"})), ParameterValue(std::vector<std::string>{"a"}));
  EXPECT_EQ(value_of("AQID", "byte_array"), ParameterValue(std::vector<uint8_t>{1, 2, 3}));
  EXPECT_EQ(value_of(json()).type(), ParameterType::NotSet);
}

TEST(ParameterJson, RejectsWhatIsNoParameterNamingIt) {
  for (const auto& [v, type] : std::vector<std::pair<json, std::optional<std::string>>>{
           {json::object(), std::nullopt},
           {json::array({1, "a"}), std::nullopt},
           {"a", std::string("float64")},
           {"@@@@", std::string("byte_array")},
           {1, std::string("int128")}}) {
    try {
      value_of(v, type);
      ADD_FAILURE() << "accepted " << v.dump();
    } catch (const ProtocolError& e) {
      EXPECT_NE(std::string(e.what()).find("/n.p"), std::string::npos) << e.what();
    }
  }
}

TEST(ParameterJson, WritesValuesAsTheSpecShowsThem) {
  const auto d = to_parameter_json("/n.alpha", ParameterValue(1.0));
  EXPECT_EQ(d.value, json(1.0));
  EXPECT_EQ(d.type.value_or(""), "float64");
  EXPECT_FALSE(to_parameter_json("/n.i", ParameterValue(int64_t{2})).type.has_value());
  const auto b =
      to_parameter_json("/n.b", ParameterValue(std::vector<uint8_t>{'A', 'B', 'C', 'D'}));
  EXPECT_EQ(b.value, json("QUJDRA=="));
  EXPECT_EQ(b.type.value_or(""), "byte_array");
}

TEST(ParameterJson, Base64RoundTrips) {
  for (std::size_t n = 0; n < 10; ++n) {
    std::vector<uint8_t> bytes;
    for (std::size_t i = 0; i < n; ++i) bytes.push_back(static_cast<uint8_t>(i * 37 + 250));
    EXPECT_EQ(base64_decode(base64_encode(bytes)), bytes) << n;
  }
  EXPECT_THROW(base64_decode("abc"), ProtocolError);
  EXPECT_THROW(base64_decode("a=bc"), ProtocolError);
  EXPECT_THROW(base64_decode("ab!c"), ProtocolError);
}

}  // namespace
}  // namespace veer_bridge
