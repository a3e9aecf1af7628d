#include "tb3_fsr/planning/planner_factory.h"

#include <stdexcept>

namespace tb3_fsr {

namespace {

using Maker = std::unique_ptr<Planner> (*)(const PlannerConfig&);

std::unique_ptr<Planner> makeBiRRT(const PlannerConfig& c) {
  return std::make_unique<BiRRTPlanner>(c.common, c.birrt);
}

template <OmplPlanner::Kind kind>
std::unique_ptr<Planner> makeOmpl(const PlannerConfig& c) {
  return std::make_unique<OmplPlanner>(kind, c.common, c.ompl);
}

struct Entry {
  const char* name;
  Maker make;
};

// Every planner name is written here and nowhere else.
constexpr Entry kPlanners[] = {
    {"birrt", makeBiRRT},
    {"ompl_rrtconnect", makeOmpl<OmplPlanner::Kind::kRRTConnect>},
    {"ompl_rrtstar", makeOmpl<OmplPlanner::Kind::kRRTStar>},
    {"ompl_prmstar", makeOmpl<OmplPlanner::Kind::kPRMStar>},
};

}  // namespace

std::string validate(const PlannerConfig& c) {
  for (const std::string& why : {validate(c.common), validate(c.birrt), validate(c.ompl)})
    if (!why.empty()) return why;
  return {};
}

const std::vector<std::string>& plannerNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const Entry& e : kPlanners) out.emplace_back(e.name);
    return out;
  }();
  return names;
}

std::unique_ptr<Planner> makePlanner(const std::string& name, const PlannerConfig& config) {
  for (const Entry& e : kPlanners)
    if (name == e.name) return e.make(config);
  const std::vector<std::string>& names = plannerNames();
  std::string expected = names.front();
  for (size_t i = 1; i < names.size(); ++i) expected += (i + 1 == names.size() ? " or " : ", ") + names[i];
  throw std::invalid_argument("unknown planner '" + name + "' (expected " + expected + ")");
}

}  // namespace tb3_fsr
