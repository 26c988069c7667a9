// OMPL escape search: RRTConnect in SE(2), the object's pose as the state, the discs as obstacles.
#include "ompl_peer.hpp"

#include <chrono>
#include <cmath>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

namespace ics::apps {
namespace ob = ompl::base;
namespace og = ompl::geometric;

void ompl_seed(unsigned seed) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(seed);
}

EscapeSearch ompl_escape(const kernel::Scene& s, double time_limit) {
  const auto t0 = std::chrono::steady_clock::now();
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  const double diam = kernel::diameter(s.polygon);
  kernel::Vec2 c = (s.discs[0] + s.discs[1] + s.discs[2]) / 3.0;
  auto space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, c.x() - 4 * diam), bounds.setHigh(0, c.x() + 4 * diam);
  bounds.setLow(1, c.y() - 4 * diam), bounds.setHigh(1, c.y() + 4 * diam);
  space->setBounds(bounds);
  og::SimpleSetup ss(space);
  ss.setStateValidityChecker([&s](const ob::State* st) {
    const auto* p = st->as<ob::SE2StateSpace::StateType>();
    const kernel::Pose pose{p->getX(), p->getY(), p->getYaw()};
    for (const auto& q : s.discs)
      if (kernel::signed_distance(s.polygon, kernel::to_object(pose, q)) < s.disc_radius) return false;
    return true;
  });
  // Fine motion checks: a step of the object must not jump over a disc.
  ss.getSpaceInformation()->setStateValidityCheckingResolution(0.0005);
  ob::ScopedState<ob::SE2StateSpace> start(space);
  start->setXY(s.object_pose.x, s.object_pose.y);
  start->setYaw(s.object_pose.theta);
  ss.setStartState(start);
  auto goals = std::make_shared<ob::GoalStates>(ss.getSpaceInformation());
  for (int k = 0; k < 8; ++k) {
    ob::ScopedState<ob::SE2StateSpace> g(space);
    g->setXY(c.x() + 3 * diam * std::cos(k * M_PI / 4), c.y() + 3 * diam * std::sin(k * M_PI / 4));
    g->setYaw(s.object_pose.theta);
    goals->addState(g);
  }
  goals->setThreshold(0.05 * diam);
  ss.setGoal(goals);
  ss.setPlanner(std::make_shared<og::RRTConnect>(ss.getSpaceInformation()));
  EscapeSearch r;
  if (ss.getSpaceInformation()->isValid(start.get())) {
    const ob::PlannerStatus st = ss.solve(time_limit);
    r.escaped = st == ob::PlannerStatus::EXACT_SOLUTION;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace ics::apps
