// The declared parameters of one component, with ROS 2 semantics.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "veer_runtime/parameter_file.hpp"
#include "veer_runtime/parameter_value.hpp"

namespace veer {

/// Allowed integers: from 'from' to 'to' inclusive, on the steps of 'step' from 'from' when
/// 'step' is not 0 ('to' is always allowed), as rcl_interfaces/IntegerRange.
struct IntegerRange {
  int64_t from, to;
  uint64_t step = 0;
};

/// Allowed doubles, as rcl_interfaces/FloatingPointRange; the bounds compare with a
/// tolerance of 100 ulp, as in rclcpp.
struct FloatingPointRange {
  double from, to;
  double step = 0;
};

/// What a component declares about one parameter, as rcl_interfaces/ParameterDescriptor.
struct ParameterDescriptor {
  std::string name{};
  ParameterType type = ParameterType::NotSet;  ///< NotSet: the type of the default value.
  std::string description{};
  std::string additional_constraints{};
  bool read_only = false;
  std::optional<IntegerRange> integer_range{};
  std::optional<FloatingPointRange> floating_point_range{};
};

/// The outcome of setting parameters, as rcl_interfaces/SetParametersResult.
struct SetParametersResult {
  bool successful;
  std::string reason{};
};

/// A named value, as rclcpp::Parameter.
struct Parameter {
  std::string name;
  ParameterValue value{};
};

/// The answer of 'list', as rcl_interfaces/ListParametersResult.
struct ListParametersResult {
  std::vector<std::string> names;
  std::vector<std::string> prefixes;
};

/// The range type a typed 'declare' takes for 'T': none for bools, strings and their arrays.
struct NoRange {};
template <class T>
struct ParameterRangeOf {
  using type = NoRange;
};
template <>
struct ParameterRangeOf<int> {
  using type = IntegerRange;
};
template <>
struct ParameterRangeOf<int64_t> {
  using type = IntegerRange;
};
template <>
struct ParameterRangeOf<std::vector<int64_t>> {
  using type = IntegerRange;
};
template <>
struct ParameterRangeOf<double> {
  using type = FloatingPointRange;
};
template <>
struct ParameterRangeOf<std::vector<double>> {
  using type = FloatingPointRange;
};

/// The parameters of one component: declared once with a type, default and range, overridden
/// from parameter files and the command line at declaration, changed at run time in two
/// phases (validate everything, then apply everything). Thread-safe; callbacks run without
/// the lock held, so they may read parameters, but they must not set them.
class Parameters {
 public:
  using ValidateCallback = std::function<SetParametersResult(const std::vector<Parameter>&)>;
  using PostSetCallback = std::function<void(const std::vector<Parameter>&)>;
  using CallbackId = uint64_t;

  /// 'node_fqn' names the component in messages ("/talker"); 'overrides' are its values
  /// from files and the command line, as ParameterFile::for_node and merge give them.
  Parameters(std::string node_fqn, ParameterOverrides overrides);
  Parameters(const Parameters&) = delete;
  Parameters& operator=(const Parameters&) = delete;

  const std::string& node_fqn() const { return node_fqn_; }

  /// Declares a parameter and returns its value: the override if there is one, else
  /// 'default_value'. An override of the wrong type or out of range throws ConfigError with
  /// the override's file, line and key; an integer is accepted for a double, an integer list
  /// for a double list, an empty list for any list. A parameter with no default (NotSet)
  /// needs an override. Declaring a name twice, or a default that does not fit the
  /// descriptor, throws veer::Error.
  ParameterValue declare(const ParameterDescriptor& descriptor,
                         const ParameterValue& default_value);

  /// Declares a parameter of type 'T' (bool, int, int64_t, double, std::string, or a vector
  /// of uint8_t, bool, int64_t, double, std::string) and returns its value as 'T'.
  template <class T, ParameterType Type = ParameterTypeOf<T>::value>
  T declare(const std::string& name, const T& default_value, const std::string& description,
            std::optional<typename ParameterRangeOf<T>::type> range = std::nullopt) {
    ParameterDescriptor declared;
    declared.name = name;
    declared.type = Type;
    declared.description = description;
    apply_range(declared, range);
    return declare(declared, ParameterValue(default_value)).template get<T>();
  }

  /// Declares a string parameter from a literal default.
  std::string declare(const std::string& name, const char* default_value,
                      const std::string& description);

  bool has(const std::string& name) const;
  /// The value of a declared parameter; throws veer::Error naming it if it is undeclared.
  ParameterValue get(const std::string& name) const;
  /// The value as 'T'; throws veer::Error naming the parameter and both types on a mismatch.
  template <class T>
  T get_as(const std::string& name) const {
    const ParameterValue value = get(name);
    try {
      return value.template get<T>();
    } catch (const Error& e) {
      throw Error(describe_name(name) + ": " + e.what());
    }
  }
  /// The descriptor of a declared parameter; throws veer::Error if it is undeclared.
  ParameterDescriptor descriptor(const std::string& name) const;
  /// The declared names under 'prefixes' ('.'-separated) down to 'depth' levels, 0 meaning
  /// no limit, as rcl_interfaces/ListParameters; names come sorted.
  ListParametersResult list(const std::vector<std::string>& prefixes = {},
                            uint64_t depth = 0) const;

  /// Sets each parameter on its own (validate, apply, notify), as rcl_interfaces/SetParameters.
  /// One result per parameter; a failure leaves the others set.
  std::vector<SetParametersResult> set_each(const std::vector<Parameter>& parameters);
  /// Sets the parameters one by one as 'set_each' does; successful if all were set, else the
  /// reasons of the failures joined by "; ".
  SetParametersResult set(const std::vector<Parameter>& parameters);
  /// Sets all the parameters or none: first checks every change (declared, not read-only,
  /// type, range) and asks every validate callback; only if all agree, applies them and calls
  /// the post-set callbacks. An integer is accepted for a double parameter.
  SetParametersResult set_atomically(const std::vector<Parameter>& parameters);

  /// Callbacks run in the order they were added.
  CallbackId add_on_set_parameters_callback(ValidateCallback callback);
  CallbackId add_post_set_parameters_callback(PostSetCallback callback);
  void remove_callback(CallbackId id);

  /// The overrides from node-specific sections of files and from the command line that name
  /// no declared parameter, in the order of file and line.
  std::vector<ParameterOverride> unused_overrides() const;
  /// Throws ConfigError for the first of 'unused_overrides', naming the node and the declared
  /// parameters: "unknown parameter 'rate_hzz' for node '/talker' (declared: rate_hz, topic)".
  void check_overrides_used() const;

 private:
  struct Entry {
    ParameterDescriptor descriptor;
    ParameterValue value;
  };

  static void apply_range(ParameterDescriptor& descriptor,
                          const std::optional<IntegerRange>& range) {
    descriptor.integer_range = range;
  }
  static void apply_range(ParameterDescriptor& descriptor,
                          const std::optional<FloatingPointRange>& range) {
    descriptor.floating_point_range = range;
  }
  static void apply_range(ParameterDescriptor&, const std::optional<NoRange>&) {}

  std::string describe_name(const std::string& name) const;
  /// Checks one change against the declarations; 'mutex_' must be held.
  SetParametersResult check_locked(Parameter& parameter) const;

  const std::string node_fqn_;
  const ParameterOverrides overrides_;
  mutable std::mutex mutex_;  ///< Guards the members below.
  std::map<std::string, Entry> entries_{};
  std::vector<std::pair<CallbackId, ValidateCallback>> validate_callbacks_{};
  std::vector<std::pair<CallbackId, PostSetCallback>> post_set_callbacks_{};
  CallbackId next_callback_id_{1};
  std::mutex set_mutex_;  ///< Serializes the two phases of every set.
  std::atomic<std::thread::id> setting_thread_{};
};

}  // namespace veer
