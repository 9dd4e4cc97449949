// Tests of ParameterValue: typing rules, getters, conversions and the YAML text form.
#include "veer_runtime/parameter_value.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>

namespace veer {
namespace {

ParameterValue yaml_value(const std::string& text) {
  return ParameterValue::from_yaml(YAML::Load("v: " + text)["v"]);
}

TEST(ParameterValueTest, TypeNumbersAreThoseOfRclInterfaces) {
  EXPECT_EQ(static_cast<int>(ParameterType::NotSet), 0);
  EXPECT_EQ(static_cast<int>(ParameterType::Bool), 1);
  EXPECT_EQ(static_cast<int>(ParameterType::Double), 3);
  EXPECT_EQ(static_cast<int>(ParameterType::StringArray), 9);
  EXPECT_STREQ(to_string(ParameterType::IntegerArray), "integer_array");
  EXPECT_STREQ(to_string(ParameterType::NotSet), "not set");
}

TEST(ParameterValueTest, ConstructorsSetTheType) {
  EXPECT_EQ(ParameterValue().type(), ParameterType::NotSet);
  EXPECT_EQ(ParameterValue(true).type(), ParameterType::Bool);
  EXPECT_EQ(ParameterValue(3).type(), ParameterType::Integer);
  EXPECT_EQ(ParameterValue(int64_t{3}).type(), ParameterType::Integer);
  EXPECT_EQ(ParameterValue(3.0).type(), ParameterType::Double);
  EXPECT_EQ(ParameterValue("x").type(), ParameterType::String);
  EXPECT_EQ(ParameterValue(std::vector<uint8_t>{1}).type(), ParameterType::ByteArray);
  EXPECT_EQ(ParameterValue(std::vector<bool>{true}).type(), ParameterType::BoolArray);
  EXPECT_EQ(ParameterValue(std::vector<int>{1, 2}).type(), ParameterType::IntegerArray);
  EXPECT_EQ(ParameterValue(std::vector<double>{1}).type(), ParameterType::DoubleArray);
  EXPECT_EQ(ParameterValue(std::vector<std::string>{"a"}).type(), ParameterType::StringArray);
}

TEST(ParameterValueTest, GettersThrowNamingBothTypes) {
  const ParameterValue value(5);
  EXPECT_EQ(value.as_integer(), 5);
  EXPECT_EQ(value.get<int>(), 5);
  try {
    value.as_double();
    FAIL() << "no throw";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "expected double, got integer 5");
  }
  EXPECT_THROW(ParameterValue("fast").as_bool(), Error);
  EXPECT_THROW(ParameterValue(int64_t{1} << 40).get<int>(), Error);
}

TEST(ParameterValueTest, YamlScalarsAreTypedAsRclDoes) {
  EXPECT_EQ(yaml_value("true"), ParameterValue(true));
  EXPECT_EQ(yaml_value("False"), ParameterValue(false));
  EXPECT_EQ(yaml_value("yes"), ParameterValue(true));
  EXPECT_EQ(yaml_value("off"), ParameterValue(false));
  EXPECT_EQ(yaml_value("42"), ParameterValue(42));
  EXPECT_EQ(yaml_value("-7"), ParameterValue(-7));
  EXPECT_EQ(yaml_value("0x1F"), ParameterValue(31));
  EXPECT_EQ(yaml_value("010"), ParameterValue(8));
  EXPECT_EQ(yaml_value("2.5"), ParameterValue(2.5));
  EXPECT_EQ(yaml_value("1e3"), ParameterValue(1000.0));
  EXPECT_EQ(yaml_value("-.inf"), ParameterValue(-std::numeric_limits<double>::infinity()));
  EXPECT_TRUE(std::isnan(yaml_value(".nan").as_double()));
  EXPECT_EQ(yaml_value("fast"), ParameterValue("fast"));
  EXPECT_EQ(yaml_value("1.2.3"), ParameterValue("1.2.3"));
}

TEST(ParameterValueTest, AnIntegerTooLargeBecomesADouble) {
  EXPECT_EQ(yaml_value("9223372036854775807"), ParameterValue(int64_t{9223372036854775807}));
  EXPECT_EQ(yaml_value("9223372036854775808").type(), ParameterType::Double);
}

TEST(ParameterValueTest, QuotedScalarsAreAlwaysStrings) {
  EXPECT_EQ(yaml_value("'true'"), ParameterValue("true"));
  EXPECT_EQ(yaml_value("\"5\""), ParameterValue("5"));
  EXPECT_EQ(yaml_value("!!str 2.5"), ParameterValue("2.5"));
  EXPECT_EQ(yaml_value("''"), ParameterValue(""));
}

TEST(ParameterValueTest, SequencesAreHomogeneousArrays) {
  EXPECT_EQ(yaml_value("[1, 2, 3]"), ParameterValue(std::vector<int64_t>{1, 2, 3}));
  EXPECT_EQ(yaml_value("[true, no]"), ParameterValue(std::vector<bool>{true, false}));
  EXPECT_EQ(yaml_value("[a, 'b']"), ParameterValue(std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(yaml_value("[1.5, 2.5]"), ParameterValue(std::vector<double>{1.5, 2.5}));
  EXPECT_EQ(yaml_value("[]"), ParameterValue(std::vector<std::string>{}));
}

TEST(ParameterValueTest, IntegersAndDoublesMixIntoADoubleArray) {
  EXPECT_EQ(yaml_value("[1, 2.5]"), ParameterValue(std::vector<double>{1.0, 2.5}));
  EXPECT_EQ(yaml_value("[0.5, 2]"), ParameterValue(std::vector<double>{0.5, 2.0}));
}

TEST(ParameterValueTest, BadYamlValuesThrowWithTheirLine) {
  const YAML::Node root = YAML::Load("a: [1, x]\nb:\n  - {k: 1}\nc: [[1]]\nd: {k: 1}\ne:\n");
  try {
    ParameterValue::from_yaml(root["a"]);
    FAIL() << "no throw";
  } catch (const ParameterValueError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.reason(),
              "a sequence mixes integer and string values; a parameter array holds one type");
  }
  try {
    ParameterValue::from_yaml(root["b"]);
    FAIL() << "no throw";
  } catch (const ParameterValueError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.reason(), "a map inside a sequence is not a parameter value");
  }
  EXPECT_THROW(ParameterValue::from_yaml(root["c"]), ParameterValueError);
  EXPECT_THROW(ParameterValue::from_yaml(root["d"]), ParameterValueError);
  EXPECT_THROW(ParameterValue::from_yaml(root["e"]), ParameterValueError);
}

TEST(ParameterValueTest, CommandLineTextIsTypedLikeYaml) {
  EXPECT_EQ(ParameterValue::parse("5"), ParameterValue(5));
  EXPECT_EQ(ParameterValue::parse("5.0"), ParameterValue(5.0));
  EXPECT_EQ(ParameterValue::parse("true"), ParameterValue(true));
  EXPECT_EQ(ParameterValue::parse("/chatter"), ParameterValue("/chatter"));
  EXPECT_EQ(ParameterValue::parse("'5'"), ParameterValue("5"));
  EXPECT_EQ(ParameterValue::parse("[1, 2.0]"), ParameterValue(std::vector<double>{1, 2}));
  EXPECT_EQ(ParameterValue::parse(""), ParameterValue(""));
  EXPECT_EQ(ParameterValue::parse("hello world"), ParameterValue("hello world"));
  EXPECT_THROW(ParameterValue::parse("[1, 2"), ParameterValueError);
  EXPECT_THROW(ParameterValue::parse("{a: 1}"), ParameterValueError);
}

TEST(ParameterValueTest, YamlStringIsWhatParamGetPrints) {
  EXPECT_EQ(ParameterValue(true).to_yaml_string(), "true");
  EXPECT_EQ(ParameterValue(5).to_yaml_string(), "5");
  EXPECT_EQ(ParameterValue(10.0).to_yaml_string(), "10.0");
  EXPECT_EQ(ParameterValue(0.1).to_yaml_string(), "0.1");
  EXPECT_EQ(ParameterValue(1e20).to_yaml_string(), "1e+20");
  EXPECT_EQ(ParameterValue(std::numeric_limits<double>::infinity()).to_yaml_string(), ".inf");
  EXPECT_EQ(ParameterValue("chatter").to_yaml_string(), "chatter");
  EXPECT_EQ(ParameterValue("5").to_yaml_string(), "\"5\"");
  EXPECT_EQ(ParameterValue("").to_yaml_string(), "\"\"");
  EXPECT_EQ(ParameterValue(std::vector<double>{1, 2.5}).to_yaml_string(), "[1.0, 2.5]");
  EXPECT_EQ(ParameterValue(std::vector<std::string>{"a", "b c", "yes"}).to_yaml_string(),
            "[a, b c, \"yes\"]");
  EXPECT_EQ(ParameterValue(std::vector<uint8_t>{1, 255}).to_yaml_string(), "[1, 255]");
  EXPECT_EQ(ParameterValue().to_yaml_string(), "null");
}

TEST(ParameterValueTest, YamlStringReadsBackToTheSameValue) {
  const std::vector<ParameterValue> values = {
      ParameterValue(false),
      ParameterValue(-12),
      ParameterValue(0.30000000000000004),
      ParameterValue(-1e-300),
      ParameterValue("a: b"),
      ParameterValue("quote \" and \\ back"),
      ParameterValue("#not a comment"),
      ParameterValue("null"),
      ParameterValue("[x]"),
      ParameterValue("package://veer/x.yaml"),
      ParameterValue(std::vector<bool>{true, false}),
      ParameterValue(std::vector<int64_t>{-1, 0, 1}),
      ParameterValue(std::vector<std::string>{"a, b", "1", ""}),
  };
  for (const ParameterValue& value : values) {
    EXPECT_EQ(ParameterValue::parse(value.to_yaml_string()), value) << value.to_yaml_string();
  }
}

TEST(ParameterValueTest, ConversionsLoseNothing) {
  EXPECT_EQ(ParameterValue(2).converted_to(ParameterType::Double), ParameterValue(2.0));
  EXPECT_FALSE(ParameterValue(2.5).converted_to(ParameterType::Integer));
  EXPECT_EQ(ParameterValue(std::vector<int64_t>{1, 2}).converted_to(ParameterType::DoubleArray),
            ParameterValue(std::vector<double>{1, 2}));
  EXPECT_EQ(ParameterValue(std::vector<int64_t>{1, 2}).converted_to(ParameterType::ByteArray),
            ParameterValue(std::vector<uint8_t>{1, 2}));
  EXPECT_FALSE(ParameterValue(std::vector<int64_t>{256}).converted_to(ParameterType::ByteArray));
  EXPECT_EQ(ParameterValue(std::vector<std::string>{}).converted_to(ParameterType::DoubleArray),
            ParameterValue(std::vector<double>{}));
  EXPECT_FALSE(ParameterValue("1").converted_to(ParameterType::Integer));
}

TEST(ParameterValueTest, DescribeQuotesStrings) {
  EXPECT_EQ(ParameterValue("fast").describe(), "string 'fast'");
  EXPECT_EQ(ParameterValue(3.5).describe(), "double 3.5");
  EXPECT_EQ(ParameterValue().describe(), "no value");
}

}  // namespace
}  // namespace veer
