#include "planning/planner_registry.hpp"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/stride/STRIDE.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <stdexcept>
#include <utility>

#include "core/yaml.hpp"
#include "planning/ompl_planners.hpp"
#include "planning/ompl_session.hpp"

namespace panelsim::planning {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

template <class P>
ob::PlannerPtr make(const ob::SpaceInformationPtr& si) {
  return std::make_shared<P>(si);
}

// The one table of planners: a name and a constructor each. Parameters are never listed here.
// registerPlannerType appends to it.
std::vector<std::pair<std::string, PlannerAllocator>>& table() {
  static std::vector<std::pair<std::string, PlannerAllocator>> planners = {
      {"RRTConnect", make<og::RRTConnect>},   {"RRT", make<og::RRT>},         {"RRTstar", make<og::RRTstar>},
      {"InformedRRTstar", make<og::InformedRRTstar>}, {"BITstar", make<og::BITstar>}, {"ABITstar", make<og::ABITstar>},
      {"AITstar", make<og::AITstar>},         {"PRM", make<og::PRM>},         {"PRMstar", make<og::PRMstar>},
      {"LazyPRM", make<og::LazyPRM>},         {"LazyPRMstar", make<og::LazyPRMstar>}, {"KPIECE1", make<og::KPIECE1>},
      {"BKPIECE1", make<og::BKPIECE1>},       {"LBKPIECE1", make<og::LBKPIECE1>}, {"EST", make<og::EST>},
      {"BiEST", make<og::BiEST>},             {"ProjEST", make<og::ProjEST>}, {"SBL", make<og::SBL>},
      {"FMT", make<og::FMT>},                 {"BFMT", make<og::BFMT>},       {"STRIDE", make<og::STRIDE>},
      {"LazyRRT", make<og::LazyRRT>},         {"TRRT", make<og::TRRT>},       {"BiTRRT", make<og::BiTRRT>},
  };
  return planners;
}

// The names of table(), in its order.
std::vector<std::string>& typeNames() {
  static std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& [name, allocate] : table()) out.push_back(name);
    return out;
  }();
  return names;
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i == text.size() || text[i] == separator) {
      out.push_back(text.substr(start, i - start));
      start = i + 1;
    }
  }
  return out;
}

std::string shortNumber(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", x);
  return buffer;
}

bool parseNumber(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(out);
}

// Checks a value against the range a planner declares for its parameter: "lo:hi" or
// "lo:step:hi" for numbers, "a,b,c" for a choice (OMPL's convention, GenericParam.h).
void checkRange(const std::string& range, const std::string& value, const std::function<core::InputError(const std::string&)>& error) {
  if (range.empty()) return;
  if (range.find(',') != std::string::npos) {
    for (const auto& choice : split(range, ','))
      if (choice == value) return;
    throw error("'" + value + "' is not one of: " + range);
  }
  const auto bounds = split(range, ':');
  double lo = 0.0, hi = 0.0, x = 0.0;
  if (bounds.size() < 2 || !parseNumber(bounds.front(), lo) || !parseNumber(bounds.back(), hi)) return;
  if (!parseNumber(value, x)) throw error("expected a number, got '" + value + "'");
  if (x < lo || x > hi) throw error("must be within [" + shortNumber(lo) + ", " + shortNumber(hi) + "] (the range the planner declares), got " + value);
}

void applyParam(ob::Planner& planner, const PlannerSpec& spec, const PlannerParam& p) {
  const auto error = [&](const std::string& why) { return core::InputError(p.where, spec.keyPath + "." + p.name, why); };
  ob::ParamSet& params = planner.params();
  if (!params.hasParam(p.name)) {
    std::vector<std::string> names;
    params.getParamNames(names);
    throw error("unknown parameter of " + spec.type + " (it has: " + joined(names) + ")");
  }
  std::string value = p.value;
  if (value == "true") value = "1";
  if (value == "false") value = "0";
  checkRange(params.getParam(p.name)->getRangeSuggestion(), value, error);
  if (!params.setParam(p.name, value)) throw error("'" + p.value + "' is not a value this parameter takes");
  // OMPL converts leniently (an integer parameter given 1.5 keeps 1): read it back.
  std::string stored;
  double want = 0.0, got = 0.0;
  if (parseNumber(value, want) && params.getParam(p.name, stored) && parseNumber(stored, got) &&
      std::abs(got - want) > 1e-6 + 1e-9 * std::abs(want)) {
    throw error("takes " + std::string(std::abs(got - std::round(got)) < 1e-12 ? "whole numbers" : "other values") + ": " + p.value +
                " was stored as " + stored);
  }
}

}  // namespace

const std::vector<std::string>& plannerTypes() { return typeNames(); }

void registerPlannerType(const std::string& name, PlannerAllocator allocate) {
  for (const auto& known : typeNames())
    if (known == name) throw std::invalid_argument("planner type '" + name + "' is registered already");
  table().emplace_back(name, std::move(allocate));
  typeNames().push_back(name);
}

ob::PlannerPtr makePlanner(const PlannerSpec& spec, const ob::SpaceInformationPtr& si) {
  for (const auto& [name, allocate] : table()) {
    if (name != spec.type) continue;
    ob::PlannerPtr planner = allocate(si);
    for (const auto& p : spec.params) applyParam(*planner, spec, p);
    // A label of its own names the planner in logs; else OMPL's name stays (BIT* calls itself
    // kBITstar in its default k-nearest form and refuses "BITstar" for it).
    if (spec.label != spec.type) planner->setName(spec.label);
    return planner;
  }
  const std::string key = spec.keyPath.empty() ? "" : spec.keyPath + (spec.type == spec.label ? "" : ".planner");
  throw core::InputError(spec.where, key, "unknown planner '" + spec.type + "' (known: " + joined(plannerTypes()) + ")");
}

PlannerSpec plannerOfType(const std::string& type) {
  PlannerSpec spec{type, type, {}, {}, ""};
  for (const auto& name : plannerTypes())
    if (name == type) return spec;
  throw core::InputError("unknown planner '" + type + "' (known: " + joined(plannerTypes()) + ")");
}

std::vector<PlannerSpec> loadPlannerSet(const std::filesystem::path& file) {
  core::YamlMap root = core::YamlMap::loadFile(file);
  root.require("planners");
  core::YamlMap planners = root.map("planners");
  std::vector<PlannerSpec> specs;
  for (const std::string& label : planners.keys()) {
    core::YamlMap entry = planners.map(label);
    PlannerSpec spec{label, label, {}, planners.location(label), planners.keyPath(label)};
    entry.read("planner", spec.type);
    for (const std::string& key : entry.keys()) {
      if (key == "planner") continue;
      const YAML::Node value = entry.take(key);
      if (!value.IsScalar()) throw entry.error(key, "expected a single value");
      spec.params.push_back({key, value.Scalar(), entry.location(key)});
    }
    entry.finish();
    specs.push_back(std::move(spec));
  }
  planners.finish();
  root.finish();
  if (specs.empty()) throw root.error("planners", "names no planner");
  // Validate now, on a stand-in space: a planner's parameters do not depend on the problem.
  const OmplSession session(0);
  auto space = std::make_shared<ob::RealVectorStateSpace>(4);
  space->setBounds(-1.0, 1.0);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  for (const auto& spec : specs) makePlanner(spec, si);
  return specs;
}

}  // namespace panelsim::planning
