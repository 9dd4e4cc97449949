// Tests of ParameterFile: node sections, wildcards, flattening, errors, overrides.
#include "veer_runtime/parameter_file.hpp"

#include <gtest/gtest.h>

#include <functional>

namespace veer {
namespace {

const std::string kData = std::string(VEER_TEST_DATA_DIR) + "/params/";

// Runs 'action' and checks that it throws a ConfigError with this file, line, key and text.
void expect_config_error(const std::function<void()>& action, const std::string& file, int line,
                         const std::string& key, const std::string& text) {
  try {
    action();
    ADD_FAILURE() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(ParameterFileTest, NodeSectionsApplyToMatchingNodes) {
  const ParameterFile file = ParameterFile::load(kData + "demo.yaml");
  const ParameterOverrides talker = file.for_node("/talker");
  ASSERT_EQ(talker.size(), 8u);
  EXPECT_EQ(talker.at("use_sim_time").value, ParameterValue(false));
  EXPECT_TRUE(talker.at("use_sim_time").from_wildcard);
  EXPECT_EQ(talker.at("use_sim_time").node_key, "/**");
  EXPECT_EQ(talker.at("rate_hz").value, ParameterValue(2.5));
  EXPECT_FALSE(talker.at("rate_hz").from_wildcard);
  EXPECT_EQ(talker.at("rate_hz").node_key, "/talker");
  EXPECT_EQ(talker.at("rate_hz").line, 8);
  EXPECT_EQ(talker.at("rate_hz").file, kData + "demo.yaml");
  EXPECT_EQ(talker.at("greeting").value, ParameterValue("5"));
  EXPECT_EQ(talker.at("weights").value, ParameterValue(std::vector<double>{1, 2.5}));
}

TEST(ParameterFileTest, NestedMapsFlattenWithDots) {
  const ParameterOverrides talker = ParameterFile::load(kData + "demo.yaml").for_node("/talker");
  EXPECT_EQ(talker.at("limits.max").value, ParameterValue(3));
  EXPECT_EQ(talker.at("limits.min").value, ParameterValue(-1));
  EXPECT_EQ(talker.at("limits.min").line, 13);
}

TEST(ParameterFileTest, AKeyWithoutSlashIsInTheRootNamespace) {
  const ParameterFile file = ParameterFile::load(kData + "demo.yaml");
  EXPECT_EQ(file.for_node("/ns/talker").count("rate_hz"), 0u);
  EXPECT_EQ(file.node_keys(),
            (std::vector<std::string>{"/**", "/talker", "/ns/*", "/**/listener"}));
}

TEST(ParameterFileTest, WildcardsFollowRos2Rules) {
  const ParameterFile file = ParameterFile::load(kData + "demo.yaml");
  EXPECT_EQ(file.for_node("/ns/x").at("qos_depth").value, ParameterValue(20));
  EXPECT_EQ(file.for_node("/ns/deeper/x").at("qos_depth").value, ParameterValue(10));
  EXPECT_EQ(file.for_node("/listener").at("topics").value,
            ParameterValue(std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(file.for_node("/a/b/listener").at("flags").value,
            ParameterValue(std::vector<bool>{true, false, true}));
  EXPECT_EQ(file.for_node("/a/b/listener2").count("flags"), 0u);
}

TEST(ParameterFileTest, NodeKeyMatching) {
  EXPECT_TRUE(node_key_matches("/**", "/talker"));
  EXPECT_TRUE(node_key_matches("/**", "/a/b/c"));
  EXPECT_TRUE(node_key_matches("talker", "/talker"));
  EXPECT_FALSE(node_key_matches("talker", "/ns/talker"));
  EXPECT_TRUE(node_key_matches("/ns/*", "/ns/talker"));
  EXPECT_FALSE(node_key_matches("/ns/*", "/ns"));
  EXPECT_FALSE(node_key_matches("/ns/*", "/ns/a/talker"));
  EXPECT_TRUE(node_key_matches("/**/talker", "/talker"));
  EXPECT_TRUE(node_key_matches("/**/talker", "/x/y/talker"));
  EXPECT_TRUE(node_key_matches("/*/talker", "/x/talker"));
  EXPECT_FALSE(node_key_matches("/*/talker", "/talker"));
  EXPECT_TRUE(node_key_matches("/ns/**", "/ns/a/b"));
}

TEST(ParameterFileTest, LaterEntriesAndLaterFilesWin) {
  const ParameterFile demo = ParameterFile::load(kData + "demo.yaml");
  const ParameterFile later = ParameterFile::load(kData + "override.yaml");
  const ParameterOverrides merged = merge({demo.for_node("/talker"), later.for_node("/talker")});
  EXPECT_EQ(merged.at("rate_hz").value, ParameterValue(5));
  EXPECT_EQ(merged.at("rate_hz").file, kData + "override.yaml");
  EXPECT_EQ(merged.at("qos_depth").value, ParameterValue(1));
  EXPECT_EQ(merged.at("topic").value, ParameterValue("chatter"));

  const ParameterFile within = ParameterFile::parse(
      "/talker: {ros__parameters: {a: 1}}\n/**: {ros__parameters: {a: 2}}\n", "inline");
  EXPECT_EQ(within.for_node("/talker").at("a").value, ParameterValue(2));
}

TEST(ParameterFileTest, WildcardEntries) {
  const std::vector<ParameterOverride> entries =
      ParameterFile::load(kData + "demo.yaml").wildcard_entries();
  ASSERT_EQ(entries.size(), 5u);
  EXPECT_EQ(entries[0].key, "use_sim_time");
  EXPECT_EQ(entries[2].node_key, "/ns/*");
  EXPECT_EQ(entries[4].key, "flags");
}

TEST(ParameterFileTest, UnusedWildcardKeysAreFound) {
  const std::vector<ParameterFile> files = {ParameterFile::load(kData + "wildcard_typo.yaml")};
  const std::vector<ParameterOverride> unused = unused_wildcard_keys(
      files, {{"/talker", {"use_sim_time", "rate_hz"}}, {"/listener", {"use_sim_time"}}});
  ASSERT_EQ(unused.size(), 1u);
  EXPECT_EQ(unused[0].key, "use_sim_tim");
  EXPECT_EQ(unused[0].line, 4);
  // No node in /ns declares qos_depth, so the '/ns/*' entry is unused.
  EXPECT_EQ(unused_wildcard_keys(
                {ParameterFile::load(kData + "demo.yaml")},
                {{"/talker", {"use_sim_time", "qos_depth"}}, {"/listener", {"topics", "flags"}}})
                .at(0)
                .node_key,
            "/ns/*");
  EXPECT_TRUE(unused_wildcard_keys({ParameterFile::load(kData + "demo.yaml")},
                                   {{"/talker", {"use_sim_time", "qos_depth"}},
                                    {"/ns/x", {"qos_depth"}},
                                    {"/listener", {"topics", "flags"}}})
                  .empty());
}

TEST(ParameterFileTest, AMissingFileIsAConfigError) {
  expect_config_error([] { ParameterFile::load(kData + "absent.yaml"); }, kData + "absent.yaml", 0,
                      "", "cannot open: No such file or directory");
}

TEST(ParameterFileTest, MalformedYamlGivesYamlCppsMessageAndLine) {
  expect_config_error([] { ParameterFile::load(kData + "bad_syntax.yaml"); },
                      kData + "bad_syntax.yaml", 4, "", "end of sequence flow not found");
}

TEST(ParameterFileTest, StructuralErrors) {
  expect_config_error([] { ParameterFile::load(kData + "empty.yaml"); }, kData + "empty.yaml", 0,
                      "", "the file is empty");
  expect_config_error([] { ParameterFile::load(kData + "bad_top_level.yaml"); },
                      kData + "bad_top_level.yaml", 1, "", "the top level must map node names");
  expect_config_error([] { ParameterFile::load(kData + "bad_no_ros_parameters.yaml"); },
                      kData + "bad_no_ros_parameters.yaml", 1, "talker",
                      "a node entry must hold 'ros__parameters'");
  expect_config_error([] { ParameterFile::load(kData + "bad_extra_key.yaml"); },
                      kData + "bad_extra_key.yaml", 4, "remappings",
                      "unexpected key beside 'ros__parameters' in the entry of node 'talker'");
  expect_config_error([] { ParameterFile::load(kData + "bad_node_key.yaml"); },
                      kData + "bad_node_key.yaml", 1, "/ns/talk er", "not a node name");
  expect_config_error([] { ParameterFile::parse("a: {ros__parameters: [1]}", "x.yaml"); }, "x.yaml",
                      1, "ros__parameters", "must map parameter names to values");
  expect_config_error([] { ParameterFile::parse("a: {ros__parameters: {}}\n---\nb: 1\n", "x"); },
                      "x", 3, "", "one YAML document");
}

TEST(ParameterFileTest, ValueErrorsNameTheKeyAndLine) {
  expect_config_error([] { ParameterFile::load(kData + "bad_map_in_sequence.yaml"); },
                      kData + "bad_map_in_sequence.yaml", 4, "points",
                      "a map inside a sequence is not a parameter value");
  expect_config_error([] { ParameterFile::load(kData + "bad_mixed_sequence.yaml"); },
                      kData + "bad_mixed_sequence.yaml", 3, "values",
                      "a sequence mixes integer and string values");
  expect_config_error([] { ParameterFile::load(kData + "bad_no_value.yaml"); },
                      kData + "bad_no_value.yaml", 3, "topic", "has no value");
}

TEST(ParameterFileTest, AnEmptyParameterSectionIsAllowed) {
  const ParameterFile file = ParameterFile::parse("talker:\n  ros__parameters:\n", "x.yaml");
  EXPECT_TRUE(file.for_node("/talker").empty());
}

TEST(ParameterFileTest, CommandLineOverrides) {
  const ParameterOverrides overrides =
      parse_command_line_overrides({"rate_hz:=5", "topic:=/talk", "limits.max:=[1, 2]"});
  ASSERT_EQ(overrides.size(), 3u);
  EXPECT_EQ(overrides.at("rate_hz").value, ParameterValue(5));
  EXPECT_EQ(overrides.at("rate_hz").file, "<command line>");
  EXPECT_FALSE(overrides.at("rate_hz").from_wildcard);
  EXPECT_EQ(overrides.at("topic").value, ParameterValue("/talk"));
  EXPECT_EQ(overrides.at("limits.max").value, ParameterValue(std::vector<int64_t>{1, 2}));
  expect_config_error([] { parse_command_line_overrides({"rate_hz=5"}); }, "<command line>", 0,
                      "rate_hz=5", "expected a parameter as NAME:=VALUE");
  expect_config_error([] { parse_command_line_overrides({":=5"}); }, "<command line>", 0, ":=5",
                      "NAME:=VALUE");
  expect_config_error([] { parse_command_line_overrides({"x:=[1, a]"}); }, "<command line>", 0, "x",
                      "mixes");
}

TEST(ParameterFileTest, ErrorMessageFormat) {
  try {
    ParameterFile::load(kData + "bad_mixed_sequence.yaml");
    FAIL() << "no throw";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              kData +
                  "bad_mixed_sequence.yaml:3: 'values': a sequence mixes integer and string "
                  "values; a parameter array holds one type");
  }
}

}  // namespace
}  // namespace veer
