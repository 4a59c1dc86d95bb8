#include "host_sim/sim/controller.hpp"

#include <utility>

#include "host_sim/common/errors.hpp"

namespace rocket::sim {

Controller::~Controller() = default;

std::optional<ControllerOutput> Controller::step_without_measurement(double /*t*/) { return std::nullopt; }
bool Controller::prepare(double /*t*/, ControllerOutput& /*out*/) { return false; }

void ControllerRegistry::add(const std::string& name, const std::string& description, ControllerFactory factory) {
  for (Entry& e : entries_) {
    if (e.name == name) {
      e.description = description;
      e.factory = std::move(factory);
      return;
    }
  }
  entries_.push_back(Entry{name, description, std::move(factory)});
}

void ControllerRegistry::reserve(const std::string& name, const std::string& description) {
  if (find(name) == nullptr) {
    entries_.push_back(Entry{name, description, ControllerFactory{}});
  }
}

const ControllerRegistry::Entry* ControllerRegistry::find(const std::string& name) const {
  for (const Entry& e : entries_) {
    if (e.name == name) {
      return &e;
    }
  }
  return nullptr;
}

bool ControllerRegistry::contains(const std::string& name) const { return find(name) != nullptr; }

bool ControllerRegistry::available(const std::string& name) const {
  const Entry* e = find(name);
  return e != nullptr && static_cast<bool>(e->factory);
}

std::vector<std::string> ControllerRegistry::names() const {
  std::vector<std::string> out;
  for (const Entry& e : entries_) {
    out.push_back(e.name);
  }
  return out;
}

std::vector<std::string> ControllerRegistry::available_names() const {
  std::vector<std::string> out;
  for (const Entry& e : entries_) {
    if (e.factory) {
      out.push_back(e.name);
    }
  }
  return out;
}

std::string ControllerRegistry::description(const std::string& name) const {
  const Entry* e = find(name);
  return e == nullptr ? std::string() : e->description;
}

std::string ControllerRegistry::available_list() const {
  std::string out;
  for (const std::string& n : available_names()) {
    out += (out.empty() ? "" : ", ") + n;
  }
  return out.empty() ? "none" : out;
}

std::unique_ptr<Controller> ControllerRegistry::make(const std::string& name, const Scenario& scenario) const {
  const Entry* e = find(name);
  if (e == nullptr) {
    throw UnknownChoiceError("unknown controller '" + name + "' (available: " + available_list() + ")");
  }
  if (!e->factory) {
    throw NotImplementedError("controller '" + name + "' is not implemented yet (available: " + available_list() + ")");
  }
  return e->factory(scenario);
}

}  // namespace rocket::sim
