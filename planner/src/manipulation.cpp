// Full manipulation plans: capture, rotation cycles with corrections, translation cycles.
#include "ics/planner/manipulation.hpp"

#include <algorithm>
#include <limits>
#include <climits>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <thread>

#include "ics/io/error.hpp"
#include "ics/io/number.hpp"
#include "ics/kernel/cage.hpp"
#include "ics/planner/plan_check.hpp"
#include "ics/planner/rigid_cycle.hpp"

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

/// Every recorded pose lies inside the cage it is recorded in, by a margin of a quarter of the
/// slack (so that the written numbers are inside exactly too): a pose that is not (an ideal
/// immobilized pose, which the slack leaves on the boundary up to rounding) is replaced by the
/// centre of the slice at its orientation, or at the arc's centre when that is off the arc.
void record_poses_inside(Plan& plan, double tol, double slack) {
  const auto f = k::make_cage_frame(plan.start);
  if (!f) return;
  std::array<Vec2, 3> q = plan.start.discs;
  for (Step& s : plan.steps) {
    q[s.disc] = s.to;
    if (s.approach) continue;
    Pose& p = s.object_pose;
    bool inside = true;
    for (int i = 0; i < 3; ++i)
      if (f->line[i].d + k::rotate(p.theta, f->line[i].n).dot(Vec2(p.x, p.y) - q[i]) < 0.25 * slack) inside = false;
    if (inside) continue;
    const k::Arc arc = k::feasible_arc(k::cage_family(*f, q), 0.0, tol);
    if (arc.empty()) continue;
    const double th = arc.contains(p.theta) ? p.theta : arc.centre;
    const auto v = k::slice_vertices(*f, q, th);
    const Vec2 c = (v[0] + v[1] + v[2]) / 3;
    p = {c.x(), c.y(), th};
  }
}

/// Re-checks every step with the kernel (the check behind `ics certify --fp`).
bool verify(const Plan& plan, std::string* why, double tol, k::Criterion criterion) {
  const FpPlanCheck c = check_plan_fp(plan, tol, criterion);
  const int i = c.first_failure();
  if (!c.start_caged) *why = "the plan does not start caged";
  if (i < 0) return c.start_caged;
  const FpStepCheck& s = c.steps[i];
  *why = "step " + std::to_string(i) + " (" + plan.steps[i].label + ") is not caged: allowed " +
         std::to_string(s.allowed) + " of " + std::to_string(s.length);
  return false;
}
}  // namespace

Scene paper_demo_scene(double r) {
  Scene s = k::paper_triangle_scene(r);
  for (int i = 0; i < 3; ++i) s.discs[i] -= 1.5 * k::inward_normal(s.polygon, i);
  return s;
}

Pose paper_demo_goal() { return {-1.0, 0.5, kPi / 3}; }

namespace {

/// The largest translation one cycle carries along each of 24 directions (every 15 degrees from
/// `first`), from the configuration of `st`. Pure translations leave the cage's geometry as it
/// is, so the figure holds for every cycle of a leg; rotations about the centroid turn it with
/// the object.
struct TranslationSurvey {
  std::array<Vec2, 24> dir;
  std::array<double, 24> step{};
  double best() const { return *std::max_element(step.begin(), step.end()); }
};
TranslationSurvey survey_translations(const k::CageFrame& f, const Scene& st, const std::array<double, 3>& at,
                                      const Vec2& first, const Options& o) {
  TranslationSurvey sv;
  const double diam = k::diameter(st.polygon);
  const Pose p = st.object_pose;
  const double a0 = std::atan2(first.y(), first.x());
  auto survey = [&](int j) {
    const Vec2 u(std::cos(a0 + kPi * j / 12), std::sin(a0 + kPi * j / 12));
    sv.dir[j] = u;
    const CycleChoice c = best_cycle(f, st, at, st.discs, p, [&](double l) { return translated(p, 2 * diam * l * u); },
                                     1.0, "translate", o);
    sv.step[j] = c.found ? 2 * diam * c.lambda : 0.0;
  };
  // The directions are independent: under the complete criterion (seconds each) they run in
  // parallel, each worker taking every n-th one (the result does not depend on the threads).
  const int workers = o.criterion == k::Criterion::Complete
                          ? std::clamp(o.threads > 0 ? o.threads : static_cast<int>(std::thread::hardware_concurrency()), 1, 24)
                          : 1;
  if (workers == 1) {
    for (int j = 0; j < 24; ++j) survey(j);
    return sv;
  }
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w)
    pool.emplace_back([&, w] {
      for (int j = w; j < 24; j += workers) survey(j);
    });
  for (std::thread& t : pool) t.join();
  return sv;
}

/// The largest rotation about the centroid one cycle carries (either sense).
double rotation_per_cycle(const k::CageFrame& f, const Scene& st, const std::array<double, 3>& at, const Options& o) {
  double r_max = 0;
  const Pose p = st.object_pose;
  for (double sense : {1.0, -1.0}) {
    const CycleChoice c =
        best_cycle(f, st, at, st.discs, p, [&](double l) { return rotated(p, sense * kPi / 2 * l); }, 1.0, "rotate", o);
    if (c.found) r_max = std::max(r_max, kPi / 2 * c.lambda);
  }
  return r_max;
}

/// The lower bound of PlanResult::lower_bound_moves from the surveys after capture.
void lower_bound(const TranslationSurvey& sv, double r_max, const Scene& st, const Pose& goal, int capture_moves,
                 PlanResult& res) {
  const Pose p = st.object_pose;
  const Vec2 d(goal.x - p.x, goal.y - p.y);
  const double t_max = sv.best();
  res.lower_bound_translation = t_max;
  res.lower_bound_rotation = r_max;
  const double a = std::abs(k::wrap_angle(goal.theta - p.theta));
  const double cycles = (t_max > 0 ? std::ceil(d.norm() / t_max - 1e-9) : 0) + (r_max > 0 ? std::ceil(a / r_max - 1e-9) : 0);
  // In doubles, then saturated: no plan that long is ever made, the figure only has to exceed the limit.
  const double moves = capture_moves + 3 * cycles;
  res.lower_bound_moves = moves < 9e18 ? static_cast<long long>(moves) : static_cast<long long>(9e18);
}

/// A translation split into at most two straight legs along surveyed directions: the fewest
/// cycles whose path stays within `max_path`.
struct Leg {
  Vec2 dir;
  double length = 0;
  int cycles = 0;
};
/// Cycles of `step` to cover `length`, saturated (a leg past a billion cycles is never planned; the
/// cast of a larger double to int is undefined).
int cycles_over(double length, double step) {
  const double n = std::ceil(length / step - 1e-9);
  return n < 1e9 ? static_cast<int>(n) : 1000000000;
}
std::vector<Leg> translation_legs(const TranslationSurvey& sv, const Vec2& d, double max_path) {
  std::vector<Leg> best;
  int best_cycles = INT32_MAX;
  double best_path = INFINITY;
  auto consider = [&](std::vector<Leg> legs) {
    int n = 0;
    double path = 0;
    for (const Leg& l : legs) n += l.cycles, path += l.length;
    if (path > max_path) return;
    if (n < best_cycles || (n == best_cycles && path < best_path)) best = std::move(legs), best_cycles = n, best_path = path;
  };
  // One leg along a surveyed direction parallel to d (within 1e-9 rad), else two legs with
  // coefficients clearly positive (so that rounding cannot flip the choice).
  const Vec2 dn = d.normalized();
  for (int a = 0; a < 24; ++a)
    if (sv.step[a] > 0 && sv.dir[a].dot(dn) > 0 && std::abs(sv.dir[a].x() * dn.y() - sv.dir[a].y() * dn.x()) < 1e-9)
      consider({{dn, d.norm(), cycles_over(d.norm(), sv.step[a])}});
  for (int a = 0; a < 24; ++a)
    for (int b = 0; b < 24; ++b) {
      if (a == b || !(sv.step[a] > 0) || !(sv.step[b] > 0)) continue;
      const Vec2 &ua = sv.dir[a], &ub = sv.dir[b];
      const double det = ua.x() * ub.y() - ua.y() * ub.x();
      if (std::abs(det) < 1e-9) continue;
      const double ca = (d.x() * ub.y() - d.y() * ub.x()) / det, cb = (ua.x() * d.y() - ua.y() * d.x()) / det;
      if (!(ca > 1e-9 * d.norm()) || !(cb > 1e-9 * d.norm())) continue;
      consider({{ua, ca, cycles_over(ca, sv.step[a])}, {ub, cb, cycles_over(cb, sv.step[b])}});
    }
  return best;
}

/// Appends the moves of a cycle and updates the state; false past the move limit.
bool append_cycle(PlanResult& res, Scene& st, const CycleChoice& c, const Pose& to) {
  for (const Step& s : c.moves.steps) res.plan.steps.push_back(s);
  st.discs = c.moves.discs_after;
  st.object_pose = to;
  res.immobilized_after.push_back(static_cast<int>(res.plan.steps.size()) - 1);
  return true;
}

/// One rotation cycle of the paper (Fig. 4 b-c) towards `remaining`, then its corrections along
/// the edges (Fig. 7); false, with the reason in res, when it is not possible.
bool paper_rotation_cycle(PlanResult& res, Scene& st, const std::array<double, 3>& at, double remaining,
                          const Options& o) {
  RotationCycle c = max_rotation_step(st, remaining > 0 ? 1.0 : -1.0, o);
  if (c.status != Status::Solved) {
    res.status = c.status;
    res.message = "rotation: " + c.message;
    return false;
  }
  res.max_rotation_step = std::max(res.max_rotation_step, std::abs(c.angle));
  if (std::abs(c.angle) > std::abs(remaining)) c = rotation_for_angle(st, c, remaining, o);
  append_rotation_cycle(res.plan, st, c, o);
  res.immobilized_after.push_back(static_cast<int>(res.plan.steps.size()) - 1);
  ++res.rotation_cycles;
  std::string why;
  if (append_corrections(res.plan, st, at, o, &why) != Status::Solved) {
    res.status = Status::Infeasible;
    res.message = "rotation: " + why;
    return false;
  }
  res.immobilized_after.push_back(static_cast<int>(res.plan.steps.size()) - 1);
  return true;
}

/// The direct planner's state and its three phases.
struct DirectPlanner {
  const k::CageFrame& f;
  PlanResult& res;
  Scene& st;
  const std::array<double, 3>& at;
  const Options& o;
  double diam = k::diameter(st.polygon);

  void report(const char* phase, double left) const {
    if (o.progress)
      o.progress(std::string("planning: ") + phase + ", " + std::to_string(res.plan.steps.size()) + " moves, " +
                 std::to_string(left) + " left");
  }
  bool over_limit() const { return static_cast<int>(res.plan.steps.size()) > o.max_moves; }

  /// Rigid rotation cycles about the centroid to orientation `target` (unwrapped), each as large
  /// as the cage allows; the paper's rotation cycle with corrections where none is caged.
  bool rotate_to(double target) {
    for (double remaining = target - st.object_pose.theta; std::abs(remaining) > 1e-12;
         remaining = target - st.object_pose.theta) {
      if (over_limit()) return false;
      const Pose p = st.object_pose;
      const double hi = std::min(1.0, (kPi / 2) / std::abs(remaining));
      const CycleChoice c =
          best_cycle(f, st, at, st.discs, p, [&](double l) { return rotated(p, l * remaining); }, hi, "rotate", o);
      if (c.found) {
        append_cycle(res, st, c, rotated(p, c.lambda * remaining));
        ++res.rotation_cycles;
        res.max_rotation_step = std::max(res.max_rotation_step, std::abs(c.lambda * remaining));
        if (c.lambda >= 1.0) st.object_pose.theta = target;
      } else if (!paper_rotation_cycle(res, st, at, remaining, o)) {
        return false;
      }
      report("rotating", std::abs(target - st.object_pose.theta));
    }
    st.object_pose.theta = target;
    return true;
  }

  /// Rigid translation cycles along the legs, in equal steps, ending at (x, y).
  bool translate(const std::vector<Leg>& legs, double x, double y) {
    for (size_t li = 0; li < legs.size(); ++li) {
      const Leg& leg = legs[li];
      const Pose leg_end = li + 1 == legs.size() ? Pose{x, y, st.object_pose.theta}
                                                : translated(st.object_pose, leg.length * leg.dir);
      for (int j = 0; j < 100 * std::max(1, leg.cycles); ++j) {
        const Vec2 offset(leg_end.x - st.object_pose.x, leg_end.y - st.object_pose.y);
        if (offset.norm() <= 1e-12 * diam) break;
        if (over_limit()) return false;
        const Pose p = st.object_pose;
        const double hi = 1.0 / std::max(1, leg.cycles - j);  // the rest of the leg in equal steps
        const CycleChoice c =
            best_cycle(f, st, at, st.discs, p, [&](double l) { return translated(p, l * offset); }, hi, "translate", o);
        if (!c.found) {
          res.status = Status::Infeasible;
          res.message = "translation: no caged cycle carries the object towards the goal";
          return false;
        }
        append_cycle(res, st, c, c.lambda >= 1.0 ? leg_end : translated(p, c.lambda * offset));
        ++res.translation_cycles;
        res.max_translation_step = std::max(res.max_translation_step, c.lambda * offset.norm());
        report("translating", (Vec2(x, y) - Vec2(st.object_pose.x, st.object_pose.y)).norm());
      }
    }
    return true;
  }
};

/// Direct method: rotate (rigid cycles about the centroid) to the orientation at which the
/// translation needs the fewest cycles, translate there in at most two straight legs (the object's
/// path at most 1.2 times the straight distance plus one diameter), rotate to the goal. The survey
/// of translations per cycle is relative to the object, so one survey serves every orientation.
bool plan_direct(const k::CageFrame& f, PlanResult& res, Scene& st, const std::array<double, 3>& at, const Pose& goal,
                 const TranslationSurvey& sv, double r_max, const Options& o) {
  DirectPlanner dp{f, res, st, at, o};
  const double th_s = st.object_pose.theta, goal_theta = th_s + k::wrap_angle(goal.theta - th_s);
  const Vec2 d(goal.x - st.object_pose.x, goal.y - st.object_pose.y);
  const double max_path = 1.2 * d.norm() + dp.diam;
  auto rot_cycles = [&](double a) { return r_max > 0 ? std::ceil(std::abs(a) / r_max - 1e-9) : (a == 0 ? 0 : 1e9); };
  // Candidates: translate at the goal orientation (rotate first, as the paper does), at the start,
  // or at any orientation 15 degrees apart in between or beyond.
  std::vector<double> thetas{goal_theta, th_s};
  for (int j = -12; j <= 12; ++j) thetas.push_back(th_s + kPi * j / 12);
  double best_cost = INFINITY, best_theta = goal_theta;
  std::vector<Leg> best_legs;
  for (double th : thetas) {
    std::vector<Leg> legs;
    double cost = rot_cycles(th - th_s) + rot_cycles(goal_theta - th);
    if (d.norm() > 1e-12 * dp.diam) {
      TranslationSurvey turned = sv;
      for (Vec2& u : turned.dir) u = k::rotate(th - th_s, u);
      legs = translation_legs(turned, d, max_path);
      if (legs.empty()) continue;
      for (const Leg& l : legs) cost += l.cycles;
    }
    if (cost < best_cost) best_cost = cost, best_theta = th, best_legs = legs;
  }
  if (d.norm() > 1e-12 * dp.diam && best_legs.empty()) best_legs = {{d.normalized(), d.norm(), 1}};  // step by bisection
  return dp.rotate_to(best_theta) && dp.translate(best_legs, goal.x, goal.y) && dp.rotate_to(goal_theta);
}

/// The paper's method: rotation cycles with corrections, then translation along the normals.
bool plan_paper(const k::CageFrame& f, PlanResult& res, Scene& st, const std::array<double, 3>& at, const Pose& goal,
                const Options& o) {
  double remaining = k::wrap_angle(goal.theta - st.object_pose.theta);
  const double goal_theta = st.object_pose.theta + remaining;
  for (int cycle = 0; std::abs(remaining) > 1e-13 && cycle < 1000; ++cycle) {
    if (static_cast<int>(res.plan.steps.size()) > o.max_moves) return false;
    if (!paper_rotation_cycle(res, st, at, remaining, o)) return false;
    remaining = goal_theta - st.object_pose.theta;
  }
  st.object_pose.theta = goal_theta;  // equal to within the bisection's 1e-13
  // Translation: split the offset over the contacts' inward normals (they positively span).
  std::array<Vec2, 3> u;
  for (int i = 0; i < 3; ++i) u[i] = k::rotate(st.object_pose.theta, f.line[i].n);
  const Vec2 offset(goal.x - st.object_pose.x, goal.y - st.object_pose.y);
  const std::array<double, 3> coef = decompose(offset, u);
  for (int i = 0; i < 3; ++i) {
    if (coef[i] <= 0) continue;
    const TranslationCycle c = max_translation_step(st, u[i], o);
    if (c.status != Status::Solved) {
      res.status = c.status;
      res.message = "translation: " + c.message;
      return false;
    }
    res.max_translation_step = std::max(res.max_translation_step, c.step);
    const double cycles = std::ceil(coef[i] / c.step);  // in doubles: 3 n wrapped round an int
    if (3 * cycles + static_cast<double>(res.plan.steps.size()) > o.max_moves) return false;
    const int n = static_cast<int>(cycles);
    for (int j = 0; j < n; ++j) {
      append_translation_cycle(res.plan, st, c, coef[i] / n, o);
      res.immobilized_after.push_back(static_cast<int>(res.plan.steps.size()) - 1);
      ++res.translation_cycles;
    }
  }
  return true;
}

/// The centroid's travel over the immobilized poses and its largest distance from the segment.
void path_statistics(PlanResult& res, const Pose& start, const Pose& goal) {
  const Vec2 a(start.x, start.y), b(goal.x, goal.y);
  res.straight_distance = (b - a).norm();
  Vec2 prev = a;
  for (int i : res.immobilized_after) {
    const Pose& p = res.plan.steps[i].object_pose;
    const Vec2 c(p.x, p.y);
    res.path_length += (c - prev).norm();
    prev = c;
    const Vec2 ab = b - a;
    const double t = ab.squaredNorm() > 0 ? std::clamp((c - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    res.path_deviation = std::max(res.path_deviation, (a + t * ab - c).norm());
  }
}

}  // namespace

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
  if (o.max_moves < 1) {
    res.message = "max_moves: must be at least 1";
    return res;
  }
  res.criterion = o.criterion;
  if (o.criterion == k::Criterion::Complete && o.method != Method::Direct) {
    res.message = "criterion: the complete criterion plans with the direct method only (the paper's method is built on the ICS)";
    return res;
  }
  std::string why;
  const auto frame = k::make_cage_frame(scene, &why);
  if (!frame) {
    res.status = Status::Infeasible;
    res.message = why;
    return res;
  }
  const double tol = absolute_tolerance(scene, o), slack = absolute_slack(scene, o);
  res.plan.start = scene;
  Scene st = scene;
  // Start caged when the discs immobilize the object at its pose (a grasp written the slack
  // outside counts: its gap is at most the tolerance plus twice the slack); otherwise capture.
  const k::ImmobilizationCheck im = k::immobilization(*frame, scene.discs);
  const k::Pose imp = k::im_config(*frame, scene.discs);
  const bool immobilizing = std::abs(im.gap) <= tol + 2 * slack &&
                            std::hypot(imp.x - scene.object_pose.x, imp.y - scene.object_pose.y) <= 1e3 * (tol + slack) &&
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
  const Pose start_pose = st.object_pose;
  TranslationSurvey survey;
  double r_max = 0;
  if (o.method == Method::Direct) {
    const Vec2 d(goal.x - st.object_pose.x, goal.y - st.object_pose.y);
    // The survey serves the translation legs only: a goal at the object's position needs none.
    if (d.norm() > 1e-12 * k::diameter(st.polygon)) survey = survey_translations(*frame, st, at, d, o);
    r_max = rotation_per_cycle(*frame, st, at, o);
    lower_bound(survey, r_max, st, goal, static_cast<int>(res.plan.steps.size()), res);
    if (res.lower_bound_moves > o.max_moves) {
      res.status = Status::Infeasible;
      res.message = "the goal needs at least " + std::to_string(res.lower_bound_moves) + " moves (limit " +
                    std::to_string(o.max_moves) +
                    (res.lower_bound_moves > std::numeric_limits<int>::max() ? "; more than any --max-moves allows)"
                                                                             : "; raise --max-moves)");
      return res;
    }
  }
  res.status = Status::Solved;
  const bool done = o.method == Method::Direct ? plan_direct(*frame, res, st, at, goal, survey, r_max, o)
                                               : plan_paper(*frame, res, st, at, goal, o);
  if (!done) {
    if (res.status == Status::Solved) {
      res.status = Status::Infeasible;
      res.message = "the plan needs more than " + std::to_string(o.max_moves) + " moves (raise --max-moves)";
    }
    return res;
  }
  st.object_pose = goal;
  if (!res.plan.steps.empty()) res.plan.steps.back().object_pose = goal;
  res.final_pose = st.object_pose;
  path_statistics(res, start_pose, goal);
  record_poses_inside(res.plan, tol, slack);
  if (!verify(res.plan, &why, tol, o.criterion)) {
    res.status = Status::Degenerate;
    res.message = why;
    return res;
  }
  res.status = Status::Solved;
  return res;
}

PlanResult plan_scene(const io::SceneSpec& spec, const std::array<io::Number, 3>& goal, Options o) {
  // The goal's texts are converted exactly: each must be a number as io::parse_number reads it
  // (a Number built by hand with "nan" or a value that disagrees with its text is bad input).
  for (const io::Number& g : goal) {
    std::optional<io::Number> read;
    try {
      read = io::parse_number(g.text, "goal");
    } catch (const io::InputError&) {
    }
    if (!read || read->value != g.value) {
      PlanResult bad;
      bad.message = "goal: \"" + g.text + "\" is not a finite number written as its value";
      return bad;
    }
  }
  const PlanFrame pf = PlanFrame::of_scene(spec);
  Scene local = pf.local_scene(spec);
  if (spec.grasp_at && !spec.discs) {
    // A grasp given as contact fractions must immobilize the object (its normals meet); its
    // contacts are placed the slack outside the object, as they will be written.
    PlanResult bad;
    bad.frame = pf;
    if (auto e = k::validate_scene(pf.in_scene_units(local), o.overlap_tolerance)) {
      bad.message = e->to_string();
      return bad;
    }
    std::string why;
    const auto f = k::make_cage_frame(local, &why);
    if (!f) {
      bad.message = "grasp.edges: " + why;
      return bad;
    }
    const k::ImmobilizationCheck im = k::immobilization(*f, local.discs);
    if (std::abs(im.gap) > absolute_tolerance(local, o)) {
      bad.message = "grasp.at: the grasp is not immobilizing: the contact normals do not meet (the slice stays open by " +
                    std::to_string(im.gap * pf.scale()) + "); use `ics grasp` to find one";
      return bad;
    }
    for (int i = 0; i < 3; ++i)
      local.discs[i] -= absolute_slack(local, o) * k::rotate(local.object_pose.theta, f->line[i].n);
  }
  // Validated in the scene's units (the frame's scale is a power of two: the same decision), so
  // that an overlap is named by its depth in them: at scale 1e-3 the frame's units made it 1024x.
  if (auto e = k::validate_scene(pf.in_scene_units(local), o.overlap_tolerance)) {
    PlanResult bad;
    bad.frame = pf;
    bad.message = e->to_string();
    return bad;
  }
  PlanResult r = plan_manipulation(local, pf.pose_to_local(goal), o);
  r.path_length *= pf.scale();
  r.straight_distance *= pf.scale();
  r.path_deviation *= pf.scale();
  r.max_translation_step *= pf.scale();
  r.lower_bound_translation *= pf.scale();
  r.frame = pf;
  return r;
}

io::PlanSpec to_plan_spec(const PlanResult& r, const io::SceneSpec& scene) {
  if (!r.frame) return to_plan_spec(r.plan);
  const PlanFrame& pf = *r.frame;
  io::PlanSpec p;
  p.scene = scene;
  if (r.criterion == k::Criterion::Complete) p.criterion = "complete";
  if (!scene.discs) {
    std::array<io::Point, 3> d;
    for (int i = 0; i < 3; ++i) d[i] = pf.to_world(r.plan.start.discs[i]);
    p.scene.discs = d;
    p.scene.grasp_at.reset();
  }
  for (const Step& s : r.plan.steps) {
    io::StepSpec st;
    st.disc = s.disc;
    st.to = pf.to_world(s.to);
    st.label = s.label;
    st.object_pose = pf.pose_to_world(s.object_pose);
    st.approach = s.approach;
    p.steps.push_back(st);
  }
  return p;
}

std::string far_frame_hint(const Scene& scene, const Pose& goal) {
  Vec2 c = Vec2::Zero();
  for (const Vec2& v : scene.polygon) c += v / static_cast<double>(scene.polygon.size());
  const double diam = kernel::diameter(scene.polygon);
  const Vec2 from = Vec2(scene.object_pose.x, scene.object_pose.y) + kernel::rotate(scene.object_pose.theta, c);
  const Vec2 to = Vec2(goal.x, goal.y) + kernel::rotate(goal.theta, c);
  if (!(c.norm() > 10 * diam && (to - from).norm() > 10 * diam)) return "";
  const Vec2 in_place = from - kernel::rotate(goal.theta, c);
  char buf[420];
  std::snprintf(buf, sizeof buf,
                "; the goal is the pose of the object's frame, whose origin lies %.3g from the polygon: this goal "
                "moves the polygon's vertex mean by %.3g (to turn it to theta = %.17g where it is: --goal "
                "%.17g,%.17g,%.17g, plus the move in x and y)",
                c.norm(), (to - from).norm(), goal.theta, in_place.x(), in_place.y(), goal.theta);
  return buf;
}

}  // namespace ics::planner
