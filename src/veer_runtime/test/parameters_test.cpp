// Tests of Parameters: declaration against overrides, listing, two-phase set, unused keys.
#include "veer_runtime/parameters.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <thread>

namespace veer {
namespace {

const std::string kData = std::string(VEER_TEST_DATA_DIR) + "/params/";

ParameterOverrides overrides_from(const std::string& file_name, const std::string& node) {
  return ParameterFile::load(kData + file_name).for_node(node);
}

std::string config_error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no ConfigError";
}

ParameterDescriptor rate_descriptor() {
  ParameterDescriptor descriptor;
  descriptor.name = "rate_hz";
  descriptor.type = ParameterType::Double;
  descriptor.description = "talker rate";
  descriptor.floating_point_range = FloatingPointRange{0.0, 2.0};
  return descriptor;
}

TEST(ParametersTest, DeclareReturnsTheDefaultWithoutOverride) {
  Parameters parameters("/talker", {});
  EXPECT_EQ(parameters.declare(rate_descriptor(), ParameterValue(1.0)), ParameterValue(1.0));
  EXPECT_TRUE(parameters.has("rate_hz"));
  EXPECT_EQ(parameters.get("rate_hz"), ParameterValue(1.0));
  EXPECT_EQ(parameters.descriptor("rate_hz").description, "talker rate");
}

TEST(ParametersTest, DeclareReturnsTheOverride) {
  Parameters parameters("/talker", overrides_from("demo.yaml", "/talker"));
  EXPECT_EQ(parameters.declare<double>("rate_hz", 1.0, "rate"), 2.5);
  EXPECT_EQ(parameters.declare("topic", "default", "topic"), "chatter");
  EXPECT_EQ(parameters.declare<std::string>("greeting", "hi", "a quoted number"), "5");
  EXPECT_EQ(parameters.declare<int>("limits.max", 0, "max", IntegerRange{0, 10}), 3);
  EXPECT_EQ(parameters.declare<int64_t>("limits.min", 0, "min"), -1);
  EXPECT_EQ(parameters.declare<bool>("use_sim_time", true, "sim"), false);
  EXPECT_EQ(parameters.declare<std::vector<double>>("weights", {}, "w"),
            (std::vector<double>{1, 2.5}));
}

TEST(ParametersTest, AnIntegerOverrideIsAcceptedForADouble) {
  Parameters parameters("/talker", overrides_from("override.yaml", "/talker"));
  const ParameterValue rate = parameters.declare(
      ParameterDescriptor{"rate_hz", ParameterType::Double, "", "", false, {}, {}},
      ParameterValue(1.0));
  EXPECT_EQ(rate, ParameterValue(5.0));
  EXPECT_EQ(parameters.get_as<double>("rate_hz"), 5.0);
}

TEST(ParametersTest, AWrongTypedOverrideNamesFileLineAndKey) {
  Parameters parameters("/talker", overrides_from("bad_type.yaml", "/talker"));
  EXPECT_EQ(config_error_of([&] { parameters.declare<double>("rate_hz", 1.0, "rate"); }),
            kData + "bad_type.yaml:4: 'rate_hz': expected double, got string 'fast'");
}

TEST(ParametersTest, AnOutOfRangeOverrideNamesFileLineAndKey) {
  Parameters parameters("/talker", overrides_from("bad_range.yaml", "/talker"));
  EXPECT_EQ(config_error_of([&] { parameters.declare(rate_descriptor(), ParameterValue(1.0)); }),
            kData + "bad_range.yaml:3: 'rate_hz': 3.5 is out of range [0, 2]");
}

TEST(ParametersTest, CommandLineOverridesAreCheckedToo) {
  Parameters parameters("/talker", parse_command_line_overrides({"count:=2.5"}));
  EXPECT_EQ(config_error_of([&] { parameters.declare<int>("count", 1, "count"); }),
            "<command line>: 'count': expected integer, got double 2.5");
}

TEST(ParametersTest, DeclaringTwiceOrWithABadDefaultIsAnError) {
  Parameters parameters("/talker", {});
  parameters.declare<int>("count", 1, "count");
  EXPECT_THROW(parameters.declare<int>("count", 1, "count"), Error);
  EXPECT_THROW(parameters.declare(rate_descriptor(), ParameterValue("x")), Error);
  EXPECT_THROW(parameters.declare(rate_descriptor(), ParameterValue(7.0)), Error);
  EXPECT_THROW(parameters.declare(ParameterDescriptor{"untyped"}, ParameterValue()), Error);
}

TEST(ParametersTest, AParameterWithoutDefaultNeedsAnOverride) {
  ParameterDescriptor map_file{"map_file", ParameterType::String};
  Parameters without("/map_server", {});
  EXPECT_EQ(config_error_of([&] { without.declare(map_file, ParameterValue()); }),
            "'map_file': parameter 'map_file' of node '/map_server' has no default: set it in a "
            "parameter file");
  Parameters with("/map_server", parse_command_line_overrides({"map_file:=/maps/a.yaml"}));
  EXPECT_EQ(with.declare(map_file, ParameterValue()), ParameterValue("/maps/a.yaml"));
}

TEST(ParametersTest, GetNamesTheParameter) {
  Parameters parameters("/talker", {});
  parameters.declare<double>("rate_hz", 1.0, "rate");
  try {
    parameters.get("rate");
    FAIL() << "no throw";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "parameter 'rate' of node '/talker' is not declared");
  }
  try {
    parameters.get_as<int64_t>("rate_hz");
    FAIL() << "no throw";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "parameter 'rate_hz' of node '/talker': expected integer, got double 1.0");
  }
  EXPECT_THROW(parameters.descriptor("rate"), Error);
}

TEST(ParametersTest, IntegerRangesHonourSteps) {
  Parameters parameters("/n", {});
  parameters.declare<int>("even", 4, "even", IntegerRange{0, 9, 2});
  EXPECT_TRUE(parameters.set({{"even", ParameterValue(8)}}).successful);
  EXPECT_TRUE(parameters.set({{"even", ParameterValue(9)}}).successful);  // 'to' is allowed.
  const SetParametersResult odd = parameters.set({{"even", ParameterValue(3)}});
  EXPECT_FALSE(odd.successful);
  EXPECT_EQ(odd.reason, "parameter 'even': 3 is out of range [0, 9] with step 2");
  EXPECT_FALSE(parameters.set({{"even", ParameterValue(-2)}}).successful);
}

TEST(ParametersTest, FloatingPointRangesHonourStepsWithTolerance) {
  Parameters parameters("/n", {});
  parameters.declare<double>("res", 0.1, "resolution", FloatingPointRange{0.0, 1.0, 0.1});
  EXPECT_TRUE(parameters.set({{"res", ParameterValue(0.7)}}).successful);
  EXPECT_TRUE(parameters.set({{"res", ParameterValue(0.1 + 0.2)}}).successful);
  EXPECT_TRUE(parameters.set({{"res", ParameterValue(1.0 + 1e-16)}}).successful);
  EXPECT_FALSE(parameters.set({{"res", ParameterValue(0.75)}}).successful);
  EXPECT_FALSE(parameters.set({{"res", ParameterValue(1.1)}}).successful);
}

TEST(ParametersTest, ArrayElementsAreRangeChecked) {
  Parameters parameters("/n", {});
  parameters.declare<std::vector<double>>("gains", {1.0}, "gains", FloatingPointRange{0, 2});
  const SetParametersResult result =
      parameters.set({{"gains", ParameterValue(std::vector<double>{1.0, 3.0})}});
  EXPECT_EQ(result.reason, "parameter 'gains': 3 at index 1 is out of range [0, 2]");
}

TEST(ParametersTest, ListFollowsListParametersSemantics) {
  Parameters parameters("/n", {});
  for (const char* name : {"a", "b.c", "b.d.e", "b.d.f", "bb", "x.y.z"}) {
    parameters.declare<int>(name, 0, "");
  }
  const ListParametersResult all = parameters.list();
  EXPECT_EQ(all.names, (std::vector<std::string>{"a", "b.c", "b.d.e", "b.d.f", "bb", "x.y.z"}));
  EXPECT_EQ(all.prefixes, (std::vector<std::string>{"b", "b.d", "x.y"}));
  EXPECT_EQ(parameters.list({}, 1).names, (std::vector<std::string>{"a", "bb"}));
  EXPECT_EQ(parameters.list({}, 2).names, (std::vector<std::string>{"a", "b.c", "bb"}));
  EXPECT_EQ(parameters.list({"b"}, 0).names, (std::vector<std::string>{"b.c", "b.d.e", "b.d.f"}));
  EXPECT_EQ(parameters.list({"b"}, 1).names, (std::vector<std::string>{"b.c"}));
  EXPECT_EQ(parameters.list({"b.d", "a"}, 1).names,
            (std::vector<std::string>{"a", "b.d.e", "b.d.f"}));
  EXPECT_EQ(parameters.list({"b"}, 1).prefixes, (std::vector<std::string>{"b"}));
}

TEST(ParametersTest, SetAtomicallyValidatesThenAppliesThenNotifies) {
  Parameters parameters("/n", {});
  parameters.declare<double>("speed", 1.0, "speed", FloatingPointRange{0, 5});
  parameters.declare<std::string>("mode", "slow", "mode");
  std::vector<std::string> calls;
  parameters.add_on_set_parameters_callback([&](const std::vector<Parameter>& changes) {
    calls.push_back("validate " + std::to_string(changes.size()));
    EXPECT_EQ(parameters.get("speed"), ParameterValue(1.0));  // Not applied yet.
    return SetParametersResult{true, ""};
  });
  parameters.add_post_set_parameters_callback([&](const std::vector<Parameter>& changes) {
    calls.push_back("post " + changes.at(0).value.to_yaml_string());
    EXPECT_EQ(parameters.get("speed"), ParameterValue(2.0));  // Applied.
  });
  const SetParametersResult result =
      parameters.set_atomically({{"speed", ParameterValue(2)}, {"mode", ParameterValue("fast")}});
  EXPECT_TRUE(result.successful) << result.reason;
  EXPECT_EQ(calls, (std::vector<std::string>{"validate 2", "post 2.0"}));
  EXPECT_EQ(parameters.get("speed"), ParameterValue(2.0));
  EXPECT_EQ(parameters.get("mode"), ParameterValue("fast"));
}

TEST(ParametersTest, AFailedValidationChangesNothing) {
  Parameters parameters("/n", {});
  parameters.declare<double>("speed", 1.0, "speed", FloatingPointRange{0, 5});
  parameters.declare<std::string>("mode", "slow", "mode");
  bool notified = false;
  parameters.add_post_set_parameters_callback([&](const auto&) { notified = true; });

  SetParametersResult result =
      parameters.set_atomically({{"mode", ParameterValue("fast")}, {"speed", ParameterValue(9.0)}});
  EXPECT_FALSE(result.successful);
  EXPECT_EQ(result.reason, "parameter 'speed': 9 is out of range [0, 5]");

  result = parameters.set_atomically({{"mode", ParameterValue("fast")}, {"x", ParameterValue(1)}});
  EXPECT_EQ(result.reason, "parameter 'x' is not declared");
  result = parameters.set_atomically({{"speed", ParameterValue("fast")}});
  EXPECT_EQ(result.reason, "parameter 'speed': expected double, got string 'fast'");

  parameters.add_on_set_parameters_callback([](const std::vector<Parameter>& changes) {
    for (const Parameter& change : changes) {
      if (change.name == "mode" && change.value.as_string() == "reckless") {
        return SetParametersResult{false, "mode 'reckless' is not allowed"};
      }
    }
    return SetParametersResult{true, ""};
  });
  result = parameters.set_atomically(
      {{"speed", ParameterValue(3.0)}, {"mode", ParameterValue("reckless")}});
  EXPECT_EQ(result.reason, "mode 'reckless' is not allowed");

  EXPECT_FALSE(notified);
  EXPECT_EQ(parameters.get("speed"), ParameterValue(1.0));
  EXPECT_EQ(parameters.get("mode"), ParameterValue("slow"));
}

TEST(ParametersTest, ReadOnlyParametersCannotBeSet) {
  Parameters parameters("/n", parse_command_line_overrides({"frame:=base"}));
  ParameterDescriptor frame{"frame", ParameterType::String};
  frame.read_only = true;
  EXPECT_EQ(parameters.declare(frame, ParameterValue("base_link")), ParameterValue("base"));
  EXPECT_EQ(parameters.set_atomically({{"frame", ParameterValue("x")}}).reason,
            "parameter 'frame' is read-only");
}

TEST(ParametersTest, SetAppliesEachParameterOnItsOwn) {
  Parameters parameters("/n", {});
  parameters.declare<int>("a", 1, "");
  parameters.declare<int>("b", 1, "");
  const std::vector<SetParametersResult> results = parameters.set_each(
      {{"a", ParameterValue(2)}, {"b", ParameterValue("x")}, {"c", ParameterValue(1)}});
  ASSERT_EQ(results.size(), 3u);
  EXPECT_TRUE(results[0].successful);
  EXPECT_FALSE(results[1].successful);
  EXPECT_FALSE(results[2].successful);
  EXPECT_EQ(parameters.get("a"), ParameterValue(2));

  const SetParametersResult joined = parameters.set(
      {{"a", ParameterValue(3)}, {"b", ParameterValue(2.5)}, {"c", ParameterValue(1)}});
  EXPECT_FALSE(joined.successful);
  EXPECT_EQ(joined.reason,
            "parameter 'b': expected integer, got double 2.5; parameter 'c' is not declared");
  EXPECT_EQ(parameters.get("a"), ParameterValue(3));
}

TEST(ParametersTest, CallbacksRunInOrderAndCanBeRemoved) {
  Parameters parameters("/n", {});
  parameters.declare<int>("a", 1, "");
  std::string order;
  const auto first = parameters.add_on_set_parameters_callback([&](const auto&) {
    order += "1";
    return SetParametersResult{true, ""};
  });
  parameters.add_on_set_parameters_callback([&](const auto&) {
    order += "2";
    return SetParametersResult{true, ""};
  });
  parameters.set({{"a", ParameterValue(2)}});
  parameters.remove_callback(first);
  parameters.set({{"a", ParameterValue(3)}});
  EXPECT_EQ(order, "122");
}

TEST(ParametersTest, SettingFromInsideACallbackIsAnError) {
  Parameters parameters("/n", {});
  parameters.declare<int>("a", 1, "");
  parameters.declare<int>("b", 1, "");
  parameters.add_post_set_parameters_callback([&](const std::vector<Parameter>& changes) {
    if (changes.at(0).name == "a") parameters.set({{"b", ParameterValue(5)}});
  });
  EXPECT_THROW(parameters.set({{"a", ParameterValue(2)}}), Error);
  EXPECT_TRUE(parameters.set({{"b", ParameterValue(3)}}).successful);
}

TEST(ParametersTest, UnknownNodeSpecificOverridesAreReported) {
  Parameters parameters("/talker", overrides_from("typo.yaml", "/talker"));
  parameters.declare<double>("rate_hz", 1.0, "rate");
  parameters.declare("topic", "chatter", "topic");
  EXPECT_EQ(config_error_of([&] { parameters.check_overrides_used(); }),
            kData +
                "typo.yaml:3: 'rate_hzz': unknown parameter 'rate_hzz' for node '/talker' "
                "(declared: rate_hz, topic)");
  ASSERT_EQ(parameters.unused_overrides().size(), 1u);
}

TEST(ParametersTest, UnknownWildcardOverridesAreNotReportedPerNode) {
  Parameters parameters("/talker", overrides_from("wildcard_typo.yaml", "/talker"));
  parameters.declare<bool>("use_sim_time", false, "sim");
  EXPECT_NO_THROW(parameters.check_overrides_used());
}

TEST(ParametersTest, UnknownCommandLineOverridesAreReported) {
  Parameters parameters("/talker", parse_command_line_overrides({"rate:=1"}));
  EXPECT_EQ(config_error_of([&] { parameters.check_overrides_used(); }),
            "<command line>: 'rate': unknown parameter 'rate' for node '/talker' (declared: none)");
}

TEST(ParametersTest, ConcurrentReadsAndWritesAreSafe) {
  Parameters parameters("/n", {});
  parameters.declare<int>("count", 0, "", IntegerRange{0, 1000000});
  std::thread writer([&] {
    for (int i = 1; i <= 2000; ++i) parameters.set({{"count", ParameterValue(i)}});
  });
  int64_t last = 0;
  for (int i = 0; i < 2000; ++i) {
    const int64_t now = parameters.get_as<int64_t>("count");
    EXPECT_GE(now, last);
    last = now;
  }
  writer.join();
  EXPECT_EQ(parameters.get_as<int>("count"), 2000);
}

}  // namespace
}  // namespace veer
