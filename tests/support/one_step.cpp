// One-step plans for tests and benchmarks.
#include "one_step.hpp"

#include <cstdio>

namespace ics::oracle {

io::PlanSpec one_step_plan(const io::SceneSpec& scene, int k, const kernel::Vec2& dir, double t,
                           const std::string& criterion) {
  io::PlanSpec p;
  p.scene = scene;
  p.criterion = criterion;
  io::StepSpec st;
  st.disc = k;
  const double x = (*scene.discs)[k][0].value + t * dir.x(), y = (*scene.discs)[k][1].value + t * dir.y();
  char bx[64], by[64];
  std::snprintf(bx, sizeof bx, "%.17g", x);
  std::snprintf(by, sizeof by, "%.17g", y);
  st.to = {io::Number{bx, x}, io::Number{by, y}};
  p.steps.push_back(st);
  return p;
}

kernel::Scene scene_before_step(const io::PlanSpec& plan, int k) {
  kernel::Scene s = io::to_kernel(plan.scene);
  for (int i = 0; i < k; ++i) s.discs[plan.steps[i].disc] = {plan.steps[i].to[0].value, plan.steps[i].to[1].value};
  return s;
}

}  // namespace ics::oracle
