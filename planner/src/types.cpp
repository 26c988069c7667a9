// Planner plain data: names of statuses and conversion to the plan file format.
#include "ics/planner/types.hpp"

namespace ics::planner {

const char* to_string(Status s) {
  switch (s) {
    case Status::Solved: return "solved";
    case Status::Infeasible: return "infeasible";
    case Status::InvalidInput: return "invalid input";
    case Status::Degenerate: return "degenerate";
  }
  return "?";
}

const char* to_string(Method m) { return m == Method::Paper ? "paper" : "direct"; }

std::array<Vec2, 3> Plan::final_discs() const {
  std::array<Vec2, 3> q = start.discs;
  for (const Step& s : steps) q[s.disc] = s.to;
  return q;
}

io::PlanSpec to_plan_spec(const Plan& plan) {
  auto num = [](double v) { return io::Number{io::format_double(v), v}; };
  io::PlanSpec p;
  p.scene = io::from_kernel(plan.start);
  for (const Step& s : plan.steps) {
    io::StepSpec st;
    st.disc = s.disc;
    st.to = {num(s.to.x()), num(s.to.y())};
    st.label = s.label;
    st.object_pose = std::array<io::Number, 3>{num(s.object_pose.x), num(s.object_pose.y), num(s.object_pose.theta)};
    st.approach = s.approach;
    p.steps.push_back(st);
  }
  return p;
}

}  // namespace ics::planner
