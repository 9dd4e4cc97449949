#include "veer_runtime/container.hpp"

#include <set>

#include "callback_fault.hpp"
#include "veer_runtime/error.hpp"

namespace veer {

Container::Container(std::shared_ptr<Context> context) : context_(std::move(context)) {
  // A bad VEER_ON_EXCEPTION stops the start, not the first fault (callback_fault.hpp).
  detail::on_exception_policy();
}

Container::~Container() {
  // Instances before libraries: loader_ is destroyed after components_ is cleared. So is the
  // work they left queued on the executor (Executor::discard_tasks): destroyed after the
  // libraries, it ran code that was no longer mapped (found by ASan: a SEGV in ~Context at the
  // end of a `veer launch` process).
  while (!components_.empty()) components_.pop_back();
  context_->executor().discard_tasks();
}

Component& Container::load(const ComponentSpec& spec) {
  if (spec.name.empty()) throw Error("component '" + spec.plugin + "' has no node name");
  names::validate_node_name(spec.name);
  const std::string fqn = names::node_fqn(spec.ns, spec.name);
  for (const auto& c : components_) {
    if (c->node().fqn() == fqn) throw Error("a component named '" + fqn + "' is already loaded");
  }
  std::vector<ParameterOverrides> layers;
  for (const auto& path : spec.parameter_files) {
    files_.push_back(ParameterFile::load(path));
    layers.push_back(files_.back().for_node(fqn));
  }
  layers.push_back(spec.parameters);
  ComponentOptions options;
  options.context = context_;
  options.node.name = spec.name;
  options.node.ns = spec.ns;
  options.node.parameter_overrides = merge(layers);
  options.node.remaps = spec.remaps;
  std::unique_ptr<Component> component;
  try {
    component = spec.package.empty() ? loader_.create_registered(spec.plugin, options)
                                     : loader_.create(spec.package, spec.plugin, options);
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    throw Error("cannot start component '" + fqn + "' (" + spec.plugin + "): " + e.what());
  }
  component->node().parameters().check_overrides_used();
  components_.push_back(std::move(component));
  return *components_.back();
}

void Container::check_wildcard_parameters() const {
  std::map<std::string, std::set<std::string>> declared;
  for (const auto& c : components_) {
    const auto names = c->node().parameters().list().names;
    declared[c->node().fqn()] = std::set<std::string>(names.begin(), names.end());
  }
  const auto unused = unused_wildcard_keys(files_, declared);
  if (!unused.empty()) {
    const auto& u = unused.front();
    throw ConfigError(
        u.file, u.line, u.key,
        "no component of this process declares this parameter (section '" + u.node_key + "')");
  }
}

bool Container::unload(const std::string& fqn) {
  for (auto it = components_.begin(); it != components_.end(); ++it) {
    if ((*it)->node().fqn() == fqn) {
      components_.erase(it);
      return true;
    }
  }
  return false;
}

std::vector<Component*> Container::components() const {
  std::vector<Component*> out;
  for (const auto& c : components_) out.push_back(c.get());
  return out;
}

void Container::spin() {
  Executor::install_signal_handlers();
  context_->executor().spin();
}

}  // namespace veer
