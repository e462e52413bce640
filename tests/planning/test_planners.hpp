#pragma once
// Planners that exist only in the tests, added through the registry's hook
// (ompl_planners.hpp's registerPlannerType): OMPL planners that crash their process on purpose.
#include <sys/resource.h>

#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <csignal>
#include <mutex>

#include "planning/ompl_planners.hpp"

namespace panelsim::test {

// Base, except that the second solve() in a process raises `Signal` (the first of each child
// process bench-planners starts runs normally). Core dumps are turned off first: the crash is
// the point, not its dump. The signal's default action is restored before it is raised: under
// AddressSanitizer, its SIGSEGV handler would end the child with a report and exit status 1
// instead, and the run must end as a crash ends without a sanitizer, killed by the signal.
template <class Base, int Signal>
class CrashesOnSecondSolve : public Base {
 public:
  CrashesOnSecondSolve(const ompl::base::SpaceInformationPtr& si, const std::string& name) : Base(si) { this->setName(name); }
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override {
    static int solves = 0;
    if (++solves == 2) {
      const rlimit none{0, 0};
      setrlimit(RLIMIT_CORE, &none);
      std::signal(Signal, SIG_DFL);
      std::raise(Signal);
    }
    return Base::solve(ptc);
  }
};

// SegfaultingRRTConnect: RRTConnect that segfaults on its second run in a process;
// AbortingRRTstar: RRT* (which declares progress properties) that aborts on its second.
inline void registerTestPlanners() {
  static std::once_flag once;
  std::call_once(once, [] {
    planning::registerPlannerType("SegfaultingRRTConnect", [](const ompl::base::SpaceInformationPtr& si) {
      return std::make_shared<CrashesOnSecondSolve<ompl::geometric::RRTConnect, SIGSEGV>>(si, "SegfaultingRRTConnect");
    });
    planning::registerPlannerType("AbortingRRTstar", [](const ompl::base::SpaceInformationPtr& si) {
      return std::make_shared<CrashesOnSecondSolve<ompl::geometric::RRTstar, SIGABRT>>(si, "AbortingRRTstar");
    });
  });
}

}  // namespace panelsim::test
