// Floating-point plan check: the kernel's MaxICS and signed clearance along the plan's steps.
#include "ics/planner/plan_check.hpp"

#include "ics/kernel/cage.hpp"
#include "ics/planner/complete_moves.hpp"
#include "ics/planner/moves.hpp"

namespace ics::planner {
namespace k = ics::kernel;

int FpPlanCheck::first_failure() const {
  for (size_t i = 0; i < steps.size(); ++i)
    if (!steps[i].caged) return static_cast<int>(i);
  return -1;
}

namespace {
FpPlanCheck check_plan_complete(const Plan& plan, double tol) {
  FpPlanCheck out;
  const Scene& s = plan.start;
  Options o;
  o.overlap_tolerance = tol / k::diameter(s.polygon);
  o.complete_jam_depth = 0.0;  // the criterion itself, not the planner's robustness
  std::array<Vec2, 3> q = s.discs;
  std::optional<k::ReachableSet> reach;
  bool caged_seen = false;
  Pose pose = s.object_pose;
  for (const Step& st : plan.steps) {
    FpStepCheck c;
    c.length = (st.to - q[st.disc]).norm();
    if (st.approach) {
      c.caged = k::segment_polygon_clearance(s.polygon, s.object_pose, q[st.disc], st.to) > s.disc_radius;
    } else {
      if (!caged_seen) {
        caged_seen = true;
        reach = complete_reach(s, q, pose, o);
        out.start_caged = reach.has_value();
      } else if (!reach) {
        reach = complete_reach(s, q, pose, o);
      }
      if (reach) {
        const CompleteMoveCheck m = check_move_complete(s, q, *reach, st.disc, st.to, {0.0, true}, o);
        c.caged = m.caged;
        c.allowed = m.caged ? c.length : m.allowed;
        reach = m.caged ? std::optional<k::ReachableSet>(m.after) : std::nullopt;
      } else {
        c.caged = false;
      }
    }
    q[st.disc] = st.to;
    pose = st.object_pose;
    out.steps.push_back(c);
  }
  return out;
}
}  // namespace

FpPlanCheck check_plan_fp(const Plan& plan, double tol, k::Criterion criterion) {
  if (criterion == k::Criterion::Complete) return check_plan_complete(plan, tol);
  FpPlanCheck out;
  const Scene& s = plan.start;
  const auto frame = k::make_cage_frame(s);
  std::array<Vec2, 3> q = s.discs;
  double theta = s.object_pose.theta;
  bool caged_seen = false;
  for (const Step& st : plan.steps) {
    FpStepCheck c;
    c.length = (st.to - q[st.disc]).norm();
    if (st.approach) {
      c.caged = k::segment_polygon_clearance(s.polygon, s.object_pose, q[st.disc], st.to) > s.disc_radius;
    } else if (!frame) {
      c.caged = false;
      out.start_caged = false;
    } else {
      if (!caged_seen) {
        caged_seen = true;
        out.start_caged = k::check_enclosure(k::cage_family(*frame, q), 0.0, tol).caged();
      }
      const k::Arc arc = k::feasible_arc(k::cage_family(*frame, q), 0.0, tol);
      if (!arc.empty() && !arc.contains(theta)) theta = arc.centre;
      const MoveCheck m = check_move(*frame, q, theta, st.disc, st.to, tol);
      c.caged = m.caged;
      c.allowed = m.allowed;
    }
    q[st.disc] = st.to;
    theta = st.object_pose.theta;
    out.steps.push_back(c);
  }
  return out;
}

FpPlanCheck check_plan_fp(const io::PlanSpec& spec, double relative_tolerance) {
  Plan plan;
  plan.start = io::to_kernel(spec.scene);
  Pose pose = plan.start.object_pose;
  for (const io::StepSpec& w : spec.steps) {
    if (w.object_pose) pose = {(*w.object_pose)[0].value, (*w.object_pose)[1].value, (*w.object_pose)[2].value};
    plan.steps.push_back({w.disc, Vec2(w.to[0].value, w.to[1].value), w.label, pose, w.approach});
  }
  return check_plan_fp(plan, relative_tolerance * k::diameter(plan.start.polygon),
                       spec.criterion == "complete" ? k::Criterion::Complete : k::Criterion::Ics);
}

}  // namespace ics::planner
