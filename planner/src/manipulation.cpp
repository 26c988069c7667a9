// Full manipulation plans: capture, rotation cycles with corrections, translation cycles.
#include "ics/planner/manipulation.hpp"

#include <cmath>

#include "ics/kernel/cage.hpp"

namespace ics::planner {
namespace k = ics::kernel;
namespace {
constexpr double kPi = 3.14159265358979323846;

/// Non-negative coefficients of d in two of the three directions (they positively span).
std::array<double, 3> decompose(const Vec2& d, const std::array<Vec2, 3>& u) {
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const double det = u[i].x() * u[j].y() - u[i].y() * u[j].x();
    if (det == 0) continue;
    const double ci = (d.x() * u[j].y() - d.y() * u[j].x()) / det;
    const double cj = (u[i].x() * d.y() - u[i].y() * d.x()) / det;
    if (ci >= 0 && cj >= 0) {
      std::array<double, 3> c{0, 0, 0};
      c[i] = ci;
      c[j] = cj;
      return c;
    }
  }
  return {0, 0, 0};
}

/// Contact fractions of the discs on their edges at the object's pose.
std::array<double, 3> contact_fractions(const Scene& s) {
  std::array<double, 3> at{};
  for (int i = 0; i < 3; ++i) {
    const int e = s.contact_edges[i];
    const Vec2 a = s.polygon[e], b = s.polygon[(e + 1) % s.polygon.size()];
    const Vec2 p = k::to_object(s.object_pose, s.discs[i]);
    at[i] = (p - a).dot(b - a) / (b - a).squaredNorm();
  }
  return at;
}

/// Re-checks every caged step with the kernel from the configuration the plan reaches.
bool verify(const Plan& plan, std::string* why, double tol) {
  const auto frame = k::make_cage_frame(plan.start);
  std::array<Vec2, 3> q = plan.start.discs;
  double theta = plan.start.object_pose.theta;
  for (size_t i = 0; i < plan.steps.size(); ++i) {
    const Step& s = plan.steps[i];
    if (!s.approach) {
      const MoveCheck m = check_move(*frame, q, theta, s.disc, s.to, tol);
      if (!m.caged) {
        *why = "step " + std::to_string(i) + " (" + s.label + ") is not caged: allowed " + std::to_string(m.allowed) +
               " of " + std::to_string(m.length);
        return false;
      }
    }
    q[s.disc] = s.to;
    theta = s.object_pose.theta;
  }
  return true;
}
}  // namespace

Scene paper_demo_scene(double r) {
  Scene s = k::paper_triangle_scene(r);
  for (int i = 0; i < 3; ++i) s.discs[i] -= 1.5 * k::inward_normal(s.polygon, i);
  return s;
}

Pose paper_demo_goal() { return {-1.0, 0.5, kPi / 3}; }

PlanResult plan_manipulation(const Scene& scene, const Pose& goal, const Options& o) {
  PlanResult res;
  if (auto e = k::validate_scene(scene, o.overlap_tolerance)) {
    res.message = e->to_string();
    return res;
  }
  if (!std::isfinite(goal.x) || !std::isfinite(goal.y) || !std::isfinite(goal.theta)) {
    res.message = "goal: must be three finite numbers X,Y,THETA";
    return res;
  }
  std::string why;
  const auto frame = k::make_cage_frame(scene, &why);
  if (!frame) {
    res.status = Status::Infeasible;
    res.message = why;
    return res;
  }
  const double tol = absolute_tolerance(scene, o);
  res.plan.start = scene;
  Scene st = scene;
  // Start caged when the discs immobilize the object at its pose; otherwise capture.
  const k::ImmobilizationCheck im = k::immobilization(*frame, scene.discs);
  const k::Pose imp = k::im_config(*frame, scene.discs);
  const bool immobilizing = std::abs(im.gap) <= tol &&
                            std::hypot(imp.x - scene.object_pose.x, imp.y - scene.object_pose.y) <= 1e3 * tol &&
                            std::abs(k::wrap_angle(imp.theta - scene.object_pose.theta)) <= 1e-6;
  std::array<double, 3> at{};
  if (immobilizing) {
    at = contact_fractions(scene);
    res.grasp.edges = scene.contact_edges;
    res.grasp.at = at;
  } else {
    const GraspResult g = grasp_on_edges(scene.polygon, scene.contact_edges);
    if (g.status != Status::Solved) {
      res.status = g.status;
      res.message = "the discs do not immobilize the object, and capture on these edges is impossible: " + g.message;
      return res;
    }
    res.grasp = g.grasps[0];
    at = res.grasp.at;
    res.capture = append_capture(res.plan, st, at, o);
    if (res.capture.status != Status::Solved) {
      res.status = res.capture.status;
      res.message = "capture: " + res.capture.message;
      return res;
    }
    res.captured = true;
    res.immobilized_after.push_back(static_cast<int>(res.plan.steps.size()) - 1);
  }
  // Rotation cycles, each followed by the corrections of the contacts along the edges.
  double remaining = k::wrap_angle(goal.theta - st.object_pose.theta);
  const double goal_theta = st.object_pose.theta + remaining;
  for (int cycle = 0; std::abs(remaining) > 1e-13 && cycle < 1000; ++cycle) {
    const double sense = remaining > 0 ? 1.0 : -1.0;
    RotationCycle c = max_rotation_step(st, sense, o);
    if (c.status != Status::Solved) {
      res.status = c.status;
      res.message = "rotation: " + c.message;
      return res;
    }
    res.max_rotation_step = std::max(res.max_rotation_step, std::abs(c.angle));
    if (std::abs(c.angle) > std::abs(remaining)) c = rotation_for_angle(st, c, remaining, o);
    append_rotation_cycle(res.plan, st, c, o);
    res.immobilized_after.push_back(static_cast<int>(res.plan.steps.size()) - 1);
    ++res.rotation_cycles;
    if (append_corrections(res.plan, st, at, o, &why) != Status::Solved) {
      res.status = Status::Infeasible;
      res.message = "rotation: " + why;
      return res;
    }
    res.immobilized_after.push_back(static_cast<int>(res.plan.steps.size()) - 1);
    remaining = goal_theta - st.object_pose.theta;
  }
  st.object_pose.theta = goal_theta;  // equal to within the bisection's 1e-13
  // Translation: split the offset over the contacts' inward normals (they positively span).
  std::array<Vec2, 3> u;
  for (int i = 0; i < 3; ++i) u[i] = k::rotate(st.object_pose.theta, frame->line[i].n);
  const Vec2 offset(goal.x - st.object_pose.x, goal.y - st.object_pose.y);
  const std::array<double, 3> coef = decompose(offset, u);
  for (int i = 0; i < 3; ++i) {
    if (coef[i] <= 0) continue;
    const TranslationCycle c = max_translation_step(st, u[i], o);
    if (c.status != Status::Solved) {
      res.status = c.status;
      res.message = "translation: " + c.message;
      return res;
    }
    res.max_translation_step = std::max(res.max_translation_step, c.step);
    const int n = static_cast<int>(std::ceil(coef[i] / c.step));
    for (int j = 0; j < n; ++j) {
      append_translation_cycle(res.plan, st, c, coef[i] / n, o);
      res.immobilized_after.push_back(static_cast<int>(res.plan.steps.size()) - 1);
      ++res.translation_cycles;
    }
  }
  st.object_pose = goal;
  if (!res.plan.steps.empty()) res.plan.steps.back().object_pose = goal;
  res.final_pose = st.object_pose;
  if (!verify(res.plan, &why, tol)) {
    res.status = Status::Degenerate;
    res.message = why;
    return res;
  }
  res.status = Status::Solved;
  return res;
}

}  // namespace ics::planner
