// Parameters: declaration against overrides, and two-phase changes at run time.
#include "veer_runtime/parameters.hpp"

#include <algorithm>
#include <tuple>

#include "parameters_range.hpp"

namespace veer {
namespace {

// Marks the calling thread as the one inside a set, for the lifetime of the guard.
class SettingThreadGuard {
 public:
  explicit SettingThreadGuard(std::atomic<std::thread::id>& id) : id_(id) {
    id_ = std::this_thread::get_id();
  }
  ~SettingThreadGuard() { id_ = std::thread::id(); }
  SettingThreadGuard(const SettingThreadGuard&) = delete;
  SettingThreadGuard& operator=(const SettingThreadGuard&) = delete;

 private:
  std::atomic<std::thread::id>& id_;
};

std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += (i > 0 ? separator : "") + items[i];
  return out;
}

}  // namespace

Parameters::Parameters(std::string node_fqn, ParameterOverrides overrides)
    : node_fqn_(std::move(node_fqn)), overrides_(std::move(overrides)) {}

std::string Parameters::describe_name(const std::string& name) const {
  return "parameter '" + name + "' of node '" + node_fqn_ + "'";
}

ParameterValue Parameters::declare(const ParameterDescriptor& descriptor,
                                   const ParameterValue& default_value) {
  ParameterDescriptor declared = descriptor;
  if (declared.type == ParameterType::NotSet) declared.type = default_value.type();
  const std::string& name = declared.name;
  if (name.empty()) throw Error("a parameter of node '" + node_fqn_ + "' has an empty name");
  if (declared.type == ParameterType::NotSet) {
    throw Error(describe_name(name) + " has neither a type nor a default value");
  }
  ParameterValue value;
  if (default_value.type() != ParameterType::NotSet) {
    const auto converted = default_value.converted_to(declared.type);
    if (!converted) {
      throw Error(describe_name(name) + " is declared as " + to_string(declared.type) +
                  " with a default of " + default_value.describe());
    }
    if (const auto violation = detail::range_violation(declared, *converted)) {
      throw Error(describe_name(name) + " has a default that breaks its range: " + *violation);
    }
    value = *converted;
  }

  std::lock_guard<std::mutex> lock(mutex_);
  if (entries_.count(name) > 0) throw Error(describe_name(name) + " is declared twice");
  const auto override_it = overrides_.find(name);
  if (override_it != overrides_.end()) {
    const ParameterOverride& source = override_it->second;
    const auto converted = source.value.converted_to(declared.type);
    if (!converted) {
      throw ConfigError(
          source.file, source.line, source.key,
          std::string("expected ") + to_string(declared.type) + ", got " + source.value.describe());
    }
    if (const auto violation = detail::range_violation(declared, *converted)) {
      throw ConfigError(source.file, source.line, source.key, *violation);
    }
    value = *converted;
  } else if (value.type() == ParameterType::NotSet) {
    throw ConfigError("", 0, name,
                      describe_name(name) + " has no default: set it in a parameter file");
  }
  entries_[name] = Entry{declared, value};
  return value;
}

std::string Parameters::declare(const std::string& name, const char* default_value,
                                const std::string& description) {
  return declare<std::string>(name, std::string(default_value), description);
}

bool Parameters::has(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return entries_.count(name) > 0;
}

ParameterValue Parameters::get(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = entries_.find(name);
  if (it == entries_.end()) throw Error(describe_name(name) + " is not declared");
  return it->second.value;
}

ParameterDescriptor Parameters::descriptor(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = entries_.find(name);
  if (it == entries_.end()) throw Error(describe_name(name) + " is not declared");
  return it->second.descriptor;
}

ListParametersResult Parameters::list(const std::vector<std::string>& prefixes,
                                      uint64_t depth) const {
  const auto separators_below_depth = [depth](const std::string& text) {
    return static_cast<uint64_t>(std::count(text.begin(), text.end(), '.')) < depth;
  };
  const auto under_prefix = [&](const std::string& name) {
    return std::any_of(prefixes.begin(), prefixes.end(), [&](const std::string& prefix) {
      if (name == prefix) return true;
      if (name.rfind(prefix + ".", 0) != 0) return false;
      return depth == 0 || separators_below_depth(name.substr(prefix.size() + 1));
    });
  };
  ListParametersResult result;
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [name, entry] : entries_) {
    const bool everything = prefixes.empty() && (depth == 0 || separators_below_depth(name));
    if (!everything && !under_prefix(name)) continue;
    result.names.push_back(name);
    const size_t last_dot = name.rfind('.');
    if (last_dot == std::string::npos) continue;
    const std::string prefix = name.substr(0, last_dot);
    if (std::find(result.prefixes.begin(), result.prefixes.end(), prefix) ==
        result.prefixes.end()) {
      result.prefixes.push_back(prefix);
    }
  }
  return result;
}

SetParametersResult Parameters::check_locked(Parameter& parameter) const {
  const auto it = entries_.find(parameter.name);
  if (it == entries_.end()) return {false, "parameter '" + parameter.name + "' is not declared"};
  const ParameterDescriptor& declared = it->second.descriptor;
  if (declared.read_only) return {false, "parameter '" + parameter.name + "' is read-only"};
  const auto converted = parameter.value.converted_to(declared.type);
  if (!converted) {
    return {false, "parameter '" + parameter.name + "': expected " + to_string(declared.type) +
                       ", got " + parameter.value.describe()};
  }
  if (const auto violation = detail::range_violation(declared, *converted)) {
    return {false, "parameter '" + parameter.name + "': " + *violation};
  }
  parameter.value = *converted;
  return {true, ""};
}

SetParametersResult Parameters::set_atomically(const std::vector<Parameter>& parameters) {
  if (setting_thread_.load() == std::this_thread::get_id()) {
    throw Error("parameters of node '" + node_fqn_ +
                "' cannot be set from inside a parameter callback");
  }
  std::lock_guard<std::mutex> set_lock(set_mutex_);
  SettingThreadGuard guard(setting_thread_);

  std::vector<Parameter> changes = parameters;
  std::vector<ValidateCallback> validators;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (Parameter& change : changes) {
      SetParametersResult checked = check_locked(change);
      if (!checked.successful) return checked;
    }
    for (const auto& [id, callback] : validate_callbacks_) validators.push_back(callback);
  }
  for (const ValidateCallback& validate : validators) {
    SetParametersResult verdict = validate(changes);
    if (!verdict.successful) return verdict;
  }

  std::vector<PostSetCallback> notifiers;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const Parameter& change : changes) entries_.at(change.name).value = change.value;
    for (const auto& [id, callback] : post_set_callbacks_) notifiers.push_back(callback);
  }
  for (const PostSetCallback& notify : notifiers) notify(changes);
  return {true, ""};
}

std::vector<SetParametersResult> Parameters::set_each(const std::vector<Parameter>& parameters) {
  std::vector<SetParametersResult> results;
  results.reserve(parameters.size());
  for (const Parameter& parameter : parameters) results.push_back(set_atomically({parameter}));
  return results;
}

SetParametersResult Parameters::set(const std::vector<Parameter>& parameters) {
  std::vector<std::string> failures;
  for (const SetParametersResult& result : set_each(parameters)) {
    if (!result.successful) failures.push_back(result.reason);
  }
  if (failures.empty()) return {true, ""};
  return {false, join(failures, "; ")};
}

Parameters::CallbackId Parameters::add_on_set_parameters_callback(ValidateCallback callback) {
  std::lock_guard<std::mutex> lock(mutex_);
  validate_callbacks_.emplace_back(next_callback_id_, std::move(callback));
  return next_callback_id_++;
}

Parameters::CallbackId Parameters::add_post_set_parameters_callback(PostSetCallback callback) {
  std::lock_guard<std::mutex> lock(mutex_);
  post_set_callbacks_.emplace_back(next_callback_id_, std::move(callback));
  return next_callback_id_++;
}

void Parameters::remove_callback(CallbackId id) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto has_id = [id](const auto& entry) { return entry.first == id; };
  validate_callbacks_.erase(
      std::remove_if(validate_callbacks_.begin(), validate_callbacks_.end(), has_id),
      validate_callbacks_.end());
  post_set_callbacks_.erase(
      std::remove_if(post_set_callbacks_.begin(), post_set_callbacks_.end(), has_id),
      post_set_callbacks_.end());
}

std::vector<ParameterOverride> Parameters::unused_overrides() const {
  std::vector<ParameterOverride> unused;
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [name, source] : overrides_) {
    if (!source.from_wildcard && entries_.count(name) == 0) unused.push_back(source);
  }
  std::stable_sort(unused.begin(), unused.end(),
                   [](const ParameterOverride& a, const ParameterOverride& b) {
                     return std::tie(a.file, a.line) < std::tie(b.file, b.line);
                   });
  return unused;
}

void Parameters::check_overrides_used() const {
  const std::vector<ParameterOverride> unused = unused_overrides();
  if (unused.empty()) return;
  std::vector<std::string> declared;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [name, entry] : entries_) declared.push_back(name);
  }
  const ParameterOverride& first = unused.front();
  throw ConfigError(first.file, first.line, first.key,
                    "unknown parameter '" + first.key + "' for node '" + node_fqn_ +
                        "' (declared: " + (declared.empty() ? "none" : join(declared, ", ")) + ")");
}

}  // namespace veer
