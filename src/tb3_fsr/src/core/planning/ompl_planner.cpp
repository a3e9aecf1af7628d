#include "tb3_fsr/planning/ompl_planner.h"

#include <algorithm>
#include <mutex>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace tb3_fsr {

namespace {

Point2D toPoint(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return {v->values[0], v->values[1]};
}

// Segments checked cell by cell with the shared MotionCheck (OMPL's default samples at a resolution and
// could step over a cell).
class GridMotionValidator : public ob::MotionValidator {
 public:
  GridMotionValidator(const ob::SpaceInformationPtr& si, const MotionCheck& check) : ob::MotionValidator(si), check_(check) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = check_.isValid(toPoint(s1), toPoint(s2));
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(s1, s2)) return true;
    // Bisection for the last valid fraction of the motion.
    const Point2D a = toPoint(s1), b = toPoint(s2);
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 20; ++i) {
      const double mid = 0.5 * (lo + hi);
      (check_.isValid(a, {a.x + (b.x - a.x) * mid, a.y + (b.y - a.y) * mid}) ? lo : hi) = mid;
    }
    if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, lo, last_valid.first);
    last_valid.second = lo;
    return false;
  }

 private:
  const MotionCheck& check_;
};

// What OMPL's termination condition takes: the seconds left, 0 once past.
double secondsUntil(Deadline end) { return std::max(secondsLeft(end), 0.0); }

}  // namespace

std::string validate(const OmplParams& p) {
  if (!(p.anytime_budget > 0.0)) return "anytime_budget must be > 0";
  if (!(p.range > 0.0)) return "ompl_range must be > 0";
  return {};
}

OmplSchedule omplSchedule(bool anytime, double anytime_budget, Deadline now, Deadline deadline) {
  if (!anytime) return {deadline, deadline};
  const Deadline end = std::min(deadline, deadlineAfter(now, anytime_budget));
  return {end - std::chrono::duration_cast<Deadline::duration>((end - now) * kFinishShare), end};
}

OmplPlanner::OmplPlanner(Kind kind, const PlannerParams& common, const OmplParams& params)
    : Planner(common), kind_(kind), ompl_(params) {
  static std::once_flag once;
  std::call_once(once, [&common] {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(common.seed));
  });
}

PlanResult OmplPlanner::solve(const MotionCheck& check, const Point2D& start, const Point2D& goal, Deadline deadline) {
  const Costmap& costmap = check.costmap();
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  // The free cells' box, widened to hold a start that lies in the inflation just outside it.
  bounds.setLow(0, std::min(costmap.freeMin().x, start.x));
  bounds.setLow(1, std::min(costmap.freeMin().y, start.y));
  bounds.setHigh(0, std::max(costmap.freeMax().x, start.x));
  bounds.setHigh(1, std::max(costmap.freeMax().y, start.y));
  space->setBounds(bounds);
  og::SimpleSetup ss(space);
  const ob::SpaceInformationPtr si = ss.getSpaceInformation();
  ss.setStateValidityChecker([&check](const ob::State* s) { return check.isValid(toPoint(s)); });
  si->setMotionValidator(std::make_shared<GridMotionValidator>(si, check));
  ob::ScopedState<> s(space), g(space);
  s[0] = start.x, s[1] = start.y;
  g[0] = goal.x, g[1] = goal.y;
  ss.setStartAndGoalStates(s, g);

  bool anytime = true;
  switch (kind_) {
    case Kind::kRRTConnect: {
      auto p = std::make_shared<og::RRTConnect>(si);
      p->setRange(ompl_.range);
      ss.setPlanner(p);
      anytime = false;
      break;
    }
    case Kind::kRRTStar: {
      auto p = std::make_shared<og::RRTstar>(si);
      p->setRange(ompl_.range);
      ss.setPlanner(p);
      break;
    }
    case Kind::kPRMStar:
      ss.setPlanner(std::make_shared<og::PRMstar>(si));
      break;
  }
  ss.setup();
  const OmplSchedule schedule = omplSchedule(anytime, ompl_.anytime_budget, std::chrono::steady_clock::now(), deadline);
  const ob::PlannerStatus solved = ss.solve(ob::timedPlannerTerminationCondition(secondsUntil(schedule.solve_end)));

  PlanResult r;
  if (kind_ == Kind::kPRMStar) {
    // PRM*'s roadmap is not copied for RViz: after 0.25 s it holds ~10^4 milestones and ~5 10^5 edges, and
    // copying them took 230-720 ms (a marker nobody can read, beyond every time budget).
    r.nodes = ss.getPlanner()->as<og::PRM>()->milestoneCount();
  } else if (params().debug) {
    ob::PlannerData data(si);
    ss.getPlannerData(data);
    r.nodes = data.numVertices();
    for (unsigned int i = 0; i < data.numVertices(); ++i) {
      std::vector<unsigned int> out;
      data.getEdges(i, out);
      auto& tree = data.getVertex(i).getTag() == 2 ? r.debug.goal_tree : r.debug.start_tree;
      for (unsigned int j : out) tree.emplace_back(toPoint(data.getVertex(i).getState()), toPoint(data.getVertex(j).getState()));
    }
  }
  if (!solved || !ss.haveExactSolutionPath()) {
    r.status = PlanStatus::kTimeout;
    r.message = "no solution within the time budget";
    return r;
  }
  if (params().debug) {
    for (const ob::State* st : ss.getSolutionPath().getStates()) r.debug.route.push_back(toPoint(st));
  }
  // The simplifier stops at the schedule's end, mid-way if need be (it keeps the path valid at every step).
  ss.simplifySolution(ob::timedPlannerTerminationCondition(secondsUntil(schedule.end)));
  for (const ob::State* st : ss.getSolutionPath().getStates()) r.path.push_back(toPoint(st));
  r.status = PlanStatus::kOk;
  return r;
}

}  // namespace tb3_fsr
