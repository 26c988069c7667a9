// Translation and rotation cycles by bisection, contact corrections and capture (paper 4.1-4.3).
#include "ics/planner/moves.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "ics/kernel/cage.hpp"
#include "ics/planner/approach.hpp"

namespace ics::planner {
namespace k = ics::kernel;
namespace {

/// Largest x in [0, hi] with pred(x), assuming pred holds below some threshold and fails above.
double bisect_max(double hi, double rel_tol, const std::function<bool(double)>& pred) {
  if (!(hi > 0)) return 0.0;
  if (pred(hi)) return hi;
  double lo = 0.0;
  while (hi - lo > rel_tol * hi) {
    const double mid = 0.5 * (lo + hi);
    (pred(mid) ? lo : hi) = mid;
  }
  return lo;
}

/// MaxICS from a configuration, or 0 when it is undefined there.
double max_ics_or_zero(const k::CageFrame& f, const std::array<Vec2, 3>& q, double theta, int disc, const Vec2& dir,
                       double tol) {
  const k::MaxIcsResult r = k::max_ics(f, q, theta, disc, dir, tol);
  return r.status == k::MaxIcsStatus::Ok ? r.max_ics : 0.0;
}

}  // namespace

double absolute_slack(const Scene& s, const Options& o) { return o.slack * k::diameter(s.polygon); }
double absolute_tolerance(const Scene& s, const Options& o) { return o.overlap_tolerance * k::diameter(s.polygon); }

MoveCheck check_move(const k::CageFrame& f, const std::array<Vec2, 3>& q, double theta, int disc, const Vec2& to,
                     double tol) {
  MoveCheck m;
  const Vec2 d = to - q[disc];
  m.length = d.norm();
  if (m.length == 0.0) {
    m.caged = true;
    m.status = k::MaxIcsStatus::Ok;
    return m;
  }
  const k::MaxIcsResult r = k::max_ics(f, q, theta, disc, d / m.length, tol);
  m.status = r.status;
  m.event = r.event;
  if (r.status != k::MaxIcsStatus::Ok) return m;
  m.allowed = r.max_ics;
  m.caged = r.max_ics >= m.length;
  return m;
}

TranslationCycle max_translation_step(const Scene& s, const Vec2& dir_in, const Options& o) {
  TranslationCycle best;
  std::string why;
  const auto frame = k::make_cage_frame(s, &why);
  if (!frame) {
    best.message = why;
    return best;
  }
  const Vec2 v = dir_in.normalized();
  const double tol = absolute_tolerance(s, o), slack = absolute_slack(s, o);
  const double th = s.object_pose.theta;
  // The pusher is the disc whose inward normal points most along v.
  int p = 0;
  double bestdot = -INFINITY;
  for (int i = 0; i < 3; ++i) {
    const double dd = k::rotate(th, frame->line[i].n).dot(v);
    if (dd > bestdot) bestdot = dd, p = i;
  }
  if (!(bestdot > 0)) {
    best.status = Status::Infeasible;
    best.message = "no disc can push along this direction";
    return best;
  }
  const std::array<int, 2> others{(p + 1) % 3, (p + 2) % 3};
  for (int order = 0; order < 2; ++order) {
    TranslationCycle c;
    c.dir = v;
    c.pusher = p;
    c.leaders = order == 0 ? others : std::array<int, 2>{others[1], others[0]};
    const int a = c.leaders[0], b = c.leaders[1];
    const std::array<Vec2, 3>& q = s.discs;
    const double d_push = max_ics_or_zero(*frame, q, th, p, -v, tol);  // delta_1 = MaxICS(q, 1, -v)
    const double d_lead = max_ics_or_zero(*frame, q, th, a, v, tol);   // delta_2 = MaxICS(q, 2, v)
    c.upper_bound = std::min(d_push, d_lead);
    std::function<bool(double)> pred;
    if (o.method == Method::Direct) {
      pred = [&](double delta) {
        std::array<Vec2, 3> q1 = q;
        q1[a] += delta * v;
        if (!check_move(*frame, q, th, a, q1[a], tol).caged) return false;
        std::array<Vec2, 3> q2 = q1;
        q2[b] += delta * v;
        if (!check_move(*frame, q1, th, b, q2[b], tol).caged) return false;
        return check_move(*frame, q2, th, p, q[p] + (delta - slack) * v, tol).caged;
      };
    } else {
      // Paper 4.2 with MATH.md trap 1: gamma is signed along v, the test is delta_3 + gamma >= delta;
      // trap 2: no re-immobilizing q' means the step fails.
      pred = [&](double delta) {
        std::array<Vec2, 3> q1 = q;
        q1[a] += delta * v;
        const auto gamma = k::im_transl(*frame, q1, b, v);
        if (!gamma) return false;
        std::array<Vec2, 3> qp = q1;
        qp[b] += *gamma * v;
        const double th_p = k::im_config(*frame, qp).theta;
        const double d3 = max_ics_or_zero(*frame, qp, th_p, b, v, tol);
        return d3 + *gamma >= delta;
      };
    }
    c.step = bisect_max(c.upper_bound, o.bisection_tolerance, pred) * (1 - o.safety);
    c.status = c.step > 0 ? Status::Solved : Status::Infeasible;
    if (c.status != Status::Solved) c.message = "no positive translation step along this direction";
    if (best.status != Status::Solved || c.step > best.step) best = c;
  }
  return best;
}

namespace {

/// One rotation cycle of size delta from the scene's configuration; status Infeasible when it
/// is not safe.
RotationCycle evaluate_rotation(const k::CageFrame& f, const Scene& s, const Vec2& v, int a, int b, double delta,
                                const Options& o) {
  RotationCycle c;
  c.dir = v;
  c.mover = a;
  c.closer = b;
  c.delta = delta;
  c.status = Status::Infeasible;
  const double tol = absolute_tolerance(s, o), slack = absolute_slack(s, o);
  const double th = s.object_pose.theta;
  const std::array<Vec2, 3>& q = s.discs;
  std::array<Vec2, 3> q1 = q;
  q1[a] += delta * v;
  const auto g = k::im_transl(f, q1, b, -v);
  if (!g || !(*g > slack)) return c;  // trap 2: the minimum runs into an asymptote
  c.gamma = *g;
  std::array<Vec2, 3> q2 = q1;
  q2[b] -= c.gamma * v;
  c.after = k::im_config(f, q2);
  c.angle = k::wrap_angle(c.after.theta - th);
  if (o.method == Method::Direct) {
    if (!check_move(f, q, th, a, q1[a], tol).caged) return c;
    if (!check_move(f, q1, th, b, q1[b] - (c.gamma - slack) * v, tol).caged) return c;
  } else {
    // Paper 4.3 with MATH.md trap 3: the bound that guarantees the cage is on |gamma|.
    if (max_ics_or_zero(f, q, th, a, v, tol) < delta) return c;
    if (max_ics_or_zero(f, q2, c.after.theta, b, v, tol) < c.gamma) return c;
  }
  c.status = Status::Solved;
  return c;
}

}  // namespace

RotationCycle max_rotation_step(const Scene& s, double sense, const Options& o) {
  RotationCycle best;
  std::string why;
  const auto frame = k::make_cage_frame(s, &why);
  if (!frame) {
    best.message = why;
    return best;
  }
  best.status = Status::Infeasible;
  best.message = "no rotation cycle turns the object this way";
  const double tol = absolute_tolerance(s, o);
  const double th = s.object_pose.theta;
  const double probe = 1e-4 * k::diameter(s.polygon);
  for (int p = 0; p < 3; ++p) {
    const Vec2 v = k::rotate(th, frame->line[p].n);
    for (int order = 0; order < 2; ++order) {
      const int a = order == 0 ? (p + 1) % 3 : (p + 2) % 3;
      const int b = order == 0 ? (p + 2) % 3 : (p + 1) % 3;
      const RotationCycle small = evaluate_rotation(*frame, s, v, a, b, probe, o);
      if (small.status != Status::Solved || small.angle * sense <= 0) continue;
      const double hi = max_ics_or_zero(*frame, s.discs, th, a, v, tol);
      const double delta = bisect_max(hi, o.bisection_tolerance, [&](double d) {
                             return evaluate_rotation(*frame, s, v, a, b, d, o).status == Status::Solved;
                           }) * (1 - o.safety);
      const RotationCycle c = evaluate_rotation(*frame, s, v, a, b, delta, o);
      if (c.status == Status::Solved && std::abs(c.angle) > std::abs(best.angle)) best = c;
    }
  }
  return best;
}

RotationCycle rotation_for_angle(const Scene& s, const RotationCycle& max, double angle, const Options& o) {
  const auto frame = k::make_cage_frame(s);
  double lo = 0.0, hi = max.delta;
  RotationCycle c = max;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * max.delta; ++it) {
    const double mid = 0.5 * (lo + hi);
    const RotationCycle m = evaluate_rotation(*frame, s, max.dir, max.mover, max.closer, mid, o);
    if (m.status != Status::Solved) {
      hi = mid;
      continue;
    }
    if (std::abs(m.angle) < std::abs(angle)) lo = mid;
    else hi = mid;
  }
  c = evaluate_rotation(*frame, s, max.dir, max.mover, max.closer, hi, o);
  if (c.status != Status::Solved) c = evaluate_rotation(*frame, s, max.dir, max.mover, max.closer, lo, o);
  return c;
}

void append_translation_cycle(Plan& plan, Scene& st, const TranslationCycle& c, double step, const Options& o) {
  const double slack = absolute_slack(st, o);
  const Pose before = st.object_pose;
  const Pose after{before.x + step * c.dir.x(), before.y + step * c.dir.y(), before.theta};
  // The pusher's nominal position in the grasp: where it would touch at the pose before.
  const auto frame = k::make_cage_frame(st);
  const int p = c.pusher;
  const Vec2 n_p = k::rotate(before.theta, frame->line[p].n);
  // Its exact contact position along dir, recovered from the gap (it may sit `slack` short).
  const double gap = frame->line[p].d + n_p.dot(Vec2(before.x, before.y) - st.discs[p]);
  const Vec2 touching = st.discs[p] + (gap / n_p.dot(c.dir)) * c.dir;
  for (int i = 0; i < 2; ++i) {
    const int a = c.leaders[i];
    st.discs[a] = st.discs[a] + step * c.dir;
    plan.steps.push_back({a, st.discs[a], "translate: release disc " + std::to_string(a), before, false});
  }
  st.discs[p] = touching + (step - slack) * c.dir;
  st.object_pose = after;
  plan.steps.push_back({p, st.discs[p], "translate: push disc " + std::to_string(p), after, false});
}

void append_rotation_cycle(Plan& plan, Scene& st, const RotationCycle& c, const Options& o) {
  const double slack = absolute_slack(st, o);
  const Pose before = st.object_pose;
  st.discs[c.mover] = st.discs[c.mover] + c.delta * c.dir;
  plan.steps.push_back({c.mover, st.discs[c.mover], "rotate: release disc " + std::to_string(c.mover), before, false});
  st.discs[c.closer] = st.discs[c.closer] - (c.gamma - slack) * c.dir;
  st.object_pose = c.after;
  plan.steps.push_back({c.closer, st.discs[c.closer], "rotate: close disc " + std::to_string(c.closer), c.after, false});
}

Status append_corrections(Plan& plan, Scene& st, const std::array<double, 3>& at, const Options& o,
                          std::string* message) {
  const auto frame = k::make_cage_frame(st);
  const double tol = absolute_tolerance(st, o), slack = absolute_slack(st, o);
  const Pose pose = st.object_pose;
  std::array<Vec2, 3> target;
  for (int i = 0; i < 3; ++i) {
    // The grasp's contact at this pose, backed off by the slack along the outward normal so
    // that, exactly, the final configuration is a tiny cage rather than a penetration.
    target[i] = k::disc_centre_on_edge(st.polygon, st.contact_edges[i], at[i], st.disc_radius, pose) -
                slack * k::rotate(pose.theta, frame->line[i].n);
  }
  const double eps = 1e-12 * k::diameter(st.polygon);
  for (int round = 0; round < 30; ++round) {
    bool all_there = true, moved = false;
    for (int i = 0; i < 3; ++i) {
      const double dist = (target[i] - st.discs[i]).norm();
      if (dist <= eps) continue;
      all_there = false;
      const MoveCheck m = check_move(*frame, st.discs, pose.theta, i, target[i], tol);
      Vec2 to = target[i];
      if (!m.caged) {
        if (m.status != k::MaxIcsStatus::Ok || m.allowed <= eps) continue;
        to = st.discs[i] + (m.allowed * (1 - o.safety) / dist) * (target[i] - st.discs[i]);
      }
      st.discs[i] = to;
      plan.steps.push_back({i, to, "rotate: correct disc " + std::to_string(i) + " along its edge", pose, false});
      moved = true;
    }
    if (all_there) return Status::Solved;
    if (!moved) break;
  }
  if (message) *message = "the contact corrections along the edges cannot reach the grasp's contact points";
  return Status::Infeasible;
}

CaptureReport append_capture(Plan& plan, Scene& st, const std::array<double, 3>& at, const Options& o) {
  CaptureReport rep;
  const auto frame = k::make_cage_frame(st, &rep.message);
  if (!frame) return rep;
  const double tol = absolute_tolerance(st, o), slack = absolute_slack(st, o);
  const Pose p0 = st.object_pose;
  const std::array<Vec2, 3> home = st.discs;
  std::array<Vec2, 3> grasp;
  for (int i = 0; i < 3; ++i)
    grasp[i] = k::disc_centre_on_edge(st.polygon, st.contact_edges[i], at[i], st.disc_radius, p0);
  // Choose the closing disc whose open cage tolerates the largest orientation error and
  // contains the nominal pose.
  rep.status = Status::Infeasible;
  rep.message = "no disc opens the grasp so that the nominal pose is inside the cage";
  double best_width = -1.0;
  std::array<Vec2, 3> best_open{};
  for (int c = 0; c < 3; ++c) {
    const Vec2 v = -k::rotate(p0.theta, frame->line[c].n);
    const k::MaxIcsResult r = k::max_ics(*frame, grasp, p0.theta, c, v, tol);
    if (r.status != k::MaxIcsStatus::Ok) continue;
    const double open = o.capture_fraction * r.max_ics;
    std::array<Vec2, 3> q = grasp;
    for (int i = 0; i < 3; ++i) q[i] += (i == c ? 0.5 : -0.5) * open * v;
    const k::CageFamily fam = k::cage_family(*frame, q);
    const k::EnclosureCheck chk = k::check_enclosure(fam, 0.0);
    if (!chk.caged() || fam.psi.a(p0.theta) < 0) continue;
    double margin = INFINITY;
    for (int i = 0; i < 3; ++i) {
      const Vec2 n = k::rotate(p0.theta, frame->line[i].n);
      margin = std::min(margin, frame->line[i].d + n.dot(Vec2(p0.x, p0.y) - q[i]));
    }
    if (margin <= 0) continue;
    if (chk.arc.half_width > best_width) {
      best_width = chk.arc.half_width;
      best_open = q;
      rep.status = Status::Solved;
      rep.message.clear();
      rep.closing_disc = c;
      rep.dir = v;
      rep.max_ics = r.max_ics;
      rep.opening = open;
      rep.theta_lo = chk.arc.lo();
      rep.theta_hi = chk.arc.hi();
      rep.positions = k::slice_vertices(*frame, q, p0.theta);
      rep.position_margin = margin;
    }
  }
  if (rep.status != Status::Solved) return rep;
  const int c = rep.closing_disc;
  // Approach: the closing disc last; each disc goes around the object (at its nominal pose) where
  // the straight line would come closer than the clearance, and every segment is checked.
  const double clearance = o.approach_clearance * k::diameter(st.polygon);
  std::array<int, 3> order{(c + 1) % 3, (c + 2) % 3, c};
  for (int i : order) {
    const std::vector<Vec2> route = approach_route(st.polygon, p0, st.disc_radius, home[i], best_open[i], clearance);
    if (route.empty()) {
      rep.status = Status::Infeasible;
      rep.message = "the home position of disc " + std::to_string(i) + " is too close to the object to approach it";
      return rep;
    }
    for (size_t w = 0; w < route.size(); ++w) {
      const Vec2 to = route[w];
      if (k::segment_polygon_clearance(st.polygon, p0, st.discs[i], to) <= st.disc_radius) {
        rep.status = Status::Degenerate;
        rep.message = "the approach of disc " + std::to_string(i) + " would touch the object";
        return rep;
      }
      st.discs[i] = to;
      plan.steps.push_back({i, to,
                            "capture: approach disc " + std::to_string(i) + (w + 1 < route.size() ? " (around the object)" : ""),
                            p0, true});
    }
  }
  // Close: the immobilizing position is grasp[c] - open/2 v; stop the slack short of it.
  const Vec2 target = grasp[c] - (0.5 * rep.opening - slack) * rep.dir;
  const MoveCheck m = check_move(*frame, st.discs, p0.theta, c, target, tol);
  if (!m.caged) {
    rep.status = Status::Degenerate;
    rep.message = "the closing move of the capture is not caged all the way";
    return rep;
  }
  st.discs[c] = target;
  st.object_pose = {p0.x - 0.5 * rep.opening * rep.dir.x(), p0.y - 0.5 * rep.opening * rep.dir.y(), p0.theta};
  plan.steps.push_back({c, target, "capture: close disc " + std::to_string(c), st.object_pose, false});
  return rep;
}

}  // namespace ics::planner
