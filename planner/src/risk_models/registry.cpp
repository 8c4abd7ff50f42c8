// The risk-model registry: the built-in models (one file each in this folder) and those added by
// registerRiskModel, found by the NAME their spec starts with.
#include <deque>
#include <limits>
#include <memory>
#include <mutex>
#include <string>

#include "covnav/planner/crowd_risk.h"
#include "risk_models.h"

namespace covnav::planner {

// The built-in models, one file each: a new model adds its file and its line here.
RiskModelEntry chanceRiskModel();  // chance_any.cpp (its shared-draw chain: chance_shared_draw.cpp)
RiskModelEntry marginRiskModel();  // margin.cpp
RiskModelEntry setRiskModel();     // set.cpp

namespace {

struct Registry {
  std::mutex mutex;
  std::deque<RiskModelEntry> entries;  // a deque: entries stay where they are as it grows
};

Registry& registry() {
  static Registry* r = [] {
    auto* made = new Registry;  // never destroyed: entries live as long as the program
    for (auto entry : {chanceRiskModel(), marginRiskModel(), setRiskModel()})
      made->entries.push_back(std::move(entry));
    return made;
  }();
  return *r;
}

// Whether spec names the entry: NAME alone or NAME:PARAMETERS.
bool names(const std::string& spec, const std::string& name) {
  return spec.compare(0, name.size(), name) == 0 &&
         (spec.size() == name.size() || spec[name.size()] == ':');
}

}  // namespace

double detail::numberAfter(const std::string& spec, const std::string& prefix) {
  const std::string number = spec.substr(prefix.size());
  std::size_t used = 0;
  double x = std::numeric_limits<double>::quiet_NaN();
  try {
    x = std::stod(number, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  return used == number.size() && !number.empty() ? x : std::numeric_limits<double>::quiet_NaN();
}

Error detail::unknownRiskModel(const std::string& spec) {
  return Error("unknown risk model '" + spec.substr(0, 40) + "' (known: " + knownRiskModels() +
               ")");
}

void registerRiskModel(RiskModelEntry entry) {
  if (entry.name.empty() || entry.name.find(':') != std::string::npos)
    throw Error("registerRiskModel: a model needs a name without ':', got '" + entry.name + "'");
  if (!entry.make) throw Error("registerRiskModel: model '" + entry.name + "' has no make()");
  if (entry.usage.empty()) entry.usage = entry.name;
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  for (const auto& e : r.entries)
    if (e.name == entry.name)
      throw Error("registerRiskModel: a risk model named '" + entry.name + "' is registered");
  r.entries.push_back(std::move(entry));
}

const RiskModelEntry* findRiskModel(const std::string& spec) {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  for (const auto& e : r.entries)
    if (names(spec, e.name)) return &e;
  return nullptr;
}

const RiskModelEntry* riskModelEntryOf(const CrowdRiskOptions& options) {
  if (options.kind == RiskModelKind::kRegistered) {
    const RiskModelEntry* e = findRiskModel(options.model_spec);
    return e && e->kind == RiskModelKind::kRegistered ? e : nullptr;
  }
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  for (const auto& e : r.entries)
    if (e.kind == options.kind) return &e;
  return nullptr;
}

std::unique_ptr<const RiskModel> makeRiskModel(const CrowdRiskOptions& options) {
  const RiskModelEntry* e = riskModelEntryOf(options);
  if (!e)
    throw detail::unknownRiskModel(options.kind == RiskModelKind::kRegistered ? options.model_spec
                                                                              : "(no model)");
  return e->make(options);
}

std::string knownRiskModels() {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  std::string out;
  for (const auto& e : r.entries) out += (out.empty() ? "" : ", ") + e.usage;
  return out;
}

}  // namespace covnav::planner
